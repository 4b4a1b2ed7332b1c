// Viewport: the OpenGL view of the main window. It draws the latest Scene snapshot with the
// shared renderer, and turns the mouse into camera moves: left drag orbits, right drag pans,
// the wheel zooms.
#pragma once

#include "Camera.h"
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

    // Y up for models that do not set GLOBAL YUp (the preference).
    void setPreferYUp(bool yUp) { m_preferYUp = yUp; }
    // Aims the camera at the scene's bodies from the current direction.
    void frameScene();

signals:
    void cameraChanged();

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;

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
};

} // namespace gaitsym::gui
