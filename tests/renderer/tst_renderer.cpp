// SPDX-License-Identifier: GPL-3.0-or-later
// Renderer tests: pictures drawn through OSMesa, checked against what the camera predicts by
// hand (a sphere's disc, a mesh's bounding box, the horizon), against the BODY mesh attributes'
// documented effects, and against committed golden images.
#include "Bounds.h"
#include "Camera.h"
#include "ImageCompare.h"
#include "Normals.h"
#include "OffscreenRenderer.h"
#include "Picking.h"
#include "TestModels.h"
#include "scene/SceneBuilder.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace gaitsym;
using namespace gaitsym::render;

namespace {

constexpr int kWidth = 480, kHeight = 360;

// Pixels that differ from the (white) background by more than half: the drawn objects, with
// anti-aliased edges counted when more than half covered.
bool covered(const QImage &image, int x, int y)
{
    const QRgb p = image.pixel(x, y);
    return 255 - std::min({qRed(p), qGreen(p), qBlue(p)}) > 128;
}

struct Coverage {
    int left = 1 << 30, right = -1, top = 1 << 30, bottom = -1;
    long long count = 0;
    double sumX = 0, sumY = 0;
    bool empty() const { return count == 0; }
    double centreX() const { return sumX / count; }
    double centreY() const { return sumY / count; }
};

Coverage coverage(const QImage &image)
{
    Coverage c;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (covered(image, x, y)) {
                c.left = std::min(c.left, x);
                c.right = std::max(c.right, x);
                c.top = std::min(c.top, y);
                c.bottom = std::max(c.bottom, y);
                ++c.count;
                c.sumX += x + 0.5;
                c.sumY += y + 0.5;
            }
    return c;
}

// Only what a test puts in the scene, in GaitSym 2014's look: no floor, axes or joints.
RenderStyle bareStyle()
{
    RenderStyle s = RenderStyle::gaitsym2014();
    s.showFloor = false;
    s.showAxes = false;
    s.showBodyAxes = false;
    s.showJoints = false;
    s.geom.a = 1;
    return s;
}

// A small file written whole (a mesh, or something that is not one); false if it cannot be.
bool writeFile(const QString &path, const QByteArray &text)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

// A box mesh [-sx/2, sx/2] × ... as OBJ, faces anticlockwise from outside (or reversed).
void writeBoxObj(const QString &path, const Eigen::Vector3d &size, bool reversed = false)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QByteArray text;
    for (int i = 0; i < 8; ++i)
        text += QByteArray("v ") + QByteArray::number((i & 1 ? 0.5 : -0.5) * size.x()) + " " +
                QByteArray::number((i & 2 ? 0.5 : -0.5) * size.y()) + " " +
                QByteArray::number((i & 4 ? 0.5 : -0.5) * size.z()) + "\n";
    // Vertex index = 1 + x + 2y + 4z. Each face anticlockwise seen from outside.
    const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                             {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
    for (const auto &q : faces) {
        int v[4] = {q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1};
        if (reversed)
            std::swap(v[1], v[3]);
        text += "f " + QByteArray::number(v[0]) + " " + QByteArray::number(v[1]) + " " +
                QByteArray::number(v[2]) + " " + QByteArray::number(v[3]) + "\n";
    }
    f.write(text);
}

std::string bodyElement(const std::string &id, const std::string &position,
                        const std::string &extra = "", const std::string &velocity = "0 0 0",
                        const std::string &quaternion = "1 0 0 0",
                        const std::string &moi = "0.02 0.02 0.02 0 0 0")
{
    return "<BODY ID=\"" + id + "\" Mass=\"1\" MOI=\"" + moi + "\" Position=\"" + position +
           "\" Quaternion=\"" + quaternion + "\" LinearVelocity=\"" + velocity +
           "\" AngularVelocity=\"0 0 0\" " + extra + "/>\n";
}

// A model written into a folder (so that its GraphicFile meshes resolve beside it), built, and
// a scene builder for it.
struct Loaded {
    ModelDescription description;
    std::unique_ptr<Simulation> sim;
    std::unique_ptr<SceneBuilder> builder;
};

std::unique_ptr<Loaded> loadModel(const QTemporaryDir &dir, const std::string &elements,
                                  const std::string &global = test::globalElement("", "0 0 0"),
                                  MeshCache *cache = nullptr)
{
    const QString path = dir.filePath("model.xml");
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return nullptr;
    // The first BODY is the fitness body.
    std::string g = global;
    const size_t idStart = elements.find("<BODY ID=\"") + 10;
    g.replace(g.find("\"Ball\""), 6,
              "\"" + elements.substr(idStart, elements.find('"', idStart) - idStart) + "\"");
    std::string text = test::model(elements, g);
    f.write(text.data(), qint64(text.size()));
    f.close();
    auto loaded = std::make_unique<Loaded>();
    loaded->description = parseModelFile(path.toStdString(), ParseOptions());
    if (loaded->description.diagnostics.hasErrors()) {
        qWarning("%s", loaded->description.diagnostics.formatAll().c_str());
        return nullptr;
    }
    loaded->sim = std::make_unique<Simulation>(loaded->description, SimulationOptions());
    loaded->builder = std::make_unique<SceneBuilder>(*loaded->sim, SceneBuilderOptions(), cache);
    return loaded;
}

Camera sideCamera(double distance = 5, double fov = 30)
{
    Camera c;
    c.distance = distance;
    c.fieldOfViewDegrees = fov;
    c.nearClip = 0.1;
    c.farClip = 100;
    return c;
}

QRectF projectedBox(const Camera &camera, const std::vector<Eigen::Vector3d> &corners)
{
    double l = 1e30, r = -1e30, t = 1e30, b = -1e30;
    for (const auto &p : corners) {
        const Eigen::Vector2d q = camera.project(p, kWidth, kHeight);
        l = std::min(l, q.x());
        r = std::max(r, q.x());
        t = std::min(t, q.y());
        b = std::max(b, q.y());
    }
    return QRectF(QPointF(l, t), QPointF(r, b));
}

// The covered box's edges against the predicted one, within 2 px (pixel i spans [i, i+1]).
void compareBox(const Coverage &c, const QRectF &predicted)
{
    QVERIFY(!c.empty());
    QVERIFY2(std::abs(c.left - predicted.left()) <= 2,
             qPrintable(QString("left %1 vs %2").arg(c.left).arg(predicted.left())));
    QVERIFY2(std::abs(c.right + 1 - predicted.right()) <= 2,
             qPrintable(QString("right %1 vs %2").arg(c.right + 1).arg(predicted.right())));
    QVERIFY2(std::abs(c.top - predicted.top()) <= 2,
             qPrintable(QString("top %1 vs %2").arg(c.top).arg(predicted.top())));
    QVERIFY2(std::abs(c.bottom + 1 - predicted.bottom()) <= 2,
             qPrintable(QString("bottom %1 vs %2").arg(c.bottom + 1).arg(predicted.bottom())));
}

// A UV sphere of radius r about the origin with stacks × slices quads (the poles' triangles),
// wound anticlockwise from outside.
std::shared_ptr<scene::Mesh> coarseSphere(double r, int stacks, int slices)
{
    auto mesh = std::make_shared<scene::Mesh>();
    for (int i = 0; i <= stacks; ++i)
        for (int j = 0; j <= slices; ++j) {
            const double theta = std::numbers::pi * i / stacks,
                         phi = 2 * std::numbers::pi * j / slices;
            mesh->vertices.emplace_back(float(r * std::sin(theta) * std::cos(phi)),
                                        float(r * std::sin(theta) * std::sin(phi)),
                                        float(r * std::cos(theta)));
        }
    auto at = [&](int i, int j) { return std::uint32_t(i * (slices + 1) + j); };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            if (i > 0)
                mesh->triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            if (i < stacks - 1)
                mesh->triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    mesh->bounds = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-r), Eigen::Vector3d::Constant(r));
    return mesh;
}

// One white light of diffuse 1 from `towards` (Z-up), no ambient or specular, on a black
// background: a pixel's level is 255 × the cosine of the angle between the normal and the light.
RenderStyle oneLightStyle(const Eigen::Vector3d &towards, Shading shading)
{
    RenderStyle s = bareStyle();
    s.background = Colour::rgb(0, 0, 0);
    s.body = Colour::rgb(255, 255, 255);
    s.lights = {
        {towards, Eigen::Vector3f::Zero(), Eigen::Vector3f::Ones(), Eigen::Vector3f::Zero()}};
    s.material = {0, 1, 0, 1};
    s.shading = shading;
    return s;
}

} // namespace

class TestRenderer : public QObject {
    Q_OBJECT

    std::unique_ptr<OffscreenRenderer> m_renderer;

    QImage draw(const scene::Scene &s, const Camera &camera, const RenderStyle &style = bareStyle(),
                int width = kWidth, int height = kHeight)
    {
        std::string error;
        QImage image = m_renderer->render(s, camera.tracked(s), style, width, height, &error);
        if (image.isNull())
            qWarning("%s", error.c_str());
        return image;
    }

    void checkGolden(const QImage &image, const QString &name)
    {
        const QString path = QString(GAITSYM_GOLDEN_DIR) + "/" + name;
        if (qEnvironmentVariableIsSet("GAITSYM_UPDATE_GOLDEN")) {
            QVERIFY(image.save(path));
            qInfo("rewrote the golden image %s", qPrintable(path));
            return;
        }
        QImage golden(path);
        QVERIFY2(!golden.isNull(), qPrintable("missing golden image " + path +
                                              " (GAITSYM_UPDATE_GOLDEN=1 writes it)"));
        golden = golden.convertToFormat(QImage::Format_RGB888);
        const long long differing = test::differingPixels(image, golden);
        const long long allowed = test::allowedDifferingPixels(image);
        if (differing > allowed)
            image.save(QDir::temp().filePath("gaitsym-" + name));
        QVERIFY2(differing <= allowed,
                 qPrintable(QString("%1 pixels differ from %2 (allowed %3); the new picture is %4")
                                .arg(differing)
                                .arg(path)
                                .arg(allowed)
                                .arg(QDir::temp().filePath("gaitsym-" + name))));
    }

private slots:
    void initTestCase()
    {
        std::string error;
        m_renderer = OffscreenRenderer::create(error);
        QVERIFY2(m_renderer, error.c_str());
        qInfo("%s", m_renderer->renderer().description().c_str());
    }

    void cleanupTestCase() { m_renderer.reset(); }

    // The camera's projection worked by hand: the target lands on the image centre, and a
    // point d·tan(fov/2) above it on the top edge.
    void projectionByHand()
    {
        Camera c = sideCamera(10, 40);
        c.target = {1, 2, 3};
        const Eigen::Vector2d centre = c.project(c.target, kWidth, kHeight);
        QVERIFY(std::abs(centre.x() - kWidth / 2.0) < 1e-9);
        QVERIFY(std::abs(centre.y() - kHeight / 2.0) < 1e-9);
        const double up = 10 * std::tan(20 * std::numbers::pi / 180);
        const Eigen::Vector2d top =
            c.project(c.target + Eigen::Vector3d(0, 0, up), kWidth, kHeight);
        QVERIFY(std::abs(top.y()) < 1e-9);
        // Side view from -Y: +X is to the right.
        QVERIFY(c.project(c.target + Eigen::Vector3d(0.1, 0, 0), kWidth, kHeight).x() > kWidth / 2);
        QVERIFY((c.eye() - Eigen::Vector3d(1, -8, 3)).norm() < 1e-12);
        setFrontView(c);
        QVERIFY((c.eye() - Eigen::Vector3d(11, 2, 3)).norm() < 1e-12);
        setTopView(c);
        QVERIFY((c.eye() - Eigen::Vector3d(1, 2, 13)).norm() < 1e-12);
        QVERIFY((c.up() - Eigen::Vector3d(0, 1, 0)).norm() < 1e-12);
    }

    // GaitSym 2014's 114 view presets: unit and distinct, the axis views among them, rings
    // 22.5° apart; each put on the camera gives exactly that eye direction, and a direction
    // between presets snaps to the nearest.
    void viewPresets()
    {
        const auto &presets = viewPresetDirections();
        QCOMPARE(presets.size(), size_t(114));
        for (size_t i = 0; i < presets.size(); ++i) {
            QVERIFY(std::abs(presets[i].norm() - 1) < 1e-12);
            for (size_t j = 0; j < i; ++j)
                QVERIFY((presets[i] - presets[j]).norm() > 0.1);
        }
        // The closest two on the equator are 22.5° apart, as are neighbouring rings.
        const double step = 2 * std::sin(22.5 / 2 * std::numbers::pi / 180);
        int neighbours = 0;
        for (const auto &p : presets)
            neighbours += std::abs((p - Eigen::Vector3d::UnitX()).norm() - step) < 1e-12;
        QCOMPARE(neighbours, 4); // ±22.5° in azimuth and in latitude
        Camera c = sideCamera(4, 30);
        c.target = {1, 2, 3};
        for (const auto &p : presets) {
            setViewFrom(c, p);
            QVERIFY((c.eye() - (c.target + 4 * p)).norm() < 1e-12);
            // The image's up stays perpendicular to the view.
            QVERIFY(std::abs(c.up().dot(p)) < 1e-12);
        }
        for (const Eigen::Vector3d &axis :
             {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 1)})
            QVERIFY((nearestViewPreset(axis) - axis).norm() < 1e-12);
        // 10° above the side view snaps down to it; 15° snaps up to the 22.5° ring.
        const double ten = 10 * std::numbers::pi / 180, fifteen = 15 * std::numbers::pi / 180;
        QVERIFY((nearestViewPreset({0, -std::cos(ten), std::sin(ten)}) - Eigen::Vector3d(0, -1, 0))
                    .norm() < 1e-12);
        const Eigen::Vector3d ring = nearestViewPreset({0, -std::cos(fifteen), std::sin(fifteen)});
        QVERIFY(std::abs(std::asin(ring.z()) * 180 / std::numbers::pi - 22.5) < 1e-9);
        // Straight down: the top view, its up +Y as setTopView's.
        setViewFrom(c, {0, 0, 1});
        QVERIFY((c.up() - Eigen::Vector3d(0, 1, 0)).norm() < 1e-12);
        // With Y up the preset is in Z-up terms: the side view's eye goes to +Z.
        c.yUp = true;
        setViewFrom(c, {0, -1, 0});
        QVERIFY((c.eye() - (c.target + Eigen::Vector3d(0, 0, 4))).norm() < 1e-12);
    }

    // With Y up the same angles turn about Y: the side view's eye is on +Z (Z-up's -Y), up is
    // +Y, and the model's YUp reaches the scene.
    void yUpCamera()
    {
        Camera c = sideCamera(10, 40);
        c.yUp = true;
        QVERIFY((c.eye() - Eigen::Vector3d(0, 0, 10)).norm() < 1e-12);
        QVERIFY((c.up() - Eigen::Vector3d(0, 1, 0)).norm() < 1e-12);
        const Eigen::Vector2d above = c.project({0, 1, 0}, kWidth, kHeight);
        QVERIFY(above.y() < kHeight / 2.0 && std::abs(above.x() - kWidth / 2.0) < 1e-9);
        QTemporaryDir dir;
        auto loaded = loadModel(dir, bodyElement("B", "0 0 0"),
                                test::globalElement("YUp=\"true\"", "0 -9.81 0"));
        QVERIFY(loaded);
        QVERIFY(loaded->builder->build().yUp);
    }

    // Markers: reporters where their body carries them, every position of a visible Vector data
    // target (the next one in time marked), nothing for Visible="false"; contacts with forces.
    void markersAndContacts()
    {
        QTemporaryDir dir;
        const std::string elements =
            "<ENVIRONMENT Plane=\"0 0 1 0\"/>\n" + bodyElement("Ball", "0 0 0.0999") +
            R"xml(<GEOM ID="Foot" Type="Sphere" BodyID="Ball" Position="Ball 0 0 0" Quaternion="Ball 1 0 0 0" Radius="0.1"/>
<REPORTER ID="Tip" Type="Position" BodyID="Ball" Position="Ball 0.1 0 0.2" Quaternion="Ball 1 0 0 0"/>
<DATATARGET ID="Path" Type="Vector" TargetID="Ball" TargetTimes="0.1 0.2" TargetValues="1 2 3 4 5 6"/>
<DATATARGET ID="Hidden" Type="Vector" TargetID="Ball" TargetTimes="0.1" TargetValues="7 8 9" Visible="false"/>
)xml";
        auto loaded = loadModel(dir, elements, test::globalElement("", "0 0 -9.81", "1e-3"));
        QVERIFY(loaded);
        test::run(*loaded->sim, 150);
        const scene::Scene s = loaded->builder->build();
        std::vector<scene::Marker> reporters, targets;
        for (const auto &m : s.markers)
            (m.kind == scene::MarkerKind::Reporter ? reporters : targets).push_back(m);
        QCOMPARE(reporters.size(), size_t(1));
        const Eigen::Vector3d tip = s.bodies[0].pose.toWorld({0.1, 0, 0.2});
        QVERIFY((reporters[0].position - tip).norm() < 1e-12);
        QCOMPARE(targets.size(), size_t(2));
        QCOMPARE(targets[0].kind, scene::MarkerKind::DataTarget);
        QCOMPARE(targets[1].kind, scene::MarkerKind::DataTargetCurrent); // t = 0.15: next is 0.2
        QVERIFY((targets[1].position - Eigen::Vector3d(4, 5, 6)).norm() < 1e-12);
        // The ball rests on the floor: its contacts carry its weight, 9.81 N upwards in all.
        QVERIFY(!s.contacts.empty());
        Eigen::Vector3d total = Eigen::Vector3d::Zero();
        for (const auto &c : s.contacts)
            total += c.force;
        QVERIFY2(std::abs(total.z() - 9.81) < 0.5, qPrintable(QString::number(total.z())));
    }

    // A sphere of radius r at distance d covers a disc of radius f·r/√(d² − r²) pixels, f being
    // the focal length in pixels, (h/2)/tan(fov/2).
    void sphereDisc()
    {
        const double r = 0.5, d = 6, fov = 30;
        scene::Scene s;
        scene::Geom g;
        g.shape = scene::GeomShape::Sphere;
        g.radius = r;
        s.geoms.push_back(g);
        const QImage image = draw(s, sideCamera(d, fov));
        QVERIFY(!image.isNull());
        const Coverage c = coverage(image);
        const double f = kHeight / 2.0 / std::tan(fov / 2 * std::numbers::pi / 180);
        const double predicted = f * r / std::sqrt(d * d - r * r);
        QVERIFY2(std::abs((c.right - c.left + 1) / 2.0 - predicted) <= 2,
                 qPrintable(QString("width radius %1, predicted %2")
                                .arg((c.right - c.left + 1) / 2.0)
                                .arg(predicted)));
        QVERIFY(std::abs((c.bottom - c.top + 1) / 2.0 - predicted) <= 2);
        QVERIFY(std::abs(c.centreX() - kWidth / 2.0) <= 1);
        QVERIFY(std::abs(c.centreY() - kHeight / 2.0) <= 1);
        // The disc's area, π ρ², within the same 2 px on the radius.
        const double area = double(c.count);
        QVERIFY(std::abs(std::sqrt(area / std::numbers::pi) - predicted) <= 2);
    }

    // The 3D cursor: nothing without a position; with one, a white sphere of the cursor
    // radius (0.005 m) there, seen on a black background as sphereDisc's disc.
    void cursorIsAWhiteSphere()
    {
        RenderStyle style = bareStyle();
        style.background = Colour::rgb(0, 0, 0);
        const Camera camera = sideCamera(0.2, 30);
        QImage image = draw(scene::Scene(), camera, style);
        image.invertPixels();
        QVERIFY(coverage(image).empty());
        style.cursorPosition = Eigen::Vector3d(0.01, 0, 0);
        QCOMPARE(style.cursorRadius, 0.005);
        image = draw(scene::Scene(), camera, style);
        // The same picture as a white, opaque sphere geom of that radius there.
        scene::Scene sphere;
        scene::Geom g;
        g.shape = scene::GeomShape::Sphere;
        g.radius = 0.005;
        g.pose.position = *style.cursorPosition;
        sphere.geoms.push_back(g);
        RenderStyle white = style;
        white.cursorPosition.reset();
        white.geom = Colour::rgb(255, 255, 255);
        QCOMPARE(test::differingPixels(image, draw(sphere, camera, white)), 0LL);
        // Lit, it is far from black everywhere on its disc: f·r/√(d² − r²) pixels in radius.
        long long count = 0;
        double sumX = 0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x)
                if (std::max({qRed(image.pixel(x, y)), qGreen(image.pixel(x, y)),
                              qBlue(image.pixel(x, y))}) > 24) {
                    ++count;
                    sumX += x + 0.5;
                }
        const double f = kHeight / 2.0 / std::tan(15 * std::numbers::pi / 180);
        const double predicted = f * 0.005 / std::sqrt(0.2 * 0.2 - 0.005 * 0.005);
        const double radius = std::sqrt(count / std::numbers::pi);
        QVERIFY2(std::abs(radius - predicted) <= 2,
                 qPrintable(QString("radius %1, predicted %2").arg(radius).arg(predicted)));
        QVERIFY(std::abs(sumX / count -
                         camera.project(*style.cursorPosition, kWidth, kHeight).x()) <= 1);
    }

    // Two placeholder boxes side by side, A and B. The selected one is drawn in the selection
    // colour and the other as before; a selection that names no drawn element (another kind, or
    // no ID of the scene) changes nothing; a hidden element is not drawn and the rest are.
    void selectedElementIsTintedAndHiddenOnesAreNotDrawn()
    {
        scene::Scene s;
        scene::Body a;
        a.id = "A";
        a.pose.position = {-0.3, 0, 0};
        a.placeholderSize = {0.2, 0.2, 0.2};
        scene::Body b = a;
        b.id = "B";
        b.pose.position = {0.3, 0, 0};
        s.bodies = {a, b};
        RenderStyle style = bareStyle();
        const Camera camera = sideCamera(3, 30);
        const QImage plain = draw(s, camera, style);
        QVERIFY(!plain.isNull());
        const Eigen::Vector2d atA = camera.project(a.pose.position, kWidth, kHeight);
        const Eigen::Vector2d atB = camera.project(b.pose.position, kWidth, kHeight);
        QVERIFY(std::abs(atA.x() - atB.x()) > 50);
        auto pixel = [](const QImage &image, const Eigen::Vector2d &at) {
            return image.pixel(int(at.x()), int(at.y()));
        };
        QVERIFY(covered(plain, int(atA.x()), int(atA.y())));
        QVERIFY(covered(plain, int(atB.x()), int(atB.y())));
        for (const ElementKey &none :
             {ElementKey{ElementKind::Geom, "A"}, ElementKey{ElementKind::Body, "C"}}) {
            style.selected = none;
            QCOMPARE(test::differingPixels(plain, draw(s, camera, style)), 0LL);
        }

        // The selection colour (orange) in the dim lights: more red than blue, where A was green.
        style.selected = ElementKey{ElementKind::Body, "A"};
        const QImage selected = draw(s, camera, style);
        const QRgb before = pixel(plain, atA), after = pixel(selected, atA);
        QVERIFY2(qRed(after) > qBlue(after) + 40 && qRed(after) > qRed(before) + 40,
                 qPrintable(QString("before %1, after %2").arg(before, 0, 16).arg(after, 0, 16)));
        QCOMPARE(pixel(selected, atB), pixel(plain, atB));

        style.selected.reset();
        style.hidden = {{ElementKind::Body, "A"}};
        const QImage hidden = draw(s, camera, style);
        QVERIFY(!covered(hidden, int(atA.x()), int(atA.y())));
        QCOMPARE(pixel(hidden, atB), pixel(plain, atB));
        // As if A were not in the scene at all.
        scene::Scene onlyB;
        onlyB.bodies = {b};
        style.hidden.clear();
        QCOMPARE(test::differingPixels(hidden, draw(onlyB, camera, style)), 0LL);
    }

    // A mesh body's bounding box projects where the camera matrix says.
    void meshBoundingBox()
    {
        QTemporaryDir dir;
        writeBoxObj(dir.filePath("box.obj"), {0.4, 0.2, 0.6});
        const Eigen::Quaterniond q(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()));
        char quaternion[128];
        std::snprintf(quaternion, sizeof quaternion, "%.17g %.17g %.17g %.17g", q.w(), q.x(), q.y(),
                      q.z());
        auto loaded = loadModel(
            dir, bodyElement("Box", "0.1 0 0.05", "GraphicFile=\"box.obj\"", "0 0 0", quaternion));
        QVERIFY(loaded);
        QCOMPARE(loaded->builder->diagnostics().items().size(), size_t(0));
        const scene::Scene s = loaded->builder->build();
        const Camera camera = sideCamera(4, 30);
        std::vector<Eigen::Vector3d> corners;
        for (int i = 0; i < 8; ++i)
            corners.push_back(
                Eigen::Vector3d(0.1, 0, 0.05) +
                q * Eigen::Vector3d(i & 1 ? 0.2 : -0.2, i & 2 ? 0.1 : -0.1, i & 4 ? 0.3 : -0.3));
        compareBox(coverage(draw(s, camera)), projectedBox(camera, corners));
    }

    // The floor's horizon: looking down by e from anywhere above a plane, the horizon is
    // f·tan(e) pixels above the image centre.
    void horizon()
    {
        scene::Scene s;
        s.planes.push_back({});
        Camera camera = sideCamera(3, 40);
        camera.target = {0, 0, 1};
        camera.elevationDegrees = 10;
        camera.farClip = 5000;
        RenderStyle style = bareStyle();
        style.showFloor = true;
        const QImage image = draw(s, camera, style);
        int firstFloorRow = -1;
        // The floor is pale: any pixel darker than the white sky by more than a few levels.
        for (int y = 0; y < kHeight && firstFloorRow < 0; ++y)
            if (qRed(image.pixel(kWidth / 2, y)) < 240)
                firstFloorRow = y;
        const double f = kHeight / 2.0 / std::tan(20 * std::numbers::pi / 180);
        const double predicted = kHeight / 2.0 - f * std::tan(10 * std::numbers::pi / 180);
        QVERIFY2(
            std::abs(firstFloorRow - predicted) <= 2,
            qPrintable(QString("horizon row %1, predicted %2").arg(firstFloorRow).arg(predicted)));
    }

    // Clockwise="true" on a mesh wound the other way draws the original; without it the mesh
    // is inside out and draws differently.
    void clockwiseRestoresWinding()
    {
        QTemporaryDir dir;
        writeBoxObj(dir.filePath("box.obj"), {0.4, 0.3, 0.5});
        writeBoxObj(dir.filePath("reversed.obj"), {0.4, 0.3, 0.5}, true);
        Camera camera = sideCamera(3, 30);
        camera.azimuthDegrees = 30;
        camera.elevationDegrees = 25;
        auto image = [&](const std::string &attributes) {
            auto loaded = loadModel(dir, bodyElement("Box", "0 0 0", attributes));
            return loaded ? draw(loaded->builder->build(), camera) : QImage();
        };
        const QImage original = image("GraphicFile=\"box.obj\"");
        const QImage restored = image("GraphicFile=\"reversed.obj\" Clockwise=\"true\"");
        const QImage insideOut = image("GraphicFile=\"reversed.obj\"");
        QVERIFY(!original.isNull() && !restored.isNull() && !insideOut.isNull());
        QCOMPARE(test::differingPixels(original, restored), 0LL);
        QVERIFY(test::differingPixels(original, insideOut) > coverage(original).count / 10);
    }

    // BadMesh draws a one-sided mesh from both sides: a triangle facing away is culled without
    // it and drawn with it.
    void badMeshDrawsBothSides()
    {
        QTemporaryDir dir;
        // Anticlockwise seen from +Y: its front faces away from the camera on -Y.
        QVERIFY(writeFile(dir.filePath("sheet.obj"),
                          "v -0.3 0 -0.3\nv 0.3 0 -0.3\nv 0 0 0.3\nf 1 3 2\n"));
        const Camera camera = sideCamera(3, 30);
        auto pixels = [&](const std::string &attributes) {
            auto loaded = loadModel(dir, bodyElement("Sheet", "0 0 0", attributes));
            return loaded ? coverage(draw(loaded->builder->build(), camera)).count : -1LL;
        };
        QCOMPARE(pixels("GraphicFile=\"sheet.obj\""), 0LL);
        const long long both = pixels("GraphicFile=\"sheet.obj\" BadMesh=\"true\"");
        // The triangle's area is 0.18 m² at 3 m: about 0.18 f²/9 pixels.
        const double f = kHeight / 2.0 / std::tan(15 * std::numbers::pi / 180);
        QVERIFY2(std::abs(both - 0.18 * f * f / 9) < 0.05 * 0.18 * f * f / 9,
                 qPrintable(QString("%1 pixels, predicted %2").arg(both).arg(0.18 * f * f / 9)));
    }

    // VerticesAsSpheresRadius draws each vertex as a sphere instead of the faces: four far-apart
    // vertices make four discs of the radius the camera predicts, f·r/√(d² − r²) each.
    void verticesAsSpheres()
    {
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("points.obj"), "v -0.6 0 -0.4\nv 0.6 0 -0.4\nv -0.6 0 0.4\n"
                                                      "v 0.6 0 0.4\nf 1 2 4\nf 1 4 3\n"));
        const double r = 0.05, d = 5;
        auto loaded =
            loadModel(dir, bodyElement("Dots", "0 0 0",
                                       "GraphicFile=\"points.obj\" "
                                       "VerticesAsSpheresRadius=\"0.05\" BadMesh=\"true\""));
        QVERIFY(loaded);
        const Coverage c = coverage(draw(loaded->builder->build(), sideCamera(d, 30)));
        const double f = kHeight / 2.0 / std::tan(15 * std::numbers::pi / 180);
        const double rho = f * r / std::sqrt(d * d - r * r);
        const double predicted = 4 * std::numbers::pi * rho * rho;
        QVERIFY2(std::abs(c.count - predicted) < 0.15 * predicted,
                 qPrintable(QString("%1 pixels, predicted %2").arg(c.count).arg(predicted)));
        // The faces themselves are not drawn: the middle of the quad is background.
        QVERIFY(
            !covered(draw(loaded->builder->build(), sideCamera(d, 30)), kWidth / 2, kHeight / 2));
    }

    // Scale (three values) stretches the mesh about the body origin, then Offset moves it in
    // the body frame: a unit cube with Scale="2 1 0.5" Offset="0.3 0 0.1" spans x in
    // [-0.7, 1.3], y in [-0.5, 0.5], z in [-0.15, 0.35] about the COM.
    void scaleAndOffset()
    {
        QTemporaryDir dir;
        writeBoxObj(dir.filePath("cube.obj"), {1, 1, 1});
        auto loaded = loadModel(dir, bodyElement("Cube", "0.2 0 0.4",
                                                 "GraphicFile=\"cube.obj\" Scale=\"2 1 0.5\" "
                                                 "Offset=\"0.3 0 0.1\""));
        QVERIFY(loaded);
        const scene::Scene s = loaded->builder->build();
        QVERIFY(s.bodies.at(0).mesh);
        const Eigen::AlignedBox3d &bounds = s.bodies[0].mesh->bounds;
        QVERIFY((bounds.min() - Eigen::Vector3d(-0.7, -0.5, -0.15)).norm() < 1e-6);
        QVERIFY((bounds.max() - Eigen::Vector3d(1.3, 0.5, 0.35)).norm() < 1e-6);
        const Camera camera = sideCamera(8, 30);
        std::vector<Eigen::Vector3d> corners;
        for (int i = 0; i < 8; ++i)
            corners.push_back(Eigen::Vector3d(0.2, 0, 0.4) + Eigen::Vector3d(i & 1 ? 1.3 : -0.7,
                                                                             i & 2 ? 0.5 : -0.5,
                                                                             i & 4 ? 0.35 : -0.15));
        compareBox(coverage(draw(s, camera)), projectedBox(camera, corners));
        // One value scales uniformly.
        auto uniform =
            loadModel(dir, bodyElement("Cube", "0 0 0", "GraphicFile=\"cube.obj\" Scale=\"0.5\""));
        QVERIFY(uniform);
        const Eigen::AlignedBox3d &b = uniform->builder->build().bodies.at(0).mesh->bounds;
        QVERIFY((b.max() - Eigen::Vector3d(0.25, 0.25, 0.25)).norm() < 1e-6);
    }

    // With X tracking a body moving along X stays on the image's centre column; moving up as
    // well, it leaves the centre row, which full follow keeps too.
    void trackingKeepsTheBodyCentred()
    {
        QTemporaryDir dir;
        const std::string elements =
            bodyElement("Sled", "0 0 0", "", "2 0 0.5") + "<INTERFACE TrackBodyID=\"Sled\"/>\n";
        auto loaded = loadModel(dir, elements, test::globalElement("", "0 0 0", "1e-3"));
        QVERIFY(loaded);
        Camera x = sideCamera(6, 30);
        x.tracking = Tracking::FollowX;
        Camera full = x;
        full.tracking = Tracking::Follow;
        Camera fixed = x;
        fixed.tracking = Tracking::None;
        double worstX = 0, worstFull = 0, driftY = 0, fixedDrift = 0;
        for (int frame = 0; frame <= 10; ++frame) {
            const scene::Scene s = loaded->builder->build();
            const Coverage cx = coverage(draw(s, x)), cf = coverage(draw(s, full));
            QVERIFY(!cx.empty() && !cf.empty());
            worstX = std::max(worstX, std::abs(cx.centreX() - kWidth / 2.0));
            driftY = std::max(driftY, std::abs(cx.centreY() - kHeight / 2.0));
            worstFull = std::max({worstFull, std::abs(cf.centreX() - kWidth / 2.0),
                                  std::abs(cf.centreY() - kHeight / 2.0)});
            const Coverage still = coverage(draw(s, fixed));
            fixedDrift = still.empty()
                             ? 1e9
                             : std::max(fixedDrift, std::abs(still.centreX() - kWidth / 2.0));
            test::run(*loaded->sim, 100); // 0.1 s: 0.2 m along X, 0.05 m up
        }
        QVERIFY2(worstX <= 2, qPrintable(QString("X tracking: %1 px off centre").arg(worstX)));
        QVERIFY2(worstFull <= 2, qPrintable(QString("full follow: %1 px off").arg(worstFull)));
        QVERIFY(driftY > 20);     // X tracking does not follow height
        QVERIFY(fixedDrift > 50); // and without tracking the body leaves the centre
    }

    // A GraphicFile that does not exist, or is not a mesh, is a located warning and the body
    // is drawn as a box of its mass and inertia.
    void missingOrBadMeshIsAWarningAndABox()
    {
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("junk.obj"), "this is not a mesh\n\x01\x02\x03"));
        for (const char *file : {"nothere.obj", "junk.obj"}) {
            auto loaded = loadModel(
                dir, bodyElement("Bone", "0 0 0", std::string("GraphicFile=\"") + file + "\""));
            QVERIFY(loaded);
            const DiagnosticList &d = loaded->builder->diagnostics();
            QCOMPARE(d.items().size(), size_t(1));
            const std::string text = d.formatAll();
            QVERIFY2(text.find("model.xml:") != std::string::npos &&
                         text.find("GraphicFile") != std::string::npos &&
                         text.find("Bone") != std::string::npos &&
                         text.find("drawn as a box") != std::string::npos,
                     text.c_str());
            QCOMPARE(d.items()[0].location.line, 5);
            const scene::Scene s = loaded->builder->build();
            QVERIFY(!s.bodies.at(0).mesh);
            // MOI 0.02 on each axis for 1 kg: a cube of edge √(6 × 0.02) = 0.346 m.
            QVERIFY(std::abs(s.bodies[0].placeholderSize.x() - std::sqrt(0.12)) < 1e-9);
            QVERIFY(coverage(draw(s, sideCamera())).count > 1000);
        }
    }

    // A mesh file used by two bodies is read once.
    void meshesAreReadOncePerFile()
    {
        QTemporaryDir dir;
        writeBoxObj(dir.filePath("bone.obj"), {0.1, 0.1, 0.4});
        MeshCache cache;
        auto loaded = loadModel(dir,
                                bodyElement("Left", "0 0.2 0", "GraphicFile=\"bone.obj\"") +
                                    bodyElement("Right", "0 -0.2 0", "GraphicFile=\"bone.obj\""),
                                test::globalElement("", "0 0 0"), &cache);
        QVERIFY(loaded);
        QCOMPARE(cache.size(), size_t(1));
        const scene::Scene s = loaded->builder->build();
        QVERIFY(s.bodies.at(0).mesh && s.bodies.at(1).mesh);
    }

    // The same pictures at any size: a sphere's disc scales with the image height.
    void sizeIndependence()
    {
        scene::Scene s;
        scene::Geom g;
        g.radius = 0.5;
        s.geoms.push_back(g);
        const Coverage small = coverage(draw(s, sideCamera(6), bareStyle(), 320, 240));
        const Coverage large = coverage(draw(s, sideCamera(6), bareStyle(), 1280, 960));
        QVERIFY(std::abs((large.right - large.left + 1) - 4.0 * (small.right - small.left + 1)) <=
                6);
    }

    // Smooth shading worked by hand: a sphere mesh of 360 triangles, lit by one light from the
    // left and the front, drawn smooth, has along the row through its centre the level
    // 255·max(n·l, 0) of the true sphere's normal n where each pixel's ray meets it, within 6
    // levels, and no step between neighbouring pixels of more than 4 levels (the true slope is
    // under 2.5 levels a pixel there); drawn flat, the same mesh steps by tens of levels at the
    // facets' edges.
    void smoothShadingFollowsTheCosine()
    {
        const double r = 1, d = 6;
        const int w = 960, h = 720;
        scene::Scene s;
        scene::Body body;
        body.mesh = coarseSphere(r, 10, 20);
        QCOMPARE(body.mesh->triangles.size(), size_t(360));
        s.bodies.push_back(body);
        const Eigen::Vector3d l = Eigen::Vector3d(-1, -1, 0).normalized();
        const Camera camera = sideCamera(d, 30);
        const QImage smooth = draw(s, camera, oneLightStyle(l, Shading::Smooth), w, h);
        const QImage flat = draw(s, camera, oneLightStyle(l, Shading::Flat), w, h);
        QVERIFY(!smooth.isNull() && !flat.isNull());
        // The disc's radius in pixels (sphereDisc); the row through the centre, keeping 10% of
        // the radius from the rim and where the cosine is over 0.05.
        const double f = h / 2.0 / std::tan(15 * std::numbers::pi / 180);
        const double disc = f * r / std::sqrt(d * d - r * r);
        const int y = h / 2;
        int worst = 0, steepest = 0, flatSteepest = 0, previous = -1, flatPrevious = -1;
        for (int x = int(w / 2.0 - 0.9 * disc); x < int(w / 2.0 + 0.9 * disc); ++x) {
            const Ray ray = pixelRay(camera, x + 0.5, y + 0.5, w, h);
            // The ray meets the true sphere at t = −b − √(b² − c) (a unit direction).
            const double b = ray.origin.dot(ray.direction), c = ray.origin.squaredNorm() - r * r;
            if (b * b - c <= 0)
                continue;
            const Eigen::Vector3d n =
                (ray.origin + (-b - std::sqrt(b * b - c)) * ray.direction).normalized();
            const double cosine = n.dot(l);
            if (cosine < 0.05) {
                previous = flatPrevious = -1;
                continue;
            }
            const int level = qGreen(smooth.pixel(x, y)), flatLevel = qGreen(flat.pixel(x, y));
            worst = std::max(worst, int(std::abs(level - 255 * cosine)));
            if (previous >= 0) {
                steepest = std::max(steepest, std::abs(level - previous));
                flatSteepest = std::max(flatSteepest, std::abs(flatLevel - flatPrevious));
            }
            previous = level;
            flatPrevious = flatLevel;
        }
        qInfo("smooth: %d levels from the cosine at worst, steps of %d at most; flat: steps of %d",
              worst, steepest, flatSteepest);
        QVERIFY2(worst <= 6, qPrintable(QString("%1 levels from the cosine").arg(worst)));
        QVERIFY2(steepest <= 4, qPrintable(QString("a step of %1 levels").arg(steepest)));
        QVERIFY2(flatSteepest >= 20, qPrintable(QString("flat: steps of %1").arg(flatSteepest)));
    }

    // Normals for smooth shading: a vertex shared by faces within the crease angle gets their
    // area-weighted mean; across a sharper edge each side keeps its own (a box stays a box).
    void creaseAngleKeepsHardEdges()
    {
        // Two triangles folded by 30° along the X axis, and a cube corner's three faces at 90°.
        const float c = float(std::cos(std::numbers::pi / 6)),
                    s = float(std::sin(std::numbers::pi / 6));
        const std::vector<Eigen::Vector3f> fold = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -c, s}};
        const std::vector<std::array<std::uint32_t, 3>> triangles = {{0, 1, 2}, {0, 3, 1}};
        const ShadedMesh smooth = withSmoothNormals(fold, triangles, 40);
        QCOMPARE(smooth.positions.size(), size_t(4)); // shared: one normal per vertex
        const Eigen::Vector3f mean = Eigen::Vector3f(0, s, 1 + c).normalized();
        QVERIFY((smooth.normals[smooth.indices[0]] - mean).norm() < 1e-5f);
        const ShadedMesh hard = withSmoothNormals(fold, triangles, 20);
        QCOMPARE(hard.positions.size(), size_t(6)); // the fold's two vertices split
        QVERIFY((hard.normals[hard.indices[0]] - Eigen::Vector3f::UnitZ()).norm() < 1e-5f);
        QVERIFY((hard.normals[hard.indices[3]] - Eigen::Vector3f(0, s, c)).norm() < 1e-5f);
    }

    // A box at a known height casts its shadow where the light's direction puts it: seen from
    // above, the dark patch on the floor is the box's corners moved along −l to the floor,
    // p − (p_z / l_z) l, projected by the camera (within 2 px), away from the box itself.
    void shadowFallsWhereTheLightPutsIt()
    {
        scene::Scene s;
        s.planes.push_back({});
        scene::Body box;
        box.pose.position = {0, 0, 0.5};
        box.placeholderSize = Eigen::Vector3d::Constant(0.2);
        s.bodies.push_back(box);
        const Eigen::Vector3d l = Eigen::Vector3d(0.5, 0.3, 1).normalized();
        RenderStyle style = bareStyle();
        style.showFloor = true;
        style.floor = style.floorGrid = Colour::rgb(200, 200, 200);
        style.lights = {
            {l, Eigen::Vector3f::Constant(0.5f), Eigen::Vector3f::Ones(), Eigen::Vector3f::Zero()}};
        style.material.specular = 0;
        style.shadows = true;
        Camera camera = sideCamera(3, 30);
        camera.elevationDegrees = 90;
        const QImage image = draw(s, camera, style);
        QVERIFY(!image.isNull());
        // Shadow: grey pixels much darker than the lit floor; the box is green.
        const int floorLevel = qRed(image.pixel(5, 5));
        Coverage shadow;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const QRgb p = image.pixel(x, y);
                if (qRed(p) < floorLevel - 40 && std::abs(qGreen(p) - qRed(p)) < 10) {
                    shadow.left = std::min(shadow.left, x);
                    shadow.right = std::max(shadow.right, x);
                    shadow.top = std::min(shadow.top, y);
                    shadow.bottom = std::max(shadow.bottom, y);
                    ++shadow.count;
                }
            }
        std::vector<Eigen::Vector3d> corners;
        for (int i = 0; i < 8; ++i) {
            const Eigen::Vector3d p =
                box.pose.position +
                Eigen::Vector3d(i & 1 ? 0.1 : -0.1, i & 2 ? 0.1 : -0.1, i & 4 ? 0.1 : -0.1);
            corners.push_back(p - p.z() / l.z() * l);
        }
        compareBox(shadow, projectedBox(camera, corners));
        // Without shadows, none.
        style.shadows = false;
        const QImage none = draw(s, camera, style);
        QVERIFY(test::differingPixels(image, none) >= shadow.count * 9 / 10);
    }

    // The default framing of a known scene: a box body and a sphere geom seen from the front
    // left and above. Every corner of their bounds projects inside the frame less a margin of
    // (1 − kFramingFill)/2 of its height and width, and touches that margin on one side
    // (within 1 px); what is drawn lies inside.
    void defaultFramingFillsTheFrame()
    {
        scene::Scene s;
        scene::Body body;
        body.pose.position = {0.3, -0.1, 0.9};
        body.placeholderSize = {0.4, 0.3, 1.2};
        s.bodies.push_back(body);
        scene::Geom g;
        g.radius = 0.15;
        g.pose.position = {-0.4, 0.2, 0.15};
        s.geoms.push_back(g);
        const RenderStyle style = bareStyle();
        const Eigen::AlignedBox3d bounds = sceneBounds(s, style);
        Camera camera = sideCamera(50, 30);
        camera.azimuthDegrees = 30;
        camera.elevationDegrees = 15;
        frameBox(camera, bounds, double(kWidth) / kHeight);
        QVERIFY((camera.target - bounds.center()).norm() < 1e-12);
        std::vector<Eigen::Vector3d> corners;
        for (int i = 0; i < 8; ++i)
            corners.push_back(bounds.corner(Eigen::AlignedBox3d::CornerType(i)));
        const QRectF box = projectedBox(camera, corners);
        const double mx = (1 - kFramingFill) / 2 * kWidth, my = (1 - kFramingFill) / 2 * kHeight;
        const double slack = std::min({box.left() - mx, kWidth - mx - box.right(), box.top() - my,
                                       kHeight - my - box.bottom()});
        QVERIFY2(slack > -1e-3 && slack < 1,
                 qPrintable(QString("the nearest edge is %1 px inside the margin").arg(slack)));
        const Coverage drawn = coverage(draw(s, camera, style));
        QVERIFY(!drawn.empty());
        QVERIFY(drawn.left >= box.left() - 1 && drawn.right + 1 <= box.right() + 1);
        QVERIFY(drawn.top >= box.top() - 1 && drawn.bottom + 1 <= box.bottom() + 1);
        // The model spans most of the frame's height or width.
        QVERIFY(std::max((drawn.bottom - drawn.top) / double(kHeight),
                         (drawn.right - drawn.left) / double(kWidth)) > 0.6);
    }

    // A fixed scene: a mesh body, each geom type, a wrapped muscle, a reporter and the floor,
    // against its committed golden images in GaitSym 2014's look and in the default one.
    void goldenScene()
    {
        QTemporaryDir dir;
        writeBoxObj(dir.filePath("bone.obj"), {0.5, 0.12, 0.12});
        const std::string elements =
            "<ENVIRONMENT Plane=\"0 0 1 0\"/>\n" +
            bodyElement("Thigh", "0 0 0.5", "GraphicFile=\"bone.obj\"") +
            bodyElement("Shank", "0.5 0 0.3", "", "0 0 0", "0.9238795 0 0.3826834 0",
                        "0.001 0.004 0.004 0 0 0") +
            R"xml(<JOINT ID="Knee" Type="Hinge" Body1ID="Thigh" Body2ID="Shank" HingeAnchor="World 0.25 0 0.5" HingeAxis="World 0 1 0"/>
<GEOM ID="Ball" Type="Sphere" BodyID="Shank" Position="Shank 0.2 0 0" Quaternion="Shank 1 0 0 0" Radius="0.08"/>
<GEOM ID="Pill" Type="CappedCylinder" BodyID="Thigh" Position="Thigh -0.2 0.1 0.1" Quaternion="Thigh 0.7071068 0.7071068 0 0" Radius="0.04" Length="0.15"/>
<GEOM ID="Block" Type="Box" BodyID="Thigh" Position="Thigh -0.3 0 -0.15" Quaternion="Thigh 1 0 0 0" Dimensions="0.1 0.2 0.1"/>
<MUSCLE ID="Wrapped" Type="MinettiAlexander" PCA="0.0004" FibreLength="0.25" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"
 Strap="CylinderWrap" OriginBodyID="Thigh" Origin="Thigh -0.1 -0.08 0.08" InsertionBodyID="Shank" Insertion="Shank 0.05 -0.08 -0.06"
 CylinderBodyID="Thigh" CylinderPosition="Thigh 0.25 -0.08 0" CylinderRadius="-0.06" CylinderQuaternion="Thigh 0.7071068 0.7071068 0 0"/>
<REPORTER ID="Marker" Type="Position" BodyID="Shank" Position="Shank -0.1 -0.1 0" Quaternion="Shank 1 0 0 0"/>
)xml";
        auto loaded = loadModel(dir, elements);
        QVERIFY(loaded);
        QCOMPARE(loaded->builder->diagnostics().items().size(), size_t(0));
        const scene::Scene s = loaded->builder->build();
        QCOMPARE(s.muscles.at(0).cylinders.size(), size_t(1));
        QVERIFY(s.muscles[0].path.size() > 2); // the strap wraps at the start
        Camera camera = sideCamera(2.2, 30);
        camera.target = {0.25, 0, 0.35};
        camera.azimuthDegrees = 25;
        camera.elevationDegrees = 15;
        RenderStyle style = RenderStyle::gaitsym2014();
        style.strapRadius = 0.01;
        style.reporterRadius = 0.02;
        const QImage image = draw(s, camera, style);
        QVERIFY(!image.isNull());
        checkGolden(image, "scene.png");
        // The same scene in the default look: smooth, ivory, shadowed, under a sky.
        RenderStyle publication;
        publication.strapRadius = 0.01;
        publication.reporterRadius = 0.02;
        checkGolden(draw(s, camera, publication), "scene-default.png");
    }
};

QTEST_APPLESS_MAIN(TestRenderer)
#include "tst_renderer.moc"
