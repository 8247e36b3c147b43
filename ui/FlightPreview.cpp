#include "FlightPreview.h"

#include "DroneColours.h"
#include "MapView.h"
#include "ThreeDView.h"

#include <QBrush>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QGraphicsEllipseItem>
#include <QGraphicsScene>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPen>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DExtras/QSphereMesh>

#include <algorithm>

namespace fp {

namespace {
constexpr double kSliderStepS = 0.05;   // the slider's resolution, the flight check's sampling
constexpr double kPlotStepS = 0.1;      // the plot's
constexpr int kTimerMs = int(FlightPreview::kTickS * 1000);  // real time while playing
// The 3D view's axes (ui/SceneBuilder.cpp): x east, y up, z south.
QVector3D to3d(const Eigen::Vector3d& p) { return QVector3D(float(p.x()), float(p.z()), float(-p.y())); }
} // namespace

FlightPreview::FlightPreview(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    auto* row = new QHBoxLayout;
    play_ = new QToolButton;
    play_->setText(tr("Play"));
    play_->setCheckable(true);
    play_->setToolTip(tr("Fly the plan in real time (the flight model's flight of the schedule)"));
    slider_ = new QSlider(Qt::Horizontal);
    slider_->setRange(0, 0);
    slider_->setToolTip(tr("The moment of the flight shown: drag to move the drones on the map and in 3D along the schedule"));
    speed_ = new QComboBox;
    speed_->addItem(tr("1x"), 1.0);
    speed_->addItem(tr("4x"), 4.0);
    speed_->addItem(tr("16x"), 16.0);
    speed_->setToolTip(tr("How fast the flight plays: real time, four or sixteen times faster"));
    worst_ = new QPushButton(tr("Worst moment"));
    worst_->setToolTip(tr("Go to the moment the flown tracks come nearest a limit: two drones closest to what they must keep apart, "
                          "the formation's largest error, or a drone closest to an obstacle's safety cylinder"));
    label_ = new QLabel(tr("No plan"));
    label_->setMinimumWidth(320);
    row->addWidget(play_);
    row->addWidget(slider_, 1);
    row->addWidget(speed_);
    row->addWidget(worst_);
    layout->addLayout(row);
    layout->addWidget(label_);
    chart_ = new QChart;
    chart_->legend()->setAlignment(Qt::AlignRight);
    error_ = new QLineSeries;
    error_->setName(tr("formation error m"));
    separation_ = new QLineSeries;
    separation_->setName(tr("least separation m"));
    cursor_ = new QLineSeries;
    cursor_->setName(tr("now"));
    auto* x = new QValueAxis;
    x->setTitleText(tr("time s"));
    auto* yError = new QValueAxis;
    auto* ySeparation = new QValueAxis;
    chart_->addSeries(error_);
    chart_->addSeries(separation_);
    chart_->addSeries(cursor_);
    chart_->addAxis(x, Qt::AlignBottom);
    chart_->addAxis(yError, Qt::AlignLeft);
    chart_->addAxis(ySeparation, Qt::AlignRight);
    for (QLineSeries* s : {error_, separation_, cursor_}) s->attachAxis(x);
    error_->attachAxis(yError);
    separation_->attachAxis(ySeparation);
    cursor_->attachAxis(ySeparation);
    auto* view = new QChartView(chart_);
    view->setMinimumHeight(160);
    layout->addWidget(view, 1);
    timer_ = new QTimer(this);
    timer_->setInterval(kTimerMs);
    connect(timer_, &QTimer::timeout, this, &FlightPreview::playOneTick);
    connect(play_, &QToolButton::toggled, this, [this](bool on) { setPlaying(on); });
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        if (std::abs(v * kSliderStepS - timeS_) > 0.5 * kSliderStepS) setTimeS(v * kSliderStepS);
    });
    connect(worst_, &QPushButton::clicked, this, &FlightPreview::goToWorstMoment);
    setPlan(nullptr);
}

FlightPreview::~FlightPreview() { clearMarkers(); }

void FlightPreview::attach(MapView* map, ThreeDView* view3d) {
    clearMarkers();
    map_ = map;
    view3d_ = view3d;
    drawMarkers();
}

void FlightPreview::setPlan(std::shared_ptr<const PlanResult> plan) {
    setPlaying(false);
    clearMarkers();
    plan_ = std::move(plan);
    const bool have = plan_ && plan_->workspace && !plan_->schedule.flights.empty();
    durationS_ = have ? plan_->flight.missionTimeS : 0.0;
    error_->clear();
    separation_->clear();
    worstS_ = 0.0;
    clockStartS_ = have ? plan_->flight.firstSwitchOnS : 0.0;
    if (have) {
        // Measured as the flight check measures it; the worst moment is the one nearest a limit.
        MeasureOptions mo;
        mo.separationMarginM = plan_->workspace->flight.separationMarginM;
        mo.keepSeries = true;
        mo.seriesStepS = kPlotStepS;
        const FlightMetrics m = measureFlight(*plan_->workspace, plan_->schedule.flights, mo);
        QList<QPointF> e, s;
        for (const auto& row : m.series) {
            e << QPointF(row.timeS - clockStartS_, row.formationErrorM);
            s << QPointF(row.timeS - clockStartS_, row.leastSeparationM);
        }
        error_->replace(e);
        separation_->replace(s);
        const FlightMetrics& f = plan_->flight;
        const double separationUse = f.separationRequiredM / std::max(1e-9, f.minSeparationM);
        const double errorUse = f.maxFormationErrorM / kFlightFormationToleranceM;
        const double clearanceUse = f.hasObstacles ? 1.0 - f.leastClearanceM : 0.0;  // 1 at the cylinder's surface
        worstS_ = (separationUse >= errorUse && separationUse >= clearanceUse ? f.minSeparationAtS
                   : errorUse >= clearanceUse                                ? f.maxFormationErrorAtS
                                                                            : f.leastClearanceAtS) - clockStartS_;
        if (s.isEmpty()) s << QPointF(0, 1.0);
        auto axes = chart_->axes();
        for (QAbstractAxis* a : axes) {
            auto* v = qobject_cast<QValueAxis*>(a);
            if (!v) continue;
            if (a->orientation() == Qt::Horizontal) v->setRange(0, durationS_);
            else if (a == error_->attachedAxes().value(1)) v->setRange(0, std::max(0.35, 1.1 * m.maxFormationErrorM));
            else v->setRange(0, 1.1 * std::max(1.0, std::max_element(s.begin(), s.end(), [](const QPointF& a, const QPointF& b) { return a.y() < b.y(); })->y()));
        }
    }
    slider_->setRange(0, int(std::ceil(durationS_ / kSliderStepS)));
    slider_->setEnabled(have);
    play_->setEnabled(have);
    worst_->setEnabled(have);
    drawMarkers();
    timeS_ = -1;
    setTimeS(0.0);
}

std::vector<QPointF> FlightPreview::mapMarkerPositions() const {
    std::vector<QPointF> p;
    for (auto* m : mapMarkers_) p.push_back(m->pos());
    return p;
}

int FlightPreview::plottedPoints() const { return int(error_->count()); }

std::vector<Eigen::Vector3d> FlightPreview::positionsAt(double t) const {
    std::vector<Eigen::Vector3d> p;
    if (!plan_) return p;
    for (const auto& f : plan_->schedule.flights) p.push_back(f.positionAt(clockStartS_ + t));
    return p;
}

void FlightPreview::setTimeS(double t) {
    t = std::clamp(t, 0.0, durationS_);
    if (t == timeS_) return;
    timeS_ = t;
    {
        const QSignalBlocker block(slider_);
        slider_->setValue(int(std::lround(t / kSliderStepS)));
    }
    const double top = cursor_->attachedAxes().size() > 1 ? qobject_cast<QValueAxis*>(cursor_->attachedAxes().value(1))->max() : 1.0;
    cursor_->replace(QList<QPointF>{{t, 0.0}, {t, top}});
    const auto at = positionsAt(t);
    if (plan_ && plan_->workspace) {
        const Workspace& ws = *plan_->workspace;
        for (size_t i = 0; i < mapMarkers_.size() && i < at.size(); ++i)
            mapMarkers_[i]->setPos(map_->sceneFromGeo(ws.frame.toGeo(at[i].head<2>())));
        for (size_t i = 0; i < transforms3d_.size() && i < at.size(); ++i) transforms3d_[i]->setTranslation(to3d(at[i]));
    }
    label_->setText(readout());
    emit timeChanged(t);
}

QString FlightPreview::readout() const {
    if (!plan_ || durationS_ <= 0) return tr("No plan");
    const auto at = positionsAt(timeS_);
    double least = 1e9, error = 0.0;
    const auto& drones = plan_->workspace->drones;
    for (size_t a = 0; a < at.size(); ++a)
        for (size_t b = a + 1; b < at.size(); ++b) {
            least = std::min(least, (at[a] - at[b]).norm());
            if (a < drones.size() && b < drones.size())
                error = std::max(error, std::abs((at[a] - at[b]).head<2>().norm() - (drones[a].offsetM - drones[b].offsetM).head<2>().norm()));
        }
    return tr("%1 s of %2 s: formation error %3 m, least separation %4 m (worst moment %5 s)")
        .arg(timeS_, 0, 'f', 2).arg(durationS_, 0, 'f', 1).arg(error, 0, 'f', 3).arg(least, 0, 'f', 2).arg(worstS_, 0, 'f', 1);
}

void FlightPreview::setPlaying(bool on) {
    if (on && timeS_ >= durationS_) setTimeS(0.0);
    if (on) timer_->start();
    else timer_->stop();
    const QSignalBlocker block(play_);
    play_->setChecked(on);
    play_->setText(on ? tr("Pause") : tr("Play"));
}

bool FlightPreview::playing() const { return timer_->isActive(); }

double FlightPreview::playbackRate() const { return speed_->currentData().toDouble(); }

void FlightPreview::playOneTick() {
    if (timeS_ >= durationS_) {
        setPlaying(false);
        return;
    }
    setTimeS(std::min(durationS_, timeS_ + playbackRate() * kTickS));
}

void FlightPreview::drawMarkers() {
    if (!plan_ || !plan_->workspace || plan_->schedule.flights.empty()) return;
    const size_t n = plan_->schedule.flights.size();
    if (map_ && map_->scene()) {
        for (size_t i = 0; i < n; ++i) {
            // A disc of the drone's colour, the same size at every zoom.
            auto* m = map_->scene()->addEllipse(-6, -6, 12, 12, QPen(Qt::black, 1.5), QBrush(droneColour(i)));
            m->setFlag(QGraphicsItem::ItemIgnoresTransformations);
            m->setZValue(50);
            m->setToolTip(QString::fromStdString(plan_->workspace->drones[i].name));
            mapMarkers_.push_back(m);
        }
    }
    if (view3d_ && view3d_->sceneRoot()) {
        markers3d_ = new Qt3DCore::QEntity(view3d_->sceneRoot());
        for (size_t i = 0; i < n; ++i) {
            auto* e = new Qt3DCore::QEntity(markers3d_);
            auto* mesh = new Qt3DExtras::QSphereMesh(e);
            mesh->setRadius(float(plan_->workspace->drones[i].safeRadiusM));
            auto* material = new Qt3DExtras::QPhongMaterial(e);
            material->setDiffuse(droneColour(i));
            auto* transform = new Qt3DCore::QTransform(e);
            e->addComponent(mesh);
            e->addComponent(material);
            e->addComponent(transform);
            transforms3d_.push_back(transform);
        }
    }
}

void FlightPreview::clearMarkers() {
    for (auto* m : mapMarkers_) delete m;
    mapMarkers_.clear();
    delete markers3d_.data();
    transforms3d_.clear();
}

} // namespace fp
