#pragma once

#include <QWidget>

#include <memory>

class QChartView;
class QTabWidget;

namespace fp {

struct PlanResult;

// The paper's H. 6 and H. 7: the paths projected on the ground plane (east, north) among the obstacles' footprints,
// and each drone's height along its path (by distance flown) against the ground under it and the altitude band.
class ProfileView : public QWidget {
    Q_OBJECT
public:
    explicit ProfileView(QWidget* parent = nullptr);
    void setPlan(std::shared_ptr<const PlanResult> plan);
    int seriesCount() const;        // of the height profiles
    int groundSeriesCount() const;  // of the ground-plane projection (box, drones, centroid)
    int footprintCount() const;     // obstacle footprints drawn on it
    void showGroundPlane();         // raises the H. 6 tab
    // The row selected in the Drones panel: a marker on that drone's height profile at its path point
    // (-1: none), a series named "selected". highlightedPoint: where it is drawn (distance along the path, height),
    // NaN when none.
    void setHighlight(int drone, int pathPoint);
    QPointF highlightedPoint() const;
    // Metres per pixel of the ground plane's plot along x and y (equal when footprints are drawn round).
    std::pair<double, double> groundMetresPerPixel() const;

protected:
    void showEvent(QShowEvent* e) override;

private:
    void draw();
    void ensureDrawn() const;
    void drawGroundPlane(const PlanResult& plan);
    // The ground plane at one scale on both axes, as a map (footprints stay circles), for the plot area's shape.
    void fitGroundScale();
    QChartView* view_;
    QChartView* ground_;
    QTabWidget* tabs_;
    class FootprintsItem* footprints_;
    std::shared_ptr<const PlanResult> plan_;
    bool drawn_ = true;
    int highlightDrone_ = -1, highlightPoint_ = -1;
    double groundMinX_ = 0, groundMinY_ = 0, groundMaxX_ = 0, groundMaxY_ = 0;
    double groundAspect_ = 0;  // the plot area's width / height the ranges were fitted to
};

} // namespace fp
