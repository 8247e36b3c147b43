#pragma once

#include "plan/Planner.h"

#include <QPointF>
#include <QPointer>
#include <QWidget>
#include <memory>
#include <vector>

class QChart;
class QComboBox;
class QGraphicsEllipseItem;
class QLabel;
class QLineSeries;
class QSlider;
class QTimer;
class QToolButton;
class QPushButton;
namespace Qt3DCore { class QEntity; class QTransform; }

namespace fp {

class MapView;
class ThreeDView;

// The plan as it will be flown: the flight model's flight of the exported rows (planner/flight/AutoFlight.h)
// under a time slider with play/pause at 1x, 4x or 16x, the drones moving on the map and in the 3D view, a plot
// of the formation error and the least separation against time, and the worst moment one click away. It draws
// what the core computed: positions from the plan's flown tracks, the figures from the same measure as report.json's.
// Times are seconds from the moment the first drone is switched on.
class FlightPreview : public QWidget {
    Q_OBJECT
public:
    explicit FlightPreview(QWidget* parent = nullptr);
    ~FlightPreview() override;
    // Where to draw the drones (either may be null).
    void attach(MapView* map, ThreeDView* view3d);
    void setPlan(std::shared_ptr<const PlanResult> plan);

    double timeS() const { return timeS_; }
    double durationS() const { return durationS_; }
    void setTimeS(double t);
    // The moment the flight is worst: the least separation against what the pair must keep, or the largest
    // formation error against its tolerance, whichever is closer to breaking.
    double worstMomentS() const { return worstS_; }
    void goToWorstMoment() { setTimeS(worstS_); }
    void setPlaying(bool on);
    bool playing() const;
    std::vector<Eigen::Vector3d> positionsAt(double t) const;

    QSlider* slider() const { return slider_; }
    QComboBox* speedBox() const { return speed_; }
    double playbackRate() const;  // 1, 4 or 16 times real time
    static constexpr double kTickS = 0.05;  // the play timer's interval, real time
    void playOneTick();                     // what each tick of the play timer does: on by playbackRate() x kTickS
    QToolButton* playButton() const { return play_; }
    QPushButton* worstButton() const { return worst_; }
    QString readout() const;
    int plottedPoints() const;
    std::vector<QPointF> mapMarkerPositions() const;  // scene positions of the drones on the map
    size_t markers3d() const { return transforms3d_.size(); }

signals:
    void timeChanged(double timeS);

private:
    void drawMarkers();
    void clearMarkers();
    std::shared_ptr<const PlanResult> plan_;
    MapView* map_ = nullptr;
    ThreeDView* view3d_ = nullptr;
    double timeS_ = 0.0, durationS_ = 0.0, worstS_ = 0.0;
    double clockStartS_ = 0.0;  // the shared clock at time 0 (the first switch-on)
    QSlider* slider_;
    QToolButton* play_;
    QComboBox* speed_;
    QPushButton* worst_;
    QLabel* label_;
    QChart* chart_;
    QLineSeries *error_, *separation_, *cursor_;
    QTimer* timer_;
    std::vector<QGraphicsEllipseItem*> mapMarkers_;
    QPointer<Qt3DCore::QEntity> markers3d_;  // under the 3D view's root, which may go with its window
    std::vector<Qt3DCore::QTransform*> transforms3d_;
};

} // namespace fp
