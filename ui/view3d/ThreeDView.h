#pragma once

#include <QWidget>

#include <memory>

namespace Qt3DCore { class QEntity; }
namespace Qt3DExtras { class Qt3DWindow; }
namespace Qt3DRender { class QCamera; }
class QLabel;

namespace fp {

struct Mission;
struct PlanResult;
struct FormationPath;
struct Workspace;

// The 3D view over the terrain (Qt3D in the main window): orbit with the left button, pan with the right, zoom
// with the wheel. Where no OpenGL window can be made (the offscreen platform, no GPU driver), a message takes its
// place instead of a crash; the scene is still built, so it can be checked.
class ThreeDView : public QWidget {
    Q_OBJECT
public:
    explicit ThreeDView(QWidget* parent = nullptr);
    ~ThreeDView() override;
    void show(const Mission& mission, std::shared_ptr<const Workspace> ws, std::shared_ptr<const PlanResult> plan);
    // While planning: the best path so far in place of the plan's lines (the terrain and obstacles stay).
    void showPreview(const Workspace& ws, const FormationPath& path);
    bool rendering() const { return window_ != nullptr; }
    Qt3DCore::QEntity* sceneRoot() const { return root_; }
    QString message() const;
    // The OpenGL renderer's name, and whether it rasterises on the CPU (then multisampling is off).
    QString glRenderer() const { return glRenderer_; }
    bool softwareGl() const { return softwareGl_; }

private:
    Qt3DExtras::Qt3DWindow* window_ = nullptr;
    Qt3DCore::QEntity* root_ = nullptr;      // owned by the window when rendering, else by this
    Qt3DCore::QEntity* content_ = nullptr;   // the mission's entities, rebuilt when the mission changes
    Qt3DCore::QEntity* planContent_ = nullptr;  // the plan's, rebuilt for every plan
    std::string missionKey_;
    QLabel* label_ = nullptr;
    bool framed_ = false;
    bool softwareGl_ = false;
    QString glRenderer_;
    // The tile resampled for the terrain mesh, kept for as long as the tile and the box stay the same: warping
    // it takes a tenth of a second or more, too long to repeat on the GUI thread at every edit or plan.
    QString tileKey_;
    QImage tile_;
};

} // namespace fp
