#include "raster/BoundedRead.h"

#include "raster/GdalError.h"
#include "io/TextFormat.h"

#include <cpl_string.h>
#include <gdal_priv.h>

#include <algorithm>
#include <cstring>

namespace fp {

namespace {

// The blocks a window of one level touches.
struct BlockGrid {
    long long blockW = 1, blockH = 1, blocksX = 1, blocksY = 1;
};

BlockGrid blocksOf(GDALRasterBand& band, int x0, int y0, int w, int h) {
    int bw = 0, bh = 0;
    band.GetBlockSize(&bw, &bh);
    BlockGrid g;
    g.blockW = std::max(1, bw);
    g.blockH = std::max(1, bh);
    g.blocksX = (x0 + w - 1) / g.blockW - x0 / g.blockW + 1;
    g.blocksY = (y0 + h - 1) / g.blockH - y0 / g.blockH + 1;
    return g;
}

// Pixels decoded: every block of the window for a resampled read; for sw x sh nearest samples only the blocks
// they fall in, at most one block column a sample column and one block row a sample row.
double smoothCost(const BlockGrid& g) { return double(g.blocksX * g.blockW) * double(g.blocksY * g.blockH); }
double sampleCost(const BlockGrid& g, int sw, int sh) {
    return double(std::min<long long>(g.blocksX, sw) * g.blockW) * double(std::min<long long>(g.blocksY, sh) * g.blockH);
}

// What is wrong with one level's blocks ("blocks of W x H pixels ..."), or "" when one can be decoded.
std::string blockProblem(GDALRasterBand& band, int together) {
    int bw = 0, bh = 0;
    band.GetBlockSize(&bw, &bh);
    const double px = double(std::max(1, bw)) * double(std::max(1, bh));
    const int valueBytes = std::max(1, GDALGetDataTypeSizeBytes(band.GetRasterDataType()));
    const double bytes = px * valueBytes * together;
    if (px > kMaxBlockPx)
        return formatText("blocks of %d x %d pixels, too big to read a part of it (the limit is %.0f million pixels a block)", bw, bh,
                          kMaxBlockPx / 1e6);
    if (bytes > kMaxBlockBytes)
        return formatText("blocks of %d x %d pixels %s, %.0f MB a block decoded: too big to read a part of it (the limit is %.0f MB a block)",
                          bw, bh,
                          together > 1 ? formatText("with all %d bands in each", together).c_str()
                                       : formatText("of %d-byte values", valueBytes).c_str(),
                          bytes / 1e6, kMaxBlockBytes / 1e6);
    return "";
}

GDALRasterBand* bandAt(GDALDataset& ds, int band, int level) {
    GDALRasterBand* b = ds.GetRasterBand(band);
    return (b && level >= 0) ? b->GetOverview(level) : b;
}

} // namespace

int bandsPerBlock(GDALDataset& ds) {
    const char* interleave = ds.GetMetadataItem("INTERLEAVE", "IMAGE_STRUCTURE");
    if (interleave && (EQUAL(interleave, "BAND") || EQUAL(interleave, "LINE"))) return 1;
    // PIXEL, or nothing said: a driver that does not say may decode every band together, so count them all.
    return std::max(1, ds.GetRasterCount());
}

bool blocksWithinBounds(GDALDataset& ds, std::string* why, std::string* fix) {
    const int together = bandsPerBlock(ds);
    for (int b = 1; b <= ds.GetRasterCount(); ++b) {
        GDALRasterBand* base = ds.GetRasterBand(b);
        if (!base) continue;
        for (int level = -1; level < base->GetOverviewCount(); ++level) {
            GDALRasterBand* band = level < 0 ? base : base->GetOverview(level);
            if (!band) continue;
            const std::string problem = blockProblem(*band, together);
            if (problem.empty()) continue;
            if (why) *why = "is stored in " + problem + (level < 0 ? "" : formatText(" (in its overview %d)", level + 1)) + ".";
            if (fix) {
                if (level >= 0) *fix = "rebuild its overviews: gdaladdo -clean in.tif, then gdaladdo -r average in.tif.";
                else if (together > 1 && problem.find("MB") != std::string::npos)
                    *fix = "keep only the bands the planner reads, each stored apart, in tiles: "
                           "gdal_translate -b 1 -b 2 -b 3 -co INTERLEAVE=BAND -co TILED=YES in.tif out.tif (a DEM: -b 1).";
                else *fix = "retile it: gdal_translate -co TILED=YES in.tif out.tif.";
            }
            return false;
        }
    }
    return true;
}

bool readWindowBounded(GDALDataset& ds, const std::vector<int>& bands, int x0, int y0, int w, int h, int outW, int outH,
                       GDALDataType type, void* buf, bool smooth, bool* sampled, std::string* error) {
    if (sampled) *sampled = false;
    auto fail = [&](const std::string& why) {
        if (error) *error = why;
        return false;
    };
    if (bands.empty() || w < 1 || h < 1 || outW < 1 || outH < 1) return fail("an empty read");
    const size_t valueBytes = size_t(GDALGetDataTypeSizeBytes(type));
    auto readLevel = [&](int level, int lx, int ly, int lw, int lh, int bufW, int bufH, void* dst, bool bilinear) {
        for (size_t i = 0; i < bands.size(); ++i) {
            GDALRasterBand* b = bandAt(ds, bands[i], level);
            if (!b) return false;
            GDALRasterIOExtraArg extra;
            INIT_RASTERIO_EXTRA_ARG(extra);
            extra.eResampleAlg = bilinear ? GRIORA_Bilinear : GRIORA_NearestNeighbour;
            char* plane = static_cast<char*>(dst) + i * size_t(bufW) * size_t(bufH) * valueBytes;
            if (b->RasterIO(GF_Read, lx, ly, lw, lh, plane, bufW, bufH, type, 0, 0, &extra) != CE_None) return false;
        }
        return true;
    };
    auto gdalFailure = [&]() {
        const std::string why = lastGdalError();
        return fail(why.empty() ? std::string("read error") : why);
    };
    GDALRasterBand* base = ds.GetRasterBand(bands.front());
    if (!base) return fail("no such band");
    // Samples decoded for each pixel counted, per band read: a pixel-interleaved block holds all n bands, so
    // reading k of them decodes n samples a pixel where the budget allows k (at least 1: k <= n).
    const double perPixel = std::max(1.0, double(bandsPerBlock(ds)) / double(bands.size()));
    auto smoothFits = [&](const BlockGrid& g) { return smoothCost(g) * perPixel <= kDecodeBudgetPx; };
    auto samplesFit = [&](const BlockGrid& g, int sw, int sh) { return sampleCost(g, sw, sh) * perPixel <= kDecodeBudgetPx; };

    // Affordable as asked: GDAL's own read (which picks an overview when zooming out), as it always was.
    const BlockGrid baseGrid = blocksOf(*base, x0, y0, w, h);
    if (smooth ? smoothFits(baseGrid) : samplesFit(baseGrid, outW, outH))
        return readLevel(-1, x0, y0, w, h, outW, outH, buf, smooth) || gdalFailure();

    // Otherwise the coarsest overview still at least as fine as the output, if every band has it.
    int level = -1;
    double scaleX = 1, scaleY = 1;
    for (int i = 0; i < base->GetOverviewCount(); ++i) {
        GDALRasterBand* o = base->GetOverview(i);
        if (!o || o->GetXSize() < 1 || o->GetYSize() < 1) continue;
        bool everyBand = true;
        for (int b : bands) {
            GDALRasterBand* ob = bandAt(ds, b, i);
            everyBand = everyBand && ob && ob->GetXSize() == o->GetXSize() && ob->GetYSize() == o->GetYSize();
        }
        const double sx = double(base->GetXSize()) / o->GetXSize(), sy = double(base->GetYSize()) / o->GetYSize();
        if (everyBand && sx <= double(w) / outW * 1.0001 && sy <= double(h) / outH * 1.0001 && sx * sy > scaleX * scaleY) {
            level = i;
            scaleX = sx;
            scaleY = sy;
        }
    }
    GDALRasterBand* at = bandAt(ds, bands.front(), level);
    const int levelW = at->GetXSize(), levelH = at->GetYSize();
    const int lx = std::clamp(int(x0 / scaleX), 0, levelW - 1), ly = std::clamp(int(y0 / scaleY), 0, levelH - 1);
    const int lw = std::clamp(int(w / scaleX + 0.5), 1, levelW - lx), lh = std::clamp(int(h / scaleY + 0.5), 1, levelH - ly);
    const BlockGrid grid = blocksOf(*at, lx, ly, lw, lh);
    // GeoRaster::open refuses such a file (blocksWithinBounds); this is for any other dataset read here.
    const std::string problem = blockProblem(*at, bandsPerBlock(ds));
    if (!problem.empty()) return fail("stored in " + problem);
    if (smooth && smoothFits(grid)) return readLevel(level, lx, ly, lw, lh, outW, outH, buf, true) || gdalFailure();

    // Still too much: fewer nearest samples, halving the side whose blocks cost more, until they fit (or one
    // sample is left: a single block, which blockProblem has bounded).
    if (sampled) *sampled = true;
    int sw = outW, sh = outH;
    while (!samplesFit(grid, sw, sh) && (sw > 1 || sh > 1)) {
        // Samples beyond one a block column (row) read no fewer blocks: drop those first.
        sw = int(std::min<long long>(sw, grid.blocksX));
        sh = int(std::min<long long>(sh, grid.blocksY));
        if (samplesFit(grid, sw, sh)) break;
        if ((sw * grid.blockW >= sh * grid.blockH && sw > 1) || sh == 1) sw = (sw + 1) / 2;
        else sh = (sh + 1) / 2;
    }
    if (sw == outW && sh == outH) return readLevel(level, lx, ly, lw, lh, outW, outH, buf, false) || gdalFailure();
    std::vector<char> samples(size_t(sw) * size_t(sh) * valueBytes * bands.size());
    if (!readLevel(level, lx, ly, lw, lh, sw, sh, samples.data(), false)) return gdalFailure();
    // Each output pixel takes the sample its centre falls in.
    for (size_t i = 0; i < bands.size(); ++i) {
        const char* from = samples.data() + i * size_t(sw) * size_t(sh) * valueBytes;
        char* to = static_cast<char*>(buf) + i * size_t(outW) * size_t(outH) * valueBytes;
        for (int y = 0; y < outH; ++y) {
            const size_t sy = size_t((long long)y * sh / outH);
            for (int x = 0; x < outW; ++x) {
                const size_t sx = size_t((long long)x * sw / outW);
                std::memcpy(to + (size_t(y) * size_t(outW) + size_t(x)) * valueBytes, from + (sy * size_t(sw) + sx) * valueBytes, valueBytes);
            }
        }
    }
    return true;
}

} // namespace fp
