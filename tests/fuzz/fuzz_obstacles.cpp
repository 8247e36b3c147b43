// libFuzzer target: an obstacle file (CSV, or GeoJSON when built with FP_FUZZ_GEOJSON) through the importer,
// via GDAL's in-memory files.
#include "FuzzSupport.h"

#include "interop/ObstacleImport.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    fp::fuzz::quietGdal();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
#ifdef FP_FUZZ_GEOJSON
    const fp::fuzz::MemFile file("/vsimem/fuzz.geojson", data, size);
#else
    const fp::fuzz::MemFile file("/vsimem/fuzz.csv", data, size);
#endif
    const fp::ObstacleImport r = fp::importObstacles(file.path());
    (void)r.diagnostics.toString();
    for (const auto& o : r.obstacles)  // what it accepts is on Earth, with a radius and height
        if (!(std::abs(o.center.latDeg) <= 90 && std::abs(o.center.lonDeg) <= 180 && o.radiusM > 0 && o.heightM > 0)) std::abort();
    return 0;
}
