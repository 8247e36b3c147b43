#include "raster/GeoTiffCopy.h"
#include "raster/GdalError.h"
#include "raster/GeoRaster.h"
#include "io/TextFormat.h"

#include <cpl_string.h>
#include <gdal_priv.h>
#include <gdal_utils.h>

#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <unistd.h>

namespace fp {

bool missionCanName(const GeoRaster& raster) {
    GDALDriver* driver = raster.dataset() ? raster.dataset()->GetDriver() : nullptr;
    if (!driver) return false;
    for (const char* const* name = missionRasterDrivers(); *name; ++name)
        if (std::strcmp(driver->GetDescription(), *name) == 0) return true;
    return false;
}

std::string geoTiffCopyPath(const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path source(path);
    const fs::path folder = source.parent_path();
    const std::string stem = source.stem().string();
    std::error_code ec;
    for (int n = 1;; ++n) {
        const fs::path candidate = folder / (n == 1 ? stem + ".tif" : stem + "-" + std::to_string(n) + ".tif");
        if (candidate != source && !fs::exists(candidate, ec)) return candidate.string();
    }
}

double geoTiffCopyBytes(const GeoRaster& raster) {
    GDALDataset* src = raster.dataset();
    if (!src || src->GetRasterCount() < 1) return 0.0;
    const double sampleBytes = GDALGetDataTypeSizeBytes(src->GetRasterBand(1)->GetRasterDataType());
    return double(raster.width()) * raster.height() * raster.bandCount() * sampleBytes;
}

bool rasterIsRemote(const GeoRaster& raster) {
    GDALDriver* driver = raster.dataset() ? raster.dataset()->GetDriver() : nullptr;
    if (!driver) return false;
    const std::string name = driver->GetDescription();
    return name == "WMS" || name == "WMTS" || name == "PLMOSAIC" || name == "EEDAI" || name == "DAAS" || name == "OGCAPI";
}

namespace {
struct CopyProgress {
    const std::function<bool(double)>* report;
    bool cancelled = false;
};
int CPL_STDCALL reportCopyProgress(double fraction, const char*, void* data) {
    auto* p = static_cast<CopyProgress*>(data);
    if (p->report && *p->report && !(*p->report)(fraction)) p->cancelled = true;
    return p->cancelled ? FALSE : TRUE;
}
} // namespace

bool writeGeoTiffCopy(const GeoRaster& raster, const std::string& outPath, Diagnostics& d,
                      const std::function<bool(double fraction)>& progress) {
    GDALDataset* src = raster.dataset();
    const std::string fix = "choose another folder, or make the GeoTIFF yourself (gdal_translate -of GTiff IN OUT.tif) and open that";
    if (!src) {
        d.error(raster.path(), "", "is not open.", fix);
        return false;
    }
    const double bytes = geoTiffCopyBytes(raster);
    if (bytes > kMaxGeoTiffCopyBytes) {
        d.error(raster.path(), "", "would make a GeoTIFF copy of " + formatText("%.1f GB", bytes / 1e9) + " uncompressed, more than the app writes (4 GB).",
                "cut or resample it first (gdal_translate -of GTiff -projwin ... or -tr ...) and open the result");
        return false;
    }
    namespace fs = std::filesystem;
    const fs::path target(outPath);
    const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::string temp = (folder / ("." + target.filename().string() + ".XXXXXX")).string();
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) {
        d.error(outPath, "", "cannot be written: no temporary file could be made in " + folder.string() + ".", fix);
        return false;
    }
    ::close(fd);
    // A world-file image's CRS may come from a .prj that GDAL's driver does not read: the copy states it.
    CPLStringList args;
    for (const char* a : {"-of", "GTiff", "-co", "TILED=YES", "-co", "COMPRESS=DEFLATE", "-co", "BIGTIFF=IF_SAFER"}) args.AddString(a);
    if (!raster.crsWkt().empty()) {
        args.AddString("-a_srs");
        args.AddString(raster.crsWkt().c_str());
    }
    GDALTranslateOptions* options = GDALTranslateOptionsNew(args.List(), nullptr);
    CopyProgress copyProgress{&progress};
    GDALTranslateOptionsSetProgress(options, reportCopyProgress, &copyProgress);
    CPLErrorReset();
    int usageError = 0;
    GDALDatasetH out = GDALTranslate(temp.c_str(), GDALDataset::ToHandle(src), options, &usageError);
    GDALTranslateOptionsFree(options);
    if (out) GDALClose(out);  // writes the rest; GDAL 3.6's GDALClose returns nothing, its error says
    const bool written = out && !usageError && CPLGetLastErrorType() < CE_Failure;
    std::error_code ec;
    if (!written || copyProgress.cancelled) {
        const std::string why = copyProgress.cancelled ? std::string("cancelled") : lastGdalError();
        fs::remove(temp, ec);
        d.error(outPath, "", "could not be written as a GeoTIFF" + (why.empty() ? std::string(".") : " (" + why + ")."), fix);
        return false;
    }
    // On disk before the rename, so a power cut leaves the whole copy or none (as io/AtomicFile).
    const int written_fd = ::open(temp.c_str(), O_RDONLY);
    const bool synced = written_fd >= 0 && ::fsync(written_fd) == 0;
    if (written_fd >= 0) ::close(written_fd);
    fs::permissions(temp, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read, ec);
    ec.clear();
    if (synced) fs::rename(temp, target, ec);
    if (!synced || ec) {
        const std::string why = synced ? ec.message() : std::string("it could not be flushed to disk");
        fs::remove(temp, ec);
        d.error(outPath, "", "could not be put in place: " + why + ".", fix);
        return false;
    }
    return true;
}

} // namespace fp
