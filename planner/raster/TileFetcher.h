#pragma once

#include "geo/GeoPoint.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fp {

// Builds a GeoTIFF (Web Mercator, EPSG:3857) for a latitude/longitude box from an XYZ tile server URL
// template ({z}, {x}, {y}; {-y} for TMS numbering), the way the operator's own imagery service serves it.
// Tiles are cached outside the project tree (default $XDG_CACHE_HOME/formation-planner/tiles, else
// ~/.cache/formation-planner/tiles) so a second run needs no network. http(s) goes through libcurl (http and
// https only, redirects too);
// file:// reads local tiles. The user supplies the URL and is responsible for honouring its licence.

// The bounds on each tile, so a hostile or broken server (issue 31) cannot take the memory, the disk or the time:
// the defaults are far above what a map tile needs (10-500 KB, 256 or 512 pixels a side, well under a second).
struct TileLimits {
    long long maxTileBytes = 8LL << 20;        // a tile's body, counted after gzip decoding (a gzip bomb stops here)
    long long maxTilePixels = 2048LL * 2048;   // width x height a tile declares, checked before any pixel is decoded
    double connectTimeoutS = 10;               // to connect to the server
    int stallTimeoutS = 10;                    // slower than stallBytesPerS for this long (a drip, no answer): given up
    int stallBytesPerS = 1024;
    double tileTimeoutS = 30;                  // one tile's whole request
    double totalTimeoutS = 1800;               // every tile of one fetch; what came is cached, so a rerun goes on
};

struct TileRequest {
    std::string urlTemplate;
    GeoPoint sw, ne;
    int zoom = 18;
    std::string cacheDir;    // empty: the default above
    std::string outPath;
    int maxTiles = 1024;     // refuse a box that would take more (a typo in the zoom, say)
    TileLimits limits;
};

struct TileResult {
    bool ok = false;
    bool cancelled = false;  // the progress callback said stop: no output file was written
    std::string error;
    int tiles = 0, fromCache = 0;
};

// What a request would fetch, before any tile is read: the tile count (and the mosaic's size in pixels), or why
// the request is refused (a template without {z}, {x} and {y}/{-y} or not http://, https:// or file://, a zoom
// outside 0 .. 23, an inverted box, more tiles than maxTiles). fetchTiles refuses exactly what this refuses.
struct TileEstimate {
    std::string error;  // empty: the request can be fetched
    int tiles = 0;      // columns x rows of tiles covering the box (also set when there are too many)
    int widthPx = 0, heightPx = 0;
};
TileEstimate estimateTiles(const TileRequest& request);

// Fetches the tiles one after another, calling progress(done, total) first with done = 0 and then after each tile.
// Cooperative cancellation: when progress returns false, fetching stops at once (before the next tile, or before
// the output is written) and the result is cancelled, with no output file and no partial file left behind. Tiles
// already fetched stay in the cache. A tile is cached only once it has decoded, and a cached tile is decoded again
// when used: one that does not (an older build's, or damaged) is removed and fetched again.
// Every error names the tile (z/x/y) and its URL, why, and what to do.
TileResult fetchTiles(const TileRequest& request, const std::function<bool(int done, int total)>& progress = {});
std::string defaultTileCacheDir();

// Decodes one tile's bytes as fetchTiles does, into 256 x 256 RGB planes (red, then green, then blue): opened by
// GDAL's PNG, JPEG, WEBP and GTiff drivers only (never VRT or any format that can name another file), with no
// sidecar file looked for, at most limits.maxTileBytes and limits.maxTilePixels, its blocks checked before any
// pixel is read. False with *why (a clause to follow the tile's name) when the bytes are not such an image.
bool decodeTile(const std::string& bytes, const TileLimits& limits, std::vector<std::uint8_t>& planes, std::string* why);
constexpr int kTileSidePx = 256;  // each tile's square in the mosaic, whatever size the server's tiles are

} // namespace fp
