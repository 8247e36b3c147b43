#include "interop/ParamFile.h"

#include "io/BoundedFile.h"
#include "io/TextFormat.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace fp {

namespace {

std::vector<std::string> tokens(const std::string& line) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : line) {
        if (c == ' ' || c == ',' || c == '\t') {
            if (!cur.empty()) out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

bool isWhole(const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
}

bool isName(const std::string& s) {
    // ArduPilot's names: 1-16 characters, capitals, digits and underscores.
    return !s.empty() && s.size() <= 16 &&
           std::all_of(s.begin(), s.end(), [](char c) { return std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'; });
}

} // namespace

ParamFileRead readParamFileText(const std::string& text, const std::string& file) {
    ParamFileRead r;
    auto& d = r.diagnostics;
    if (text.size() > kMaxParamFileBytes) {
        d.error(file, "", formatText("is %zu bytes, more than a parameter file's %zu.", text.size(), kMaxParamFileBytes),
                "give the vehicle's parameter list as the ground station saved it.");
        return r;
    }
    if (text.find('\0') != std::string::npos) {
        d.error(file, "", "is not a text file.", "give a .param file saved by Mission Planner (Config > Full Parameter List > Save to file).");
        return r;
    }
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        if (size_t(++lineNo) > kMaxParamFileLines) {
            d.error(file, "", formatText("has more than %zu lines.", kMaxParamFileLines), "give the vehicle's parameter list as saved.", lineNo);
            return r;
        }
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (lineNo == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
        const size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') continue;
        std::vector<std::string> t = tokens(line);
        // QGroundControl's rows: vehicle id, component id, name, value, type.
        if (t.size() >= 4 && isWhole(t[0]) && isWhole(t[1]) && isName(t[2])) t.erase(t.begin(), t.begin() + 2);
        if (t.size() < 2 || !isName(t[0])) {
            d.error(file, "", "line \"" + shortQuote(line) + "\" is not NAME,VALUE.",
                    "give the parameter list as the ground station saved it (NAME,VALUE per line, '#' for comments).", lineNo);
            continue;
        }
        double v = 0;
        if (!parseDecimal(t[1], v) || !std::isfinite(v)) {
            d.error(file, "", t[0] + "'s value \"" + shortQuote(t[1]) + "\" is not a number.", "correct the line.", lineNo);
            continue;
        }
        if (r.values.count(t[0])) d.warning(file, "", t[0] + " is given twice; the later value is used.", "", lineNo);
        r.values[t[0]] = v;
        r.lines[t[0]] = lineNo;
    }
    r.ok = !d.hasErrors();
    if (r.ok && r.values.empty()) {
        d.error(file, "", "holds no parameters.", "give the vehicle's parameter list as the ground station saved it.");
        r.ok = false;
    }
    return r;
}

ParamFileRead readParamFile(const std::string& path) {
    std::string text, error;
    if (!readFileBounded(path, kMaxParamFileBytes, text, &error)) {
        ParamFileRead r;
        r.diagnostics.error(path, "", error, "check the path, and that it is a parameter file.");
        return r;
    }
    return readParamFileText(text, path);
}

bool applyParamFile(const ParamFileRead& file, const std::string& path, VehicleParams& out, Diagnostics& d) {
    // All or nothing: a file with one bad line changes none of the parameters.
    bool ok = file.ok;
    VehicleParams params = out;
    for (const VehicleParamInfo& info : vehicleParamTable()) {
        const auto it = file.values.find(info.name);
        if (it == file.values.end()) continue;
        const double si = it->second * info.fileToSi;
        const int line = file.lines.count(info.name) ? file.lines.at(info.name) : 0;
        if (!(si >= info.minSi && si <= info.maxSi)) {
            d.error(path, "", formatText("%s is %g; ArduCopter takes %g to %g (%s).", info.name, it->second, info.minSi / info.fileToSi,
                                         info.maxSi / info.fileToSi, info.meaning),
                    "check the vehicle's parameter list.", line);
            ok = false;
            continue;
        }
        params.*info.member = si;
        if (std::find(params.fromFile.begin(), params.fromFile.end(), info.name) == params.fromFile.end()) params.fromFile.push_back(info.name);
    }
    if (ok) {
        params.fromFileName = path.substr(path.find_last_of("/\\") == std::string::npos ? 0 : path.find_last_of("/\\") + 1);
        out = params;
    }
    return ok;
}

std::string paramFileText(const VehicleParams& p, const std::string& header) {
    std::string s;
    std::istringstream lines(header);
    std::string line;
    while (std::getline(lines, line)) s += "# " + line + "\n";
    s += std::string("# The flight model follows ") + kFlightModelFirmware + ".\n";
    const VehicleParams defaults;
    for (const VehicleParamInfo& info : vehicleParamTable()) {
        const bool given = std::find(p.fromFile.begin(), p.fromFile.end(), info.name) != p.fromFile.end();
        s += formatText("# %s: %s%s\n", info.name, info.meaning, given ? " (from the vehicle's file)" : p.*info.member == defaults.*info.member ? " (ArduCopter's default)" : "");
    }
    for (const VehicleParamInfo& info : vehicleParamTable()) s += formatText("%s,%.7g\n", info.name, p.*info.member / info.fileToSi);
    return s;
}

} // namespace fp
