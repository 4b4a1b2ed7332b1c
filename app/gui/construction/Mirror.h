// SPDX-License-Identifier: GPL-3.0-or-later
// Mirror: Model ▸ Mirror Selected Elements… and Mirror Every Left Element…: the mirrored
// counterparts of elements across the model's plane of symmetry (IOCONTROL SanityCheckLeft,
// SanityCheckRight and SanityCheckAxis, written there when the model has none), made or
// replaced as one undo step. The mirroring itself is simcore's (config/MirrorElements.h).
#pragma once

#include "config/MirrorElements.h"
#include "editing/ModelEditing.h"

#include <QDialog>
#include <QObject>
#include <QString>

#include <functional>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QMenu;
class QPlainTextEdit;

namespace gaitsym::gui {

// The command's dialog: the Left and Right strings, the axis, whether drivers are mirrored and
// with what phase offset. Its object name is "MirrorDialog"; its fields' are "Left", "Right",
// "Axis" (x, y, z), "MirrorDrivers" and "PhaseOffset" (a fraction of a cycle).
class MirrorDialog : public QDialog {
    Q_OBJECT
public:
    // `what` says what is mirrored ("every element whose ID contains Left", ...); `written`,
    // whether the strings will be written into IOCONTROL (the model has none).
    MirrorDialog(const MirrorOptions &options, const QString &title, const QString &what,
                 bool written, QWidget *parent = nullptr);
    MirrorOptions options() const;

public slots:
    // Refused (and said why) unless Left and Right are two different, non-empty strings.
    void accept() override;

private:
    MirrorOptions m_base;
    QLineEdit *m_left = nullptr, *m_right = nullptr;
    QComboBox *m_axis = nullptr;
    QCheckBox *m_drivers = nullptr;
    QDoubleSpinBox *m_phase = nullptr;
};

class MirrorCommand : public QObject {
    Q_OBJECT
public:
    struct Hooks {
        std::function<QString()> modelFile;    // the model file the editor shows
        std::function<QString()> graphicsRoot; // the preferences' graphics folder
    };
    MirrorCommand(ModelEditing *editing, QPlainTextEdit *editor, QWidget *dialogParent,
                  ModelEditing::Hooks editingHooks, Hooks hooks);

    // Adds "Mirror Selected Elements…" and "Mirror Every Left Element…" (enabled while the
    // model commands are).
    void addActions(QMenu *menu);

    // The commands. False when nothing was changed (cancelled or refused, the user told why).
    bool mirrorSelected();
    bool mirrorEveryLeft();

signals:
    void message(const QString &text);

private:
    bool run(bool everyLeft);

    ModelEditing *m_editing;
    QPlainTextEdit *m_editor;
    QWidget *m_parent;
    ModelEditing::Hooks m_editingHooks;
    Hooks m_hooks;
};

} // namespace gaitsym::gui
