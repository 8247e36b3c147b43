#pragma once

#include <optional>

#include "geo/LocalFrame.h"
#include "mission/Mission.h"

#include <QGraphicsView>
#include <QPointer>
#include <QSet>

#include <memory>

class QGraphicsLineItem;
class QGraphicsPixmapItem;
class QGraphicsRectItem;
class QGraphicsSimpleTextItem;
class QMenu;
class QToolButton;
class QTimer;

namespace fp {

struct PlanResult;
struct BestPathReport;
class ImageryLoader;
class MissionDocument;

// The map: the mission's tile (any raster GDAL reads, resampled into the local frame), the workspace box,
// obstacles with their safety rings and inspection bands, take-off and landing with the formation drawn at
// each; or a plain metre grid when there is no tile. Scene units are metres: x east, y south (so north is up).
// Wheel zooms about the cursor, dragging empty ground (or the middle button) pans, and the tools edit the
// mission through its document, one undo step per gesture.
class MapView : public QGraphicsView {
    Q_OBJECT
public:
    enum class Tool { Select, Box, Obstacle, Takeoff, Landing, Ruler };

    explicit MapView(MissionDocument* doc, QWidget* parent = nullptr);
    ~MapView() override;

    Tool tool() const { return tool_; }
    void setTool(Tool t);
    QList<int> selectedObstacles() const;
    void setSelectedObstacles(const QList<int>& indices);
    void deleteSelection();
    void fitMission();
    void centreOn(const GeoPoint& g);  // keeps the zoom
    // Go to: centred there and marked with a cross-hair (its tooltip the position) until the next Go to or
    // another mission; the item carries data(0) "goto".
    void goTo(const GeoPoint& g);
    // Zooms by factor keeping the scene point under viewPos where it is (the wheel; the zoom buttons use the centre).
    void zoomAbout(const QPoint& viewPos, double factor);
    void zoomIn();   // about the centre, the map's + button
    void zoomOut();
    // The right-click menu at a place on the map: add an obstacle, set the take-off or landing there, delete
    // the obstacle under it, copy the position. The caller owns the menu.
    QMenu* contextMenuAt(const QPoint& viewPos);
    // A new obstacle at g: like the last one placed (radius, height, kind, danger, inspected), else a 1.5 m tree.
    // Like the last obstacle placed on the map in this mission (its size, kind, danger, inspected or not), else an
    // ordinary tree: not the file's last row, which may be a shed.
    ObstacleSpec newObstacleAt(const GeoPoint& g) const;
    // The ruler (tool R): click, click; distance and bearing of the last measurement ("" before one).
    QString rulerText() const { return rulerText_; }
    QString startHint() const;  // shown over a mission that has no box and no tile yet
    // Draws a plan over the mission: the centroid's path, each drone's path in its colour with numbered
    // waypoints, the formation's triangle at each waypoint, and in red any leg that breaks a constraint (its
    // reason in the tooltip). Cleared when the mission changes, since it no longer belongs to it.
    void setPlan(std::shared_ptr<const PlanResult> plan);
    std::shared_ptr<const PlanResult> plan() const { return plan_; }
    // The centroid's waypoint (1 .. n, not take-off or landing) under a view position, or -1.
    int waypointAt(const QPoint& viewPos) const;
    int violatingLegs() const { return violatingLegs_; }
    // A drone's free waypoint (its path point 1 .. n) under a view position: {drone, point}, or {-1, -1}. The
    // centroid's handles come first.
    std::pair<int, int> droneWaypointAt(const QPoint& viewPos) const;
    // The row selected in the Drones panel: a ring round that drone's path point (-1: none). The item
    // carries data(0) "highlight".
    void setHighlight(int drone, int pathPoint);
    std::pair<int, int> highlight() const { return {highlightDrone_, highlightPoint_}; }
    // While planning: the best path so far, faded and dashed, in place of any earlier plan (which no longer
    // shows, so the two are not confused). Cleared by setPlan and by any edit.
    void setPreview(std::shared_ptr<const BestPathReport> preview);
    bool showsPreview() const { return !previewItems_.isEmpty(); }

    // Conversions for tests and for the status bar.
    QPointF sceneFromGeo(const GeoPoint& g) const;
    GeoPoint geoFromScene(const QPointF& p) const;
    bool hasImagery() const { return imagery_ != nullptr; }
    // Metres per pixel of the zoomed-in detail layer, 0 when it is not shown (tests).
    double detailResolutionM() const { return detailRes_; }
    // Asks for the detail layer of the visible part now (the map asks shortly after a zoom or pan settles).
    void updateDetailNow();
    // The tile is opened and warped on the imagery thread (ui/imagery/ImageryLoader): this waits until what was
    // asked has arrived and is drawn (tests, the automation probe). Deterministic: no timeout.
    void waitForImagery();
    bool imageryLoading() const;
    // Why the imagery is not drawn, or what to know about how it is (empty when all is well).
    QString imageryMessage() const { return imageryMessage_; }

signals:
    void selectionChanged(const QList<int>& obstacles);
    // The operator edited the plan's centroid path (dragged, inserted or deleted a waypoint): the whole new
    // path, take-off and landing included, in the plan's local frame. The window re-judges it.
    // gesture: the drag's id, the same for every move of one drag (one undo step), -1 for a one-off edit.
    void centroidEdited(const std::vector<Eigen::Vector3d>& centroid, int gesture = -1);
    // A drone's waypoint dragged (Select): where it was put, in the plan's local frame (plan view; the height as
    // it was). The window moves the formation's waypoint with it (plan/DroneResults.h).
    void droneWaypointDragged(int drone, int pathPoint, const Eigen::Vector2d& localM, int gesture);
    void cursorMoved(const fp::GeoPoint& position, const QPointF& localM, double terrainM, bool terrainKnown);
    // The tile arrived and is drawn, or could not be: imageryMessage() says why, or what to know.
    void imageryChanged();

protected:
    void wheelEvent(QWheelEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;
    void drawBackground(QPainter* p, const QRectF& rect) override;
    void drawForeground(QPainter* p, const QRectF& rect) override;
    void scrollContentsBy(int dx, int dy) override;
    void resizeEvent(QResizeEvent* e) override;

private:
    std::optional<GeoPoint> goToMark_;
    std::optional<ObstacleSpec> lastPlaced_;  // newObstacleAt's model; none after Open or New
    int lastPlacedIndex_ = -1;                // its row, while it stays where it was placed (its values typed in follow)
    enum class Drag { None, Pan, Box, BoxCorner, MoveObstacle, ResizeObstacle, Takeoff, Landing, RubberBand, Waypoint, DroneWaypoint };
    void rebuild();
    void loadImagery();
    int obstacleAt(const QPointF& scenePos, bool* onEdge) const;
    int boxCornerAt(const QPointF& scenePos) const;
    double pixelsToMetres(double px) const;
    QList<QRect> overlayRects() const;  // the scale bar's and the north arrow's places in the viewport

    MissionDocument* doc_;
    LocalFrame viewFrame_;      // the frame the scene is drawn in: fixed while a mission is open
    bool haveFrame_ = false;
    // The frame was chosen with nothing to place it (no box, no tile): the first box or tile re-places it.
    bool framePlaceholder_ = false;
    QString imageryPath_;
    QString imageryMessage_;
    QGraphicsPixmapItem* imagery_ = nullptr;
    // Large tiles: one overview-sized picture of the whole tile, plus a detail picture of just the visible part
    // at screen resolution, redrawn shortly after a zoom or pan settles; both warped on the imagery thread.
    ImageryLoader* imageryLoader_ = nullptr;
    bool fitWhenImageryArrives_ = false;  // a mission placed by its tile alone: fitted once the tile is drawn
    void showOverview(const QImage& overview, const QRectF& sceneRect, double overviewResM, double nativeResM, const QString& message);
    void showDetail(const QImage& image, const QRectF& sceneRect, double resolutionM);
    double baseRes_ = 0, nativeRes_ = 0;
    QRectF rasterRect_;
    QGraphicsPixmapItem* detail_ = nullptr;
    double detailRes_ = 0;
    QTimer* detailTimer_ = nullptr;
    QList<QGraphicsItem*> items_;
    std::shared_ptr<const PlanResult> plan_;
    std::shared_ptr<const BestPathReport> preview_;
    QList<QGraphicsItem*> previewItems_;
    void drawPreview();
    void clearPreview();
    int violatingLegs_ = 0;
    void drawPlan();
    QGraphicsRectItem* rubber_ = nullptr;
    Tool tool_ = Tool::Select;
    QSet<int> selected_;
    Drag drag_ = Drag::None;
    QPoint pressViewPos_;
    QPointF pressScenePos_;
    int dragObstacle_ = -1;
    int dragCorner_ = -1;
    int dragWaypoint_ = -1;
    int dragDrone_ = -1;
    int highlightDrone_ = -1, highlightPoint_ = -1;
    QGraphicsItem* highlightItem_ = nullptr;
    void drawHighlight();
    int gesture_ = 1000;
    bool dragMoved_ = false;
    // Navigation (MapViewNavigation.cpp): zoom buttons over the map's corner, the ruler.
    QToolButton *zoomInButton_ = nullptr, *zoomOutButton_ = nullptr, *fitButton_ = nullptr;
    void buildZoomButtons();
    void placeZoomButtons();
    QGraphicsLineItem* rulerLine_ = nullptr;
    QGraphicsSimpleTextItem* rulerLabel_ = nullptr;
    bool rulerMeasuring_ = false;
    QPointF rulerStart_;
    QString rulerText_;
    void rulerClick(const QPointF& scenePos);
    void rulerMove(const QPointF& scenePos);
    void clearRuler();
};

} // namespace fp
