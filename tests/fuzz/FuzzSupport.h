#pragma once
// Shared by the fuzz targets: inputs handed to GDAL through an in-memory file, and a quiet GDAL.
#include "raster/GeoRaster.h"

#include <cpl_error.h>
#include <cpl_vsi.h>

#include <cstdint>
#include <string>

namespace fp::fuzz {

// Registers GDAL once and silences its error printing (every rejected input would print a line).
inline void quietGdal() {
    static const bool done = [] {
        ensureGdalRegistered();
        CPLSetErrorHandler(CPLQuietErrorHandler);
        return true;
    }();
    (void)done;
}

// The input as a GDAL in-memory file (/vsimem/...): no disk, and GDAL opens it as it would a real file.
class MemFile {
public:
    MemFile(const std::string& path, const std::uint8_t* data, size_t size) : path_(path) {
        VSIFCloseL(VSIFileFromMemBuffer(path_.c_str(), const_cast<GByte*>(data), vsi_l_offset(size), FALSE));
    }
    ~MemFile() { VSIUnlink(path_.c_str()); }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

} // namespace fp::fuzz
