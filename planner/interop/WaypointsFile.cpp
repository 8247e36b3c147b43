#include "interop/WaypointsFile.h"
#include "io/TextFormat.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fp {

namespace {

std::vector<std::string> splitFields(const std::string& row) {
    std::vector<std::string> f;
    std::string cur;
    bool in = false;
    for (char c : row) {
        if (c == '\t' || c == ' ') {
            if (in) f.push_back(cur);
            cur.clear();
            in = false;
        } else {
            cur += c;
            in = true;
        }
    }
    if (in) f.push_back(cur);
    return f;
}

bool toInt(const std::string& s, int& out) {
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end || errno == ERANGE || v < -2147483647L || v > 2147483647L) return false;
    out = int(v);
    return true;
}

bool toDouble(const std::string& s, double& out) {
    char* end = nullptr;
    out = parseDecimal(s.c_str(), &end);
    return !s.empty() && !*end;
}

} // namespace

WaypointsRead readWaypointsText(const std::string& text, const std::string& file) {
    WaypointsRead r;
    auto& d = r.diagnostics;
    if (text.find('\0') != std::string::npos) {
        d.error(file, "", "is not a text file.", "choose a .waypoints or .txt mission saved by Mission Planner or QGroundControl.", 1);
        return r;
    }
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    bool header = false;
    const char* columns = "INDEX CURRENT FRAME COMMAND P1 P2 P3 P4 LAT LON ALT AUTOCONTINUE";
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') continue;  // blank and comment lines
        if (!header) {
            const std::string h = line.substr(first);
            const std::string version = h.rfind("QGC WPL ", 0) == 0 ? h.substr(8) : "";
            const bool numbered = !version.empty() && version.find_first_not_of("0123456789") == std::string::npos;
            if (!numbered) {
                d.error(file, "", "the first line is \"" + h.substr(0, 40) + "\", not the header \"QGC WPL 110\".",
                        "this is not a QGC WPL mission; export one from Mission Planner or QGroundControl.", lineNo);
                return r;
            }
            if (h != "QGC WPL 110")
                d.warning(file, "", "header \"" + h + "\" is read as QGC WPL 110.", "", lineNo);
            header = true;
            continue;
        }
        const auto f = splitFields(line);
        if (f.size() != 12) {
            d.error(file, "", "line has " + std::to_string(f.size()) + " fields, a mission row has 12 (" + columns + ").",
                    "complete or remove the row (a truncated file ends like this).", lineNo);
            continue;
        }
        MissionItem it;
        it.line = lineNo;
        int current = 0, autoContinue = 1;
        double v[7];
        bool ok = toInt(f[0], it.seq) && toInt(f[1], current) && toInt(f[2], it.frame) && toInt(f[3], it.command) && toInt(f[11], autoContinue);
        if (!ok) {
            d.error(file, "", "INDEX, CURRENT, FRAME, COMMAND and AUTOCONTINUE must be whole numbers.", "correct the row.", lineNo);
            continue;
        }
        bool numbers = true;
        for (int k = 0; k < 7; ++k) numbers = numbers && toDouble(f[size_t(4 + k)], v[k]);
        if (!numbers) {
            d.error(file, "", "P1..P4, LAT, LON and ALT must be numbers.", "correct the row.", lineNo);
            continue;
        }
        bool finite = true;
        for (int k = 0; k < 7; ++k) finite = finite && std::isfinite(v[k]);
        if (!finite) {
            d.error(file, "", "a value is NaN or infinite.", "write finite numbers (0 for an unused parameter).", lineNo);
            continue;
        }
        it.current = current != 0;
        it.autoContinue = autoContinue != 0;
        it.param1 = v[0]; it.param2 = v[1]; it.param3 = v[2]; it.param4 = v[3];
        it.latDeg = v[4]; it.lonDeg = v[5]; it.altM = v[6];
        if (!isKnownFrame(it.frame)) {
            d.error(file, "", "unknown coordinate frame " + std::to_string(it.frame) + ".",
                    "use 0 (absolute), 3 (relative to home) or 10 (above terrain).", lineNo);
            continue;
        }
        // Every position a ground-station file gives is checked before anything converts it: home (row 0,
        // whatever its command) and every command with a location in MAVLink's definitions.
        if (it.seq == 0 || commandHasPosition(it.command)) {
            const std::string problem = positionProblem(it);
            if (!problem.empty()) {
                d.error(file, "", (it.seq == 0 ? "the home row's " : "") + problem + ".",
                        "latitude must be within +-90 and longitude within +-180 degrees, the altitude within +-100 km.", lineNo);
                continue;
            }
        }
        if (!r.items.empty() && it.seq != r.items.back().seq + 1)
            d.warning(file, "", "row index " + std::to_string(it.seq) + " follows " + std::to_string(r.items.back().seq) +
                                    "; rows are read in file order.", "", lineNo);
        for (const std::string& note : itemNotes(it)) d.warning(file, "", note, "", lineNo);
        r.items.push_back(it);
    }
    if (!header) {
        d.error(file, "", "the file is empty: there is no \"QGC WPL 110\" header.", "choose a mission file exported by a ground station.", lineNo);
        return r;
    }
    if (!r.items.empty() && r.items.front().seq == 0)
        r.hasHome = r.items.front().latDeg != 0.0 || r.items.front().lonDeg != 0.0;
    if (r.items.empty() || r.items.front().seq != 0)
        d.warning(file, "", "there is no home row (index 0); ArduPilot sets home on arming.", "");
    else if (!r.hasHome)
        d.warning(file, "", "the home row is at 0, 0: the vehicle's own home applies.", "", r.items.front().line);
    for (const std::string& note : missionNotes(r.items)) d.warning(file, "", note, "");
    r.ok = !d.hasErrors();
    return r;
}

WaypointsRead readWaypointsFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        WaypointsRead r;
        r.diagnostics.error(path, "", "cannot be opened.", "check the path and its permissions.");
        return r;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return readWaypointsText(ss.str(), path);
}

std::string formatWaypoints(const std::vector<MissionItem>& items) {
    std::string out = "QGC WPL 110\n";
    for (size_t i = 0; i < items.size(); ++i) {
        const MissionItem& r = items[i];
        out += formatText("%d\t%d\t%d\t%d\t%.8f\t%.8f\t%.8f\t%.8f\t%.8f\t%.8f\t%.6f\t%d\n", int(i), r.current ? 1 : 0,
                      r.frame, r.command, r.param1, r.param2, r.param3, r.param4, r.latDeg, r.lonDeg, r.altM, r.autoContinue ? 1 : 0);
    }
    return out;
}

} // namespace fp
