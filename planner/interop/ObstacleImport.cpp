#include "interop/ObstacleImport.h"

#include "io/TextFormat.h"
#include "mission/Validation.h"
#include "raster/GeoRaster.h"

#include <cpl_http.h>
#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <cpl_vsi.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace fp {

namespace {

int fieldIndex(OGRFeatureDefn* defn, std::initializer_list<const char*> names) {
    for (const char* n : names)
        for (int i = 0; i < defn->GetFieldCount(); ++i)
            if (EQUAL(defn->GetFieldDefn(i)->GetNameRef(), n)) return i;
    return -1;
}

bool toNumber(OGRFeature* f, int field, double& out) {
    if (field < 0 || !f->IsFieldSetAndNotNull(field)) return false;
    const char* s = f->GetFieldAsString(field);
    char* end = nullptr;
    out = parseDecimal(s, &end);
    while (end && std::isspace(static_cast<unsigned char>(*end))) ++end;
    return end && *end == '\0' && end != s && std::isfinite(out);
}

// The CSV's header row, read before GDAL opens the file: its column names, lower case and trimmed.
std::vector<std::string> csvHeader(const std::string& path) {
    std::vector<std::string> names;
    VSILFILE* f = VSIFOpenL(path.c_str(), "rb");
    if (!f) return names;
    std::string header;
    char c = 0;
    while (header.size() < 65536 && VSIFReadL(&c, 1, 1, f) == 1 && c != '\n' && c != '\r') header += c;
    VSIFCloseL(f);
    if (header.rfind("\xEF\xBB\xBF", 0) == 0) header.erase(0, 3);  // a UTF-8 byte-order mark
    // The separator GDAL would pick: the first of , ; TAB that the header holds.
    char sep = ',';
    for (char s : {',', ';', '\t'})
        if (header.find(s) != std::string::npos) {
            sep = s;
            break;
        }
    std::string cell;
    bool quoted = false;
    for (size_t i = 0; i <= header.size(); ++i) {
        const char ch = i < header.size() ? header[i] : sep;
        if (ch == '"') {
            quoted = !quoted;
        } else if (ch != sep || quoted) {
            cell += char(std::tolower(static_cast<unsigned char>(ch)));
        } else {
            const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
            names.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
            cell.clear();
        }
    }
    return names;
}

// The names GDAL's CSV driver takes a position from (X_POSSIBLE_NAMES, Y_POSSIBLE_NAMES below).
const char* const kEastNames[] = {"lon", "longitude", "lng", "x", "easting", "east"};
const char* const kNorthNames[] = {"lat", "latitude", "y", "northing", "north"};

std::string joinOr(const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? (i + 1 == v.size() ? " and " : ", ") : "") + ("\"" + shortQuote(v[i]) + "\"");
    return s;
}

// What is ambiguous about a CSV header, empty when nothing: two columns of one name (case aside; GDAL 3.6 also
// crashes on some, `north,north,r,h` with geometry columns dropped), or more than one column that could be the
// position: GDAL's CSV driver takes the first it finds, so "x,y,lon,lat" put a mast at latitude 22, longitude 14
// (the local metres) and said nothing.
std::string ambiguousCsvHeader(const std::vector<std::string>& names) {
    for (size_t i = 0; i < names.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (!names[i].empty() && names[i] == names[j])
                return "columns " + std::to_string(j + 1) + " and " + std::to_string(i + 1) + " are both named \"" + shortQuote(names[i]) + "\"";
    for (const auto& group : {std::pair{std::begin(kEastNames), std::end(kEastNames)}, std::pair{std::begin(kNorthNames), std::end(kNorthNames)}}) {
        std::vector<std::string> found;
        for (const auto& n : names)
            if (std::find_if(group.first, group.second, [&](const char* k) { return n == k; }) != group.second) found.push_back(n);
        if (found.size() > 1)
            return "columns " + joinOr(found) + " could each be the position's " + (group.first == std::begin(kEastNames) ? "east" : "north") +
                   " coordinate, and the importer cannot tell which is meant";
    }
    return {};
}

// The UTF-8 character at s[i]: its length in bytes and code point, or 0 when the bytes there are not UTF-8.
int utf8At(const std::string& s, size_t i, unsigned& cp) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || i + size_t(len) > s.size()) return 0;
    cp = len == 1 ? c : c & (0x3Fu >> (len - 1));
    for (int k = 1; k < len; ++k) {
        const unsigned char cc = static_cast<unsigned char>(s[i + size_t(k)]);
        if ((cc & 0xC0) != 0x80) return 0;
        cp = (cp << 6) | (cc & 0x3Fu);
    }
    return len;
}

bool isControl(unsigned cp) { return cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0); }

// Why a name or kind cannot be kept, empty when it can: control characters (a tab, a bell, an escape; they break
// the KML and JSON written from it and the rows an operator reads) and bytes that are not UTF-8.
std::string textProblem(const std::string& s) {
    for (size_t i = 0; i < s.size();) {
        unsigned cp = 0;
        const int len = utf8At(s, i, cp);
        if (len == 0) return formatText("byte %zu is not UTF-8 text", i + 1);
        if (isControl(cp)) return formatText("it holds the control character U+%04X", cp);
        i += size_t(len);
    }
    return {};
}

// Text as a message may print it: control characters as \u escapes (an escape sequence would act on the
// operator's terminal), bytes that are not UTF-8 as \x escapes.
std::string printable(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size();) {
        unsigned cp = 0;
        const int len = utf8At(s, i, cp);
        if (len == 0) out += formatText("\\x%02X", unsigned(static_cast<unsigned char>(s[i])));
        else if (isControl(cp)) out += formatText("\\u%04X", cp);
        else out.append(s, i, size_t(len));
        i += size_t(len == 0 ? 1 : len);
    }
    return out;
}

// Every HTTP request GDAL would make (a GeoJSON "crs" link, a CRS given as a URL) is answered with a failure here,
// and its URL kept: importing a file never makes a request on the operator's behalf.
CPLHTTPResult* refuseHttp(const char* url, CSLConstList, GDALProgressFunc, void*, CPLHTTPFetchWriteFunc, void*, void* user) {
    static_cast<std::vector<std::string>*>(user)->push_back(url ? url : "");
    auto* r = static_cast<CPLHTTPResult*>(CPLCalloc(1, sizeof(CPLHTTPResult)));
    r->nStatus = 1;
    r->pszErrBuf = CPLStrdup("importing obstacles makes no network request");
    return r;
}

struct NoNetwork {
    std::vector<std::string> refusedUrls;
    NoNetwork() { CPLHTTPPushFetchCallback(refuseHttp, &refusedUrls); }  // this thread only
    ~NoNetwork() { CPLHTTPPopFetchCallback(); }
    NoNetwork(const NoNetwork&) = delete;
    NoNetwork& operator=(const NoNetwork&) = delete;
};

// GDAL's failures while a file is opened (an unknown CRS is one, and the GeoJSON driver then takes WGS 84 and
// goes on), kept rather than printed.
struct GdalFailures {
    std::vector<std::string> messages;
    static void CPL_STDCALL handler(CPLErr level, CPLErrorNum, const char* msg) {
        if (level >= CE_Failure) static_cast<GdalFailures*>(CPLGetErrorHandlerUserData())->messages.push_back(msg ? msg : "");
    }
    GdalFailures() { CPLPushErrorHandlerEx(handler, this); }
    ~GdalFailures() { CPLPopErrorHandler(); }
    GdalFailures(const GdalFailures&) = delete;
    GdalFailures& operator=(const GdalFailures&) = delete;
};

// How far an obstacle's disc is outside the box, in metres (0 when it reaches into it): on the sphere, enough to
// tell a tree at the edge from a mast in another country.
double metresOutside(const ObstacleSpec& o, const ImportBox& b) {
    const double lat = std::clamp(o.center.latDeg, b.sw.latDeg, b.ne.latDeg), lon = std::clamp(o.center.lonDeg, b.sw.lonDeg, b.ne.lonDeg);
    const double mPerDeg = 111320.0, d2r = 3.14159265358979323846 / 180.0;
    const double north = (o.center.latDeg - lat) * mPerDeg, east = (o.center.lonDeg - lon) * mPerDeg * std::cos(o.center.latDeg * d2r);
    return std::max(0.0, std::hypot(north, east) - o.radiusM);
}

constexpr int kMaxOutsideNamed = 10;  // rows named one by one; the rest counted

std::string distanceText(double m) { return m < 10000 ? formatText("%.0f m", m) : formatText("%.0f km", m / 1000.0); }

} // namespace

ObstacleImport importObstacles(const std::string& path, const std::string& csvCrs, const std::optional<ImportBox>& box) {
    ensureGdalRegistered();
    ObstacleImport r;
    auto& d = r.diagnostics;
    // A file on disk (or GDAL's memory, the fuzz targets'): a /vsicurl/ or /vsis3/ path would be a request.
    if (path.rfind("/vsi", 0) == 0 && path.rfind("/vsimem/", 0) != 0) {
        d.error(path, "", "is a GDAL virtual path, not a file.", "give the CSV or GeoJSON file itself (download it first).");
        return r;
    }
    const NoNetwork noNetwork;
    const bool csv = path.size() > 4 && EQUAL(path.substr(path.size() - 4).c_str(), ".csv");
    r.csv = csv;
    if (csv) {
        const std::string why = ambiguousCsvHeader(csvHeader(path));
        if (!why.empty()) {
            d.error(path, "", "its header row is ambiguous: " + why + ".",
                    "give each column its own name, and one pair for the position: lon and lat in degrees (WGS 84, or the CRS "
                    "--crs names), or x and y with --crs for projected coordinates.",
                    1);
            return r;
        }
    }
    char** options = nullptr;
    if (csv) {
        // KEEP_GEOM_COLUMNS=NO is not passed: with it GDAL 3.6.2 crashes on some headers (`north,north,r,h`, issue 15);
        // the position columns then stay as fields too, which nothing below reads.
        options = CSLSetNameValue(options, "X_POSSIBLE_NAMES", "lon,longitude,lng,x,easting,east");
        options = CSLSetNameValue(options, "Y_POSSIBLE_NAMES", "lat,latitude,y,northing,north");
        options = CSLSetNameValue(options, "AUTODETECT_TYPE", "NO");
    }
    // Only the two formats the importer promises (README, File > Import obstacles): a KML, GPX or shapefile that
    // some other driver would read is refused with the message below instead of being half-understood, and no
    // other driver's parser sees the user's file (issue 15; it also halves the open's cost).
    const char* const drivers[] = {"CSV", "GeoJSON", nullptr};
    std::vector<std::string> openFailures;
    std::unique_ptr<GDALDataset> ds;
    {
        const GdalFailures failures;
        ds.reset(static_cast<GDALDataset*>(GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers, options, nullptr)));
        openFailures = failures.messages;
    }
    CSLDestroy(options);
    if (!noNetwork.refusedUrls.empty()) {
        d.error(path, "", "its CRS is given as a link (" + shortQuote(noNetwork.refusedUrls.front()) + "), which is never fetched.",
                "give the CRS by name (\"crs\": {\"type\": \"name\", \"properties\": {\"name\": \"EPSG:32649\"}}), or write the file in "
                "WGS 84 without a \"crs\" (RFC 7946).");
        return r;
    }
    if (ds && !openFailures.empty()) {
        // The GeoJSON driver goes on in WGS 84 when the file's CRS is one it does not know: positions in another CRS
        // would be taken as degrees.
        d.error(path, "", "GDAL could not read all of it (" + printable(shortQuote(openFailures.front(), 200)) +
                              "); a CRS it does not know would have been taken for WGS 84.",
                "give the CRS by an EPSG code GDAL knows (gdalsrsinfo EPSG:N shows it), or write the file in WGS 84 without a \"crs\".");
        return r;
    }
    if (!ds || ds->GetLayerCount() < 1) {
        d.error(path, "", "is not a CSV or GeoJSON file GDAL can read" + std::string(ds ? " (no layer)." : "."),
                "use a CSV with lon, lat, radius_m and height_m columns, or a GeoJSON of points.");
        return r;
    }
    OGRLayer* layer = ds->GetLayer(0);
    OGRFeatureDefn* defn = layer->GetLayerDefn();
    const int radiusF = fieldIndex(defn, {"radius_m", "radius", "r"}), heightF = fieldIndex(defn, {"height_m", "height", "h"});
    const int nameF = fieldIndex(defn, {"name", "id", "label"}), kindF = fieldIndex(defn, {"kind", "type", "class"});
    const int dangerF = fieldIndex(defn, {"danger", "danger_level"}), inspectF = fieldIndex(defn, {"inspect", "inspection"});
    if (radiusF < 0 || heightF < 0) {
        d.error(path, "", std::string("has no ") + (radiusF < 0 ? "radius" : "height") + " column or property.",
                "name the columns radius_m and height_m (metres).");
        return r;
    }
    r.radiusColumn = defn->GetFieldDefn(radiusF)->GetNameRef();
    r.heightColumn = defn->GetFieldDefn(heightF)->GetNameRef();
    r.dangerColumn = dangerF >= 0 ? defn->GetFieldDefn(dangerF)->GetNameRef() : "danger";
    OGRSpatialReference source, wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    const OGRSpatialReference* layerSrs = layer->GetSpatialRef();
    if (layerSrs && !csv) {
        source = *layerSrs;
    } else if (source.SetFromUserInput(csvCrs.c_str(), OGRSpatialReference::SET_FROM_USER_INPUT_LIMITATIONS_get()) != OGRERR_NONE) {
        // The limitations: no URL fetched, no file read, for a CRS typed on the command line.
        d.error(path, "", "the CRS \"" + shortQuote(csvCrs) + "\" is not one GDAL knows.", "give an EPSG code such as EPSG:4326 or EPSG:32649.");
        return r;
    }
    source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    // Positions already in WGS 84 (a GeoJSON file, a CSV in EPSG:4326: nearly every file) are taken as they are:
    // creating a PROJ transformation (about 0.1 ms, more than GDAL takes to open a small GeoJSON file) would give
    // the identity; the range check below is then all that refuses a position off the Earth.
    const bool alreadyWgs84 = source.IsSame(&wgs84);
    std::unique_ptr<OGRCoordinateTransformation> toWgs(alreadyWgs84 ? nullptr : OGRCreateCoordinateTransformation(&source, &wgs84));
    if (!alreadyWgs84 && !toWgs) {
        d.error(path, "", "its CRS cannot be transformed to WGS 84.", "reproject the file to EPSG:4326 first.");
        return r;
    }
    int row = 0, outside = 0;
    layer->ResetReading();
    for (std::unique_ptr<OGRFeature> f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature())) {
        ++row;
        const int line = csv ? row + 1 : 0;  // the CSV's header is line 1
        const std::string where = csv ? "" : "/features/" + std::to_string(row - 1);
        const std::string what = csv ? "row " + std::to_string(row) : "feature " + std::to_string(row);
        auto leaveOut = [&](const std::string& why, const std::string& fix) { d.warning(path, where, what + " left out: " + why, fix, line); };
        const OGRGeometry* g = f->GetGeometryRef();
        if (!g || g->IsEmpty()) {
            leaveOut("no position.", "give its lon and lat (or x and y).");
            continue;
        }
        if (wkbFlatten(g->getGeometryType()) != wkbPoint) {
            leaveOut(std::string("a ") + g->getGeometryName() + ", not a point.", "give each obstacle as a point at its centre.");
            continue;
        }
        double x = g->toPoint()->getX(), y = g->toPoint()->getY();
        if ((toWgs && !toWgs->Transform(1, &x, &y)) || !(std::abs(y) <= 90 && std::abs(x) <= 180)) {  // NaN too
            leaveOut("its position is not on Earth in " + std::string(source.GetName() ? source.GetName() : csvCrs) + ".",
                     "check the coordinates and the CRS.");
            continue;
        }
        double radius = 0, height = 0;
        if (!toNumber(f.get(), radiusF, radius) || radius <= 0) {
            leaveOut("radius \"" + shortQuote(f->GetFieldAsString(radiusF)) + "\" is not a number > 0.", "give the radius in metres.");
            continue;
        }
        if (!toNumber(f.get(), heightF, height) || height <= 0) {
            leaveOut("height \"" + shortQuote(f->GetFieldAsString(heightF)) + "\" is not a number > 0.", "give the height in metres.");
            continue;
        }
        ObstacleSpec o;
        o.center = {y, x};
        o.radiusM = radius;
        o.heightM = height;
        o.kind = kindF >= 0 && f->IsFieldSetAndNotNull(kindF) ? f->GetFieldAsString(kindF) : "tree";
        o.name = nameF >= 0 && f->IsFieldSetAndNotNull(nameF) ? f->GetFieldAsString(nameF) : o.kind + " " + std::to_string(row);
        // Only a text read from its own column: a name made from the kind (no name column) is the kind's problem.
        for (const auto& [text, column] : {std::pair{&o.name, nameF}, {&o.kind, kindF}})
            if (const std::string why = column >= 0 ? textProblem(*text) : std::string(); !why.empty())
                // Refused, not left out: the obstacle is real, only its text is unusable.
                d.error(path, where, what + ": its " + defn->GetFieldDefn(column)->GetNameRef() + " \"" + printable(shortQuote(*text)) + "\" cannot be kept: " + why + ".",
                        "remove the character (or save the file as UTF-8).", line);
        double danger = 1.0;
        if (dangerF >= 0 && f->IsFieldSetAndNotNull(dangerF) && (!toNumber(f.get(), dangerF, danger) || danger <= 0)) {
            leaveOut("danger \"" + shortQuote(f->GetFieldAsString(dangerF)) + "\" is not a number > 0.", "use 1 for an ordinary obstacle.");
            continue;
        }
        o.danger = danger;
        o.inspect = o.kind == "tree";
        if (inspectF >= 0 && f->IsFieldSetAndNotNull(inspectF)) {
            const std::string v = f->GetFieldAsString(inspectF);
            o.inspect = v == "1" || EQUAL(v.c_str(), "true") || EQUAL(v.c_str(), "yes");
        }
        if (box) {
            const double off = metresOutside(o, *box);
            if (off > 0 && ++outside <= kMaxOutsideNamed)
                d.error(path, where, formatText("%s (\"%s\") at %.6f, %.6f is %s outside the workspace box: these coordinates are not this mission's.",
                                                what.c_str(), printable(shortQuote(o.name)).c_str(), o.center.latDeg,
                                                o.center.lonDeg, distanceText(off).c_str()),
                        csv ? "check which columns hold the position and the CRS (--crs, for x and y), or enlarge the box." : "check the file's CRS, or enlarge the box.",
                        line);
        }
        r.obstacles.push_back(o);
        r.sources.push_back({row, line});
    }
    if (outside > kMaxOutsideNamed) d.error(path, "", formatText("%d more obstacles are outside the workspace box.", outside - kMaxOutsideNamed), "");
    if (row == 0) d.warning(path, "", "has no rows.", "");
    r.ok = !d.hasErrors();
    if (!r.ok) {
        r.obstacles.clear();
        r.sources.clear();
    }
    return r;
}

void validateWithImported(const Mission& m, const std::string& outLabel, size_t firstImported, const std::string& inputPath,
                          const ObstacleImport& imp, Diagnostics& d) {
    Diagnostics all;
    validateMission(m, outLabel, all);
    const std::string prefix = "/obstacles/";
    for (Diagnostic item : all.items) {
        size_t index = 0, end = prefix.size();
        const bool onObstacle = item.field.rfind(prefix, 0) == 0 && end < item.field.size() && std::isdigit(static_cast<unsigned char>(item.field[end]));
        if (onObstacle) {
            while (end < item.field.size() && std::isdigit(static_cast<unsigned char>(item.field[end]))) index = index * 10 + size_t(item.field[end++] - '0');
        }
        if (onObstacle && index >= firstImported && index - firstImported < imp.sources.size()) {
            // The new mission's /obstacles/12/radius_m is the input's row 3, column radius: name what the operator can open.
            const ObstacleImportSource& src = imp.sources[index - firstImported];
            const std::string key = item.field.substr(std::min(item.field.size(), end + 1));
            const std::string column = key == "radius_m" ? imp.radiusColumn : key == "height_m" ? imp.heightColumn : key == "danger" ? imp.dangerColumn : "";
            item.file = inputPath;
            item.line = src.line;
            if (imp.csv) {
                item.field.clear();
                item.message = "row " + std::to_string(src.row) + (column.empty() ? "" : ", " + column) + ": " + item.message;
            } else {
                item.field = "/features/" + std::to_string(src.row - 1) + (column.empty() ? "/geometry" : "/properties/" + column);
            }
        }
        d.items.push_back(std::move(item));
    }
}

} // namespace fp
