#include "raster/GeoRaster.h"
#include "io/TextFormat.h"
#include "raster/BoundedRead.h"
#include "raster/GdalError.h"

#include "geo/LocalFrame.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <gdal_priv.h>
#include <gdalwarper.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <set>

namespace fp {

void ensureGdalRegistered() {
    static std::once_flag once;
    std::call_once(once, [] {
        GDALAllRegister();
        // Messages come back through our diagnostics, not GDAL's stderr.
        CPLSetErrorHandler(CPLQuietErrorHandler);
        // GDAL's block cache defaults to 5 % of the RAM; a planner needs far less, and a bound keeps a huge
        // image from taking gigabytes. An operator's GDAL_CACHEMAX still wins.
        if (!CPLGetConfigOption("GDAL_CACHEMAX", nullptr)) GDALSetCacheMax64(256LL << 20);
    });
}

GeoRaster::~GeoRaster() {
    if (toWgs84_) OGRCoordinateTransformation::DestroyCT(toWgs84_);
    if (fromWgs84_) OGRCoordinateTransformation::DestroyCT(fromWgs84_);
    if (ds_) GDALClose(ds_);
}

namespace {

std::mutex trustedMutex;
std::set<std::string> trustedPaths;

std::string normalPath(const std::string& path) {
    std::error_code ec;
    const auto p = std::filesystem::weakly_canonical(path, ec);
    return ec ? path : p.string();
}

} // namespace

const char* const* missionRasterDrivers() {
    static const char* const kDrivers[] = {"GTiff", "PNG", "JPEG", "WEBP", "SRTMHGT", "MBTiles", nullptr};
    return kDrivers;
}

void trustChosenRaster(const std::string& path) {
    std::lock_guard<std::mutex> lock(trustedMutex);
    trustedPaths.insert(normalPath(path));
}

std::unique_ptr<GeoRaster> GeoRaster::open(const std::string& path, Diagnostics& d, RasterOrigin origin) {
    ensureGdalRegistered();
    std::error_code ec;
    const bool virtualPath = path.rfind("/vsi", 0) == 0 || path.rfind("<", 0) == 0;
    if (origin == RasterOrigin::NamedByMission) {
        std::lock_guard<std::mutex> lock(trustedMutex);
        if (trustedPaths.count(normalPath(path))) origin = RasterOrigin::ChosenByUser;
    }
    const bool limited = origin == RasterOrigin::NamedByMission;
    const char* const kFix = "convert it to a GeoTIFF (gdal_translate -of GTiff IN OUT.tif) and name OUT.tif in the mission, or open the file "
                             "yourself in the app (Mission > Set imagery or Set DEM), where every GDAL format is read";
    // A zipped DEM on this machine (docs/maps.md's /vsizip/N12E109.hgt.zip/N12E109.hgt) is the one virtual path a
    // mission may name: the archive is a local file, and what is in it opens with the same drivers.
    const bool localZip = path.rfind("/vsizip/", 0) == 0 && path.find("/vsi", 1) == std::string::npos && path.find('<') == std::string::npos;
    if (limited && !localZip && (virtualPath || path.find("/vsi") != std::string::npos)) {
        d.error(path, "", "is a GDAL virtual path, which a mission's raster may not be: it would read from other files or hosts.", kFix);
        return nullptr;
    }
    if (!virtualPath && !std::filesystem::exists(path, ec)) {
        d.error(path, "", "no such file.", "check the path.");
        return nullptr;
    }
    CPLErrorReset();
    std::unique_ptr<GeoRaster> r(new GeoRaster);
    r->path_ = path;
    r->ds_ = static_cast<GDALDataset*>(
        GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, limited ? missionRasterDrivers() : nullptr, nullptr, nullptr));
    if (!r->ds_ && limited) {
        // What it is, told from its first bytes by every driver's identify (which opens nothing else).
        GDALDriverH other = GDALIdentifyDriverEx(path.c_str(), GDAL_OF_RASTER, nullptr, nullptr);
        if (other) {
            d.error(path, "", std::string("is a ") + GDALGetDriverLongName(other) + " (" + GDALGetDriverShortName(other) +
                                  ") file; a raster a mission names is opened only as GeoTIFF, PNG, JPEG, WebP, SRTM .hgt or MBTiles "
                                  "(a VRT or a WMS description reads other files and hosts).",
                    kFix);
            return nullptr;
        }
    }
    if (!r->ds_) {
        const std::string why = lastGdalError();
        d.error(path, "", "is not a raster GDAL can read" + (why.empty() ? std::string(".") : " (" + why + ")."),
                "use a GeoTIFF, a PNG or JPEG with a world file, an MBTiles file or a GDAL WMS description.");
        return nullptr;
    }
    r->width_ = r->ds_->GetRasterXSize();
    r->height_ = r->ds_->GetRasterYSize();
    r->bands_ = r->ds_->GetRasterCount();
    if (r->bands_ < 1 || r->width_ < 1 || r->height_ < 1) {
        d.error(path, "", "has no raster bands.", "use an image or elevation raster.");
        return nullptr;
    }
    // Any read decodes whole blocks, every band a block holds, GDAL allocating all of it at once: one bigger than
    // the bounds would cost that much for a single pixel. Checked on the header alone, before any read.
    std::string why, fix;
    if (!blocksWithinBounds(*r->ds_, &why, &fix)) {
        d.error(path, "", why, fix);
        return nullptr;
    }
    const bool hasGt = r->ds_->GetGeoTransform(r->gt_) == CE_None;
    const OGRSpatialReference* srs = r->ds_->GetSpatialRef();
    if (!hasGt || (r->gt_[0] == 0 && r->gt_[1] == 1 && r->gt_[3] == 0 && r->gt_[5] == 1)) {
        d.error(path, "", "has no georeference: no geotransform in the file and no world file beside it.",
                "georeference it (gdal_translate -a_ullr ... -a_srs ...), or put a world file (.wld, .pgw, .jgw) and a .prj beside it.");
        return nullptr;
    }
    // A world-file image usually carries its CRS in an ESRI .prj beside it, which not every GDAL driver reads.
    OGRSpatialReference sidecar;
    if ((!srs || srs->IsEmpty()) && !virtualPath) {
        const std::filesystem::path prj = std::filesystem::path(path).replace_extension(".prj");
        if (std::filesystem::exists(prj, ec)) {
            char** lines = CSLLoad(prj.string().c_str());
            if (lines && sidecar.importFromESRI(lines) == OGRERR_NONE) srs = &sidecar;
            else if (lines && lines[0] && sidecar.SetFromUserInput(lines[0]) == OGRERR_NONE) srs = &sidecar;
            CSLDestroy(lines);
        }
    }
    if (!srs || srs->IsEmpty()) {
        d.error(path, "", "has a geotransform but no coordinate reference system, so its pixels cannot be placed.",
                "add a .prj file beside it or assign one: gdal_translate -a_srs EPSG:... in out.tif.");
        return nullptr;
    }
    OGRSpatialReference source(*srs), wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    r->crsName_ = source.GetName() ? source.GetName() : "unnamed CRS";
    char* wkt = nullptr;
    source.exportToWkt(&wkt);
    r->wkt_ = wkt ? wkt : "";
    CPLFree(wkt);
    CPLErrorReset();
    r->toWgs84_ = OGRCreateCoordinateTransformation(&source, &wgs84);
    r->fromWgs84_ = OGRCreateCoordinateTransformation(&wgs84, &source);
    double probeX = r->gt_[0] + r->gt_[1] * r->width_ / 2.0, probeY = r->gt_[3] + r->gt_[5] * r->height_ / 2.0;
    if (!r->toWgs84_ || !r->fromWgs84_ || !r->toWgs84_->Transform(1, &probeX, &probeY)) {
        d.error(path, "", "its coordinate reference system (" + r->crsName_ + ") cannot be transformed to WGS 84" +
                              (lastGdalError().empty() ? "." : " (" + lastGdalError() + ")."),
                "reproject it first: gdalwarp -t_srs EPSG:4326 in out.tif.");
        return nullptr;
    }
    if (!GDALInvGeoTransform(r->gt_, r->inv_)) {
        d.error(path, "", "its geotransform cannot be inverted.", "check the file's georeference.");
        return nullptr;
    }
    // Decode a little of it now, so a truncated or corrupt file fails here, not half-way through drawing.
    // Not for a tile service description: its corners are tiles nobody asked for.
    const std::string driver = r->ds_->GetDriver() ? r->ds_->GetDriver()->GetDescription() : "";
    if (driver == "WMS" || driver == "WMTS") return r;
    // Through the bounded read like every other: the corners' blocks decode every band they hold.
    std::uint8_t probe[64];
    CPLErrorReset();
    const int cornerW = std::min(r->width_, 8), cornerH = std::min(r->height_, 8);
    const int lastX = r->width_ - cornerW, lastY = r->height_ - cornerH;
    for (int pass = 0; pass < 2; ++pass) {
        const int x = pass ? lastX : 0, y = pass ? lastY : 0;
        std::string readError;
        if (!readWindowBounded(*r->ds_, {1}, x, y, cornerW, cornerH, cornerW, cornerH, GDT_Byte, probe, false, nullptr, &readError)) {
            d.error(path, "", "cannot be decoded (" + readError + "): the file is truncated or corrupt.", "download or export it again.");
            return nullptr;
        }
    }
    if (double(r->width_) * double(r->height_) > kDecodeBudgetPx && r->overviewCount() == 0)
        d.warning(path, "", formatText("is %d x %d pixels with no overviews: zoomed out, it is drawn from samples (coarse) to stay quick.",
                                       r->width_, r->height_),
                  "build overviews for a smooth picture: gdaladdo -r average " + path + ".");
    return r;
}

int GeoRaster::overviewCount() const { return ds_->GetRasterBand(1)->GetOverviewCount(); }

GeoPoint GeoRaster::pixelToGeo(double px, double py) const {
    double x = gt_[0] + px * gt_[1] + py * gt_[2];
    double y = gt_[3] + px * gt_[4] + py * gt_[5];
    toWgs84_->Transform(1, &x, &y);
    return {y, x};
}

bool GeoRaster::geoToPixel(const GeoPoint& g, double& px, double& py) const {
    double x = g.lonDeg, y = g.latDeg;
    if (!fromWgs84_->Transform(1, &x, &y)) return false;
    px = inv_[0] + x * inv_[1] + y * inv_[2];
    py = inv_[3] + x * inv_[4] + y * inv_[5];
    return true;
}

std::array<GeoPoint, 4> GeoRaster::cornersGeo() const {
    return {pixelToGeo(0, 0), pixelToGeo(width_, 0), pixelToGeo(width_, height_), pixelToGeo(0, height_)};
}

bool GeoRaster::readRgba(int x0, int y0, int w, int h, int outW, int outH, RgbaImage& out, std::string* error) const {
    out.width = outW;
    out.height = outH;
    out.pixels.assign(size_t(outW) * size_t(outH) * 4, 255);
    GDALRasterBand* first = ds_->GetRasterBand(1);
    const bool palette = bands_ == 1 && first->GetColorInterpretation() == GCI_PaletteIndex && first->GetColorTable();
    const bool grey = bands_ < 3 && !palette;
    CPLErrorReset();
    const int channels = (palette || grey) ? 1 : std::min(bands_, 4);
    // The channels in one read: in a pixel-interleaved file each block holds them all, and the budget counts a
    // block once for the bands read together (read apart, each would be charged for every band's samples).
    std::vector<int> bandList;
    for (int c = 1; c <= channels; ++c) bandList.push_back(c);
    const size_t plane = size_t(outW) * size_t(outH);
    std::vector<std::uint8_t> planes(plane * size_t(channels));
    std::string why;
    if (!readWindowBounded(*ds_, bandList, x0, y0, w, h, outW, outH, GDT_Byte, planes.data(), !palette, nullptr, &why)) {
        if (error) *error = path_ + ": " + why;
        return false;
    }
    for (int c = 0; c < channels; ++c) {
        GDALRasterBand* band = ds_->GetRasterBand(c + 1);
        const std::uint8_t* buf = planes.data() + size_t(c) * plane;
        int hasNodata = 0;
        const double nodata = band->GetNoDataValue(&hasNodata);
        for (size_t i = 0; i < plane; ++i) {
            std::uint8_t* px = &out.pixels[i * 4];
            if (palette) {
                const GDALColorEntry* e = first->GetColorTable()->GetColorEntry(buf[i]);
                if (e) { px[0] = std::uint8_t(e->c1); px[1] = std::uint8_t(e->c2); px[2] = std::uint8_t(e->c3); px[3] = std::uint8_t(e->c4); }
            } else if (grey) {
                px[0] = px[1] = px[2] = buf[i];
            } else {
                px[c] = buf[i];
            }
            // A nodata value in a colour band marks the pixel transparent only where every band agrees; the
            // common case (all bands nodata) is what GDAL writes for areas outside the survey.
            if (hasNodata && c == 0 && double(buf[i]) == nodata && bands_ < 3) px[3] = 0;
        }
    }
    return true;
}

namespace {
// The local east/north frame as a PROJ CRS: the ellipsoidal orthographic projection about the frame's origin
// is the tangent plane GeographicLib's LocalCartesian uses (east and north of a point on the ellipsoid).
OGRSpatialReference localCrs(const LocalFrame& frame) {
    OGRSpatialReference s;
    const std::string def = formatText("+proj=ortho +lat_0=%.12f +lon_0=%.12f +x_0=0 +y_0=0 +ellps=WGS84 +units=m +no_defs",
                  frame.origin().latDeg, frame.origin().lonDeg);
    s.importFromProj4(def.c_str());
    s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    return s;
}
} // namespace

bool GeoRaster::warpToLocal(const LocalFrame& frame, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double res, RgbaImage& out,
                            std::string* error) const {
    const int w = std::max(1, int(std::ceil((hi.x() - lo.x()) / res))), h = std::max(1, int(std::ceil((hi.y() - lo.y()) / res)));
    if (double(w) * h > 64e6) {
        if (error) *error = path_ + ": a local image of " + std::to_string(w) + " x " + std::to_string(h) + " pixels is too large";
        return false;
    }
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    const int srcBands = bands_ >= 3 ? 3 : 1;
    // The source pixels under the destination. GDAL's warper would find them itself, but it takes no overview,
    // and where its transformer fails at some points it reads the whole raster: so the window is ours, and past
    // the budget the warp reads a bounded copy of it (an overview, or samples) held in memory.
    int sx = 0, sy = 0, sw = width_, sh = height_;
    if (!sourceWindow(frame, lo, hi, sx, sy, sw, sh)) {
        sx = sy = 0;
        sw = width_;
        sh = height_;
    }
    if (sw < 1 || sh < 1) {  // nothing of the raster there
        out.width = w;
        out.height = h;
        out.pixels.assign(size_t(w) * size_t(h) * 4, 0);
        return true;
    }
    std::string why;
    GDALDataset* reduced = nullptr;
    // The warper reads srcBands of the window; a pixel-interleaved block decodes every band it holds.
    const double perPixel = std::max(1.0, double(bandsPerBlock(*ds_)) / srcBands);
    if (double(sw) * double(sh) * perPixel > kDecodeBudgetPx && !(reduced = reducedCopy(sx, sy, sw, sh, w, h, srcBands, &why))) {
        if (error) *error = path_ + ": " + why;
        return false;
    }
    GDALDataset* src = reduced ? reduced : ds_;
    const int outBands = 4;
    GDALDataset* dst = mem->Create("", w, h, outBands, GDT_Byte, nullptr);
    const OGRSpatialReference crs = localCrs(frame);
    dst->SetSpatialRef(&crs);
    double gt[6] = {lo.x(), res, 0, hi.y(), 0, -res};
    dst->SetGeoTransform(gt);
    GDALWarpOptions* wo = GDALCreateWarpOptions();
    wo->hSrcDS = src;
    wo->hDstDS = dst;
    wo->eResampleAlg = GRA_Bilinear;
    wo->nBandCount = srcBands;
    wo->panSrcBands = static_cast<int*>(CPLMalloc(sizeof(int) * size_t(srcBands)));
    wo->panDstBands = static_cast<int*>(CPLMalloc(sizeof(int) * size_t(srcBands)));
    for (int b = 0; b < srcBands; ++b) {
        wo->panSrcBands[b] = b + 1;
        wo->panDstBands[b] = b + 1;
    }
    wo->nDstAlphaBand = 4;
    // The resampling kernel's scales (destination pixels per source pixel), ours. GDAL takes them as the window's
    // ratios, as here, but where its y scale passes 100 times its x scale it re-derives the x scale from its
    // transformer at points across the destination, whatever XSCALE says; a georeference no map has (fuzz_raster:
    // pixels 0.003 m wide and 9e161 m tall) gave 8e-9 there, a kernel 119 million source pixels wide and 1.9 GB
    // of weights for a 3 x 32 picture. Held within 50 times each other, GDAL keeps them, and a kernel's radius,
    // 1 / scale source pixels, is at most the window's side and at most sqrt(50 x its pixels), which the budget
    // bounds (28,000 at 16 million). An ordinary map's two ratios are near each other: it is drawn as before.
    const double srcW = reduced ? reduced->GetRasterXSize() : sw, srcH = reduced ? reduced->GetRasterYSize() : sh;
    constexpr double kMaxScaleRatio = 50;
    double scaleX = double(w) / srcW, scaleY = double(h) / srcH;
    scaleX = std::max(scaleX, scaleY / kMaxScaleRatio);
    scaleY = std::max(scaleY, scaleX / kMaxScaleRatio);
    wo->papszWarpOptions = CSLSetNameValue(wo->papszWarpOptions, "XSCALE", formatText("%.17g", scaleX).c_str());
    wo->papszWarpOptions = CSLSetNameValue(wo->papszWarpOptions, "YSCALE", formatText("%.17g", scaleY).c_str());
    char* dstWkt = nullptr;
    crs.exportToWkt(&dstWkt);
    wo->pTransformerArg = GDALCreateGenImgProjTransformer(src, wkt_.c_str(), dst, dstWkt, FALSE, 0.0, 1);
    CPLFree(dstWkt);
    wo->pfnTransformer = GDALGenImgProjTransform;
    bool ok = wo->pTransformerArg != nullptr;
    if (ok) {
        GDALWarpOperation op;
        ok = op.Initialize(wo) == CE_None &&
             (reduced ? op.ChunkAndWarpImage(0, 0, w, h) : op.WarpRegion(0, 0, w, h, sx, sy, sw, sh)) == CE_None;
        GDALDestroyGenImgProjTransformer(wo->pTransformerArg);
    }
    GDALDestroyWarpOptions(wo);
    if (ok) {
        out.width = w;
        out.height = h;
        out.pixels.assign(size_t(w) * size_t(h) * 4, 0);
        for (int b = 0; b < 4 && ok; ++b)
            ok = dst->GetRasterBand(b + 1)->RasterIO(GF_Read, 0, 0, w, h, out.pixels.data() + b, w, h, GDT_Byte, 4, 4 * w, nullptr) == CE_None;
        if (srcBands == 1)
            for (size_t i = 0; i < size_t(w) * size_t(h); ++i) out.pixels[i * 4 + 1] = out.pixels[i * 4 + 2] = out.pixels[i * 4];
    }
    if (!ok && error) *error = path_ + ": cannot be resampled to the local frame (" + lastGdalError() + ")";
    GDALClose(dst);
    if (reduced) GDALClose(reduced);
    return ok;
}

bool GeoRaster::sourceWindow(const LocalFrame& frame, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int& x0, int& y0, int& w,
                             int& h) const {
    // The destination's edges, nine points a side, taken into the raster's pixels: the projections between
    // the two are smooth over a map's extent, so the edges bound the window; two pixels of margin for the
    // bilinear kernel.
    double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
    for (int i = 0; i <= 8; ++i) {
        const double t = i / 8.0;
        const Eigen::Vector2d edge[4] = {{lo.x() + t * (hi.x() - lo.x()), lo.y()}, {lo.x() + t * (hi.x() - lo.x()), hi.y()},
                                         {lo.x(), lo.y() + t * (hi.y() - lo.y())}, {hi.x(), lo.y() + t * (hi.y() - lo.y())}};
        for (const Eigen::Vector2d& p : edge) {
            double px = 0, py = 0;
            if (!geoToPixel(frame.toGeo(p), px, py) || !std::isfinite(px) || !std::isfinite(py)) return false;
            minX = std::min(minX, px); maxX = std::max(maxX, px);
            minY = std::min(minY, py); maxY = std::max(maxY, py);
        }
    }
    const double cx0 = std::clamp(std::floor(minX) - 2, 0.0, double(width_)), cy0 = std::clamp(std::floor(minY) - 2, 0.0, double(height_));
    const double cx1 = std::clamp(std::ceil(maxX) + 2, 0.0, double(width_)), cy1 = std::clamp(std::ceil(maxY) + 2, 0.0, double(height_));
    x0 = int(cx0);
    y0 = int(cy0);
    w = int(cx1) - x0;
    h = int(cy1) - y0;
    return true;
}

GDALDataset* GeoRaster::reducedCopy(int x0, int y0, int w, int h, int dstW, int dstH, int srcBands, std::string* why) const {
    const double windowPx = double(w) * double(h);
    // Twice the destination's resolution each way is enough for a bilinear warp; never more than the budget.
    const double scale = std::sqrt(windowPx / std::min(kDecodeBudgetPx, 4.0 * double(dstW) * double(dstH)));
    const int sw = std::clamp(int(w / scale), 1, w), sh = std::clamp(int(h / scale), 1, h);
    std::vector<std::uint8_t> pixels(size_t(sw) * size_t(sh) * size_t(srcBands));
    std::vector<int> bandList;
    for (int b = 1; b <= srcBands; ++b) bandList.push_back(b);
    if (!readWindowBounded(*ds_, bandList, x0, y0, w, h, sw, sh, GDT_Byte, pixels.data(), true, nullptr, why)) return nullptr;
    GDALDataset* reduced = GetGDALDriverManager()->GetDriverByName("MEM")->Create("", sw, sh, srcBands, GDT_Byte, nullptr);
    if (!reduced) {
        *why = "no memory for a reduced copy of the image";
        return nullptr;
    }
    const double sx = double(w) / sw, sy = double(h) / sh;
    double gt[6] = {gt_[0] + x0 * gt_[1] + y0 * gt_[2], gt_[1] * sx, gt_[2] * sy, gt_[3] + x0 * gt_[4] + y0 * gt_[5], gt_[4] * sx, gt_[5] * sy};
    reduced->SetGeoTransform(gt);
    reduced->SetProjection(wkt_.c_str());
    if (reduced->RasterIO(GF_Write, 0, 0, sw, sh, pixels.data(), sw, sh, GDT_Byte, srcBands, nullptr, 0, 0, 0, nullptr) != CE_None) {
        *why = "cannot hold a reduced copy of the image (" + lastGdalError() + ")";
        GDALClose(reduced);
        return nullptr;
    }
    return reduced;
}

bool GeoRaster::sampleLocalGrid(const LocalFrame& frame, const Eigen::Vector2d& origin, double spacing, int cols, int rows,
                                std::vector<double>& heights, std::string* error, std::string* fix) const {
    GDALRasterBand* band = ds_->GetRasterBand(1);
    int hasNodata = 0;
    const double nodata = band->GetNoDataValue(&hasNodata);
    // Read the part of the raster the grid covers, then interpolate bilinearly at each node's pixel position.
    std::vector<double> px(size_t(cols) * size_t(rows)), py(px.size());
    double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const size_t i = size_t(r) * size_t(cols) + size_t(c);
            const GeoPoint g = frame.toGeo(origin + Eigen::Vector2d(c * spacing, r * spacing));
            if (!geoToPixel(g, px[i], py[i])) {
                if (error) *error = path_ + ": a grid point cannot be transformed into the raster's CRS";
                return false;
            }
            // Pixel centres sit at +0.5: shift so that integer coordinates are centres.
            px[i] -= 0.5;
            py[i] -= 0.5;
            minX = std::min(minX, px[i]); maxX = std::max(maxX, px[i]);
            minY = std::min(minY, py[i]); maxY = std::max(maxY, py[i]);
        }
    const int x0 = std::max(0, int(std::floor(minX))), y0 = std::max(0, int(std::floor(minY)));
    const int x1 = std::min(width_ - 1, int(std::ceil(maxX)) + 1), y1 = std::min(height_ - 1, int(std::ceil(maxY)) + 1);
    heights.assign(px.size(), std::nan(""));
    if (x1 < x0 || y1 < y0) {
        if (error) *error = path_ + ": the raster does not cover the workspace";
        return false;
    }
    const int w = x1 - x0 + 1, h = y1 - y0 + 1;
    // Terrain is flown over, so it is never sampled coarser than the file: every pixel under the grid is read,
    // in bands of rows of at most the decode budget each (memory stays bounded), up to a limit past which the
    // file is refused with the way to make it fit.
    if (double(w) * double(h) > kMaxDemWindowPx) {
        if (error)
            *error = path_ + formatText(": %d x %d pixels lie under the workspace, more than the %.0f million a DEM may have there",
                                        w, h, kMaxDemWindowPx / 1e6);
        if (fix) *fix = formatText("resample it to the planner's %.2f m grid first: gdalwarp -tr %.2f %.2f in.tif out.tif (in the DEM's units).",
                                   spacing, spacing, spacing);
        return false;
    }
    const int bandRows = std::clamp(int(kDecodeBudgetPx / w), 2, h);
    std::vector<double> block;
    for (int start = y0; start <= y1; start += bandRows - 1) {
        const int end = std::min(y1, start + bandRows - 1), n = end - start + 1;
        block.resize(size_t(w) * size_t(n));
        CPLErrorReset();
        // Read as stored, never sampled (the budget's sampling is for pictures): at full resolution GDAL decodes
        // just the blocks under these rows.
        if (band->RasterIO(GF_Read, x0, start, w, n, block.data(), w, n, GDT_Float64, 0, 0, nullptr) != CE_None) {
            if (error) *error = path_ + ": " + lastGdalError();
            return false;
        }
        auto at = [&](int x, int y) -> double {
            if (x < x0 || y < start || x > x1 || y > end) return std::nan("");
            const double v = block[size_t(y - start) * size_t(w) + size_t(x - x0)];
            return (hasNodata && v == nodata) || !std::isfinite(v) ? std::nan("") : v;
        };
        for (size_t i = 0; i < px.size(); ++i) {
            const double fx = std::clamp(px[i], 0.0, double(width_ - 1)), fy = std::clamp(py[i], 0.0, double(height_ - 1));
            const int ix = std::min(int(fx), width_ - 2 < 0 ? 0 : width_ - 2), iy = std::min(int(fy), height_ - 2 < 0 ? 0 : height_ - 2);
            const int iy1 = std::min(iy + 1, height_ - 1);
            // A node in the band holding both its rows (bands share a row, so there is one); a node with a row
            // outside the window stays NaN, as a hole.
            if (iy < start || iy1 > end) continue;
            const double tx = fx - ix, ty = fy - iy;
            const int ix1 = std::min(ix + 1, width_ - 1);
            const double v = (at(ix, iy) * (1 - tx) + at(ix1, iy) * tx) * (1 - ty) + (at(ix, iy1) * (1 - tx) + at(ix1, iy1) * tx) * ty;
            heights[i] = v;  // NaN when any neighbour is a hole
        }
    }
    return true;
}

} // namespace fp
