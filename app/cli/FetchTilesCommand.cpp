// formation-planner-cli fetch-tiles: a GeoTIFF of your own area from your tile server (docs/maps.md).
#include "Commands.h"

#include "io/TextFormat.h"
#include "raster/TileFetcher.h"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace fp::cli {

namespace {

// "south,west,north,east": four numbers in the C locale's syntax, nothing else.
bool parseBox(const std::string& text, double (&v)[4]) {
    size_t start = 0;
    for (int k = 0; k < 4; ++k) {
        const size_t comma = text.find(',', start);
        if ((k < 3) != (comma != std::string::npos)) return false;
        if (!parseDecimal(text.substr(start, k < 3 ? comma - start : std::string::npos), v[k])) return false;
        start = comma + 1;
    }
    return true;
}

} // namespace

int runFetchTiles(const Args& a) {
    if (!a.has("url") || !a.has("box") || !a.has("out")) return usage("fetch-tiles needs --url TEMPLATE, --box S,W,N,E and --out FILE.tif");
    TileRequest req;
    req.urlTemplate = *a.get("url");
    req.outPath = *a.get("out");
    if (a.has("cache")) req.cacheDir = *a.get("cache");
    std::string err;
    if (a.has("zoom")) {
        auto z = parseInteger("zoom", *a.get("zoom"), 0, 23, &err);
        if (!z) return usage(err);
        req.zoom = int(*z);
    }
    double v[4];
    if (!parseBox(*a.get("box"), v))
        return usage("--box takes south,west,north,east in degrees, e.g. 12.2331,109.1145,12.2336,109.1152");
    req.sw = {v[0], v[1]};
    req.ne = {v[2], v[3]};
    const TileResult r = fetchTiles(req, [](int done, int total) {
        if (done > 0 && (done == total || done % 20 == 0)) std::cerr << "tiles " << done << " / " << total << "\n";
        return true;
    });
    if (!r.ok) {
        std::cerr << "fetch-tiles: " << r.error << "\n";
        return kExitIo;
    }
    std::cerr << "wrote " << req.outPath << " from " << r.tiles << " tiles (" << r.fromCache << " from the cache)\n";
    return kExitOk;
}

} // namespace fp::cli
