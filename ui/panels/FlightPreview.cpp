#include "panels/FlightPreview.h"

#include "style/DroneColours.h"
#include "map/MapView.h"
#include "view3d/ThreeDView.h"

#include <QBrush>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QGraphicsEllipseItem>
#include <QGraphicsPolygonItem>
#include <QGraphicsSimpleTextItem>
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
// The 3D view's axes (ui/view3d/SceneBuilder.cpp): x east, y up, z south.
QVector3D to3d(const Eigen::Vector3d& p) { return QVector3D(float(p.x()), float(p.z()), float(-p.y())); }

// The flights' indices of a pair named as the metrics name it ("UAV1-UAV2"), matched whole rather than split at
// the dash (a drone's name may hold one).
bool pairIndices(const std::vector<FlownTrack>& flights, const std::string& pair, size_t& a, size_t& b) {
    for (a = 0; a < flights.size(); ++a)
        for (b = a + 1; b < flights.size(); ++b)
            if (flights[a].name + "-" + flights[b].name == pair) return true;
    return false;
}
} // namespace

WorstMoment worstMoment(const FlightMetrics& f, const std::vector<FlownTrack>& flights) {
    WorstMoment w;
    auto consider = [&](const WorstMoment& c) {
        if (w.kind == WorstMoment::Kind::None || c.headroomM < w.headroomM) w = c;
    };
    size_t a = 0, b = 0;
    if (pairIndices(flights, f.separationPair, a, b)) {
        WorstMoment c;
        c.kind = WorstMoment::Kind::Separation;
        c.clockS = f.minSeparationAtS;
        c.valueM = f.minSeparationM;
        c.limitM = f.separationRequiredM;
        c.headroomM = c.valueM - c.limitM;  // the distance beyond what they must keep
        c.drones = {a, b};
        c.whereM = 0.5 * (flights[a].positionAt(c.clockS) + flights[b].positionAt(c.clockS)).head<2>();
        consider(c);
    }
    if (pairIndices(flights, f.formationErrorPair, a, b)) {
        WorstMoment c;
        c.kind = WorstMoment::Kind::Formation;
        c.clockS = f.maxFormationErrorAtS;
        c.valueM = f.maxFormationErrorM;
        c.limitM = kFlightFormationToleranceM;
        c.headroomM = c.limitM - c.valueM;  // the tolerance left
        c.drones = {a, b};
        c.whereM = 0.5 * (flights[a].positionAt(c.clockS) + flights[b].positionAt(c.clockS)).head<2>();
        consider(c);
    }
    if (f.hasObstacles && f.clearanceObstacle >= 0) {
        WorstMoment c;
        c.kind = WorstMoment::Kind::Clearance;
        c.clockS = f.leastClearanceAtS;
        c.valueM = f.leastClearanceM;
        c.limitM = 0.0;
        c.headroomM = c.valueM;  // the cylinder's surface is the limit
        for (size_t i = 0; i < flights.size(); ++i)
            if (flights[i].name == f.clearanceDrone) c.drones = {i};
        c.obstacle = f.clearanceObstacle;
        c.whereM = f.clearanceWhereM;
        consider(c);
    }
    return w;
}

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
    label_->setWordWrap(true);  // the bottom dock is narrow at 1280x800: the figures wrap rather than being cut
    row->addWidget(play_);
    row->addWidget(slider_, 1);
    row->addWidget(speed_);
    row->addWidget(worst_);
    layout->addLayout(row);
    layout->addWidget(label_);
    chart_ = new QChart;
    // The legend under the plot, its three names in a row: at the right, in the bottom dock's width at 1280 x 800,
    // Qt Charts cut them to "formation e..." and "least sep...".
    chart_->legend()->setAlignment(Qt::AlignBottom);
    chart_->setMargins(QMargins(4, 4, 4, 4));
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
    worstDetail_ = WorstMoment{};
    const bool have = plan_ && plan_->workspace && !plan_->schedule.flights.empty();
    durationS_ = have ? plan_->schedule.metrics.missionTimeS : 0.0;
    error_->clear();
    separation_->clear();
    worstS_ = 0.0;
    clockStartS_ = have ? plan_->schedule.metrics.firstSwitchOnS : 0.0;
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
        worstDetail_ = fp::worstMoment(plan_->schedule.metrics, plan_->schedule.flights);
        if (worstDetail_.kind != WorstMoment::Kind::None) worstS_ = worstDetail_.clockS - clockStartS_;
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
    worstText_ = have ? describeWorst() : QString();
    worst_->setToolTip(tr("Go to the moment the flown tracks come nearest a limit: two drones closest to what they must keep apart, "
                          "the formation's largest error, or a drone closest to an obstacle's safety cylinder (marked on the map)") +
                       (worstText_.isEmpty() ? QString() : "\n" + worstText_));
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

QString FlightPreview::describeWorst() const {
    const WorstMoment& w = worstDetail_;
    if (!plan_ || w.kind == WorstMoment::Kind::None) return {};
    const auto& flights = plan_->schedule.flights;
    auto name = [&](size_t i) { return i < flights.size() ? QString::fromStdString(flights[i].name) : QString("?"); };
    // The preview's time (from the first switch-on, as the slider) and the schedule's (from the start time the
    // drones wait for), so the moment can be found both here and in the files' own terms.
    const QString when = tr("%1 s (%2 s after the start)").arg(w.clockS - clockStartS_, 0, 'f', 1).arg(w.clockS - plan_->schedule.startS, 0, 'f', 1);
    const bool broken = w.headroomM < 0;
    switch (w.kind) {
    case WorstMoment::Kind::Separation:
        return tr("Worst moment, at %1: %2 and %3 pass %4 m apart, centre to centre; they must keep %5 m (their safe radii and the margin)%6.")
            .arg(when, name(w.drones[0]), name(w.drones[1]))
            .arg(w.valueM, 0, 'f', 2)
            .arg(w.limitM, 0, 'f', 2)
            .arg(broken ? tr(": TOO CLOSE by %1 m").arg(-w.headroomM, 0, 'f', 2) : tr(", %1 m to spare").arg(w.headroomM, 0, 'f', 2));
    case WorstMoment::Kind::Formation:
        return tr("Worst moment, at %1: the formation is out by %2 m between %3 and %4 (tolerance %5 m)%6.")
            .arg(when)
            .arg(w.valueM, 0, 'f', 2)
            .arg(name(w.drones[0]), name(w.drones[1]))
            .arg(w.limitM, 0, 'f', 2)
            .arg(broken ? tr(": BROKEN by %1 m").arg(-w.headroomM, 0, 'f', 2) : tr(", %1 m to spare").arg(w.headroomM, 0, 'f', 2));
    case WorstMoment::Kind::Clearance: {
        // Named as every message names it (the flight's metrics carry the workspace's name for it).
        const QString obstacle = QString::fromStdString(obstacleName(*plan_->workspace, size_t(std::max(0, w.obstacle))));
        const QString drone = w.drones.empty() ? QString::fromStdString(plan_->schedule.metrics.clearanceDrone) : name(w.drones[0]);
        return broken ? tr("Worst moment, at %1: %2 flies %3 m INSIDE %4's safety cylinder.").arg(when, drone).arg(-w.valueM, 0, 'f', 2).arg(obstacle)
                      : tr("Worst moment, at %1: %2 passes %3 m from %4's safety cylinder (the least clearance of the flight).")
                            .arg(when, drone)
                            .arg(w.valueM, 0, 'f', 2)
                            .arg(obstacle);
    }
    case WorstMoment::Kind::None: break;
    }
    return {};
}

void FlightPreview::drawMarkers() {
    if (!plan_ || !plan_->workspace || plan_->schedule.flights.empty()) return;
    const size_t n = plan_->schedule.flights.size();
    if (map_ && map_->scene() && worstDetail_.kind != WorstMoment::Kind::None) {
        // A hollow diamond the same size at every zoom, framing the drone's disc that sits in it at that moment
        // (over the discs, so hovering it says what it is, without hiding them), with a "!" badge at its corner:
        // red where the limit is broken, amber where it holds; a dark outline keeps it seen on any imagery.
        const bool broken = worstDetail_.headroomM < 0;
        const QColor colour = broken ? QColor("#e02020") : QColor("#ffb000");
        const QPolygonF diamond({{0, -14}, {14, 0}, {0, 14}, {-14, 0}});
        auto* m = map_->scene()->addPolygon(diamond, QPen(QColor("#202020"), 5), Qt::NoBrush);
        m->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        m->setZValue(51);
        m->setPos(map_->sceneFromGeo(plan_->workspace->frame.toGeo(worstDetail_.whereM)));
        m->setToolTip(worstText_);
        auto* ring = new QGraphicsPolygonItem(diamond, m);
        ring->setPen(QPen(colour, 3));
        ring->setToolTip(worstText_);
        auto* badge = new QGraphicsEllipseItem(7, -19, 12, 12, m);
        badge->setPen(QPen(QColor("#202020"), 1));
        badge->setBrush(colour);
        badge->setToolTip(worstText_);
        auto* mark = new QGraphicsSimpleTextItem("!", badge);
        QFont f = mark->font();
        f.setBold(true);
        f.setPixelSize(10);
        mark->setFont(f);
        mark->setPos(13 - mark->boundingRect().width() / 2, -13 - mark->boundingRect().height() / 2);
        mark->setToolTip(worstText_);
        worstMarker_ = m;
    }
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
    delete worstMarker_;
    worstMarker_ = nullptr;
    delete markers3d_.data();
    transforms3d_.clear();
}

} // namespace fp
