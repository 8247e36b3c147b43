#include "text/ProblemText.h"

#include <QCoreApplication>
#include <QRegularExpression>

namespace fp {

namespace {

QString tr(const char* s) { return QCoreApplication::translate("ProblemText", s); }


bool boxUnset(const Mission& m) {
    return isUnsetPlace(m.workspaceSw) && isUnsetPlace(m.workspaceNe);
}

// The settings panel's label for a field of the mission (either file format).
QString settingName(const QString& f) {
    static const QList<QPair<QString, const char*>> names = {
        {"/workspace/max_height_m", "Box height (Mission settings)"},
        {"/max_height_m", "Box height (Mission settings)"},
        {"/altitude_above_terrain_m/min", "Altitude band min (Mission settings)"},
        {"/altitude_above_terrain_m/max", "Altitude band max (Mission settings)"},
        {"/altitude_above_terrain_m", "Altitude band (Mission settings)"},
        {"/inspection_distance_m/min", "Inspection band min (Mission settings)"},
        {"/inspection_distance_m/max", "Inspection band max (Mission settings)"},
        {"/inspection_distance_m", "Inspection band (Mission settings)"},
        {"/waypoints", "Waypoints (Mission settings)"},
        {"/optimizer/particles", "Swarm size (Mission settings)"},
        {"/optimizer/iterations", "Iterations (Mission settings)"},
        {"/optimizer/algorithm", "Algorithm (Mission settings)"},
        {"/optimizer/params", "GEPSO parameters (Mission settings)"},
        {"/optimizer/threads", "Threads (the mission file)"},
        {"/cost_weights/range", "Cost of length (Mission settings)"},
        {"/cost_weights/safe", "Cost of obstacles (Mission settings)"},
        {"/cost_weights/alt", "Cost of altitude (Mission settings)"},
        {"/cost_weights/mission", "Cost of inspection (Mission settings)"},
        {"/cost_weights", "Cost weights (the mission file)"},
        {"/terrain", "Terrain (Mission settings)"},
        {"/imagery", "Imagery (Mission > Set imagery)"},
        {"/uav_safe_radius_m", "Safe radius m (Formation)"},
        {"/formation_offsets_m", "Formation"},
        {"/formation", "Formation"},
        {"/workspace", "Workspace box (tool B)"},
        {"/site_elevation_amsl_m", "Site elevation (Mission settings)"},
        {"/flight/vehicle_params", "Vehicle parameters (Mission > Vehicle parameters)"},
        {"/flight/endurance_s", "Endurance min (Drones)"},
        {"/flight/battery_reserve_pct", "Reserve % (Drones)"},
        {"/plan", "The plan saved with the mission (plan again to replace it)"},
        {"/takeoff", "Take-off (tool T)"},
        {"/landing", "Landing (tool L)"},
    };
    for (const auto& [prefix, name] : names)
        if (f == prefix || f.startsWith(prefix + "/")) return tr(name);
    return QString();
}

} // namespace

QString appTerms(const QString& text) {
    // Literal phrases of the planner's messages (planner/plan, planner/mission, planner/export), each with what
    // the app says instead; tst_gui_issue32 checks none of the mission file's names is left.
    static const QList<QPair<QString, QString>> phrases = {
        {" (report.json lists them all)", " (Results lists them all)"},
        {" Let each drone's height follow its own ground (formation.heights_follow_terrain), widen the band or raise the waypoint count.",
         " Widen the altitude band or raise Waypoints (Mission settings)."},
        {"Fix: add \"site_elevation_amsl_m\": the ground's height above sea level at take-off, or for a DEM its \"vertical_datum\" "
         "(amsl, egm96 or ellipsoid); or export relative to home (frame 3, the default).",
         "Fix: give the Site elevation in Mission settings (the ground's height above sea level at take-off), or export relative to "
         "home (frame 3, the default)."},
        {" (site_elevation_amsl_m)", " (Site elevation, Mission settings)"},
        {" (terrain.datum_amsl_m)", ""},
        {" plus terrain.datum_amsl_m = ", " plus the terrain's datum, "},
        {" (terrain.datum_amsl_m, terrain.vertical_datum or an SRTM tile)", " (an SRTM tile, or the mission file's terrain)"},
        {"(--start-utc HH:MM:SS, or the export's start time)", "(the export's Start time)"},
        {" (flight.endurance_s, flight.battery_reserve_pct)", " (Endurance min and Reserve %, Drones)"},
        {"(optimizer.threads or --threads; 0 uses one per core)", "(the mission file's optimizer.threads; 0 uses one per core)"},
    };
    QString s = text;
    for (const auto& [core, app] : phrases) s.replace(core, app);
    // The take-off's or landing's heading is not set in the app: the remedy it has is to move the spot.
    static const QRegularExpression heading(", or set (?:takeoff|landing)_heading_deg so every drone stands inside the box\\.");
    s.replace(heading, " (drag it on the map, or type it in Places).");
    return s;
}

QString appTerms(const std::string& text) { return appTerms(QString::fromStdString(text)); }

QString ProblemText::line() const {
    QString s = place.isEmpty() ? message : place + ": " + message;
    if (!fix.isEmpty()) s += "\n" + tr("Fix: ") + fix;
    return s;
}

ProblemText problemText(const Diagnostic& d, const Mission& m) {
    ProblemText t;
    const QString f = QString::fromStdString(d.field);
    t.message = appTerms(d.message);
    t.fix = appTerms(d.fix);
    static const QRegularExpression obstacle("^/obstacles/(\\d+)(?:/(\\w+))?");
    static const QRegularExpression drone("^/(?:formation/drones|formation_offsets_m)/(\\d+)(?:/(\\w+))?");
    if (const auto o = obstacle.match(f); o.hasMatch()) {
        const size_t k = size_t(o.captured(1).toInt());
        const bool named = k < m.obstacles.size() && !m.obstacles[k].name.empty();
        static const QMap<QString, const char*> columns = {{"radius_m", "Radius m"}, {"height_m", "Height m"}, {"danger", "Danger"},
                                                           {"center", "Latitude, Longitude"}, {"inspect", "Inspect"}};
        // Its name, else its row (obstacleName), as everything else names it.
        t.place = named ? tr("obstacle \"%1\"").arg(QString::fromStdString(m.obstacles[k].name)) : tr("obstacle %1").arg(k + 1);
        if (columns.contains(o.captured(2))) t.place += ", " + tr(columns.value(o.captured(2)));
        t.place += tr(" (Obstacles)");
    } else if (const auto dr = drone.match(f); dr.hasMatch()) {
        const size_t i = size_t(dr.captured(1).toInt());
        const QString name = i < m.drones.size() ? QString::fromStdString(m.drones[i].name) : QString::number(i + 1);
        t.place = tr("drone %1").arg(name);
        if (dr.captured(2) == "safe_radius_m") t.place += tr(", Safe radius m");
        else if (dr.captured(2) == "offset_m") t.place += tr(", offsets");
        t.place += tr(" (Formation)");
    } else {
        t.place = settingName(f);
        if (t.place.isEmpty()) t.place = f;
    }
    if ((f == "/takeoff" && isUnsetPlace(m.takeoff)) || (f == "/landing" && isUnsetPlace(m.landing))) {
        const bool takeoff = f == "/takeoff";
        t.message = takeoff ? tr("there is no take-off yet.") : tr("there is no landing yet.");
        t.fix = takeoff ? tr("click it with the Take-off tool (T), right-click the map > Set take-off here, or type it in Places.")
                        : tr("click it with the Landing tool (L), right-click the map > Set landing here, or type it in Places.");
    }
    // A new mission: say how to start, not that a box of zeros is "inverted".
    if (f == "/workspace" && boxUnset(m)) {
        t.message = tr("there is no workspace box yet.");
        t.fix = tr("draw the workspace box (B) on the map, or type its corners in Places; File > New mission from image sets it to the image.");
    }
    return t;
}

} // namespace fp
