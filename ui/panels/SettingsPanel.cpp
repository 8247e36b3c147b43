#include "panels/SettingsPanel.h"

#include "text/AlgorithmText.h"
#include "document/MissionDocument.h"
#include "dialogs/VehicleParamsDialog.h"

#include "mission/MissionJson.h"
#include "optim/Gepso.h"
#include "optim/Optimizer.h"

#include <nlohmann/json.hpp>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QVBoxLayout>
#include <QInputDialog>
#include <QPushButton>
#include <map>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

namespace fp {

namespace {
constexpr double kSiteElevationUnset = -500.0;  // the spin box's minimum: no site elevation in the mission
QDoubleSpinBox* number(double lo, double hi, double step, const QString& tip) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(2);
    s->setToolTip(tip);
    return s;
}
QSpinBox* integer(int lo, int hi, const QString& tip) {
    auto* s = new QSpinBox;
    s->setRange(lo, hi);
    s->setToolTip(tip);
    return s;
}
} // namespace

SettingsPanel::SettingsPanel(MissionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    auto* form = new QFormLayout(this);
    // Labels say what a setting does; the paper's symbol and equation are in the tooltip.
    altMin_ = number(-100, 500, 0.1, tr("The lowest the drones may fly above the ground, metres (z_min, Eq. 11)"));
    altMax_ = number(-100, 500, 0.1, tr("The highest the drones may fly above the ground, metres (z_max, Eq. 11)"));
    inspMin_ = number(-10, 100, 0.1, tr("The closest a drone should come to an inspected tree's surface, metres (d_min, Eq. 12)"));
    inspMax_ = number(-10, 100, 0.1, tr("The farthest a drone should be from the nearest inspected tree, metres (d_max, Eq. 12)"));
    maxHeight_ = number(1, 1000, 1, tr("The workspace box's height above the terrain datum, metres (H_max); above the altitude band's top"));
    pRange_ = number(0, 1e6, 0.1, tr("How much a longer path costs (p_range, Eq. 7; 1: the cost is in metres)"));
    pSafe_ = number(0, 1e6, 1, tr("How much flying into an obstacle's safety cylinder costs (p_safe, Eq. 10)"));
    pAlt_ = number(0, 1e6, 1, tr("How much leaving the altitude band costs (p_alt, Eq. 11)"));
    pMission_ = number(0, 1e6, 0.1, tr("How much straying from the inspection distance costs (p_mission, Eq. 14)"));
    waypoints_ = integer(1, 200, tr("Waypoints of the formation's centre between take-off and landing that the optimiser places (n); more follow the trees closer, and take longer"));
    particles_ = integer(2, 100000, tr("How many candidate paths the swarm moves at once (population size)"));
    iterations_ = integer(1, 1000000, tr("How many rounds the optimiser runs; Cancel keeps the best so far"));
    seed_ = integer(0, 2147483647, tr("The same seed gives the same plan, on any number of cores"));
    algorithm_ = new QComboBox;
    for (const auto& n : optimizerNames()) algorithm_->addItem(QString::fromStdString(n));
    describeAlgorithms(algorithm_);
    algorithm_->setToolTip(tr("Which optimiser moves the candidate paths: gepso is the paper's method (with the readings of "
                              "docs/planner.md), cmaes the strongest on these missions (docs/results.md); each item says what it is"));
    terrain_ = new QLabel;
    terrain_->setWordWrap(true);
    terrain_->setObjectName("terrainLabel");
    siteElevation_ = number(kSiteElevationUnset, 9000, 1, QString());
    siteElevation_->setObjectName("siteElevation");
    siteElevation_->setSpecialValueText(tr("not stated"));
    altMin_->setObjectName("altitudeBandMin");
    altMax_->setObjectName("altitudeBandMax");
    form->addRow(tr("Altitude band min m"), altMin_);
    form->addRow(tr("Altitude band max m"), altMax_);
    form->addRow(tr("Inspection band min m"), inspMin_);
    form->addRow(tr("Inspection band max m"), inspMax_);
    form->addRow(tr("Box height m"), maxHeight_);
    form->addRow(tr("Terrain"), terrain_);
    form->addRow(tr("Site elevation m"), siteElevation_);
    form->addRow(tr("Cost of length"), pRange_);
    form->addRow(tr("Cost of obstacles"), pSafe_);
    form->addRow(tr("Cost of altitude"), pAlt_);
    form->addRow(tr("Cost of inspection"), pMission_);
    form->addRow(tr("Algorithm"), algorithm_);
    form->addRow(tr("Swarm size"), particles_);
    form->addRow(tr("Iterations"), iterations_);
    form->addRow(tr("Waypoints"), waypoints_);
    form->addRow(tr("Random seed"), seed_);
    auto* terrainButtons = new QHBoxLayout;
    auto* flat = new QPushButton(tr("Flat..."));
    auto* dem = new QPushButton(tr("DEM file..."));
    flat->setToolTip(tr("Flat ground at one elevation"));
    dem->setToolTip(tr("A DEM raster (GeoTIFF in any CRS, SRTM .hgt, zipped): heights under the workspace"));
    terrainButtons->addWidget(flat);
    terrainButtons->addWidget(dem);
    form->addRow(tr("Terrain source"), terrainButtons);
    // The autopilot's parameters the flight model flies the files with (issue 29): their own window, as a table.
    vehicle_ = new QLabel;
    vehicle_->setObjectName("vehicleParamsSource");
    vehicle_->setWordWrap(true);
    auto* vehicleButton = new QPushButton(tr("Vehicle parameters..."));
    vehicleButton->setObjectName("vehicleParamsButton");
    vehicleButton->setToolTip(tr("The ArduCopter parameters the plan assumes (Mission > Vehicle parameters); load the drones' own from a .param file"));
    auto* vehicleRow = new QVBoxLayout;
    vehicleRow->addWidget(vehicle_);
    vehicleRow->addWidget(vehicleButton);
    form->addRow(tr("Vehicle"), vehicleRow);
    connect(vehicleButton, &QPushButton::clicked, this, &SettingsPanel::vehicleParamsRequested);
    connect(flat, &QPushButton::clicked, this, [this] {
        bool ok = false;
        const double h = QInputDialog::getDouble(this, tr("Flat terrain"), tr("Ground elevation (m):"), 0.0, -500, 9000, 2, &ok);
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
    // GEPSO's parameters, Table 1's symbols, each explained where it is set.
    auto* gepso = new QGroupBox(tr("GEPSO parameters (Table 1)"));
    auto* grid = new QFormLayout(gepso);
    struct Symbol { const char* key; double def; const char* label; const char* tip; };
    const Symbol symbols[] = {
        {"psi", 0.9, "Constriction", "How much every velocity is damped each round (psi, Eq. 17; used with constriction = table)"},
        {"w1", 0.5, "Keep going", "How much a candidate keeps its own velocity (omega_1; Eq. 19 adapts it)"},
        {"w2", 0.5, "Pull to own best", "How hard a candidate is pulled to the best place it has found (omega_2)"},
        {"w3", 0.8, "Pull to swarm's best", "How hard the swarm is pulled to its best (omega_3)"},
        {"w4", 0.8, "Pull to another's best", "How hard a candidate is pulled to a random other's best (omega_4)"},
        {"w5", 0.9, "Random push", "How much random velocity is added (omega_5)"},
        {"alpha1", 4.5, "Swarm-best scale", "Regulating constant of the pull to the swarm's best (alpha_1)"},
        {"alpha2", 2.0, "Other's-best scale", "Regulating constant of the pull to a random other's best (alpha_2)"},
        {"alpha3", 2.0, "Random-push scale", "Regulating constant of the random velocity (alpha_3)"},
        {"phi1", 2.0, "Own-best acceleration", "Acceleration towards a candidate's own best (phi_1)"},
        {"phi2", 3.0, "Swarm-best acceleration", "Acceleration towards the swarm's best (phi_2)"},
        {"phi3", 2.0, "Other's-best acceleration", "Acceleration towards a random other's best (phi_3)"},
        {"phi4", 2.0, "Random acceleration", "Acceleration of the random velocity (phi_4)"},
        {"r1", 2.0, "Random factor 1 max", "Upper bound of the first random factor (r_1 max; with random_factors = up_to_rmax)"},
        {"r2", 2.0, "Random factor 2 max", "Upper bound of the second random factor (r_2 max)"},
        {"r3", 1.5, "Random factor 3 max", "Upper bound of the third random factor (r_3 max)"},
        {"r4", 1.5, "Random factor 4 max", "Upper bound of the fourth random factor (r_4 max)"}};
    for (const Symbol& sym : symbols) {
        auto* box = number(0, 100, 0.1, tr(sym.tip));
        box->setValue(sym.def);
        box->setObjectName(sym.key);
        grid->addRow(tr(sym.label), box);
        gepsoFields_.push_back(box);
        connect(box, &QDoubleSpinBox::editingFinished, this, &SettingsPanel::commit);
    }
    form->addRow(gepso);
    for (QDoubleSpinBox* s : {altMin_, altMax_, inspMin_, inspMax_, maxHeight_, pRange_, pSafe_, pAlt_, pMission_, siteElevation_})
        connect(s, &QDoubleSpinBox::editingFinished, this, &SettingsPanel::commit);
    for (QSpinBox* s : {waypoints_, particles_, iterations_, seed_}) connect(s, &QSpinBox::editingFinished, this, &SettingsPanel::commit);
    connect(algorithm_, &QComboBox::currentTextChanged, this, [this] { if (!refreshing_) commit(); });
    connect(doc_, &MissionDocument::changed, this, &SettingsPanel::refresh);
    refresh();
}

void SettingsPanel::refresh() {
    refreshing_ = true;
    const Mission& m = doc_->mission();
    altMin_->setValue(m.altitudeBandM.minM);
    altMax_->setValue(m.altitudeBandM.maxM);
    inspMin_->setValue(m.inspectionBandM.minM);
    inspMax_->setValue(m.inspectionBandM.maxM);
    maxHeight_->setValue(m.maxHeightM);
    pRange_->setValue(m.weights.range);
    pSafe_->setValue(m.weights.safe);
    pAlt_->setValue(m.weights.alt);
    pMission_->setValue(m.weights.mission);
    waypoints_->setValue(m.waypoints);
    particles_->setValue(m.optimizer.particles);
    iterations_->setValue(m.optimizer.iterations);
    seed_->setValue(int(m.seed));
    algorithm_->setCurrentText(QString::fromStdString(m.optimizer.algorithm));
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
                             : tr("The terrain's heights are not tied to sea level: export relative to home or above terrain, or give the "
                                  "Site elevation for absolute altitudes"));
    siteElevation_->setValue(m.siteElevationAmslM ? *m.siteElevationAmslM : kSiteElevationUnset);
    siteElevation_->setEnabled(!m.terrain.datumStated);
    siteElevation_->setToolTip(m.terrain.datumStated
                                   ? tr("The terrain states its own datum, so the site elevation is not needed (and may not be given as well)")
                                   : tr("The ground's height above mean sea level at take-off, metres: absolute altitudes (export frame 0) need it "
                                        "on a terrain that does not state its datum. Lowest value: not stated"));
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
    const nlohmann::json params = nlohmann::json::parse(m.optimizer.paramsJson, nullptr, false);
    for (QDoubleSpinBox* box : gepsoFields_) {
        const std::string key = box->objectName().toStdString();
        if (params.is_object() && params.contains(key) && params[key].is_number()) box->setValue(params[key].get<double>());
    }
    refreshing_ = false;
}

void SettingsPanel::commit() {
    if (refreshing_) return;
    Mission m = doc_->mission();
    m.altitudeBandM = {altMin_->value(), altMax_->value()};
    m.inspectionBandM = {inspMin_->value(), inspMax_->value()};
    m.maxHeightM = maxHeight_->value();
    m.weights.range = pRange_->value();
    m.weights.safe = pSafe_->value();
    m.weights.alt = pAlt_->value();
    m.weights.mission = pMission_->value();
    m.waypoints = waypoints_->value();
    m.optimizer.particles = particles_->value();
    m.optimizer.iterations = iterations_->value();
    m.seed = std::uint64_t(seed_->value());
    m.optimizer.algorithm = algorithm_->currentText().toStdString();
    if (siteElevation_->isEnabled()) {
        if (siteElevation_->value() <= kSiteElevationUnset) m.siteElevationAmslM.reset();
        else m.siteElevationAmslM = siteElevation_->value();
    }
    // Only values that differ from Table 1 are written, so a mission keeps the defaults it did not change.
    nlohmann::json params = nlohmann::json::parse(m.optimizer.paramsJson, nullptr, false);
    if (!params.is_object()) params = nlohmann::json::object();
    const GepsoParams table1;
    const std::map<std::string, double> defaults = {
        {"psi", table1.psi}, {"w1", table1.w1}, {"w2", table1.w2}, {"w3", table1.w3}, {"w4", table1.w4}, {"w5", table1.w5},
        {"alpha1", table1.alpha1}, {"alpha2", table1.alpha2}, {"alpha3", table1.alpha3}, {"phi1", table1.phi1}, {"phi2", table1.phi2},
        {"phi3", table1.phi3}, {"phi4", table1.phi4}, {"r1", table1.r1}, {"r2", table1.r2}, {"r3", table1.r3}, {"r4", table1.r4}};
    if (m.optimizer.algorithm.rfind("gepso", 0) == 0)
        for (QDoubleSpinBox* box : gepsoFields_) {
            const std::string key = box->objectName().toStdString();
            if (std::abs(box->value() - defaults.at(key)) > 1e-9) params[key] = box->value();
            else params.erase(key);
        }
    m.optimizer.paramsJson = params.dump();
    if (missionToJsonText(m) != missionToJsonText(doc_->mission())) doc_->apply(m, tr("Change settings"));
}

} // namespace fp
