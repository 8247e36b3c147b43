#include "mission/ObstacleImport.h"

#include "io/TextFormat.h"
#include "raster/GeoRaster.h"

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <cpl_vsi.h>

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

// The CSV's header row, read before GDAL opens the file: two columns of one name (case aside) are ambiguous,
// and GDAL 3.6 crashes on some such headers (`north,north,r,h` with geometry columns dropped). Empty when fine.
std::string duplicateCsvColumn(const std::string& path) {
    VSILFILE* f = VSIFOpenL(path.c_str(), "rb");
    if (!f) return {};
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
    std::vector<std::string> names;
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
            const std::string name = a == std::string::npos ? "" : cell.substr(a, b - a + 1);
            cell.clear();
            for (size_t j = 0; j < names.size() && !name.empty(); ++j)
                if (names[j] == name)
                    return "columns " + std::to_string(j + 1) + " and " + std::to_string(names.size() + 1) + " are both named \"" +
                           shortQuote(name) + "\"";
            names.push_back(name);
        }
    }
    return {};
}

} // namespace

ObstacleImport importObstacles(const std::string& path, const std::string& csvCrs) {
    ensureGdalRegistered();
    ObstacleImport r;
    auto& d = r.diagnostics;
    const bool csv = path.size() > 4 && EQUAL(path.substr(path.size() - 4).c_str(), ".csv");
    if (csv) {
        const std::string dup = duplicateCsvColumn(path);
        if (!dup.empty()) {
            d.error(path, "", "its header row is ambiguous: " + dup + ".", "give each column its own name (lon, lat, radius_m, height_m).", 1);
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
    std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers, options, nullptr)));
    CSLDestroy(options);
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
    OGRSpatialReference source, wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    const OGRSpatialReference* layerSrs = layer->GetSpatialRef();
    if (layerSrs && !csv) source = *layerSrs;
    else if (source.SetFromUserInput(csvCrs.c_str()) != OGRERR_NONE) {
        d.error(path, "", "the CRS \"" + csvCrs + "\" is not one GDAL knows.", "give an EPSG code such as EPSG:4326 or EPSG:32649.");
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
    r.ok = true;
    int row = 0;
    layer->ResetReading();
    for (std::unique_ptr<OGRFeature> f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature())) {
        ++row;
        const int line = csv ? row + 1 : 0;  // the CSV's header is line 1
        const std::string where = csv ? "" : "feature " + std::to_string(row);
        auto leaveOut = [&](const std::string& why, const std::string& fix) {
            d.warning(path, where, (csv ? "row " + std::to_string(row) : "feature " + std::to_string(row)) + " left out: " + why, fix, line);
        };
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
        r.obstacles.push_back(o);
    }
    if (row == 0) d.warning(path, "", "has no rows.", "");
    return r;
}

} // namespace fp
