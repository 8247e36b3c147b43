#include "raster/BoundedRead.h"

#include "raster/GdalError.h"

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

GDALRasterBand* bandAt(GDALDataset& ds, int band, int level) {
    GDALRasterBand* b = ds.GetRasterBand(band);
    return (b && level >= 0) ? b->GetOverview(level) : b;
}

} // namespace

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

    // Affordable as asked: GDAL's own read (which picks an overview when zooming out), as it always was.
    const BlockGrid baseGrid = blocksOf(*base, x0, y0, w, h);
    if ((smooth ? smoothCost(baseGrid) : sampleCost(baseGrid, outW, outH)) <= kDecodeBudgetPx)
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
    if (double(grid.blockW) * double(grid.blockH) > kMaxBlockPx)
        return fail(std::to_string(grid.blockW) + " x " + std::to_string(grid.blockH) +
                    "-pixel blocks are too big to read any part of the image");
    if (smooth && smoothCost(grid) <= kDecodeBudgetPx) return readLevel(level, lx, ly, lw, lh, outW, outH, buf, true) || gdalFailure();

    // Still too much: fewer nearest samples, halving the side whose blocks cost more, until they fit.
    if (sampled) *sampled = true;
    int sw = outW, sh = outH;
    while (sampleCost(grid, sw, sh) > kDecodeBudgetPx && (sw > 1 || sh > 1)) {
        // Samples beyond one a block column (row) read no fewer blocks: drop those first.
        sw = int(std::min<long long>(sw, grid.blocksX));
        sh = int(std::min<long long>(sh, grid.blocksY));
        if (sampleCost(grid, sw, sh) <= kDecodeBudgetPx) break;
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
