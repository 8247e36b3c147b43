#pragma once

#include "plan/Planner.h"

#include <QPointF>
#include <QStringList>
#include <QPointer>
#include <QWidget>
#include <memory>
#include <vector>

class QChart;
class QComboBox;
class QGraphicsEllipseItem;
class QGraphicsItem;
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

// The moment the flown tracks come nearest a limit, and what it is: two drones closest to what they must keep
// apart, the formation's largest error against its tolerance, or a drone closest to an obstacle's safety cylinder.
// "Nearest" is by the headroom in metres left to each limit (distance beyond the required separation; tolerance
// beyond the error; clearance beyond the cylinder's surface): all three are distances, so they compare like with
// like, where ratios would weigh a 0.3 m tolerance the same as a 1.2 m separation. Ties go to the drones'
// separation, then the formation.
struct WorstMoment {
    enum class Kind { None, Separation, Formation, Clearance };
    Kind kind = Kind::None;
    double clockS = 0.0;            // on the flights' shared clock
    double valueM = 0.0;            // the distance apart, the formation's error, or the clearance
    double limitM = 0.0;            // what the pair must keep, the tolerance, or 0 (the cylinder's surface)
    double headroomM = 0.0;         // how far from the limit; negative: broken
    std::vector<size_t> drones;     // the pair (Separation, Formation) or the drone (Clearance), indices of the flights
    int obstacle = -1;              // Clearance: the workspace's obstacle, 0-based
    Eigen::Vector2d whereM{0, 0};   // local frame: the pair's midpoint at that moment, or the drone
};
WorstMoment worstMoment(const FlightMetrics& metrics, const std::vector<FlownTrack>& flights);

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
    // The moment the flight is worst (worstMoment above: the pair too close, the formation's largest error or the
    // least clearance, whichever has the fewest metres left to its limit), in the preview's time.
    double worstMomentS() const { return worstS_; }
    const WorstMoment& worstDetail() const { return worstDetail_; }
    // The mark on the map where and when the flight is worst (a diamond, red where the limit is broken, amber
    // where it holds), its tooltip the words of worstText(); null without a plan or a map.
    QGraphicsItem* worstMarker() const { return worstMarker_; }
    QString worstText() const { return worstText_; }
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
    QGraphicsItem* worstMarker_ = nullptr;
    WorstMoment worstDetail_;
    QString worstText_;
    QString describeWorst() const;
    QPointer<Qt3DCore::QEntity> markers3d_;  // under the 3D view's root, which may go with its window
    std::vector<Qt3DCore::QTransform*> transforms3d_;
};

} // namespace fp
