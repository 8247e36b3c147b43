#pragma once

#include <gdal.h>

#include <string>
#include <vector>

class GDALDataset;

namespace fp {

// Source pixels (per band) one read may decode. A window needing more is read from an overview, or sampled
// nearest-neighbour from only as many blocks as fit, so a huge image without overviews (or a 379-byte file that
// only claims to be one) costs bounded time and memory instead of minutes and gigabytes.
constexpr double kDecodeBudgetPx = 16e6;
// The most DEM pixels under a workspace: terrain is read at full resolution (in bands of rows, so memory stays
// bounded by the budget), never sampled; past this a DEM is refused with the resampling that makes it fit.
constexpr double kMaxDemWindowPx = 256e6;
// The largest block (strip or tile) a raster may have: reading any pixel of a block decodes all of it.
constexpr double kMaxBlockPx = 16e6;

// Reads the window (x0, y0, w, h) of the bands listed (1-based) into buf: band after band, outW x outH values of
// `type` each, rows from the top. smooth asks for bilinear resampling where the budget allows it; otherwise, and
// always when !smooth, values are nearest-neighbour samples. *sampled (when given) says whether the budget made
// the read coarser than asked (fewer samples than output pixels, replicated). On failure false with *error set
// (GDAL's message, or the block size that no budget can read).
bool readWindowBounded(GDALDataset& ds, const std::vector<int>& bands, int x0, int y0, int w, int h, int outW, int outH,
                       GDALDataType type, void* buf, bool smooth, bool* sampled, std::string* error);

} // namespace fp
