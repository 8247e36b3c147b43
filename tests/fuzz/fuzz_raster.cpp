// libFuzzer target: a raster file (any format GDAL probes: GeoTIFF, PNG, ...) through GeoRaster::open, which
// checks its georeference and decodes its first block, then what the app does with what opens: a small RGBA
// read of the whole image, and for one input in eight (by length, so the choice is the input's own) the map
// view's first picture: the whole extent warped into a local frame at its centre, at 32 pixels a side instead of
// 4096. The warp's set-up (PROJ transformations, two in-memory datasets) costs about 10 ms under ASan, twice what
// the rest does: on every input it would put 10^6 inputs out of reach.
#include "FuzzSupport.h"

#include "geo/LocalFrame.h"

#include <algorithm>
#include <cmath>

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
    const fp::LocalFrame frame(raster->pixelToGeo(raster->width() / 2.0, raster->height() / 2.0));
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const fp::GeoPoint& c : raster->cornersGeo()) {
        lo = lo.cwiseMin(frame.toLocal(c));
        hi = hi.cwiseMax(frame.toLocal(c));
    }
    const double side = std::max(hi.x() - lo.x(), hi.y() - lo.y());
    if (size % 8 == 0 && std::isfinite(side) && side > 0) raster->warpToLocal(frame, lo, hi, side / 32.0, img, &err);
    return 0;
}
