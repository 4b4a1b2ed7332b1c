// SPDX-License-Identifier: GPL-3.0-or-later
// ModelEditing: the window's commands that build and change a model through its elements (New
// Element, Edit, Rename, Duplicate, Delete), each made as one named step of the editor's undo
// history and then applied to the running model, and the Undo and Redo actions' names.
#pragma once

#include "ElementDialog.h"
#include "config/XmlReader.h"

#include <QObject>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

class QAction;
class QMenu;
class QPlainTextEdit;
class QTimer;
class QWidget;

namespace gaitsym::gui {

struct SelectedElement {
    QString kind; // "JOINT"
    QString id;
    int index = -1; // in the reader's list of elements, when known
};

// The edits that make `bodyId`, the first BODY of a model text that has none yet, the body whose
// distance is the score (GLOBAL DistanceTravelledBodyID) and that the camera follows (INTERFACE
// TrackBodyID, in a new INTERFACE when there is none), where those are not set; none when the
// text has a BODY already. `document` is the parse of `text`. Made after the body's own
// insertion in the same list, a new INTERFACE at the same place goes before the body.
QList<TextEdit> firstBodyEdits(const XmlDocument &document, const QString &text,
                               const QString &bodyId);

// The edit that gives an attribute of an element this value: its value replaced (the name
// compared as written), or the attribute added after the last one.
TextEdit attributeEdit(const XmlElement &element, const QString &name, const QString &value);

// Why the commands cannot work on a model text (it is not well-formed XML, or not a GAITSYMODE
// document), in words for the user; empty when they can.
QString modelTextProblem(const QString &text);

// The element whose text holds this position (or starts on its line), if any.
std::optional<SelectedElement> elementAt(const QString &text, int position);

class ModelEditing : public QObject {
    Q_OBJECT
public:
    struct Hooks {
        // Re-reads the editor's text into the simulation (Apply).
        std::function<void()> apply;
        // What every dialog is given: the file, the graphics folder, the 3D cursor.
        std::function<ElementDialogSetup()> dialogSetup;
        // The element the commands act on (the tree's selection).
        std::function<std::optional<SelectedElement>()> selected;
        // Every selected element, for the commands that take several (the tree's selection, or
        // the one selected()).
        std::function<std::vector<SelectedElement>()> selectedAll;
        // After an edit made or renamed an element: select it.
        std::function<void(const SelectedElement &)> select;
    };
    ModelEditing(QPlainTextEdit *editor, QWidget *dialogParent, Hooks hooks);

    // Adds "New Element ▸ New BODY…" and the rest, and Edit, Rename, Duplicate and Delete.
    void addActions(QMenu *menu);
    // The commands on the selected element, for the tree's context menu.
    QList<QAction *> elementActions() const { return m_elementActions; }
    // The window's Undo and Redo: named after the step they undo or redo.
    void setUndoActions(QAction *undo, QAction *redo);

    // The commands. False when nothing was changed (cancelled or refused, with the reason
    // shown).
    bool newElement(const QString &kind);
    bool editElement(const SelectedElement &element);
    bool renameElement(const SelectedElement &element);
    bool duplicateElement(const SelectedElement &element);
    bool deleteElement(const SelectedElement &element);

    // Makes the edits, worked out on the text `basis`, as one undo step called `name` ("Delete
    // JOINT Knee") and applies them; refused (false, and the user told) when the editor's
    // text is no longer `basis`.
    bool makeEdits(const QList<TextEdit> &edits, const QString &name, const QString &basis);
    // The names the Undo and Redo actions have now (empty when there is nothing to do).
    QString undoName() const;
    QString redoName() const;

    // Why the commands are disabled now (the text is not well-formed XML), or empty.
    const QString &unavailableReason() const { return m_unavailable; }

signals:
    void message(const QString &text);
    // The commands became available, or not (`reason` says why).
    void availabilityChanged(const QString &reason);

private:
    struct Parsed;
    // A parse of the editor's text, or nothing (and the reason shown) when it is not
    // well-formed.
    std::optional<Parsed> parse(const QString &action);
    void updateUndoNames();
    // Enables the commands while the text is well-formed XML (checked a moment after typing).
    void updateAvailability();

    QPlainTextEdit *m_editor;
    QWidget *m_parent;
    Hooks m_hooks;
    QList<QAction *> m_elementActions;
    QMenu *m_newMenu = nullptr;
    QTimer *m_availability = nullptr;
    QString m_unavailable;
    QAction *m_undo = nullptr, *m_redo = nullptr;
    // Each named step: the text's hash before and after it, so that the Undo and Redo actions
    // can tell which step the editor's next undo or redo is.
    struct Step {
        QString name;
        size_t before = 0, after = 0;
    };
    std::vector<Step> m_steps;
};

} // namespace gaitsym::gui
