#include "charts/ProfileView.h"

#include "style/DroneColours.h"

#include "mission/Workspace.h"
#include "plan/Planner.h"

#include <QAreaSeries>
#include <QChart>
#include <QGraphicsItem>
#include <QChartView>
#include <QLineSeries>
#include <QScatterSeries>
#include <QLegend>
#include <QLegendMarker>
#include <QTabWidget>
#include <QValueAxis>

#include <cmath>
#include <QVBoxLayout>

namespace fp {

// The obstacles' footprints over a chart's plot area, mapped through one of its series (so through its axes), all
// painted in one pass.
class FootprintsItem : public QGraphicsItem {
public:
    explicit FootprintsItem(QChart* chart) : QGraphicsItem(chart), chart_(chart) { setZValue(chart->zValue() + 1); }
    void setObstacles(const std::vector<Obstacle>& obstacles, QLineSeries* mapping) {
        prepareGeometryChange();
        obstacles_ = obstacles;
        mapping_ = mapping;
        update();
    }
    void clear() { setObstacles({}, nullptr); }
    // The plot area or the axes moved: map again.
    void refresh() {
        prepareGeometryChange();
        update();
    }
    int count() const { return int(obstacles_.size()); }
    QRectF boundingRect() const override { return chart_->plotArea(); }
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override {
        if (!mapping_) return;
        p->setClipRect(chart_->plotArea());
        p->setRenderHint(QPainter::Antialiasing);
        for (const Obstacle& o : obstacles_) {
            const QPointF c = chart_->mapToPosition(QPointF(o.centerM.x(), o.centerM.y()), mapping_);
            const QPointF e = chart_->mapToPosition(QPointF(o.centerM.x() + o.radiusM, o.centerM.y()), mapping_);
            const double r = std::abs(e.x() - c.x());
            p->setPen(QPen(o.inspect ? QColor(40, 150, 60) : QColor(130, 130, 140), 1));
            p->setBrush(Qt::NoBrush);
            p->drawEllipse(c, r, r);
        }
    }

private:
    QChart* chart_;
    QLineSeries* mapping_ = nullptr;
    std::vector<Obstacle> obstacles_;
};

ProfileView::ProfileView(QWidget* parent) : QWidget(parent) {
    view_ = new QChartView(new QChart);
    view_->setRenderHint(QPainter::Antialiasing);
    ground_ = new QChartView(new QChart);
    ground_->setRenderHint(QPainter::Antialiasing);
    // No chart titles (the tabs name them) and the legends at the side: in a dock 200 px high Qt Charts
    // otherwise elides the axis labels to "...".
    for (QChartView* v : {view_, ground_}) {
        v->chart()->setMargins(QMargins(4, 4, 4, 4));
        v->chart()->legend()->setAlignment(Qt::AlignRight);
    }
    footprints_ = new FootprintsItem(ground_->chart());
    // The footprints follow the axes (a re-ranging or a new plot area moves them).
    connect(ground_->chart(), &QChart::plotAreaChanged, this, [this] { footprints_->refresh(); });
    // Queued: re-ranging from inside Qt Charts' own layout pass recursed without end (seen under Xvfb).
    connect(ground_->chart(), &QChart::plotAreaChanged, this, &ProfileView::fitGroundScale, Qt::QueuedConnection);
    tabs_ = new QTabWidget;
    tabs_->addTab(view_, tr("Heights (H. 7)"));
    tabs_->addTab(ground_, tr("Ground plane (H. 6)"));
    tabs_->setTabToolTip(0, tr("Each drone's height along its path against the ground under it and the altitude band (the paper's H. 7)"));
    tabs_->setTabToolTip(1, tr("The paths seen from above, at one scale on both axes, with the obstacles' footprints (the paper's H. 6)"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(tabs_);
}

void ProfileView::showGroundPlane() { tabs_->setCurrentWidget(ground_); }

std::pair<double, double> ProfileView::groundMetresPerPixel() const {
    ensureDrawn();
    QChart* chart = ground_->chart();
    const auto h = chart->axes(Qt::Horizontal), v = chart->axes(Qt::Vertical);
    const QRectF area = chart->plotArea();
    if (h.isEmpty() || v.isEmpty() || area.isEmpty()) return {0, 0};
    auto* x = qobject_cast<QValueAxis*>(h.front());
    auto* y = qobject_cast<QValueAxis*>(v.front());
    return {(x->max() - x->min()) / area.width(), (y->max() - y->min()) / area.height()};
}

int ProfileView::footprintCount() const {
    ensureDrawn();
    return footprints_->count();
}

int ProfileView::groundSeriesCount() const {
    ensureDrawn();
    return int(ground_->chart()->series().size());
}

void ProfileView::drawGroundPlane(const PlanResult& plan) {
    QChart* chart = ground_->chart();
    const Workspace& ws = *plan.workspace;
    auto* x = new QValueAxis;
    auto* y = new QValueAxis;
    x->setTitleText(tr("east (m)"));
    y->setTitleText(tr("north (m)"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    auto attach = [&](QAbstractSeries* s) {
        chart->addSeries(s);
        s->attachAxis(x);
        s->attachAxis(y);
    };
    // The workspace box, the limit of every path.
    auto* box = new QLineSeries;
    box->setName(tr("workspace"));
    box->setPen(QPen(QColor(200, 160, 0), 1, Qt::DashLine));
    for (const Eigen::Vector2d& c : {ws.boxMinM, Eigen::Vector2d(ws.boxMaxM.x(), ws.boxMinM.y()), ws.boxMaxM,
                                     Eigen::Vector2d(ws.boxMinM.x(), ws.boxMaxM.y()), ws.boxMinM})
        box->append(c.x(), c.y());
    attach(box);
    // Obstacles as their footprint circles: one item painting them all over the plot area, not a chart series
    // each (600 series took 170 ms to build on a farm).
    footprints_->setObstacles(ws.obstacles, box);
    for (size_t i = 0; i < plan.path.drones.size(); ++i) {
        auto* s = new QLineSeries;
        s->setName(QString::fromStdString(ws.drones[i].name));
        s->setPen(QPen(droneColourOnLight(i), 2));
        for (const auto& p : plan.path.drones[i]) s->append(p.x(), p.y());
        attach(s);
    }
    auto* centroid = new QLineSeries;
    centroid->setName(tr("centroid"));
    centroid->setPen(QPen(Qt::black, 1, Qt::DashLine));
    for (const auto& p : plan.path.centroid) centroid->append(p.x(), p.y());
    attach(centroid);
    groundMinX_ = ws.boxMinM.x();
    groundMinY_ = ws.boxMinM.y();
    groundMaxX_ = ws.boxMaxM.x();
    groundMaxY_ = ws.boxMaxM.y();
    groundAspect_ = 0;
    fitGroundScale();
}

void ProfileView::fitGroundScale() {
    QChart* chart = ground_->chart();
    const auto h = chart->axes(Qt::Horizontal), v = chart->axes(Qt::Vertical);
    if (h.isEmpty() || v.isEmpty() || groundMaxX_ <= groundMinX_) return;
    auto* x = qobject_cast<QValueAxis*>(h.front());
    auto* y = qobject_cast<QValueAxis*>(v.front());
    const QRectF area = chart->plotArea();
    const double wM = groundMaxX_ - groundMinX_, hM = groundMaxY_ - groundMinY_;
    // Before the first layout the plot area is empty: assume a wide dock until it is known.
    const double aspect = area.width() > 10 && area.height() > 10 ? area.width() / area.height() : 3.0;
    // Re-ranging changes the tick labels' width and so the plot area, which calls this again: refit only when
    // the shape changed by more than the labels can move it, or the ranges could chase each other forever.
    if (groundAspect_ > 0 && std::abs(aspect - groundAspect_) < 0.03 * groundAspect_) return;
    groundAspect_ = aspect;
    const double spanY = std::max(wM / aspect, hM), spanX = spanY * aspect;  // metres, the box fits both ways
    const double cx = 0.5 * (groundMinX_ + groundMaxX_), cy = 0.5 * (groundMinY_ + groundMaxY_);
    x->setRange(cx - spanX / 2, cx + spanX / 2);
    y->setRange(cy - spanY / 2, cy + spanY / 2);
    // Round ticks (1, 2 or 5 x 10^k metres, anchored at 0) at the same step on both axes, as a map grid.
    const double rough = std::max(spanX, spanY) / 8, decade = std::pow(10.0, std::floor(std::log10(rough)));
    const double step = rough / decade < 2 ? decade : rough / decade < 5 ? 2 * decade : 5 * decade;
    footprints_->refresh();
    for (QValueAxis* a : {x, y}) {
        a->setTickType(QValueAxis::TicksDynamic);
        a->setTickAnchor(0);
        a->setTickInterval(step);
        a->setLabelFormat("%.0f");
    }
}

int ProfileView::seriesCount() const {
    ensureDrawn();
    return int(view_->chart()->series().size());
}

void ProfileView::setPlan(std::shared_ptr<const PlanResult> plan) {
    plan_ = std::move(plan);
    drawn_ = false;
    // Drawn when seen: the charts' ~45 series take about 9 ms to rebuild, which a result should not add to the
    // GUI thread while the dock is behind another tab.
    if (isVisible()) draw();
}

void ProfileView::setHighlight(int drone, int pathPoint) {
    highlightDrone_ = drone;
    highlightPoint_ = pathPoint;
    drawn_ = false;
    if (isVisible()) draw();
}

QPointF ProfileView::highlightedPoint() const {
    ensureDrawn();
    for (QAbstractSeries* s : view_->chart()->series())
        if (s->name() == tr("selected"))
            if (auto* sc = qobject_cast<QScatterSeries*>(s); sc && sc->count() == 1) return sc->at(0);
    return {qQNaN(), qQNaN()};
}

void ProfileView::showEvent(QShowEvent* e) {
    QWidget::showEvent(e);
    if (!drawn_) draw();
}

void ProfileView::ensureDrawn() const {
    if (!drawn_) const_cast<ProfileView*>(this)->draw();
}

void ProfileView::draw() {
    drawn_ = true;
    const std::shared_ptr<const PlanResult> plan = plan_;
    QChart* chart = view_->chart();
    for (QChart* c : {chart, ground_->chart()}) {
        if (c == ground_->chart()) footprints_->clear();  // before its mapping series goes
        c->removeAllSeries();
        for (QAbstractAxis* a : c->axes()) c->removeAxis(a);
    }
    if (!plan || !plan->workspace || plan->path.drones.empty()) return;
    drawGroundPlane(*plan);
    const Workspace& ws = *plan->workspace;
    auto* x = new QValueAxis;
    x->setTitleText(tr("distance along the path (m)"));
    x->setLabelFormat("%d");
    auto* y = new QValueAxis;
    y->setTitleText(tr("height (m)"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    double yMin = 1e300, yMax = -1e300, xMax = 1;
    auto attach = [&](QAbstractSeries* s) {
        chart->addSeries(s);
        s->attachAxis(x);
        s->attachAxis(y);
    };
    // The ground and the band under the first drone (the others differ by the formation's width).
    auto* ground = new QLineSeries;
    ground->setName(tr("ground"));
    auto* bandLo = new QLineSeries;
    auto* bandHi = new QLineSeries;
    for (size_t i = 0; i < plan->path.drones.size(); ++i) {
        const auto& p = plan->path.drones[i];
        auto* s = new QLineSeries;
        s->setName(QString::fromStdString(ws.drones[i].name));
        s->setPen(QPen(droneColourOnLight(i), 2));
        double along = 0, total = 0;
        for (size_t j = 0; j + 1 < p.size(); ++j) total += (p[j + 1] - p[j]).head<2>().norm();
        // Every 0.5 m, or at most about 800 samples a path (a 1.4 km farm path at 0.5 m was 17,000 chart points).
        const double stepM = std::max(0.5, total / 800);
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            const double len = (p[j + 1] - p[j]).head<2>().norm();
            const int steps = std::max(1, int(len / stepM));
            for (int k = 0; k < steps; ++k) {
                const Eigen::Vector3d q = p[j] + (double(k) / steps) * (p[j + 1] - p[j]);
                const double d = along + len * k / steps;
                s->append(d, q.z());
                yMin = std::min(yMin, q.z());
                yMax = std::max(yMax, q.z());
                if (i == 0) {
                    const double g = ws.terrain->heightM(q.x(), q.y());
                    ground->append(d, g);
                    bandLo->append(d, g + ws.altitudeBandM.minM);
                    bandHi->append(d, g + ws.altitudeBandM.maxM);
                    yMin = std::min(yMin, g);
                }
            }
            along += len;
        }
        s->append(along, p.back().z());
        xMax = std::max(xMax, along);
        attach(s);
    }
    // The selected row's path point, at its distance along that drone's path.
    if (highlightDrone_ >= 0 && size_t(highlightDrone_) < plan->path.drones.size() && highlightPoint_ >= 0 &&
        size_t(highlightPoint_) < plan->path.drones[size_t(highlightDrone_)].size()) {
        const auto& p = plan->path.drones[size_t(highlightDrone_)];
        double along = 0;
        for (size_t j = 0; j < size_t(highlightPoint_); ++j) along += (p[j + 1] - p[j]).head<2>().norm();
        auto* mark = new QScatterSeries;
        mark->setName(tr("selected"));
        mark->setColor(QColor(255, 0, 255));
        mark->setMarkerSize(12);
        mark->append(along, p[size_t(highlightPoint_)].z());
        attach(mark);
    }
    auto* band = new QAreaSeries(bandHi, bandLo);
    band->setName(tr("altitude band"));
    band->setColor(QColor(80, 200, 120, 60));
    band->setBorderColor(QColor(80, 200, 120, 120));
    attach(band);
    ground->setPen(QPen(QColor(120, 90, 60), 2));
    attach(ground);
    x->setRange(0, xMax);
    y->setRange(yMin - 0.5, yMax + 0.5);
    x->applyNiceNumbers();
    y->applyNiceNumbers();
}

} // namespace fp
