#include "view3d/SceneBuilder.h"

#include "style/DroneColours.h"

#include "mission/Workspace.h"
#include "plan/Planner.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QPerVertexColorMaterial>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DExtras/QTextureMaterial>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QPaintedTextureImage>
#include <Qt3DRender/QTexture>

#include <QPainter>
#include <cmath>
#include <QVector3D>

namespace fp {

namespace {

using Qt3DCore::QAttribute;
using Qt3DCore::QEntity;

QVector3D toScene(const Eigen::Vector3d& p) { return QVector3D(float(p.x()), float(p.z()), float(-p.y())); }



// The ground where there is no imagery: the whole terrain without a tile, the margin past a tile's extent with one.
const QColor kPlainGround(120, 140, 90);

// A texture from an in-memory image (the tile as the map shows it).
class ImageTexture : public Qt3DRender::QPaintedTextureImage {
public:
    explicit ImageTexture(QImage image) : image_(std::move(image)) { setSize(image_.size()); }
    void paint(QPainter* p) override { p->drawImage(0, 0, image_); }

private:
    QImage image_;
};

QAttribute* attribute(Qt3DCore::QGeometry* g, const QByteArray& data, const QString& name, int components, int count) {
    auto* buffer = new Qt3DCore::QBuffer(g);
    buffer->setData(data);
    auto* a = new QAttribute(g);
    a->setName(name);
    a->setAttributeType(QAttribute::VertexAttribute);
    a->setVertexBaseType(QAttribute::Float);
    a->setVertexSize(uint(components));
    a->setByteStride(uint(components * sizeof(float)));
    a->setBuffer(buffer);
    a->setCount(uint(count));
    g->addAttribute(a);
    return a;
}

QAttribute* indexAttribute(Qt3DCore::QGeometry* g, const std::vector<quint32>& indices) {
    auto* buffer = new Qt3DCore::QBuffer(g);
    buffer->setData(QByteArray(reinterpret_cast<const char*>(indices.data()), int(indices.size() * sizeof(quint32))));
    auto* a = new QAttribute(g);
    a->setAttributeType(QAttribute::IndexAttribute);
    a->setVertexBaseType(QAttribute::UnsignedInt);
    a->setBuffer(buffer);
    a->setCount(uint(indices.size()));
    g->addAttribute(a);
    return a;
}

QByteArray floats(const std::vector<QVector3D>& v) {
    QByteArray data(int(v.size() * 3 * sizeof(float)), 0);
    float* f = reinterpret_cast<float*>(data.data());
    for (const auto& x : v) { *f++ = x.x(); *f++ = x.y(); *f++ = x.z(); }
    return data;
}

// Coloured line segments (pairs of points, a colour per segment) as one entity: one draw call however many
// segments. Every entity and material is paid for on every frame, and on a software renderer the GUI thread
// waits for the frame, so the plan's lines are batched rather than an entity a path or a triangle.
class LineBatch {
public:
    void add(const QVector3D& a, const QVector3D& b, const QColor& colour) {
        ends_.push_back(a);
        ends_.push_back(b);
        const QVector3D c(float(colour.redF()), float(colour.greenF()), float(colour.blueF()));
        colours_.push_back(c);
        colours_.push_back(c);
    }
    QEntity* build(QEntity* root, const QString& name) const {
        auto* e = new QEntity(root);
        e->setObjectName(name);
        auto* g = new Qt3DCore::QGeometry(e);
        const int n = int(ends_.size());
        attribute(g, floats(ends_), QAttribute::defaultPositionAttributeName(), 3, n);
        // The shading reads a normal per vertex; lines have none of their own, so give them "up".
        attribute(g, floats(std::vector<QVector3D>(ends_.size(), QVector3D(0, 1, 0))), QAttribute::defaultNormalAttributeName(), 3, n);
        attribute(g, floats(colours_), QAttribute::defaultColorAttributeName(), 3, n);
        auto* r = new Qt3DRender::QGeometryRenderer(e);
        r->setGeometry(g);
        r->setPrimitiveType(Qt3DRender::QGeometryRenderer::Lines);
        e->addComponent(r);
        e->addComponent(new Qt3DExtras::QPerVertexColorMaterial(e));
        return e;
    }

private:
    std::vector<QVector3D> ends_, colours_;
};

// Cylinders (side and top; they stand on the ground) merged into one mesh, one draw call for all of them.
QEntity* cylinders(QEntity* root, const std::vector<const Obstacle*>& obstacles, const QColor& colour, const QString& name) {
    std::vector<QVector3D> pos, nor;
    std::vector<quint32> idx;
    for (const Obstacle* o : obstacles) {
        const float cx = float(o->centerM.x()), cz = float(-o->centerM.y()), r = float(o->radiusM);
        const float top = float(o->topM), bottom = float(o->topM - o->heightM);
        const quint32 base = quint32(pos.size());
        for (int s = 0; s <= kCylinderSlices; ++s) {
            const float a = float(2 * M_PI * s / kCylinderSlices), c = std::cos(a), sn = std::sin(a);
            pos.emplace_back(cx + r * c, bottom, cz + r * sn);
            pos.emplace_back(cx + r * c, top, cz + r * sn);
            nor.emplace_back(c, 0.0f, sn);
            nor.emplace_back(c, 0.0f, sn);
        }
        for (quint32 s = 0; s < quint32(kCylinderSlices); ++s) {
            const quint32 b0 = base + 2 * s, t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
            idx.insert(idx.end(), {b0, t0, b1, b1, t0, t1});
        }
        const quint32 centre = quint32(pos.size());
        pos.emplace_back(cx, top, cz);
        nor.emplace_back(0.0f, 1.0f, 0.0f);
        for (int s = 0; s <= kCylinderSlices; ++s) {
            const float a = float(2 * M_PI * s / kCylinderSlices);
            pos.emplace_back(cx + r * std::cos(a), top, cz + r * std::sin(a));
            nor.emplace_back(0.0f, 1.0f, 0.0f);
        }
        for (quint32 s = 0; s < quint32(kCylinderSlices); ++s) idx.insert(idx.end(), {centre, centre + 2 + s, centre + 1 + s});
    }
    auto* e = new QEntity(root);
    e->setObjectName(name);
    auto* g = new Qt3DCore::QGeometry(e);
    attribute(g, floats(pos), QAttribute::defaultPositionAttributeName(), 3, int(pos.size()));
    attribute(g, floats(nor), QAttribute::defaultNormalAttributeName(), 3, int(nor.size()));
    indexAttribute(g, idx);
    auto* r = new Qt3DRender::QGeometryRenderer(e);
    r->setGeometry(g);
    e->addComponent(r);
    // Opaque: a see-through material writes no depth, so the terrain covered the cylinders (stubs, or none)
    // whenever the renderer drew it after them, an order that changes as the scene is rebuilt or redrawn.
    auto* m = new Qt3DExtras::QPhongMaterial(e);
    m->setDiffuse(colour);
    m->setAmbient(colour.darker(250));
    e->addComponent(m);
    return e;
}

} // namespace

SceneContent buildScene(QEntity* root, const Workspace& ws, const PlanResult* plan, const QImage& tile) {
    SceneContent out = buildMissionScene(root, ws, tile);
    if (plan) {
        const SceneContent p = buildPlanScene(root, ws, *plan);
        out.paths = p.paths;
        out.triangles = p.triangles;
    }
    return out;
}

SceneContent buildMissionScene(QEntity* root, const Workspace& ws, const QImage& tile) {
    SceneContent out;
    // Terrain: a grid over the box and a margin, at most 160 x 160 vertices, textured with the tile.
    const double margin = 5.0;
    const Eigen::Vector2d lo = ws.boxMinM - Eigen::Vector2d(margin, margin), hi = ws.boxMaxM + Eigen::Vector2d(margin, margin);
    const int nx = std::clamp(int((hi.x() - lo.x()) / 0.5), 2, 160), ny = std::clamp(int((hi.y() - lo.y()) / 0.5), 2, 160);
    {
        auto* e = new QEntity(root);
        e->setObjectName("terrain");
        auto* g = new Qt3DCore::QGeometry(e);
        const int vertices = nx * ny;
        QByteArray pos(vertices * 3 * int(sizeof(float)), 0), nor(vertices * 3 * int(sizeof(float)), 0), uv(vertices * 2 * int(sizeof(float)), 0);
        float *p = reinterpret_cast<float*>(pos.data()), *n = reinterpret_cast<float*>(nor.data()), *t = reinterpret_cast<float*>(uv.data());
        const double dx = (hi.x() - lo.x()) / (nx - 1), dy = (hi.y() - lo.y()) / (ny - 1);
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const double x = lo.x() + i * dx, y = lo.y() + j * dy;
                const double h = ws.terrain->heightM(x, y);
                *p++ = float(x); *p++ = float(h); *p++ = float(-y);
                // Normal from central differences of the height field.
                const double hx = ws.terrain->heightM(x + dx, y) - ws.terrain->heightM(x - dx, y);
                const double hy = ws.terrain->heightM(x, y + dy) - ws.terrain->heightM(x, y - dy);
                QVector3D nv(float(-hx / (2 * dx)), 1.0f, float(hy / (2 * dy)));
                nv.normalize();
                *n++ = nv.x(); *n++ = nv.y(); *n++ = nv.z();
                *t++ = float(i) / float(nx - 1);
                *t++ = float(j) / float(ny - 1);  // the image's rows run from the north: flipped by the texture's origin
            }
        attribute(g, pos, QAttribute::defaultPositionAttributeName(), 3, vertices);
        attribute(g, nor, QAttribute::defaultNormalAttributeName(), 3, vertices);
        attribute(g, uv, QAttribute::defaultTextureCoordinateAttributeName(), 2, vertices);
        std::vector<quint32> idx;
        idx.reserve(size_t((nx - 1) * (ny - 1) * 6));
        for (int j = 0; j + 1 < ny; ++j)
            for (int i = 0; i + 1 < nx; ++i) {
                const quint32 a = quint32(j * nx + i), b = a + 1, c = a + quint32(nx), d = c + 1;
                idx.insert(idx.end(), {a, b, c, b, d, c});
            }
        indexAttribute(g, idx);
        auto* r = new Qt3DRender::QGeometryRenderer(e);
        r->setGeometry(g);
        e->addComponent(r);
        if (!tile.isNull()) {
            auto* m = new Qt3DExtras::QTextureMaterial(e);
            auto* tex = new Qt3DRender::QTexture2D(m);
            // Opaque: the mesh runs 5 m past the box, where a tile that is the box's extent has no pixels (alpha 0).
            // Drawn as they were, under software GL those texels came out as speckles and stripes of whatever the
            // window held there; they are the plain ground colour of a mission without imagery instead.
            QImage opaque(tile.size(), QImage::Format_RGB32);
            opaque.fill(kPlainGround);
            {
                QPainter paint(&opaque);
                paint.drawImage(0, 0, tile);
            }
            tex->addTextureImage(new ImageTexture(opaque.mirrored(false, true)));
            out.texture = opaque;
            tex->setMinificationFilter(Qt3DRender::QAbstractTexture::Linear);
            tex->setMagnificationFilter(Qt3DRender::QAbstractTexture::Linear);
            m->setTexture(tex);
            e->addComponent(m);
            out.textured = true;
        } else {
            auto* m = new Qt3DExtras::QPhongMaterial(e);
            m->setDiffuse(kPlainGround);
            e->addComponent(m);
        }
        out.terrain = true;
    }
    // Obstacles: cylinders of their radius and height standing on the ground at their centre, the inspected ones
    // green, the others grey, each kind one mesh.
    std::vector<const Obstacle*> inspected, other;
    for (const Obstacle& o : ws.obstacles) (o.inspect ? inspected : other).push_back(&o);
    if (!inspected.empty()) cylinders(root, inspected, QColor(40, 150, 50), "obstacles inspected");
    if (!other.empty()) cylinders(root, other, QColor(150, 150, 160), "obstacles other");
    out.obstacles = int(ws.obstacles.size());
    // The workspace box's edges, from the ground to its height.
    {
        const double top = ws.maxHeightM, g0 = ws.terrain->heightM(ws.boxMinM.x(), ws.boxMinM.y());
        const Eigen::Vector2d c[4] = {ws.boxMinM, {ws.boxMaxM.x(), ws.boxMinM.y()}, ws.boxMaxM, {ws.boxMinM.x(), ws.boxMaxM.y()}};
        const QColor yellow(255, 220, 40);
        LineBatch box;
        for (int i = 0; i < 4; ++i) {
            const auto& a = c[i];
            const auto& b = c[(i + 1) % 4];
            for (double z : {g0, top}) box.add(toScene({a.x(), a.y(), z}), toScene({b.x(), b.y(), z}), yellow);
            box.add(toScene({a.x(), a.y(), g0}), toScene({a.x(), a.y(), top}), yellow);
        }
        box.build(root, "box");
    }
    return out;
}

SceneContent buildPlanScene(QEntity* root, const Workspace& ws, const PlanResult& plan) { return buildPathScene(root, ws, plan.path); }

SceneContent buildPathScene(QEntity* root, const Workspace& /*ws*/, const FormationPath& path) {
    SceneContent out;
    if (path.drones.empty()) return out;
    LineBatch paths, triangles;
    auto polyline = [&](const std::vector<Eigen::Vector3d>& pts, const QColor& colour) {
        for (size_t j = 0; j + 1 < pts.size(); ++j) paths.add(toScene(pts[j]), toScene(pts[j + 1]), colour);
        ++out.paths;
    };
    polyline(path.centroid, Qt::white);
    for (size_t i = 0; i < path.drones.size(); ++i) polyline(path.drones[i], droneColour(i));
    for (size_t j = 0; j < path.centroid.size(); ++j) {
        for (size_t i = 0; i < path.drones.size(); ++i)
            triangles.add(toScene(path.drones[i][j]), toScene(path.drones[(i + 1) % path.drones.size()][j]), QColor(230, 230, 230));
        ++out.triangles;
    }
    paths.build(root, "paths");
    triangles.build(root, "triangles");
    return out;
}

} // namespace fp
