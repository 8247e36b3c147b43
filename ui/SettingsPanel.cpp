#include "SettingsPanel.h"

#include "MissionDocument.h"

#include "mission/MissionJson.h"
#include "optim/Gepso.h"
#include "optim/Optimizer.h"

#include <nlohmann/json.hpp>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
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
    altMin_ = number(-100, 500, 0.1, tr("z_min of Eq. 11: lowest height above terrain, metres"));
    altMax_ = number(-100, 500, 0.1, tr("z_max of Eq. 11: highest height above terrain, metres"));
    inspMin_ = number(-10, 100, 0.1, tr("d_min of Eq. 12: closest a drone should be to an inspection target's surface"));
    inspMax_ = number(-10, 100, 0.1, tr("d_max of Eq. 12: farthest a drone should be from the nearest inspection target"));
    maxHeight_ = number(1, 1000, 1, tr("H_max: the workspace box's height above the terrain datum"));
    pRange_ = number(0, 1e6, 0.1, tr("p_range of Eq. 7: weight of the path length (1: cost in metres)"));
    pSafe_ = number(0, 1e6, 1, tr("p_safe of Eq. 10: weight of flying into obstacles' safety cylinders"));
    pAlt_ = number(0, 1e6, 1, tr("p_alt of Eq. 11: weight of leaving the altitude band"));
    pMission_ = number(0, 1e6, 0.1, tr("p_mission of Eq. 14: weight of leaving the inspection band"));
    waypoints_ = integer(1, 200, tr("n: free waypoints of the centroid's path between take-off and landing"));
    particles_ = integer(2, 100000, tr("Swarm (population) size"));
    iterations_ = integer(1, 1000000, tr("Iterations of the optimiser"));
    seed_ = integer(0, 2147483647, tr("Random seed: the same seed gives the same plan"));
    algorithm_ = new QComboBox;
    for (const auto& n : optimizerNames()) algorithm_->addItem(QString::fromStdString(n));
    algorithm_->setToolTip(tr("gepso: the paper's method with the readings of docs/planner.md; cmaes is the strongest here (docs/results.md)"));
    terrain_ = new QLabel;
    terrain_->setWordWrap(true);
    altMin_->setObjectName("altitudeBandMin");
    altMax_->setObjectName("altitudeBandMax");
    form->addRow(tr("Altitude band min m"), altMin_);
    form->addRow(tr("Altitude band max m"), altMax_);
    form->addRow(tr("Inspection band min m"), inspMin_);
    form->addRow(tr("Inspection band max m"), inspMax_);
    form->addRow(tr("Box height m"), maxHeight_);
    form->addRow(tr("Terrain"), terrain_);
    form->addRow(tr("p_range"), pRange_);
    form->addRow(tr("p_safe"), pSafe_);
    form->addRow(tr("p_alt"), pAlt_);
    form->addRow(tr("p_mission"), pMission_);
    form->addRow(tr("Algorithm"), algorithm_);
    form->addRow(tr("Particles"), particles_);
    form->addRow(tr("Iterations"), iterations_);
    form->addRow(tr("Waypoints"), waypoints_);
    form->addRow(tr("Seed"), seed_);
    auto* terrainButtons = new QHBoxLayout;
    auto* flat = new QPushButton(tr("Flat..."));
    auto* dem = new QPushButton(tr("DEM file..."));
    flat->setToolTip(tr("Flat ground at one elevation"));
    dem->setToolTip(tr("A DEM raster (GeoTIFF in any CRS, SRTM .hgt, zipped): heights under the workspace"));
    terrainButtons->addWidget(flat);
    terrainButtons->addWidget(dem);
    form->addRow(tr("Terrain source"), terrainButtons);
    connect(flat, &QPushButton::clicked, this, [this] {
        bool ok = false;
        const double h = QInputDialog::getDouble(this, tr("Flat terrain"), tr("Ground elevation (m):"), 0.0, -500, 9000, 2, &ok);
        if (!ok) return;
        Mission m = doc_->mission();
        m.terrain.kind = TerrainSpec::Kind::Flat;
        m.terrain.flatElevationM = h;
        doc_->apply(m, tr("Flat terrain"));
    });
    // The window checks the file is a DEM before the mission takes it (Mission > Set DEM does the same).
    connect(dem, &QPushButton::clicked, this, &SettingsPanel::demRequested);
    // GEPSO's parameters, Table 1's symbols, each explained where it is set.
    auto* gepso = new QGroupBox(tr("GEPSO parameters (Table 1)"));
    auto* grid = new QFormLayout(gepso);
    struct Symbol { const char* key; double def; const char* tip; };
    const Symbol symbols[] = {
        {"psi", 0.9, "psi: constriction of Eq. 17 (used with constriction = table)"},
        {"w1", 0.5, "omega_1: inertia weight on the particle's own velocity (Eq. 19 adapts it)"},
        {"w2", 0.5, "omega_2: weight of the pull to the particle's own best"},
        {"w3", 0.8, "omega_3: weight of the pull to the swarm's best"},
        {"w4", 0.8, "omega_4: weight of the pull to a random particle's best"},
        {"w5", 0.9, "omega_5: weight of the random velocity term"},
        {"alpha1", 4.5, "alpha_1: regulating constant of the swarm-best term"},
        {"alpha2", 2.0, "alpha_2: regulating constant of the random-best term"},
        {"alpha3", 2.0, "alpha_3: regulating constant of the random-velocity term"},
        {"phi1", 2.0, "phi_1: acceleration towards the particle's own best"},
        {"phi2", 3.0, "phi_2: acceleration towards the swarm's best"},
        {"phi3", 2.0, "phi_3: acceleration towards a random particle's best"},
        {"phi4", 2.0, "phi_4: acceleration of the random velocity"},
        {"r1", 2.0, "r_1 max: random factor bound (with random_factors = up_to_rmax)"},
        {"r2", 2.0, "r_2 max"},
        {"r3", 1.5, "r_3 max"},
        {"r4", 1.5, "r_4 max"}};
    for (const Symbol& sym : symbols) {
        auto* box = number(0, 100, 0.1, tr(sym.tip));
        box->setValue(sym.def);
        box->setObjectName(sym.key);
        grid->addRow(sym.key, box);
        gepsoFields_.push_back(box);
        connect(box, &QDoubleSpinBox::editingFinished, this, &SettingsPanel::commit);
    }
    form->addRow(gepso);
    for (QDoubleSpinBox* s : {altMin_, altMax_, inspMin_, inspMax_, maxHeight_, pRange_, pSafe_, pAlt_, pMission_})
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
    terrain_->setText(t + " (" + QString::fromStdString(m.terrain.verticalDatum) + ")");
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
