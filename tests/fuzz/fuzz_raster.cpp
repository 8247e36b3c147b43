// libFuzzer target: a raster file (any format GDAL probes: GeoTIFF, PNG, ...) through GeoRaster::open, which
// checks its georeference and decodes its first block, and a small RGBA read of what opens.
#include "FuzzSupport.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    fp::fuzz::quietGdal();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    const fp::fuzz::MemFile file("/vsimem/fuzz.tif", data, size);
    fp::Diagnostics d;
    auto raster = fp::GeoRaster::open(file.path(), d);
    (void)d.toString();
    if (!raster) return 0;
    fp::RgbaImage img;
    std::string err;
    raster->readRgba(0, 0, raster->width(), raster->height(), 16, 16, img, &err);
    (void)raster->cornersGeo();
    return 0;
}
