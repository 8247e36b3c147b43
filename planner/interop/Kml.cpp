#include "interop/Kml.h"
#include "io/TextFormat.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace fp {

namespace {

std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '&') o += "&amp;";
        else if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

std::string coord(const Workspace& ws, const Eigen::Vector2d& en, double altM) {
    const GeoPoint g = ws.frame.toGeo(en);
    std::string text;  // "%.8f,%.8f,%.3f"
    appendFixed(text, g.lonDeg, 8);
    text += ',';
    appendFixed(text, g.latDeg, 8);
    text += ',';
    appendFixed(text, altM, 3);
    return text;
}

} // namespace

std::string kmlText(const Workspace& ws, const FormationPath& path, const std::string& name, const KmlOptions& options) {
    const char* colours[] = {"ff2828d6", "ffb4771f", "ff2ca02c", "ffbd6794", "ff0e7fff", "ff4b568c"};  // aabbggrr
    // The obstacles drawn, and which of them the .plan's geofence holds.
    std::vector<size_t> drawn;
    if (options.drawn) drawn = options.drawn->kept;
    else
        for (size_t o = 0; o < ws.obstacles.size(); ++o) drawn.push_back(o);
    drawn.erase(std::remove_if(drawn.begin(), drawn.end(), [&](size_t o) { return o >= ws.obstacles.size(); }), drawn.end());
    std::vector<bool> inFence(ws.obstacles.size(), !options.fence);
    if (options.fence)
        for (size_t o : *options.fence)
            if (o < inFence.size()) inFence[o] = true;
    const bool split = std::any_of(drawn.begin(), drawn.end(), [&](size_t o) { return !inFence[o]; });
    std::ostringstream k;
    k << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n";
    k << "<name>" << escape(name) << "</name>\n";
    for (size_t i = 0; i < ws.drones.size(); ++i)
        k << "<Style id=\"drone" << i << "\"><LineStyle><color>" << colours[i % 6] << "</color><width>3</width></LineStyle></Style>\n";
    k << "<Style id=\"centroid\"><LineStyle><color>ff000000</color><width>1</width></LineStyle></Style>\n";
    k << "<Style id=\"obstacle\"><LineStyle><color>ff0000ff</color></LineStyle><PolyStyle><color>660000ff</color></PolyStyle></Style>\n";
    if (split)
        k << "<Style id=\"obstacleOutsideFence\"><LineStyle><color>ff0080ff</color></LineStyle><PolyStyle><color>440080ff</color></PolyStyle></Style>\n";
    const double datum = ws.datumAmslM;
    k << "<Folder><name>Paths</name>\n";
    for (size_t i = 0; i < path.drones.size(); ++i) {
        k << "<Placemark><name>" << escape(ws.drones[i].name) << "</name><styleUrl>#drone" << i << "</styleUrl>\n"
          << "<LineString><altitudeMode>absolute</altitudeMode><coordinates>\n";
        const Eigen::Vector2d home = droneGroundSpot(ws, i, true), land = droneGroundSpot(ws, i, false);
        k << coord(ws, home, ws.terrain->heightM(home.x(), home.y()) + datum) << "\n";
        for (const auto& p : path.drones[i]) k << coord(ws, p.head<2>(), p.z() + datum) << "\n";
        k << coord(ws, land, ws.terrain->heightM(land.x(), land.y()) + datum) << "\n";
        k << "</coordinates></LineString></Placemark>\n";
    }
    k << "<Placemark><name>centroid</name><styleUrl>#centroid</styleUrl><LineString><altitudeMode>absolute</altitudeMode><coordinates>\n";
    for (const auto& p : path.centroid) k << coord(ws, p.head<2>(), p.z() + datum) << "\n";
    k << "</coordinates></LineString></Placemark>\n</Folder>\n";
    k << "<Placemark><name>workspace</name><LineString><altitudeMode>clampToGround</altitudeMode><coordinates>\n";
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(ws.boxMinM.x(), ws.boxMinM.y()), Eigen::Vector2d(ws.boxMaxM.x(), ws.boxMinM.y()),
                                     Eigen::Vector2d(ws.boxMaxM.x(), ws.boxMaxM.y()), Eigen::Vector2d(ws.boxMinM.x(), ws.boxMaxM.y()),
                                     Eigen::Vector2d(ws.boxMinM.x(), ws.boxMinM.y())})
        k << coord(ws, c, 0) << "\n";
    k << "</coordinates></LineString></Placemark>\n";
    auto obstacle = [&](size_t o, const char* style) {
        const Obstacle& ob = ws.obstacles[o];
        k << "<Placemark><name>" << escape(obstacleName(ws, o)) << "</name><styleUrl>#" << style << "</styleUrl><Polygon><extrude>1</extrude>"
          << "<altitudeMode>relativeToGround</altitudeMode><outerBoundaryIs><LinearRing><coordinates>\n";
        for (int a = 0; a <= 36; ++a) {
            const double t = 2 * M_PI * a / 36;
            k << coord(ws, ob.centerM + ob.radiusM * Eigen::Vector2d(std::cos(t), std::sin(t)), ob.heightM) << " ";
        }
        k << "\n</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>\n";
    };
    auto description = [&](const std::string& text) {
        if (!text.empty()) k << "<description>" << escape(text) << "</description>\n";
    };
    // What this file leaves out of the drawing (for viewing: the nearest kKmlObstacleLimit are drawn).
    const std::string drawnNote = options.drawn && !options.drawn->all()
                                      ? "This file draws the " + std::to_string(drawn.size()) + " obstacles nearest the drones' paths: " +
                                            fenceLeftOutNote(*options.drawn, "obstacles") + "."
                                      : "";
    if (!split) {
        k << "<Folder><name>Obstacles</name>\n";
        description(drawnNote.empty() ? options.fenceNote : drawnNote);
        for (size_t o : drawn) obstacle(o, "obstacle");
    } else {
        // What the autopilot's fence holds, then the rest drawn for viewing only.
        k << "<Folder><name>Obstacles in the geofence (the .plan's exclusion circles)</name>\n";
        description(options.fenceNote);
        for (size_t o : drawn)
            if (inFence[o]) obstacle(o, "obstacle");
        k << "</Folder>\n<Folder><name>Obstacles near the paths, not in the geofence</name>\n";
        description(drawnNote);
        for (size_t o : drawn)
            if (!inFence[o]) obstacle(o, "obstacleOutsideFence");
    }
    k << "</Folder>\n</Document>\n</kml>\n";
    return k.str();
}

} // namespace fp
