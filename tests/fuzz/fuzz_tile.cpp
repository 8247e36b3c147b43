// libFuzzer target: a tile's bytes as fetch-tiles decodes them (fp::decodeTile, for a server's answer and for a
// cached tile alike): GDAL's PNG, JPEG, WEBP and GTiff drivers only, no sidecar looked for, the declared size and
// the blocks checked before any pixel, a 256 x 256 RGB read. A tile that decodes must begin as one of those four
// formats does (so no other driver took it: a VRT, a GeoPackage) and fill its three planes; one that does not
// must say why, in a sentence of bounded length (it is quoted in the error naming the tile).
#include "FuzzSupport.h"

#include "raster/TileFetcher.h"

#include <cstdlib>
#include <cstring>

namespace {

// The signatures GDAL's PNG, JPEG, WEBP and GTiff drivers identify a file by (their Identify functions).
bool isOneOfTheFourImageFormats(const std::uint8_t* d, size_t n) {
    auto at = [&](size_t offset, const char* magic, size_t len) { return n >= offset + len && std::memcmp(d + offset, magic, len) == 0; };
    return at(0, "\x89PNG\r\n\x1a\n", 8) || at(0, "\xff\xd8\xff", 3) || (at(0, "RIFF", 4) && at(8, "WEBP", 4)) ||
           at(0, "II*\0", 4) || at(0, "MM\0*", 4) || at(0, "II+\0", 4) || at(0, "MM\0+", 4);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    fp::fuzz::quietGdal();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    std::vector<std::uint8_t> planes;
    std::string why;
    if (fp::decodeTile(bytes, fp::TileLimits{}, planes, &why)) {
        if (!isOneOfTheFourImageFormats(data, size)) std::abort();
        if (planes.size() != size_t(3) * fp::kTileSidePx * fp::kTileSidePx) std::abort();
    } else if (why.empty() || why.size() > 1000) {
        std::abort();
    }
    return 0;
}
