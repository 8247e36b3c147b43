#pragma once

#include <cpl_error.h>

#include <string>

namespace fp {

// GDAL's last error message (what a failed call left), empty when it left none: the readers put it in their own
// messages, since GDAL's own printing is silenced (GeoRaster.cpp).
inline std::string lastGdalError() {
    const char* m = CPLGetLastErrorMsg();
    return m && *m ? std::string(m) : std::string();
}

} // namespace fp
