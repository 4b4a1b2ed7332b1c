// SPDX-License-Identifier: GPL-3.0-or-later
// Viewport: the OpenGL view of the main window. It draws the latest Scene snapshot with the
// shared renderer, and turns the mouse into camera moves: left drag orbits, right drag pans,
// the wheel zooms. Shift + left click puts the 3D cursor on the body under the mouse; X, Y and Z
// nudge it along the world axes (any modifier: backwards) and S snaps it to the nudge grid. A
// left click without a drag picks the body, geom, muscle or marker under the mouse (the window
// selects it).
#pragma once

#include "Camera.h"
#include "Picking.h"
#include "RenderStyle.h"
#include "Renderer.h"
#include "scene/Scene.h"

#include <QOpenGLWidget>

#include <memory>

namespace gaitsym::gui {

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit Viewport(QWidget *parent = nullptr);
    ~Viewport() override;

    void setScene(std::shared_ptr<const scene::Scene> scene);
    std::shared_ptr<const scene::Scene> currentScene() const { return m_scene; }
    render::Camera &camera() { return m_camera; }
    void setCamera(const render::Camera &camera);
    render::RenderStyle &style() { return m_style; }
    // The camera as drawn (tracking applied to the current scene).
    render::Camera drawnCamera() const;
    // Renderer problems (no OpenGL 3.3 core, shaders), or empty.
    const QString &glError() const { return m_error; }
    QString glDescription() const;
    int framesDrawn() const { return m_framesDrawn; }

    // Multisampling: samples per pixel. Takes effect before the view is first shown (the
    // OpenGL context is made then), so a change applies from the next start.
    void setSamples(int samples);
    // Y up for models that do not set GLOBAL YUp (the preference).
    void setPreferYUp(bool yUp) { m_preferYUp = yUp; }
    // Aims the camera at the scene's drawn bodies and geoms from the current direction.
    void frameScene();
    // The 3D cursor's radius as drawn: the CursorRadius preference, but never under
    // kMinCursorPixels on a picture of this height (device pixels).
    static constexpr double kMinCursorPixels = 8;
    double drawnCursorRadius(int heightInPixels) const;

    // The 3D cursor (world coordinates), when placed, and the ID of the body last picked.
    std::optional<Eigen::Vector3d> cursorPosition() const { return m_style.cursorPosition; }
    const QString &cursorBody() const { return m_cursorBody; }
    void placeCursor(const Eigen::Vector3d &world, const QString &bodyId);
    // What Shift + click at this widget point would pick in the current scene.
    std::optional<render::Pick> pickAt(const QPointF &position) const;
    // What a plain click at this widget point would pick: muscles and markers within
    // kClickPixels of the mouse.
    static constexpr double kClickPixels = 4;
    std::optional<render::ElementPick> elementAt(const QPointF &position) const;
    // The distance X, Y and Z move the cursor, and its grid for S (GaitSym 2014's Nudge).
    double nudge() const { return m_nudge; }
    void setNudge(double nudge) { m_nudge = nudge; }

signals:
    void cameraChanged();
    // The cursor was placed by a pick or moved by a key.
    void cursorMoved();
    // A Shift + click that met no body.
    void pickMissed();
    // A left click (no drag, no Shift) on a drawn element.
    void elementClicked(const gaitsym::render::ElementKey &element);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    void cleanup();

    render::Renderer m_renderer;
    std::shared_ptr<const scene::Scene> m_scene;
    render::Camera m_camera;
    render::RenderStyle m_style;
    QString m_error;
    QPoint m_lastMouse;
    int m_framesDrawn = 0;
    bool m_preferYUp = false;
    QString m_cursorBody;
    double m_nudge = 0.005;
    bool m_picking = false; // the press was a pick: no orbit until the next press
    QPointF m_pressPosition; // where the left button went down
    bool m_dragged = false;  // the mouse moved far enough since then to be a drag
};

} // namespace gaitsym::gui
