#pragma once

#include "base/Diagnostic.h"
#include "mission/Mission.h"

#include <optional>
#include <string>
#include <vector>

namespace fp {

// Where an imported obstacle came from in its file, so a problem found later names the input, not the mission.
struct ObstacleImportSource {
    int row = 0;   // the data row (CSV) or feature (GeoJSON), from 1
    int line = 0;  // the CSV line (the header is line 1); 0 for GeoJSON
};

// Obstacles from a CSV or GeoJSON file of points, in any CRS GDAL knows: a radius and a height per point (columns
// or properties named radius_m/radius/r and height_m/height/h), optionally name, kind, danger, inspect. CSV
// positions come from one pair of lon/lat (or x/y, easting/northing) columns in the CRS given (default WGS 84,
// "EPSG:4326"); GeoJSON carries its own. Every row that cannot become an obstacle is reported with its row number
// and why; none is skipped silently.
//
// Refused as a whole (errors, nothing imported): a CSV header with two columns that could each be the position
// (lon and x); a CRS GDAL does not know (the file's or --crs), or one given as a link or URL (never fetched: no
// request leaves the machine while a file is imported); a name or kind holding control characters or bytes that
// are not UTF-8; and, given the workspace box, an obstacle that cannot touch the box (its coordinates or CRS are
// not this mission's).
struct ObstacleImport {
    std::vector<ObstacleSpec> obstacles;
    std::vector<ObstacleImportSource> sources;  // one per obstacle
    bool csv = false;
    std::string radiusColumn, heightColumn, dangerColumn;  // the file's own names, for messages
    Diagnostics diagnostics;  // errors: the file itself; warnings: rows left out
    bool ok = false;          // the file was read (some rows may have been left out)
};

struct ImportBox {
    GeoPoint sw, ne;
};

ObstacleImport importObstacles(const std::string& path, const std::string& csvCrs = "EPSG:4326",
                               const std::optional<ImportBox>& box = std::nullopt);

// Validates a mission whose obstacles from firstImported on are imp's (in order), into d. A problem with an
// imported obstacle is named by the input file's line (CSV) or feature (GeoJSON, /features/N) and column, not by
// the new mission's /obstacles/N; the rest are named as validation names them, in outLabel.
void validateWithImported(const Mission& m, const std::string& outLabel, size_t firstImported, const std::string& inputPath,
                          const ObstacleImport& imp, Diagnostics& d);

} // namespace fp
