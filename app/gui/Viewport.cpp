// SPDX-License-Identifier: GPL-3.0-or-later
// Viewport: QOpenGLWidget around the renderer.
#include "Viewport.h"

#include "Bounds.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <cmath>

namespace gaitsym::gui {

namespace {

void *resolve(const char *name, void *context)
{
    return reinterpret_cast<void *>(static_cast<QOpenGLContext *>(context)->getProcAddress(name));
}

} // namespace

Viewport::Viewport(QWidget *parent) : QOpenGLWidget(parent)
{
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    m_camera.fieldOfViewDegrees = 30;
    m_camera.distance = 5;
    m_camera.nearClip = 0.05;
    m_camera.farClip = 500;
    m_camera.tracking = render::Tracking::FollowX;
    m_camera.elevationDegrees = 10;
}

Viewport::~Viewport()
{
    cleanup();
}

void Viewport::cleanup()
{
    if (!m_renderer.initialised() || !context())
        return;
    makeCurrent();
    m_renderer.release();
    doneCurrent();
}

void Viewport::initializeGL()
{
    std::string error;
    if (!m_renderer.initialise(resolve, context(), error))
        m_error = QString::fromStdString(error);
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::cleanup);
}

void Viewport::setSamples(int samples)
{
    if (context())
        return;
    QSurfaceFormat f = format();
    f.setSamples(samples);
    setFormat(f);
}

QString Viewport::glDescription() const
{
    return QString::fromStdString(m_renderer.description());
}

void Viewport::setScene(std::shared_ptr<const scene::Scene> scene)
{
    m_scene = std::move(scene);
    update();
}

void Viewport::setCamera(const render::Camera &camera)
{
    m_camera = camera;
    emit cameraChanged();
    update();
}

render::Camera Viewport::drawnCamera() const
{
    return m_scene ? m_camera.tracked(*m_scene) : m_camera;
}

void Viewport::frameScene()
{
    if (!m_scene)
        return;
    // Where the drawn meshes, boxes and geoms are (a body's mesh need not be near its origin).
    const Eigen::AlignedBox3d box = render::sceneBounds(*m_scene, m_style);
    if (box.isEmpty())
        return;
    m_camera.yUp = m_scene->yUp || m_preferYUp;
    render::frameBox(m_camera, box, double(std::max(1, width())) / std::max(1, height()));
    if (m_scene->trackBodyPosition)
        m_camera.trackingOffset = m_camera.target.x() - m_scene->trackBodyPosition->x();
    emit cameraChanged();
    update();
}

double Viewport::drawnCursorRadius(int heightInPixels) const
{
    // At least kMinCursorPixels on the screen at the cursor's depth, so that it can be seen
    // however far the camera is.
    if (!m_style.cursorPosition || heightInPixels <= 0)
        return m_style.cursorRadius;
    const render::Camera camera = drawnCamera();
    const Eigen::Vector3d forward = (camera.target - camera.eye()).normalized();
    const double depth = std::max((*m_style.cursorPosition - camera.eye()).dot(forward), 0.0);
    const double metresPerPixel =
        2 * depth * std::tan(camera.fieldOfViewDegrees * M_PI / 360.0) / heightInPixels;
    return std::max(m_style.cursorRadius, kMinCursorPixels * devicePixelRatioF() * metresPerPixel);
}

void Viewport::paintGL()
{
    const qreal ratio = devicePixelRatioF();
    const int w = int(std::lround(width() * ratio)), h = int(std::lround(height() * ratio));
    if (!m_renderer.initialised())
        return; // glError() says why; the window reports it
    static const scene::Scene empty;
    const scene::Scene &s = m_scene ? *m_scene : empty;
    render::RenderStyle style = m_style;
    style.cursorRadius = drawnCursorRadius(h);
    m_renderer.draw(s, m_camera.tracked(s), style, w, h);
    ++m_framesDrawn;
}

void Viewport::mousePressEvent(QMouseEvent *event)
{
    m_lastMouse = event->position().toPoint();
    m_pressPosition = event->position();
    m_dragged = false;
    m_picking = event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier);
    if (!m_picking)
        return;
    if (const auto pick = pickAt(event->position()))
        placeCursor(pick->world, QString::fromStdString(pick->bodyId));
    else
        emit pickMissed();
}

void Viewport::mouseMoveEvent(QMouseEvent *event)
{
    if (m_picking)
        return;
    if ((event->position() - m_pressPosition).manhattanLength() >=
        QApplication::startDragDistance())
        m_dragged = true;
    const QPoint p = event->position().toPoint();
    const QPoint d = p - m_lastMouse;
    m_lastMouse = p;
    if (event->buttons() & Qt::LeftButton) {
        m_camera.azimuthDegrees -= 0.4 * d.x();
        m_camera.elevationDegrees =
            std::clamp(m_camera.elevationDegrees + 0.4 * d.y(), -90.0, 90.0);
    } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
        // The target follows the mouse in the plane through it facing the camera.
        const double perPixel = 2 * m_camera.distance *
                                std::tan(m_camera.fieldOfViewDegrees * M_PI / 360.0) /
                                std::max(1, height());
        const Eigen::Vector3d forward = (m_camera.target - m_camera.eye()).normalized();
        const Eigen::Vector3d right = forward.cross(m_camera.up()).normalized();
        const Eigen::Vector3d shift = perPixel * (-d.x() * right + d.y() * m_camera.up());
        m_camera.target += shift;
    } else {
        return;
    }
    emit cameraChanged();
    update();
}

void Viewport::mouseReleaseEvent(QMouseEvent *event)
{
    // A click rather than the end of an orbit: the element under the mouse is chosen.
    if (event->button() != Qt::LeftButton || m_picking || m_dragged)
        return;
    if (const auto pick = elementAt(event->position()))
        emit elementClicked(pick->element);
}

void Viewport::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    m_camera.distance = std::clamp(m_camera.distance * std::pow(0.9, steps), 1e-3, 1e5);
    m_camera.nearClip = m_camera.distance / 100;
    m_camera.farClip = m_camera.distance * 100;
    emit cameraChanged();
    update();
}

std::optional<render::Pick> Viewport::pickAt(const QPointF &position) const
{
    if (!m_scene)
        return std::nullopt;
    // The picture is drawn in device pixels: the ray goes through the centre of the device
    // pixel under the mouse, in the camera as drawn.
    const qreal ratio = devicePixelRatioF();
    const int w = int(std::lround(width() * ratio)), h = int(std::lround(height() * ratio));
    const render::Ray ray = render::pixelRay(drawnCamera(), (position.x() + 0.5) * ratio,
                                             (position.y() + 0.5) * ratio, w, h);
    return render::pickBody(*m_scene, ray, m_style);
}

std::optional<render::ElementPick> Viewport::elementAt(const QPointF &position) const
{
    if (!m_scene)
        return std::nullopt;
    const qreal ratio = devicePixelRatioF();
    const int w = int(std::lround(width() * ratio)), h = int(std::lround(height() * ratio));
    const render::Camera camera = drawnCamera();
    const render::Ray ray =
        render::pixelRay(camera, (position.x() + 0.5) * ratio, (position.y() + 0.5) * ratio, w, h);
    // kClickPixels at a distance d along the ray span this many metres per metre of d.
    const double slack = kClickPixels * ratio * 2 *
                         std::tan(camera.fieldOfViewDegrees * M_PI / 360.0) / std::max(1, h);
    return render::pickElement(*m_scene, ray, m_style, slack);
}

void Viewport::placeCursor(const Eigen::Vector3d &world, const QString &bodyId)
{
    m_style.cursorPosition = world;
    m_cursorBody = bodyId;
    emit cursorMoved();
    update();
}

void Viewport::keyPressEvent(QKeyEvent *event)
{
    // GaitSym 2014: +Nudge along the axis, −Nudge with any modifier; S snaps to the grid.
    const Eigen::Vector3d cursor = m_style.cursorPosition.value_or(Eigen::Vector3d::Zero());
    const Qt::KeyboardModifiers any =
        Qt::ShiftModifier | Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier;
    const double step = (event->modifiers() & any) ? -m_nudge : m_nudge;
    Eigen::Vector3d moved = cursor;
    switch (event->key()) {
    case Qt::Key_X:
        moved.x() += step;
        break;
    case Qt::Key_Y:
        moved.y() += step;
        break;
    case Qt::Key_Z:
        moved.z() += step;
        break;
    case Qt::Key_S:
        if (m_nudge > 0)
            for (int i = 0; i < 3; ++i)
                moved[i] = std::round(moved[i] / m_nudge) * m_nudge;
        break;
    default:
        QOpenGLWidget::keyPressEvent(event);
        return;
    }
    placeCursor(moved, m_cursorBody);
}

} // namespace gaitsym::gui
