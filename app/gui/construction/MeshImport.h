// SPDX-License-Identifier: GPL-3.0-or-later
// MeshImport: Model ▸ Import Meshes as Bodies… (and the import half of New from Geometry): each
// mesh file becomes a BODY at its centre of mass, with the mass properties of the solid it
// bounds at a density the user gives, written as numbers or as Density; all of it one undo step.
#pragma once

#include "editing/ModelTextEdits.h"
#include "mesh/MassProperties.h"

#include <QDialog>
#include <QObject>
#include <QString>
#include <QStringList>

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <vector>

class QAction;
class QButtonGroup;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QWidget;

namespace gaitsym {
struct XmlDocument;
}

namespace gaitsym::gui {

class ModelEditing;

// How the bodies' mass properties are written.
enum class MassForm {
    // Density="-1" with Mass, MOI, Position (the centre of mass) and an Offset that keeps the
    // mesh where its file has it; the meshes are lifted together onto the floor.
    ExplicitValues,
    // Density="<density>": GaitSym computes them from the mesh when it loads the model, placing
    // the body where the mesh's own coordinates put it. The numbers are written as well (GaitSym
    // 2014 requires them, and its command line reads nothing else).
    DensityAttribute,
};

// What is done with a mesh that bounds no solid as it is.
enum class MeshRepair {
    None,        // it bounds one: nothing
    Clockwise,   // closed but wound inwards: Clockwise="true" reverses it
    BoundingBox, // the mass properties of a solid box of the mesh's bounds instead
    LeaveOut,    // no body for it
};

// A mesh file as read, measured at density 1.
struct MeshSolid {
    QString path; // absolute
    MeshClosure closure;
    MassProperties unit;             // as wound: the volume is negative when wound inwards
    Eigen::Vector3d lowest, highest; // the bounds of its vertices
    enum class State { Solid, WoundInward, NotClosed };
    State state() const;
    // What is wrong with it as a solid, for the user; empty for a solid.
    QString problem() const;
    // Whether a repair can be used for it (a box needs bounds of some thickness each way).
    bool canRepair(MeshRepair repair) const;
    // The repair a mesh gets unless the user chooses another.
    MeshRepair defaultRepair() const;
};

// Reads and measures a mesh file; nothing, with the reason in `error`, when it cannot be read.
std::optional<MeshSolid> readMeshSolid(const QString &path, QString *error);

// The mass, centre of mass and inertia (about the centre, in world axes) of the body a mesh
// becomes with a repair, at a density.
MassProperties bodyMassProperties(const MeshSolid &mesh, MeshRepair repair, double density);

struct MeshImportChoices {
    double density = 1000; // kg/m^3
    MassForm form = MassForm::ExplicitValues;
    std::vector<MeshRepair> repairs; // one per mesh (MeshRepair::None for a solid)
};

// The meshes and what the user chose for them.
struct MeshImportPlan {
    std::vector<MeshSolid> meshes;
    MeshImportChoices choices;
};

// The edits that add the plan's bodies to a model text.
struct MeshImportEdits {
    QList<TextEdit> edits;
    QStringList bodyIds; // in the order of the meshes imported
    QString name;        // the undo step's name: "Import 3 Meshes", "Import Mesh femur.obj"
    double lift = 0;     // the vertical offset given to every body (explicit values only)
};

// The edits that add one BODY per mesh (but those left out) to `modelText`, a well-formed
// GAITSYMODE text parsed as `document`, of the model file `modelFile`: named after the mesh files
// (made unique), after the last BODY (as insertionPoint says), the first of a model without
// bodies made its scored and followed body. GraphicFile names the mesh relative to `graphicsRoot`
// or the model's folder when it lies inside and is found so, else by its absolute path. With
// explicit values every body is raised or lowered by the one offset that puts the lowest vertex of
// all the meshes on the floor (the first ENVIRONMENT's horizontal Plane, else z = 0).
MeshImportEdits meshImportEdits(const QString &modelText, const XmlDocument &document,
                                const QString &modelFile, const QString &graphicsRoot,
                                const MeshImportPlan &plan);

// The floor's height: that of the first ENVIRONMENT Plane whose normal is vertical, else 0.
double floorHeight(const XmlDocument &document);

// The import's dialog: the density, the form, and for each mesh that bounds no solid, what is
// wrong and what to do instead. Its object name is "MeshImportDialog"; its fields' are
// "Density", "ExplicitValues", "DensityAttribute" and "Repair:<file name>" (a combo box whose
// items hold their MeshRepair as int user data, the ones that cannot help disabled) beside
// "Problem:<file name>".
class MeshImportDialog : public QDialog {
    Q_OBJECT
public:
    MeshImportDialog(const std::vector<MeshSolid> &meshes, const QString &modelName,
                     QWidget *parent = nullptr);
    MeshImportChoices choices() const;

public slots:
    // Refused (and said why) when every mesh would be left out.
    void accept() override;

private:
    void updateSummary();
    std::vector<MeshSolid> m_meshes;
    QDoubleSpinBox *m_density = nullptr;
    QButtonGroup *m_form = nullptr;
    std::vector<QComboBox *> m_repairs; // per mesh; null for a solid
    QLabel *m_summary = nullptr;
};

// The command, on the editor's text, through ModelEditing's named undo steps.
class MeshImport : public QObject {
    Q_OBJECT
public:
    struct Hooks {
        std::function<QString()> modelFile;    // the model file the editor shows
        std::function<QString()> graphicsRoot; // the preferences' graphics folder
    };
    MeshImport(ModelEditing *editing, QPlainTextEdit *editor, QWidget *dialogParent, Hooks hooks);

    // Adds "Import Meshes as Bodies…" (enabled while the model commands are).
    QAction *addAction(QMenu *menu);
    // The action: asks for the files, then as importFiles.
    bool importMeshes();
    // Reads the files and asks for the choices (the dialog says they go into `modelName`, by
    // default the model file's name): nothing when cancelled, or when a file cannot be read (the
    // user told which and why).
    std::optional<MeshImportPlan> prepare(const QStringList &files,
                                          const QString &modelName = QString());
    // Adds the plan's bodies to the editor's text now, as one undo step, then applies the model.
    bool importPlan(const MeshImportPlan &plan);
    bool importFiles(const QStringList &files);

signals:
    void message(const QString &text);

private:
    ModelEditing *m_editing;
    QPlainTextEdit *m_editor;
    QWidget *m_parent;
    Hooks m_hooks;
};

} // namespace gaitsym::gui
