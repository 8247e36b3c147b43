#pragma once

#include "interop/MissionItem.h"
#include "base/Diagnostic.h"

#include <string>
#include <vector>

namespace fp {

// QGC WPL 110 text, both ways. The writer is strict (QGroundControl's rules, the strictest reader: header
// exactly "QGC WPL 110", rows of exactly 12 TAB-separated fields, integer columns as integers, latitude and
// longitude with 8 decimals, LF, no blank or comment lines). The reader is lenient the way ground stations
// are (CRLF or LF, TABs or spaces, 6 or 8 decimals, '#' comment lines and blank lines skipped), reports every
// row it cannot use with its line number, and never throws.
struct WaypointsRead {
    bool ok = false;
    std::vector<MissionItem> items;  // in file order, home row (seq 0) included when present
    bool hasHome = false;            // a row 0 with a non-zero position
    Diagnostics diagnostics;         // errors make ok false; warnings say what a plan cannot represent
};

WaypointsRead readWaypointsText(const std::string& text, const std::string& file);
WaypointsRead readWaypointsFile(const std::string& path);
std::string formatWaypoints(const std::vector<MissionItem>& items);

} // namespace fp
