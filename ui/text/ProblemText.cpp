#include "text/ProblemText.h"

#include <QCoreApplication>
#include <QRegularExpression>

namespace fp {

namespace {

QString tr(const char* s) { return QCoreApplication::translate("ProblemText", s); }


bool boxUnset(const Mission& m) {
    return isUnsetPlace(m.workspaceSw) && isUnsetPlace(m.workspaceNe);
}

// Each field of the mission (either file format) with the control the app shows for it: its label as the
// Problems panel says it, and the control's objectName (tst_gui_settings finds every one in the window). The first
// prefix that matches wins: longer ones first.
struct FieldSetting { const char* prefix; const char* label; const char* control; };
const FieldSetting kSettings[] = {
    {"/workspace/max_height_m", "Box height (Mission settings)", "boxHeight"},
    {"/max_height_m", "Box height (Mission settings)", "boxHeight"},
    {"/workspace/sw", "Box south-west (Places)", "boxSouthWest"},
    {"/workspace/ne", "Box north-east (Places)", "boxNorthEast"},
    {"/workspace", "Workspace box (tool B)", "boxSouthWest"},
    {"/altitude_above_terrain_m/min", "Altitude band min (Mission settings)", "altitudeBandMin"},
    {"/altitude_above_terrain_m/max", "Altitude band max (Mission settings)", "altitudeBandMax"},
    {"/altitude_above_terrain_m", "Altitude band (Mission settings)", "altitudeBandMin"},
    {"/inspection_distance_m/min", "Inspection distance min (Mission settings)", "inspectionMin"},
    {"/inspection_distance_m/max", "Inspection distance max (Mission settings)", "inspectionMax"},
    {"/inspection_distance_m", "Inspection distance (Mission settings)", "inspectionMin"},
    {"/waypoints", "Waypoints (Mission settings)", "waypoints"},
    {"/seed_route", "Start part of the swarm on a safe route (Mission settings)", "seedRoute"},
    {"/seed", "Random seed (Mission settings)", "seed"},
    {"/optimizer/particles", "Swarm size (Mission settings)", "particles"},
    {"/optimizer/iterations", "Iterations (Mission settings)", "iterations"},
    {"/optimizer/algorithm", "Algorithm (Mission settings)", "algorithm"},
    {"/optimizer/params", "Algorithm parameters (Mission settings)", "optimizerParams"},
    {"/optimizer/threads", "Threads (Mission settings)", "threads"},
    {"/optimizer", "Optimiser (Mission settings)", "algorithm"},
    {"/cost_weights/range", "Cost of length (Mission settings)", "costRange"},
    {"/cost_weights/safe", "Cost of obstacles (Mission settings)", "costSafe"},
    {"/cost_weights/alt", "Cost of altitude (Mission settings)", "costAlt"},
    {"/cost_weights/mission", "Cost of inspection (Mission settings)", "costMission"},
    {"/cost_weights/turn", "Cost of turning (Mission settings)", "costTurn"},
    {"/cost_weights/unsafe_penalty", "Unsafe path penalty (Mission settings)", "unsafePenalty"},
    {"/cost_weights/safety_margin_m", "Scored safety margin (Mission settings)", "safetyMargin"},
    {"/cost_weights/altitude_band", "Altitude band counts as (Mission settings)", "altitudeBandReading"},
    {"/cost_weights", "Cost weights (Mission settings)", "costRange"},
    {"/flight/cruise_speed_mps", "Cruise speed (Mission settings)", "cruiseSpeed"},
    {"/flight/max_heading_change_deg", "Heading limit (Mission settings)", "maxHeadingChange"},
    {"/flight/separation_margin_m", "Separation margin (Mission settings)", "separationMargin"},
    {"/flight/vehicle_params", "Vehicle parameters (Mission > Vehicle parameters)", "vehicleParamsButton"},
    {"/flight/endurance_s", "Endurance min (Drones)", "enduranceMin"},
    {"/flight/battery_reserve_pct", "Reserve % (Drones)", "reservePct"},
    {"/flight", "Flight (Mission settings)", "cruiseSpeed"},
    {"/terrain/vertical_datum", "Heights above (Mission settings)", "verticalDatum"},
    {"/terrain/datum_amsl_m", "Datum above sea level (Mission settings)", "datumAmsl"},
    {"/terrain/geoid_undulation_m", "Geoid undulation (Mission settings)", "geoidUndulation"},
    {"/terrain/elevation_m", "Terrain, Flat... (Mission settings)", "flatTerrainButton"},
    {"/terrain/file", "Terrain, DEM file... (Mission settings)", "demButton"},
    // A slope + hill formula or a height grid comes from a scene file: the app replaces it with flat ground or a DEM.
    {"/terrain", "Terrain (Mission settings)", "terrainLabel"},
    {"/site_elevation_amsl_m", "Site elevation (Mission settings)", "siteElevation"},
    {"/takeoff_heading_deg", "Take-off heading (Mission settings)", "takeoffHeading"},
    {"/landing_heading_deg", "Landing heading (Mission settings)", "landingHeading"},
    {"/takeoff", "Take-off (tool T)", "takeoff"},
    {"/landing", "Landing (tool L)", "landing"},
    {"/reference/straight_m", "Reference straight (Mission settings)", "referenceStraight"},
    {"/reference/uav_disc_m", "Reference one-drone path (Mission settings)", "referenceUavDisc"},
    {"/reference/formation_disc_m", "Reference formation path (Mission settings)", "referenceFormationDisc"},
    {"/reference", "Reference lengths (Mission settings)", "referenceStraight"},
    {"/name", "Name (Mission settings)", "missionName"},
    {"/description", "Description (Mission settings)", "missionDescription"},
    {"/imagery", "Imagery (Mission > Set imagery)", ""},
    {"/plan", "The plan saved with the mission (plan again to replace it)", ""},
    {"/uav_safe_radius_m", "Safe radius m (Formation)", "formationTable"},
    {"/formation_offsets_m", "Formation", "formationTable"},
    {"/formation/turn_with_heading", "Offsets turn with the heading (Formation)", "turnWithHeading"},
    {"/formation/heights_follow_terrain", "Each drone's height follows its own ground (Mission settings)", "heightsFollowTerrain"},
    {"/formation", "Formation", "formationTable"},
    {"/obstacles", "Obstacles", "obstacleTable"},
};

const FieldSetting* settingOf(const QString& f) {
    for (const FieldSetting& s : kSettings) {
        const QString prefix = QString::fromLatin1(s.prefix);
        if (f == prefix || f.startsWith(prefix + "/")) return &s;
    }
    return nullptr;
}

QString settingName(const QString& f) {
    const FieldSetting* s = settingOf(f);
    return s ? tr(s->label) : QString();
}

} // namespace

QString appTerms(const QString& text) {
    // Literal phrases of the planner's messages (planner/plan, planner/mission, planner/export), each with what
    // the app says instead; tst_gui_issue32 checks none of the mission file's names is left.
    static const QList<QPair<QString, QString>> phrases = {
        {" (report.json lists them all)", " (Results lists them all)"},
        {" Let each drone's height follow its own ground (formation.heights_follow_terrain), widen the band or raise the waypoint count.",
         " Tick \"Each drone's height follows its own ground\" (Mission settings, Flight), widen the altitude band or raise Waypoints (Mission settings)."},
        {"Fix: add \"site_elevation_amsl_m\": the ground's height above sea level at take-off, or for a DEM its \"vertical_datum\" "
         "(amsl, egm96 or ellipsoid); or export relative to home (frame 3, the default).",
         "Fix: give the Site elevation in Mission settings (the ground's height above sea level at take-off), or for a DEM what its Heights "
         "are above (Mission settings); or export relative to home (frame 3, the default)."},
        {" (site_elevation_amsl_m)", " (Site elevation, Mission settings)"},
        {" (terrain.datum_amsl_m)", ""},
        {" plus terrain.datum_amsl_m = ", " plus the terrain's datum, "},
        {" (terrain.datum_amsl_m, terrain.vertical_datum or an SRTM tile)", " (Heights above and Datum above sea level in Mission settings, or an SRTM tile)"},
        {"(--start-utc HH:MM:SS, or the export's start time)", "(the export's Start time)"},
        {" (flight.endurance_s, flight.battery_reserve_pct)", " (Endurance min and Reserve %, Drones)"},
        {"(optimizer.threads or --threads; 0 uses one per core)", "(Threads in Mission settings; 0 uses one per core)"},
    };
    QString s = text;
    for (const auto& [core, app] : phrases) s.replace(core, app);
    // The take-off's and landing's headings are in Mission settings, by their labels there.
    s.replace(", or set takeoff_heading_deg so every drone stands inside the box.", ", or turn the Take-off heading (Mission settings) so every drone stands inside the box.");
    s.replace(", or set landing_heading_deg so every drone stands inside the box.", ", or turn the Landing heading (Mission settings) so every drone stands inside the box.");
    return s;
}

QString appTerms(const std::string& text) { return appTerms(QString::fromStdString(text)); }

QString problemControl(const QString& field) {
    const FieldSetting* s = settingOf(field);
    return s ? QString::fromLatin1(s->control) : QString();
}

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
