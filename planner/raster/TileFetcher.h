#pragma once

#include "geo/GeoPoint.h"

#include <functional>
#include <string>

namespace fp {

// Builds a GeoTIFF (Web Mercator, EPSG:3857) for a latitude/longitude box from an XYZ tile server URL
// template ({z}, {x}, {y}; {-y} for TMS numbering), the way the operator's own imagery service serves it.
// Tiles are cached outside the project tree (default $XDG_CACHE_HOME/formation-planner/tiles, else
// ~/.cache/formation-planner/tiles) so a second run needs no network. http(s) goes through GDAL's curl;
// file:// reads local tiles. The user supplies the URL and is responsible for honouring its licence.
struct TileRequest {
    std::string urlTemplate;
    GeoPoint sw, ne;
    int zoom = 18;
    std::string cacheDir;    // empty: the default above
    std::string outPath;
    int maxTiles = 1024;     // refuse a box that would take more (a typo in the zoom, say)
};

struct TileResult {
    bool ok = false;
    bool cancelled = false;  // the progress callback said stop: no output file was written
    std::string error;
    int tiles = 0, fromCache = 0;
};

// What a request would fetch, before any tile is read: the tile count (and the mosaic's size in pixels), or why
// the request is refused (a template without {z}, {x} and {y}/{-y}, a zoom outside 0 .. 23, an inverted box, more
// tiles than maxTiles). fetchTiles refuses exactly what this refuses.
struct TileEstimate {
    std::string error;  // empty: the request can be fetched
    int tiles = 0;      // columns x rows of tiles covering the box (also set when there are too many)
    int widthPx = 0, heightPx = 0;
};
TileEstimate estimateTiles(const TileRequest& request);

// Fetches the tiles one after another, calling progress(done, total) first with done = 0 and then after each tile.
// Cooperative cancellation: when progress returns false, fetching stops at once (before the next tile, or before
// the output is written) and the result is cancelled, with no output file and no partial file left behind. Tiles
// already fetched stay in the cache.
TileResult fetchTiles(const TileRequest& request, const std::function<bool(int done, int total)>& progress = {});
std::string defaultTileCacheDir();

} // namespace fp
