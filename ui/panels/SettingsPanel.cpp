#include "panels/SettingsPanel.h"
#include "panels/WheelGuard.h"

#include "document/MissionDocument.h"
#include "dialogs/VehicleParamsDialog.h"
#include "panels/NumberBox.h"
#include "text/AlgorithmText.h"

#include "mission/Limits.h"
#include "mission/MissionJson.h"
#include "optim/Gepso.h"
#include "optim/Optimizer.h"
#include "study/Study.h"
#include "terrain/Terrain.h"

#include <nlohmann/json.hpp>
#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QScrollArea>
#include <QTabWidget>
#include <QVBoxLayout>

#include <cmath>
#include <map>

namespace fp {

using namespace limits;

namespace {
// A spin box's lowest value standing for "not given" (its special text): one below the field's range.
constexpr double kSiteElevationUnset = kMinGroundM - 1.0;
constexpr double kHeadingUnset = -kMaxGroundHeadingDeg - 1.0;

QString fieldTip(const QString& what, const char* field) { return what + QObject::tr(" (mission file: %1)").arg(field); }

// A tab of its own scroll area: at 1280 x 800 the dock shares its column with Formation and the 3D view, a few
// rows high, so one tab bar and a page that scrolls leave the most rows in sight.
QFormLayout* page(QTabWidget* pages, const QString& title, const char* name, const QString& tip) {
    auto* w = new QWidget;
    w->setObjectName(QString::fromLatin1(name) + "Content");
    auto* form = new QFormLayout(w);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    // Labels over their fields when the dock is narrow: a label and a field side by side cut both at 1280 x 800.
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    // Narrow margins: at 1280 x 800 the style's 9 px each side left the headings' fields 10 px short of their
    // width beside their labels, so each took two lines (label above field) and the page showed three rows.
    form->setContentsMargins(4, 4, 4, 4);
    auto* scroll = new QScrollArea;
    scroll->setObjectName(name);
    scroll->setWidget(w);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    const int i = pages->addTab(scroll, title);
    pages->setTabToolTip(i, tip);
    return form;
}

// GEPSO's Table 1 symbols, each explained where it is set.
struct Symbol { const char* key; const char* label; const char* tip; };
const Symbol kSymbols[] = {
    {"psi", "Constriction", "How much every velocity is damped each round (psi, Eq. 17; used with constriction = table)"},
    {"w1", "Keep going", "How much a candidate keeps its own velocity (omega_1; Eq. 19 adapts it)"},
    {"w2", "Pull to own best", "How hard a candidate is pulled to the best place it has found (omega_2)"},
    {"w3", "Pull to swarm's best", "How hard the swarm is pulled to its best (omega_3)"},
    {"w4", "Pull to another's best", "How hard a candidate is pulled to a random other's best (omega_4)"},
    {"w5", "Random push", "How much random velocity is added (omega_5)"},
    {"alpha1", "Swarm-best scale", "Regulating constant of the pull to the swarm's best (alpha_1)"},
    {"alpha2", "Other's-best scale", "Regulating constant of the pull to a random other's best (alpha_2)"},
    {"alpha3", "Random-push scale", "Regulating constant of the random velocity (alpha_3)"},
    {"phi1", "Own-best acceleration", "Acceleration towards a candidate's own best (phi_1)"},
    {"phi2", "Swarm-best acceleration", "Acceleration towards the swarm's best (phi_2)"},
    {"phi3", "Other's-best acceleration", "Acceleration towards a random other's best (phi_3)"},
    {"phi4", "Random acceleration", "Acceleration of the random velocity (phi_4)"},
    {"r1", "Random factor 1 max", "Upper bound of the first random factor (r_1 max; with random_factors = up_to_rmax)"},
    {"r2", "Random factor 2 max", "Upper bound of the second random factor (r_2 max)"},
    {"r3", "Random factor 3 max", "Upper bound of the third random factor (r_3 max)"},
    {"r4", "Random factor 4 max", "Upper bound of the fourth random factor (r_4 max)"}};

double table1(const std::string& key) {
    const GepsoParams t;
    const std::map<std::string, double> v = {
        {"psi", t.psi}, {"w1", t.w1}, {"w2", t.w2}, {"w3", t.w3}, {"w4", t.w4}, {"w5", t.w5}, {"alpha1", t.alpha1}, {"alpha2", t.alpha2},
        {"alpha3", t.alpha3}, {"phi1", t.phi1}, {"phi2", t.phi2}, {"phi3", t.phi3}, {"phi4", t.phi4}, {"r1", t.r1}, {"r2", t.r2}, {"r3", t.r3}, {"r4", t.r4}};
    return v.at(key);
}

nlohmann::json paramsObject(const Mission& m) {
    nlohmann::json p = nlohmann::json::parse(m.optimizer.paramsJson, nullptr, false);
    return p.is_object() ? p : nlohmann::json::object();
}

// The algorithm's parameters as the field shows them: key=value, ..., numbers with a point (as the study's tokens).
QString paramsText(const Mission& m) {
    QStringList parts;
    const nlohmann::json params = paramsObject(m);  // items() refers into it: it must outlive the loop
    for (const auto& [k, v] : params.items())
        parts << QString::fromStdString(k) + "=" + QString::fromStdString(v.is_string() ? v.get<std::string>() : v.dump());
    return parts.join(", ");
}
} // namespace

NumberBox* SettingsPanel::number(const char* name, double lo, double hi, int decimals, const QString& tip,
                                 std::function<double(const Mission&)> read, std::function<void(Mission&, double)> write) {
    auto* s = new NumberBox;
    s->setObjectName(name);
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setSingleStep(decimals == 0 ? 1.0 : hi - lo > 100 ? 1.0 : 0.1);
    s->setToolTip(tip);
    s->setKeyboardTracking(false);
    refreshers_.push_back([s, read](const Mission& m) { s->setValue(read(m)); });
    // Only this field is written: a value the loader took out of the box's range is not clamped by another edit.
    connect(s, &QDoubleSpinBox::editingFinished, this, [this, s, write] {
        // Undo says the field as its label does ("Undo Change Cruise speed m/s").
        const auto* form = s->parentWidget() ? qobject_cast<QFormLayout*>(s->parentWidget()->layout()) : nullptr;
        const auto* label = form ? qobject_cast<QLabel*>(form->labelForField(s)) : nullptr;
        edit(tr("Change %1").arg(label ? label->text() : tr("a setting")), [&](Mission& m) { write(m, s->value()); });
    });
    return s;
}

void SettingsPanel::edit(const QString& what, const std::function<void(Mission&)>& change) {
    if (refreshing_) return;
    Mission m = doc_->mission();
    change(m);
    if (missionToJsonText(m) != missionToJsonText(doc_->mission())) doc_->apply(m, what);
}

SettingsPanel::SettingsPanel(MissionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    pages_ = new QTabWidget;
    pages_->setDocumentMode(true);
    pages_->setUsesScrollButtons(true);
    pages_->setObjectName("settingsPages");
    layout->addWidget(pages_);

    // --- Mission: its name, and the reference lengths a report compares the path with.
    QFormLayout* mission = page(pages_, tr("Mission"), "missionPage", tr("The mission's name and description, and the reference lengths of its report"));
    auto* name = new QLineEdit;
    name->setObjectName("missionName");
    name->setToolTip(fieldTip(tr("The mission's name, shown in reports and exported files"), "name"));
    auto* description = new QLineEdit;
    description->setObjectName("missionDescription");
    description->setToolTip(fieldTip(tr("A line about the mission, shown in reports"), "description"));
    mission->addRow(tr("Name"), name);
    mission->addRow(tr("Description"), description);
    refreshers_.push_back([name, description](const Mission& m) {
        name->setText(QString::fromStdString(m.name));
        description->setText(QString::fromStdString(m.description));
    });
    connect(name, &QLineEdit::editingFinished, this, [this, name] { edit(tr("Rename the mission"), [&](Mission& m) { m.name = name->text().toStdString(); }); });
    connect(description, &QLineEdit::editingFinished, this,
            [this, description] { edit(tr("Change the description"), [&](Mission& m) { m.description = description->text().toStdString(); }); });
    // 0 is "not given", as in the file; a value is checked against Validation's range.
    struct Ref { const char* name; const char* label; const char* field; const char* tip; double ReferenceLengths::*member; };
    const Ref refs[] = {
        {"referenceStraight", "Reference straight m", "reference.straight_m", "The straight line's length from take-off to landing the report compares with", &ReferenceLengths::straightM},
        {"referenceUavDisc", "Reference one-drone path m", "reference.uav_disc_m", "A single drone's shortest safe path, to report against", &ReferenceLengths::uavDiscM},
        {"referenceFormationDisc", "Reference formation path m", "reference.formation_disc_m", "The formation's shortest safe path; the report divides the centroid's length by it", &ReferenceLengths::formationDiscM}};
    for (const Ref& r : refs) {
        auto* box = number(r.name, 0.0, kMaxReferenceM, 2, fieldTip(tr(r.tip) + tr(", metres; 0: not given"), r.field),
                           [member = r.member](const Mission& m) { return m.reference ? (*m.reference).*member : 0.0; },
                           [member = r.member](Mission& m, double v) {
                               if (!m.reference) m.reference = ReferenceLengths{};
                               (*m.reference).*member = v;
                               const ReferenceLengths& x = *m.reference;
                               if (x.straightM == 0 && x.uavDiscM == 0 && x.formationDiscM == 0) m.reference.reset();
                           });
        box->setSpecialValueText(tr("not given"));
        mission->addRow(tr(r.label), box);
    }

    // --- Altitude and terrain.
    QFormLayout* alt = page(pages_, tr("Altitude"), "altitudePage",
                            tr("The altitude band, the inspection distance, the box's height, the ground and its sea-level datum"));
    alt->addRow(tr("Altitude band min m"), number("altitudeBandMin", 0.0, kMaxHeightM, 2,
        fieldTip(tr("The lowest the drones may fly above the ground, metres (z_min, Eq. 11)"), "altitude_above_terrain_m.min"),
        [](const Mission& m) { return m.altitudeBandM.minM; }, [](Mission& m, double v) { m.altitudeBandM.minM = v; }));
    alt->addRow(tr("Altitude band max m"), number("altitudeBandMax", 0.0, kMaxHeightM, 2,
        fieldTip(tr("The highest the drones may fly above the ground, metres (z_max, Eq. 11)"), "altitude_above_terrain_m.max"),
        [](const Mission& m) { return m.altitudeBandM.maxM; }, [](Mission& m, double v) { m.altitudeBandM.maxM = v; }));
    alt->addRow(tr("Inspection distance min m"), number("inspectionMin", 0.0, kMaxHeightM, 2,
        fieldTip(tr("The closest a drone should come to an inspected tree's surface, metres (d_min, Eq. 12)"), "inspection_distance_m.min"),
        [](const Mission& m) { return m.inspectionBandM.minM; }, [](Mission& m, double v) { m.inspectionBandM.minM = v; }));
    alt->addRow(tr("Inspection distance max m"), number("inspectionMax", 0.0, kMaxHeightM, 2,
        fieldTip(tr("The farthest a drone should be from the nearest inspected tree, metres (d_max, Eq. 12)"), "inspection_distance_m.max"),
        [](const Mission& m) { return m.inspectionBandM.maxM; }, [](Mission& m, double v) { m.inspectionBandM.maxM = v; }));
    alt->addRow(tr("Box height m"), number("boxHeight", 0.0, kMaxHeightM, 1,
        fieldTip(tr("The workspace box's height above the terrain, metres (H_max); above the altitude band's top"), "workspace.max_height_m"),
        [](const Mission& m) { return m.maxHeightM; }, [](Mission& m, double v) { m.maxHeightM = v; }));
    terrain_ = new QLabel;
    terrain_->setWordWrap(true);
    terrain_->setObjectName("terrainLabel");
    alt->addRow(tr("Terrain"), terrain_);
    auto* terrainButtons = new QHBoxLayout;
    auto* flat = new QPushButton(tr("Flat..."));
    flat->setObjectName("flatTerrainButton");
    auto* dem = new QPushButton(tr("DEM file..."));
    dem->setObjectName("demButton");
    flat->setToolTip(fieldTip(tr("Flat ground at one elevation"), "terrain.kind flat, terrain.elevation_m"));
    dem->setToolTip(fieldTip(tr("A DEM raster (GeoTIFF in any CRS, SRTM .hgt, zipped): heights under the workspace"), "terrain.file"));
    terrainButtons->addWidget(flat);
    terrainButtons->addWidget(dem);
    alt->addRow(tr("Terrain source"), terrainButtons);
    connect(flat, &QPushButton::clicked, this, [this] {
        bool ok = false;
        const double h = QInputDialog::getDouble(this, tr("Flat terrain"), tr("Ground elevation m:"), 0.0, kMinGroundM, kMaxGroundM, 2, &ok);
        if (!ok) return;
        Mission m = doc_->mission();
        m.terrain.kind = TerrainSpec::Kind::Flat;
        m.terrain.flatElevationM = h;
        // An earlier terrain's datum is not this ground's (the site elevation, the operator's, stays).
        m.terrain.datumStated = false;
        m.terrain.datumAmslM = 0.0;
        m.terrain.verticalDatum = "amsl";
        doc_->apply(m, tr("Flat terrain"));
    });
    // The window checks the file is a DEM before the mission takes it (Mission > Set DEM does the same).
    connect(dem, &QPushButton::clicked, this, &SettingsPanel::demRequested);
    // What the terrain's heights are above: absolute (frame 0) altitudes need it, or the site elevation.
    auto* datum = new QComboBox;
    datum->setObjectName("verticalDatum");
    datum->addItem(tr("not stated"), QString());
    datum->addItem(tr("mean sea level"), QString("amsl"));
    datum->addItem(tr("EGM96 geoid (SRTM)"), QString("egm96"));
    datum->addItem(tr("WGS 84 ellipsoid"), QString("ellipsoid"));
    datum->setToolTip(fieldTip(tr("What the terrain's heights are measured from. Stated, the export's absolute frame (0) can be used; "
                                  "not stated, give the Site elevation instead"), "terrain.vertical_datum"));
    alt->addRow(tr("Heights above"), datum);
    refreshers_.push_back([datum](const Mission& m) {
        datum->setCurrentIndex(m.terrain.datumStated ? std::max(0, datum->findData(QString::fromStdString(m.terrain.verticalDatum))) : 0);
    });
    connect(datum, &QComboBox::activated, this, [this, datum] {
        edit(tr("Terrain datum"), [&](Mission& m) {
            const QString d = datum->currentData().toString();
            m.terrain.datumStated = !d.isEmpty();
            m.terrain.verticalDatum = d.isEmpty() ? "amsl" : d.toStdString();
            if (d.isEmpty()) m.terrain.datumAmslM = 0.0;
            // The file takes one of the two: the terrain's datum or the site's elevation.
            if (m.terrain.datumStated) m.siteElevationAmslM.reset();
        });
    });
    auto* datumAmsl = number("datumAmsl", kMinGroundM, kMaxGroundM, 2,
        fieldTip(tr("How far the terrain's datum is above mean sea level, metres (0 when its heights are above sea level already)"), "terrain.datum_amsl_m"),
        [](const Mission& m) { return m.terrain.datumAmslM; }, [](Mission& m, double v) { m.terrain.datumAmslM = v; m.terrain.datumStated = true; });
    alt->addRow(tr("Datum above sea level m"), datumAmsl);
    auto* geoid = number("geoidUndulation", -kMaxGeoidUndulationM, kMaxGeoidUndulationM, 2,
        fieldTip(tr("The geoid's height above the WGS 84 ellipsoid at the site, metres (N; ellipsoidal heights minus N are above sea level)"), "terrain.geoid_undulation_m"),
        [](const Mission& m) { return m.terrain.geoidUndulationM; }, [](Mission& m, double v) { m.terrain.geoidUndulationM = v; });
    alt->addRow(tr("Geoid undulation m"), geoid);
    auto* site = number("siteElevation", kSiteElevationUnset, kMaxGroundM, 2, QString(),
        [](const Mission& m) { return m.siteElevationAmslM ? *m.siteElevationAmslM : kSiteElevationUnset; },
        [](Mission& m, double v) {
            if (m.terrain.datumStated) return;
            if (v <= kSiteElevationUnset) m.siteElevationAmslM.reset();
            else m.siteElevationAmslM = v;
        });
    site->setSpecialValueText(tr("not stated"));
    alt->addRow(tr("Site elevation m"), site);
    refreshers_.push_back([datumAmsl, geoid, site](const Mission& m) {
        datumAmsl->setEnabled(m.terrain.datumStated);
        geoid->setEnabled(m.terrain.datumStated && m.terrain.verticalDatum == "ellipsoid");
        site->setEnabled(!m.terrain.datumStated);
        site->setToolTip(m.terrain.datumStated
                             ? fieldTip(tr("The terrain states its own datum (Heights above), so the site elevation is not needed (and may not be given as well)"), "site_elevation_amsl_m")
                             : fieldTip(tr("The ground's height above mean sea level at take-off, metres: absolute altitudes (export frame 0) need it "
                                           "on a terrain that does not state its datum. Lowest value: not stated"), "site_elevation_amsl_m"));
    });

    // --- Flight.
    QFormLayout* flight = page(pages_, tr("Flight"), "flightPage", tr("Cruise speed, heading changes, the headings on the ground, separation, the vehicle"));
    auto* cruise = number("cruiseSpeed", kMinCruiseSpeedMps, VehicleParams{}.wpnavSpeedMps, 2,
        fieldTip(tr("The formation centre's ground speed, m/s; at most the vehicle's WPNAV_SPEED. Slower keeps the formation tighter in turns"), "flight.cruise_speed_mps"),
        [](const Mission& m) { return m.flight.cruiseSpeedMps; }, [](Mission& m, double v) { m.flight.cruiseSpeedMps = v; });
    refreshers_.insert(refreshers_.end() - 1, [cruise](const Mission& m) {
        // At most WPNAV_SPEED (Validation's bound); a file's faster value is shown as it is, and Problems says so.
        cruise->setMaximum(std::max(m.flight.vehicle.wpnavSpeedMps, m.flight.cruiseSpeedMps));
    });
    flight->addRow(tr("Cruise speed m/s"), cruise);
    // Short: "Heading change limit °/waypoint" widened the label column until the headings' fields below wrapped.
    flight->addRow(tr("Heading limit °/waypoint"), number("maxHeadingChange", kMinHeadingChangeDeg, kMaxHeadingChangeDeg, 1,
        fieldTip(tr("The most the formation's heading may turn from one waypoint to the next, degrees; less keeps the outer drones' speed down"),
                 "flight.max_heading_change_deg"),
        [](const Mission& m) { return m.flight.maxHeadingChangeDeg; }, [](Mission& m, double v) { m.flight.maxHeadingChangeDeg = v; }));
    flight->addRow(tr("Separation margin m"), number("separationMargin", 0.0, kMaxSeparationMarginM, 2,
        fieldTip(tr("How much farther apart than their safe radii the drones keep, metres"), "flight.separation_margin_m"),
        [](const Mission& m) { return m.flight.separationMarginM; }, [](Mission& m, double v) { m.flight.separationMarginM = v; }));
    for (const bool takeoff : {true, false}) {
        auto* h = number(takeoff ? "takeoffHeading" : "landingHeading", kHeadingUnset, kMaxGroundHeadingDeg, 1,
            fieldTip(takeoff ? tr("The formation's heading standing at take-off, degrees clockwise from north; turn it so every drone stands inside "
                                  "the box and clear of obstacles. Lowest value: towards the landing")
                             : tr("The formation's heading standing at the landing, degrees clockwise from north. Lowest value: the take-off-to-landing direction"),
                     takeoff ? "takeoff_heading_deg" : "landing_heading_deg"),
            [takeoff](const Mission& m) {
                const auto& v = takeoff ? m.takeoffHeadingDeg : m.landingHeadingDeg;
                return v ? *v : kHeadingUnset;
            },
            [takeoff](Mission& m, double v) {
                auto& h = takeoff ? m.takeoffHeadingDeg : m.landingHeadingDeg;
                if (v <= kHeadingUnset) h.reset();
                else h = v;
            });
        h->setSpecialValueText(tr("towards the landing"));
        flight->addRow(takeoff ? tr("Take-off heading °") : tr("Landing heading °"), h);
    }
    auto* follow = new QCheckBox(tr("Each drone's height follows its own ground"));
    follow->setObjectName("heightsFollowTerrain");
    follow->setToolTip(fieldTip(tr("On: each drone is as high above the ground under it as the centre is above its ground (plus its up-offset). "
                                   "Off: the formation is rigid in 3D"), "formation.heights_follow_terrain"));
    flight->addRow(follow);
    refreshers_.push_back([follow](const Mission& m) { follow->setChecked(m.heightsFollowTerrain); });
    connect(follow, &QCheckBox::toggled, this, [this](bool on) { edit(tr("Heights follow the ground"), [on](Mission& m) { m.heightsFollowTerrain = on; }); });
    // The autopilot's parameters the flight model flies the files with (issue 29): their own window, as a table.
    vehicle_ = new QLabel;
    vehicle_->setObjectName("vehicleParamsSource");
    vehicle_->setWordWrap(true);
    auto* vehicleButton = new QPushButton(tr("Vehicle parameters..."));
    vehicleButton->setObjectName("vehicleParamsButton");
    vehicleButton->setToolTip(fieldTip(tr("The ArduCopter parameters the plan assumes (Mission > Vehicle parameters); load the drones' own from a .param file"),
                                       "flight.vehicle_params"));
    flight->addRow(tr("Vehicle"), vehicle_);
    flight->addRow(vehicleButton);  // a row of its own: beside the label it was cut at 1280 x 800
    connect(vehicleButton, &QPushButton::clicked, this, &SettingsPanel::vehicleParamsRequested);

    // --- Cost weights (Eq. 6's p's).
    QFormLayout* cost = page(pages_, tr("Cost"), "costPage", tr("The cost weights of Eq. 6, the penalty of an unsafe path and how the altitude band counts"));
    struct Weight { const char* name; const char* label; const char* field; const char* tip; double CostWeights::*member; double hi; int decimals; };
    const Weight weights[] = {
        {"costRange", "Cost of length", "cost_weights.range", "How much a longer path costs (p_range, Eq. 7; 1: the cost is in metres)", &CostWeights::range, kMaxWeight, 2},
        {"costSafe", "Cost of obstacles", "cost_weights.safe", "How much flying into an obstacle's safety cylinder costs (p_safe, Eq. 10)", &CostWeights::safe, kMaxWeight, 2},
        {"costAlt", "Cost of altitude", "cost_weights.alt", "How much leaving the altitude band costs (p_alt, Eq. 11)", &CostWeights::alt, kMaxWeight, 2},
        {"costMission", "Cost of inspection", "cost_weights.mission", "How much straying from the inspection distance costs (p_mission, Eq. 14)", &CostWeights::mission, kMaxWeight, 2},
        {"costTurn", "Cost of turning /°", "cost_weights.turn", "How much each degree the formation centre's path turns costs (not the paper's; 0: off). "
                                                                  "With Cost of length 1, 0.1 makes 10 degrees of turn worth a metre", &CostWeights::turn, kMaxWeight, 3},
        {"unsafePenalty", "Unsafe path penalty", "cost_weights.unsafe_penalty", "Added to the cost of a path that collides, so the convergence chart shows the jump to a safe one", &CostWeights::unsafePenalty, kMaxPenalty, 1},
        {"safetyMargin", "Scored safety margin m", "cost_weights.safety_margin_m", "Clearance beyond the safe radius the cost asks for, metres, so rounding the waypoints cannot tip a leg into an obstacle", &CostWeights::safetyMarginM, kMaxSafeRadiusM, 2}};
    for (const Weight& w : weights)
        cost->addRow(tr(w.label), number(w.name, 0.0, w.hi, w.decimals, fieldTip(tr(w.tip), w.field),
                                         [member = w.member](const Mission& m) { return m.weights.*member; },
                                         [member = w.member](Mission& m, double v) { m.weights.*member = v; }));
    auto* band = new QComboBox;
    band->setObjectName("altitudeBandReading");
    band->addItems({tr("a constraint, as a collision"), tr("a penalty only (the paper's)")});
    band->setToolTip(fieldTip(tr("A constraint: any plan inside the altitude band beats any plan outside it. A penalty: only the cost of altitude, which a shorter path can outbid"),
                              "cost_weights.altitude_band"));
    cost->addRow(tr("Altitude band counts as"), band);
    refreshers_.push_back([band](const Mission& m) { band->setCurrentIndex(m.weights.altitudeBandIsConstraint ? 0 : 1); });
    connect(band, &QComboBox::activated, this, [this](int i) { edit(tr("Altitude band reading"), [i](Mission& m) { m.weights.altitudeBandIsConstraint = i == 0; }); });

    // --- Optimiser.
    QFormLayout* opt = page(pages_, tr("Optimiser"), "optimiserPage", tr("The algorithm and its parameters, the budget, the seed and the threads"));
    algorithm_ = new QComboBox;
    algorithm_->setObjectName("algorithm");
    for (const auto& n : optimizerNames()) algorithm_->addItem(QString::fromStdString(n));
    describeAlgorithms(algorithm_);
    algorithm_->setToolTip(fieldTip(tr("Which optimiser moves the candidate paths: gepso is the paper's method (with the readings of "
                                       "docs/planner.md), cmaes the strongest on these missions (docs/results.md); each item says what it is"),
                                    "optimizer.algorithm"));
    opt->addRow(tr("Algorithm"), algorithm_);
    refreshers_.push_back([this](const Mission& m) { algorithm_->setCurrentText(QString::fromStdString(m.optimizer.algorithm)); });
    connect(algorithm_, &QComboBox::activated, this, [this] {
        edit(tr("Change the algorithm"), [this](Mission& m) {
            const std::string a = algorithm_->currentText().toStdString();
            // Parameters belong to their algorithm (PSO refuses GEPSO's psi): another algorithm starts from its defaults.
            if (a != m.optimizer.algorithm) m.optimizer.paramsJson = "{}";
            m.optimizer.algorithm = a;
        });
    });
    params_ = new QLineEdit;
    params_->setObjectName("optimizerParams");
    params_->setPlaceholderText(tr("the algorithm's defaults"));
    params_->setToolTip(fieldTip(tr("The algorithm's own parameters as key=value, separated by commas, numbers with a point "
                                    "(inertia=constant, psi=0.8 for GEPSO; start_sigma=0.01 for CMA-ES); empty for its defaults; "
                                    "a wrong key is named with the keys the algorithm knows"), "optimizer.params"));
    opt->addRow(tr("Algorithm parameters"), params_);
    paramsError_ = new QLabel;
    paramsError_->setObjectName("optimizerParamsError");
    paramsError_->setWordWrap(true);
    paramsError_->setStyleSheet("color: #b00020");
    paramsError_->hide();
    opt->addRow(paramsError_);
    connect(params_, &QLineEdit::editingFinished, this, &SettingsPanel::commitParams);
    refreshers_.push_back([this](const Mission& m) {
        if (!params_->hasFocus() || paramsError_->isHidden()) params_->setText(paramsText(m));
    });
    auto* particles = new QSpinBox;
    particles->setObjectName("particles");
    particles->setRange(kMinParticles, kMaxParticles);
    particles->setToolTip(fieldTip(tr("How many candidate paths the swarm moves at once (population size)"), "optimizer.particles"));
    auto* iterations = new QSpinBox;
    iterations->setObjectName("iterations");
    iterations->setRange(kMinIterations, kMaxIterations);
    iterations->setToolTip(fieldTip(tr("How many rounds the optimiser runs; Cancel keeps the best so far"), "optimizer.iterations"));
    auto* waypoints = new QSpinBox;
    waypoints->setObjectName("waypoints");
    waypoints->setRange(kMinWaypoints, kMaxWaypoints);
    waypoints->setToolTip(fieldTip(tr("Waypoints of the formation's centre between take-off and landing that the optimiser places (n); more follow the "
                                      "trees closer, and take longer"), "waypoints"));
    auto* threads = new QSpinBox;
    threads->setObjectName("threads");
    threads->setRange(0, kMaxThreads);
    threads->setSpecialValueText(tr("one per core"));
    threads->setToolTip(fieldTip(tr("How many threads evaluate the swarm; the plan is the same on any number"), "optimizer.threads"));
    opt->addRow(tr("Swarm size"), particles);
    opt->addRow(tr("Iterations"), iterations);
    opt->addRow(tr("Waypoints"), waypoints);
    opt->addRow(tr("Threads"), threads);
    struct IntField { QSpinBox* box; int Mission::*top; int OptimizerSpec::*inOpt; const char* what; };
    for (const IntField& f : {IntField{particles, nullptr, &OptimizerSpec::particles, "Swarm size"}, IntField{iterations, nullptr, &OptimizerSpec::iterations, "Iterations"},
                              IntField{waypoints, &Mission::waypoints, nullptr, "Waypoints"}, IntField{threads, nullptr, &OptimizerSpec::threads, "Threads"}}) {
        f.box->setKeyboardTracking(false);
        refreshers_.push_back([f](const Mission& m) { f.box->setValue(f.top ? m.*f.top : m.optimizer.*f.inOpt); });
        connect(f.box, &QSpinBox::editingFinished, this, [this, f] {
            edit(tr("Change %1").arg(tr(f.what)), [&](Mission& m) { (f.top ? m.*f.top : m.optimizer.*f.inOpt) = f.box->value(); });
        });
    }
    opt->addRow(tr("Random seed"), number("seed", 0.0, double(kMaxSeed), 0,
        fieldTip(tr("The same seed gives the same plan, on any number of cores"), "seed"),
        [](const Mission& m) { return double(m.seed); }, [](Mission& m, double v) { m.seed = std::uint64_t(std::llround(v)); }));
    auto* route = new QCheckBox(tr("Start part of the swarm on a safe route"));
    route->setObjectName("seedRoute");
    route->setToolTip(fieldTip(tr("A route search finds a collision-free corridor first and some candidates start on it (docs/planner.md); off: all start at random"),
                               "seed_route"));
    opt->addRow(route);
    refreshers_.push_back([route](const Mission& m) { route->setChecked(m.seedRoute); });
    connect(route, &QCheckBox::toggled, this, [this](bool on) { edit(tr("Route seed"), [on](Mission& m) { m.seedRoute = on; }); });
    // GEPSO's parameters, Table 1's symbols, each explained where it is set; only values that differ from Table 1
    // are written, so a mission keeps the defaults it did not change.
    gepso_ = new QGroupBox(tr("GEPSO parameters (Table 1)"));
    gepso_->setObjectName("gepsoParameters");
    auto* grid = new QFormLayout(gepso_);
    grid->setRowWrapPolicy(QFormLayout::WrapLongRows);
    for (const Symbol& sym : kSymbols) {
        const std::string key = sym.key;
        auto* box = number(sym.key, 0.0, 100.0, 2, fieldTip(tr(sym.tip), qPrintable("optimizer.params." + QString::fromLatin1(sym.key))),
            [key](const Mission& m) {
                const nlohmann::json p = paramsObject(m);
                return p.contains(key) && p[key].is_number() ? p[key].get<double>() : table1(key);
            },
            [key](Mission& m, double v) {
                if (m.optimizer.algorithm.rfind("gepso", 0) != 0) return;
                nlohmann::json p = paramsObject(m);
                if (std::abs(v - table1(key)) > 1e-9) p[key] = v;
                else p.erase(key);
                m.optimizer.paramsJson = p.dump();
            });
        grid->addRow(tr(sym.label), box);
    }
    opt->addRow(gepso_);
    refreshers_.push_back([this](const Mission& m) { gepso_->setVisible(m.optimizer.algorithm.rfind("gepso", 0) == 0); });

    connect(doc_, &MissionDocument::changed, this, &SettingsPanel::refresh);
    WheelGuard::install(this);  // the wheel scrolls the pages, it does not edit the fields it passes over
    refresh();
}

QString SettingsPanel::paramsError() const { return paramsError_->isHidden() ? QString() : paramsError_->text(); }

void SettingsPanel::commitParams() {
    if (refreshing_) return;
    const Mission& now = doc_->mission();
    const QStringList parts = params_->text().split(QRegularExpression("[,;\\s+]+"), Qt::SkipEmptyParts);
    std::string token = now.optimizer.algorithm;
    for (const QString& p : parts) token += "+" + p.trimmed().toStdString();
    std::string name, json, why;
    // The study's reading of key=value (numbers stay numbers), then the algorithm's own check of every key and value.
    if (!parseAlgorithmToken(token, name, json, &why) || !makeOptimizer(name, now.optimizer.particles, now.optimizer.iterations, json, &why)) {
        paramsError_->setText(tr("Algorithm parameters: %1.\nFix: give key=value pairs the algorithm knows, or clear the field for its defaults.")
                                  .arg(QString::fromStdString(why)));
        paramsError_->show();
        return;
    }
    paramsError_->hide();
    edit(tr("Change the algorithm's parameters"), [&](Mission& m) { m.optimizer.paramsJson = nlohmann::json::parse(json).dump(); });
    params_->setText(paramsText(doc_->mission()));
}

void SettingsPanel::showControl(const QString& objectName) {
    QWidget* w = findChild<QWidget*>(objectName);
    for (QWidget* p = w; p; p = p->parentWidget()) {
        const int i = pages_->indexOf(p);  // the page's scroll area
        if (i >= 0) {
            pages_->setCurrentIndex(i);
            qobject_cast<QScrollArea*>(p)->ensureWidgetVisible(w);
            w->setFocus();
            return;
        }
    }
}

void SettingsPanel::refresh() {
    refreshing_ = true;
    const Mission& m = doc_->mission();
    for (const auto& r : refreshers_) r(m);
    const char* kinds[] = {"flat", "slope + hill formula", "height grid", "DEM"};
    QString t = tr(kinds[int(m.terrain.kind)]);
    if (m.terrain.kind == TerrainSpec::Kind::Dem) t += ": " + QString::fromStdString(m.terrain.demFile).section('/', -1);
    // The datum only where the mission states one: an untagged DEM or a flat ground's heights are above
    // something unknown, which the relative frames need not know and the absolute frame must.
    const QString datum = QString::fromStdString(m.terrain.verticalDatum);
    if (m.terrain.datumStated)
        t += m.terrain.kind == TerrainSpec::Kind::Dem ? (datum == "egm96" ? tr(" (heights above the EGM96 geoid)") : datum == "ellipsoid" ? tr(" (heights above the WGS 84 ellipsoid)") : tr(" (heights above mean sea level)"))
                                                       : tr(" (datum %1 m above sea level)").arg(m.terrain.datumAmslM);
    else if (m.siteElevationAmslM)
        t += tr(" (sea level from the site elevation)");
    else
        t += tr(" (no sea-level datum)");
    terrain_->setText(t);
    terrain_->setToolTip(m.terrain.datumStated || m.siteElevationAmslM
                             ? tr("Heights above sea level are known: the export's absolute frame (0) can be used")
                             : tr("The terrain's heights are not tied to sea level: export relative to home or above terrain, or set Heights above "
                                  "or the Site elevation for absolute altitudes"));
    {
        int fromFile = 0, changed = 0;
        for (const VehicleParamInfo& info : vehicleParamTable()) {
            const VehicleParamSource s = vehicleParamSource(m.flight.vehicle, info);
            fromFile += s == VehicleParamSource::VehicleFile;
            changed += s == VehicleParamSource::Mission;
        }
        const int defaults = int(vehicleParamTable().size()) - fromFile - changed;
        QStringList parts;
        if (fromFile) parts << tr("%1 from the vehicle's file").arg(fromFile);
        if (changed) parts << tr("%1 set in the mission file").arg(changed);
        if (defaults && !parts.isEmpty()) parts << (defaults == 1 ? tr("1 ArduCopter's default") : tr("%1 ArduCopter's defaults").arg(defaults));
        vehicle_->setText(parts.isEmpty() ? tr("ArduCopter's defaults") : parts.join(", "));
    }
    refreshing_ = false;
}

} // namespace fp
