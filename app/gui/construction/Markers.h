// SPDX-License-Identifier: GPL-3.0-or-later
// Markers: Model ▸ New Marker at Cursor, Move Marker to Cursor, and marker files (CSV, one marker
// a row: MarkerID,BodyID,Frame,X,Y,Z) imported as MARKER elements and exported from them; each
// command one undo step of the editor's text.
#pragma once

#include "editing/ModelEditing.h"
#include "editing/ModelTextEdits.h"
#include "scene/Scene.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <Eigen/Core>

#include <functional>
#include <map>
#include <optional>
#include <vector>

class QAction;
class QMenu;
class QPlainTextEdit;
class QWidget;

namespace gaitsym {
struct ModelDescription;
struct XmlDocument;
} // namespace gaitsym

namespace gaitsym::gui {

// The first line of a marker file, exactly.
inline const QString kMarkerCsvHeader = "MarkerID,BodyID,Frame,X,Y,Z";

// The coordinates a row's X, Y and Z are in: the world's, or its body's (at the model's start).
enum class MarkerFrame { World, Body };

// The bodies' poses at the model's start, by ID ("World" is the world itself).
using BodyPoses = std::map<QString, scene::Pose>;
BodyPoses startPoses(const ModelDescription &model);

// A number as the marker commands write it: 15 significant digits (what a double holds for
// sure, so a value computed from a typed one reads as typed), no "-0".
QString markerNumber(double value);

// One row of a marker file, checked.
struct MarkerRow {
    int line = 0; // in the file, from 1 (the header)
    QString id, bodyId;
    MarkerFrame frame = MarkerFrame::Body;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    int replaces = -1; // the model's MARKER of that ID (index in the document), or -1: a new one
};

struct MarkerCsv {
    std::vector<MarkerRow> rows;
    // "FILE:LINE: column NAME: what was expected, and what was found", in line order; none
    // when every row is good.
    QStringList errors;
};

// Reads a marker file's text, checking every row against the model: the header, six columns,
// a valid ID that no other row has and that no element other than a MARKER of the model has, a
// body the model has (or World) defined before the MARKER a row replaces, a frame of world or
// body (any case), and three finite numbers. Blank lines are skipped; fields may be quoted
// ("a,b"). `fileName` is what the messages call the file.
MarkerCsv readMarkerCsv(const QString &fileName, const QString &text, const XmlDocument &document,
                        const BodyPoses &bodies);

// A marker file of the model's markers in file order, in world coordinates or in each marker's
// body's at the model's start.
QString markerCsvText(const ModelDescription &model, MarkerFrame frame);

// A row's Position value as the MARKER element takes it: "BodyID x y z" in the body's frame at
// the model's start (a world row converted into it), or "x y z" for a marker on World.
QString markerPositionValue(const MarkerRow &row, const BodyPoses &bodies);

struct MarkerImportEdits {
    QList<TextEdit> edits;
    QStringList added, replaced; // the markers' IDs
    QString name;                // the undo step's: "Import 3 Markers from markers.csv"
};
// The edits that put the rows into `modelText` (read as `document`): the new markers as MARKER
// elements after the last MARKER and every body they are on, those of IDs the model has with
// their BodyID and Position replaced (their Quaternion kept).
MarkerImportEdits markerImportEdits(const QString &modelText, const XmlDocument &document,
                                    const std::vector<MarkerRow> &rows, const BodyPoses &bodies,
                                    const QString &fileName);

// The commands, on the editor's text, through ModelEditing's named undo steps.
class Markers : public QObject {
    Q_OBJECT
public:
    struct Hooks {
        std::function<QString()> modelFile;    // the model file the editor shows
        std::function<QString()> graphicsRoot; // the preferences' graphics folder
        // The 3D cursor: where it is, the body it was put on and that body's pose now (as the
        // element dialogs get it).
        std::function<ElementDialogSetup()> cursor;
        // The element the commands act on (the tree's selection), and selecting one.
        std::function<std::optional<SelectedElement>()> selected;
        std::function<void(const SelectedElement &)> select;
    };
    Markers(ModelEditing *editing, QPlainTextEdit *editor, QWidget *dialogParent, Hooks hooks);

    // Adds New Marker at Cursor, Move Marker to Cursor, Import Markers from CSV… and Export
    // Markers to CSV… (enabled while the model commands are).
    void addActions(QMenu *menu);

    // A new MARKER at the 3D cursor, on the body the cursor was put on (World when none), in
    // that body's coordinates at the model's start; it is selected.
    bool newMarkerAtCursor();
    // The selected MARKER's Position becomes the 3D cursor's point, in the coordinates of the
    // body the marker is on (which stays its body).
    bool moveMarkerToCursor();
    // Asks for a file, then as importFile.
    bool importMarkers();
    // The file's markers into the model as one undo step, or nothing when a row is bad (the
    // user told every bad row's line and column); asks before replacing markers of IDs the
    // model has.
    bool importFile(const QString &path);
    // Asks the coordinates and the file, then as exportFile.
    bool exportMarkers();
    // The model's markers into the file (written whole or not at all); false, the user told why,
    // when it cannot be written or the model's markers cannot all be read.
    bool exportFile(const QString &path, MarkerFrame frame);

signals:
    void message(const QString &text);

private:
    struct Model;
    // The editor's text read and parsed, or nothing (the user told why) when it is not a model
    // text the commands can work on.
    std::optional<Model> readModel(const QString &action);
    // The same, when its markers can be exported: every MARKER read, and one at least.
    std::optional<Model> exportableModel(const QString &action);
    // The 3D cursor's point where its body is at the model's start, in world coordinates;
    // nothing (the user told) when there is no cursor.
    std::optional<Eigen::Vector3d> cursorAtStart(const Model &model, QString *body,
                                                 const QString &action);
    void refuse(const QString &action, const QString &why);

    ModelEditing *m_editing;
    QPlainTextEdit *m_editor;
    QWidget *m_parent;
    Hooks m_hooks;
};

} // namespace gaitsym::gui
