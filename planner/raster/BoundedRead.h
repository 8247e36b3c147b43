#pragma once

#include <gdal.h>

#include <string>
#include <vector>

class GDALDataset;

namespace fp {

// Source pixels (per band read) one read may decode. A window needing more is read from an overview, or sampled
// nearest-neighbour from only as many blocks as fit, so a huge image without overviews (or a 379-byte file that
// only claims to be one) costs bounded time and memory instead of minutes and gigabytes. In a pixel-interleaved
// file a block holds every band, so a read of k of its n bands decodes n/k samples for each pixel it counts.
constexpr double kDecodeBudgetPx = 16e6;
// The most DEM pixels under a workspace: terrain is read at full resolution (in bands of rows, so memory stays
// bounded by the budget), never sampled; past this a DEM is refused with the resampling that makes it fit.
constexpr double kMaxDemWindowPx = 256e6;
// The largest block (strip or tile) a raster may have: reading any pixel of a block decodes all of it.
constexpr double kMaxBlockPx = 16e6;
// The most bytes one block may decode to, all the bands it holds together: GDAL allocates a whole block to read any
// pixel of it, outside its cache's bound. kMaxBlockPx of one Float64 band; a 442-byte TIFF whose 32,832-pixel
// strips each held 65,535 bands made GDAL allocate 2.15 GB (fuzz_raster, tests/fixtures/reproducers).
constexpr double kMaxBlockBytes = 128e6;

// How many bands one block of ds holds: every band where they are pixel-interleaved (GeoTIFF's contiguous
// planar configuration, PNG, JPEG) or the driver does not say, else 1 (INTERLEAVE=BAND or LINE).
int bandsPerBlock(GDALDataset& ds);

// Whether every block of ds, at every level (the overviews too: GDAL picks one itself when zooming out), can be
// decoded within kMaxBlockPx and kMaxBlockBytes. If not, false with *why ("is stored in blocks of ...", to follow
// the file's name) and *fix (the gdal_translate that makes it readable). Reads no pixel.
bool blocksWithinBounds(GDALDataset& ds, std::string* why, std::string* fix);

// Reads the window (x0, y0, w, h) of the bands listed (1-based) into buf: band after band, outW x outH values of
// `type` each, rows from the top. smooth asks for bilinear resampling where the budget allows it; otherwise, and
// always when !smooth, values are nearest-neighbour samples. *sampled (when given) says whether the budget made
// the read coarser than asked (fewer samples than output pixels, replicated). On failure false with *error set
// (GDAL's message, or the block size that no budget can read).
bool readWindowBounded(GDALDataset& ds, const std::vector<int>& bands, int x0, int y0, int w, int h, int outW, int outH,
                       GDALDataType type, void* buf, bool smooth, bool* sampled, std::string* error);

} // namespace fp
