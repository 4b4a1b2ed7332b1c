// SPDX-License-Identifier: GPL-3.0-or-later
// Preferences: the desktop application's settings, kept with QSettings under GaitSym 2014's
// key names where it had them (behaviour notes 5.3), with its defaults.
#pragma once

#include "RenderStyle.h"

#include <QColor>
#include <QDialog>
#include <QString>

class QSettings;
class QFormLayout;

namespace gaitsym::gui {

struct Preferences {
    bool yUp = false;     // YUp: the up axis when the model does not say
    QString graphicsPath; // GraphicsPath: searched first for meshes
    // Bodies ivory, as bone (GaitSym 2014: green).
    QColor background{255, 255, 255}, body{232, 222, 200}, strap{255, 0, 0}, geom{255, 255, 0, 128},
        reporter{255, 128, 0}, floor{205, 205, 200};
    double jointAxisSize = 0.05; // JointX
    double geomForceScale = 0.00001;
    double strapRadius = 0.005;    // StrapRadius
    double cursorRadius = 0.005;   // CursorRadius
    double nudge = 0.005;          // Nudge: the 3D cursor's key step
    double cameraFieldOfView = 30; // DefaultCameraFoV (GaitSym 2014: 5)
    int stride = 100;              // MovieSkip: steps between displayed frames
    double recordFps = 30;         // frames per simulated second when recording
    int imageWidth = 1280, imageHeight = 720;
    QString moviePath = "Movie"; // MoviePath: under the model's folder unless absolute
    double bodyOpacity = 1;      // BodyOpacity: 1 opaque; less shows what is inside bodies
    double plotInterval = 1e-3;  // PlotInterval: simulated seconds between plotted samples
    bool smoothShading = true;   // SmoothShading: false draws every triangle flat (GaitSym 2014)
    bool shadows = true;         // Shadows: the key light's shadows on the floor
    bool sky = true;             // Sky: a gradient behind the floor instead of the background
    int samples = 4;             // Multisampling: samples per pixel (from the next window)

    static Preferences load();
    void save() const;
    // Colours and sizes into the renderer's style.
    void applyTo(render::RenderStyle &style) const;
};

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(const Preferences &preferences, QWidget *parent = nullptr);
    Preferences preferences() const { return m_preferences; }

private:
    void fill();
    void restoreDefaults();
    Preferences m_preferences;
    QFormLayout *m_form = nullptr;
};

} // namespace gaitsym::gui
