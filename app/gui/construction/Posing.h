// SPDX-License-Identifier: GPL-3.0-or-later
// Posing: the Pose panel (Model ▸ Pose…): a slider and a value per degree of freedom of the
// applied model's joint tree (simcore's sim/Posing.h), the posed bodies shown in the viewport
// with the muscles following them and nothing simulated, Reset, and "Use this pose as the
// start", which writes the pose into the model text (io/StartPose.h) as one undo step.
#pragma once

#include "editing/ModelEditing.h"
#include "sim/Posing.h"

#include <QString>
#include <QWidget>

#include <functional>
#include <map>
#include <memory>
#include <vector>

class QAction;
class QDockWidget;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QMainWindow;
class QMenu;
class QPlainTextEdit;
class QPushButton;
class QSlider;

namespace gaitsym::gui {

// The panel, in a dock "Pose" (object name "PoseDock"). Each degree of freedom has a QSlider
// "PoseSlider:LABEL" and a QDoubleSpinBox "PoseValue:LABEL" (degrees, or metres for a slider),
// LABEL being the joint's ID ("Knee", "Hip 2" for a ball's second angle).
class PosePanel : public QWidget {
    Q_OBJECT
public:
    struct Hooks {
        std::function<QString()> modelFile;    // the model file the editor shows
        std::function<QString()> graphicsRoot; // the preferences' graphics folder
        // Shows the bodies at these poses in the viewport (the simulation at t = 0, not run).
        std::function<void(const std::map<std::string, BodyPose> &)> show;
    };
    PosePanel(ModelEditing *editing, QPlainTextEdit *editor, Hooks hooks, QMainWindow *window);

    // Adds "Pose…", which shows the panel.
    void addAction(QMenu *menu);
    QDockWidget *dock() const { return m_dock; }

public slots:
    // A model was loaded or applied: the editor's text is the model the panel poses.
    void modelLoaded();
    // Every degree of freedom back to its start.
    void reset();
    // The pose written as the model's start. False when nothing was changed (the reason shown).
    bool useAsStart();

signals:
    void message(const QString &text);

private:
    void rebuild();
    void clearRows();
    void setValue(size_t coordinate, double value);
    void showPose();
    void say(const QString &text);

    ModelEditing *m_editing;
    QPlainTextEdit *m_editor;
    Hooks m_hooks;
    QDockWidget *m_dock = nullptr;
    QLabel *m_about = nullptr;  // what is fixed, what is left alone
    QLabel *m_status = nullptr; // the last refusal or result
    QGridLayout *m_rows = nullptr;
    QWidget *m_rowsWidget = nullptr;
    QPushButton *m_reset = nullptr, *m_use = nullptr;
    std::vector<QSlider *> m_sliders;
    std::vector<QDoubleSpinBox *> m_spins;

    QString m_basis; // the editor's text the pose model was read from
    bool m_stale = true;
    std::unique_ptr<PoseModel> m_pose;
    std::vector<double> m_values; // radians or metres, one per coordinate
};

} // namespace gaitsym::gui
