#include "ProfileView.h"

#include "DroneColours.h"

#include "plan/Planner.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QLegend>
#include <QLegendMarker>
#include <QTabWidget>
#include <QValueAxis>

#include <cmath>
#include <QVBoxLayout>

namespace fp {

ProfileView::ProfileView(QWidget* parent) : QWidget(parent) {
    view_ = new QChartView(new QChart);
    view_->setRenderHint(QPainter::Antialiasing);
    view_->chart()->setTitle(tr("Height profiles"));
    ground_ = new QChartView(new QChart);
    ground_->setRenderHint(QPainter::Antialiasing);
    ground_->chart()->setTitle(tr("Ground plane"));
    auto* tabs = new QTabWidget;
    tabs->addTab(view_, tr("Heights (H. 7)"));
    tabs->addTab(ground_, tr("Ground plane (H. 6)"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(tabs);
}

int ProfileView::groundSeriesCount() const { return int(ground_->chart()->series().size()); }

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
    // Obstacles as their footprint circles, one series for all (NaN-free: each circle closes on itself).
    for (size_t k = 0; k < ws.obstacles.size(); ++k) {
        const Obstacle& o = ws.obstacles[k];
        auto* c = new QLineSeries;
        c->setPen(QPen(o.inspect ? QColor(40, 150, 60) : QColor(130, 130, 140), 1));
        for (int a = 0; a <= 24; ++a)
            c->append(o.centerM.x() + o.radiusM * std::cos(a * M_PI / 12), o.centerM.y() + o.radiusM * std::sin(a * M_PI / 12));
        attach(c);
    }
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
    // The same scale on both axes, as a map.
    const double w = ws.boxMaxM.x() - ws.boxMinM.x(), h = ws.boxMaxM.y() - ws.boxMinM.y();
    x->setRange(ws.boxMinM.x(), ws.boxMinM.x() + std::max(w, h * 1.6));
    y->setRange(ws.boxMinM.y(), ws.boxMinM.y() + std::max(h, w / 1.6));
    for (QLegendMarker* m : chart->legend()->markers())
        if (m->series()->name().isEmpty()) m->setVisible(false);
}

int ProfileView::seriesCount() const { return int(view_->chart()->series().size()); }

void ProfileView::setPlan(std::shared_ptr<const PlanResult> plan) {
    QChart* chart = view_->chart();
    for (QChart* c : {chart, ground_->chart()}) {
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
    y->setTitleText(tr("height (m, terrain datum)"));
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
        double along = 0;
        for (size_t j = 0; j + 1 < p.size(); ++j) {
            const double len = (p[j + 1] - p[j]).head<2>().norm();
            const int steps = std::max(1, int(len / 0.5));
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
    auto* band = new QAreaSeries(bandHi, bandLo);
    band->setName(tr("altitude band"));
    band->setColor(QColor(80, 200, 120, 60));
    band->setBorderColor(QColor(80, 200, 120, 120));
    attach(band);
    ground->setPen(QPen(QColor(120, 90, 60), 2));
    attach(ground);
    x->setRange(0, xMax);
    y->setRange(yMin - 0.5, yMax + 0.5);
}

} // namespace fp
