#include "view3d/ThreeDView.h"

#include "view3d/SceneBuilder.h"

#include "mission/MissionJson.h"
#include "mission/Workspace.h"
#include "plan/Planner.h"
#include "raster/GeoRaster.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/QOrbitCameraController>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QRenderSettings>

#include <QGuiApplication>
#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QVBoxLayout>

#include <cmath>

namespace fp {

namespace {
struct GlProbe {
    bool canRender = false;
    bool software = false;  // Mesa's llvmpipe/softpipe or another CPU rasteriser
    QString renderer;
};

// A Qt3DWindow on the offscreen platform (no display) crashes: decide before making one. The renderer's name
// tells a software rasteriser, on which every frame is paid for by the CPU the planner and the GUI share.
GlProbe probeGl() {
    GlProbe probe;
    const QString platform = QGuiApplication::platformName();
    if (platform == "offscreen" || platform == "minimal") return probe;
    QOpenGLContext ctx;
    if (!ctx.create()) return probe;
    probe.canRender = true;
    QOffscreenSurface surface;
    surface.setFormat(ctx.format());
    surface.create();
    if (surface.isValid() && ctx.makeCurrent(&surface)) {
        probe.renderer = QString::fromLatin1(reinterpret_cast<const char*>(ctx.functions()->glGetString(GL_RENDERER)));
        ctx.doneCurrent();
    }
    const QString r = probe.renderer.toLower();
    probe.software = r.contains("llvmpipe") || r.contains("softpipe") || r.contains("swrast") || r.contains("software");
    return probe;
}
} // namespace

ThreeDView::ThreeDView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    const GlProbe gl = probeGl();
    if (gl.canRender) {
        // Qt 6.4's default RHI backend spent 40-120 ms of the GUI thread on a frame of this scene under Mesa's
        // software renderer, the OpenGL backend 20-35 ms (bench_gui, docs/performance.md). Both come with
        // libqt63drender6; an operator's own QT3D_RENDERER wins.
        if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
        window_ = new Qt3DExtras::Qt3DWindow;
        if (gl.software) {
            // Qt3DWindow asks for 4x multisampling; a CPU rasteriser pays for it in fill, and the GUI thread waits
            // for the frame (with the OpenGL backend the longest stall while planning fell from 56 to 30 ms
            // without it under Xvfb: bench_gui).
            QSurfaceFormat f = window_->format();
            f.setSamples(0);
            window_->setFormat(f);
        }
        softwareGl_ = gl.software;
        glRenderer_ = gl.renderer;
        setToolTip(tr("The terrain, obstacles, box and paths in 3D: drag with the left button to orbit, the right button to pan, "
                      "the wheel to zoom. Drawn with OpenGL on %1%2")
                       .arg(gl.renderer, gl.software ? tr(" (software: no multisampling)") : QString()));
        window_->defaultFrameGraph()->setClearColor(QColor(30, 34, 40));
        // Render when something changes, not continuously: a continuous loop takes a core (all of it with a
        // software renderer) from the planner and the GUI.
        window_->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);
        root_ = new Qt3DCore::QEntity;
        auto* light = new Qt3DCore::QEntity(root_);
        auto* sun = new Qt3DRender::QDirectionalLight(light);
        sun->setWorldDirection(QVector3D(0.4f, -1.0f, -0.3f));
        sun->setIntensity(0.9f);
        light->addComponent(sun);
        auto* controller = new Qt3DExtras::QOrbitCameraController(root_);
        controller->setCamera(window_->camera());
        controller->setLinearSpeed(60.0f);
        controller->setLookSpeed(180.0f);
        window_->setRootEntity(root_);
        layout->addWidget(QWidget::createWindowContainer(window_, this));
    } else {
        root_ = new Qt3DCore::QEntity;
        label_ = new QLabel(tr("The 3D view needs an OpenGL display, and none is available here (platform \"%1\"). "
                               "The map, the profiles and the results show the plan.")
                                .arg(QGuiApplication::platformName()));
        label_->setWordWrap(true);
        label_->setAlignment(Qt::AlignCenter);
        layout->addWidget(label_);
    }
}

ThreeDView::~ThreeDView() {
    if (!window_) delete root_;
}

QString ThreeDView::message() const { return label_ ? label_->text() : QString(); }

void ThreeDView::showPreview(const Workspace& ws, const FormationPath& path) {
    if (!content_) return;  // no mission scene to draw it over
    delete planContent_;
    planContent_ = new Qt3DCore::QEntity(root_);
    planContent_->setObjectName("preview");
    buildPathScene(planContent_, ws, path);
}

void ThreeDView::show(const Mission& mission, std::shared_ptr<const Workspace> ws, std::shared_ptr<const PlanResult> plan) {
    delete planContent_;
    planContent_ = nullptr;
    if (!ws) {
        delete content_;
        content_ = nullptr;
        missionKey_.clear();
        return;
    }
    // The terrain, its texture and the obstacles are rebuilt only when the mission changes: a new plan for the
    // same mission only replaces its lines (re-uploading the terrain stalled the GUI thread).
    const std::string key = missionToJsonText(mission);
    if (content_ && key == missionKey_) {
        if (plan) {
            planContent_ = new Qt3DCore::QEntity(root_);
            planContent_->setObjectName("plan");
            buildPlanScene(planContent_, *ws, *plan);
        }
        return;
    }
    missionKey_ = key;
    delete content_;
    content_ = new Qt3DCore::QEntity(root_);
    content_->setObjectName("mission");
    // The tile over the same extent as the terrain mesh, in the workspace's frame.
    const Eigen::Vector2d lo = ws->boxMinM - Eigen::Vector2d(5, 5), hi = ws->boxMaxM + Eigen::Vector2d(5, 5);
    const QString tileKey = QString("%1|%2,%3|%4,%5,%6,%7").arg(QString::fromStdString(mission.imageryFile))
                            .arg(ws->frame.origin().latDeg, 0, 'f', 9).arg(ws->frame.origin().lonDeg, 0, 'f', 9)
                            .arg(lo.x()).arg(lo.y()).arg(hi.x()).arg(hi.y());
    if (tileKey != tileKey_) {
        tileKey_ = tileKey;
        tile_ = QImage();
    }
    QImage& tile = tile_;
    if (tile.isNull() && !mission.imageryFile.empty()) {
        Diagnostics d;
        if (auto r = GeoRaster::open(mission.imageryFile, d, RasterOrigin::NamedByMission)) {
            RgbaImage img;
            std::string err;
            const double res = std::max((hi - lo).maxCoeff() / 1024.0, 0.05);
            if (r->warpToLocal(ws->frame, lo, hi, res, img, &err))
                tile = QImage(img.pixels.data(), img.width, img.height, img.width * 4, QImage::Format_RGBA8888).copy();
        }
    }
    buildMissionScene(content_, *ws, tile);
    if (plan) {
        planContent_ = new Qt3DCore::QEntity(root_);
        planContent_->setObjectName("plan");
        buildPlanScene(planContent_, *ws, *plan);
    }
    if (window_ && !framed_) {
        // Look at the box from the south-west, above, from just far enough for its bounding sphere to fit the
        // narrower of the two fields of view.
        Qt3DRender::QCamera* cam = window_->camera();
        const Eigen::Vector2d c = 0.5 * (ws->boxMinM + ws->boxMaxM);
        const double size = (ws->boxMaxM - ws->boxMinM).maxCoeff();
        const float ground = float(ws->terrain->heightM(c.x(), c.y()));
        const float aspect = float(window_->width()) / float(std::max(1, window_->height()));
        const double halfHeightM = 0.5 * (ws->maxHeightM - ground);
        const double radiusM = 0.5 * std::hypot((ws->boxMaxM - ws->boxMinM).x(), (ws->boxMaxM - ws->boxMinM).y(), 2 * halfHeightM);
        const double verticalFovDeg = 45.0;
        const double halfFovRad = 0.5 * verticalFovDeg * M_PI / 180.0;
        const double narrowHalfFovRad = aspect >= 1.0f ? halfFovRad : std::atan(std::tan(halfFovRad) * aspect);
        const double distanceM = 1.05 * radiusM / std::sin(narrowHalfFovRad);
        cam->lens()->setPerspectiveProjection(float(verticalFovDeg), aspect, 0.1f, float(size * 20 + distanceM));
        const QVector3D centre(float(c.x()), ground + float(halfHeightM), float(-c.y()));
        const QVector3D fromSouthWestAbove = QVector3D(-0.5f, 0.75f, 0.8f).normalized();
        cam->setPosition(centre + fromSouthWestAbove * float(distanceM));
        cam->setViewCenter(centre);
        cam->setUpVector(QVector3D(0, 1, 0));
        framed_ = true;
    }
}

} // namespace fp
