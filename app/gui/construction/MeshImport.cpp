// SPDX-License-Identifier: GPL-3.0-or-later
// MeshImport: meshes measured (simcore/mesh), the choices asked, and the BODY elements written as
// GaitSym 2014 requires them (behaviour notes 2.5 and 6), placed as insertionPoint says.
#include "MeshImport.h"

#include "editing/ModelTextEdits.h"

#include "ModelDocument.h"
#include "editing/ModelEditing.h"

#include "config/ModelReferences.h"
#include "config/StringGrammar.h"
#include "config/XmlReader.h"
#include "mesh/TriangleMesh.h"

#include <QAction>
#include <QApplication>
#include <QButtonGroup>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

namespace gaitsym::gui {

namespace {

// The shortest text that reads back as the same double (no "-0").
QString number(double value)
{
    return QString::number(value + 0.0, 'g', QLocale::FloatingPointShortest);
}

QString vector3(const Eigen::Vector3d &v)
{
    return number(v.x()) + " " + number(v.y()) + " " + number(v.z());
}

// I11 I22 I33 I12 I13 I23, as BODY MOI takes them.
QString moi(const Eigen::Matrix3d &inertia)
{
    return number(inertia(0, 0)) + " " + number(inertia(1, 1)) + " " + number(inertia(2, 2)) + " " +
           number(inertia(0, 1)) + " " + number(inertia(0, 2)) + " " + number(inertia(1, 2));
}

// A body ID from a file name: white space and punctuation other than '_', '-' and '.' become
// '_', and a name that still could not be an ID ("12", "World") is prefixed "Body_".
QString idFromFileName(const QString &path)
{
    QString id = QFileInfo(path).completeBaseName();
    for (QChar &c : id)
        if (!(c.isLetterOrNumber() && c.unicode() < 128) && c != '_' && c != '-' && c != '.')
            c = '_';
    const XmlDocument empty;
    if (!isValidId(empty, "BODY", s(id)))
        id = "Body_" + id;
    return id;
}

// `base`, or base_2, base_3 ...: the first that no element of the document and no name in
// `taken` has.
QString freeId(const XmlDocument &document, const QString &base, const std::set<QString> &taken)
{
    for (int n = 1;; ++n) {
        const QString id = n == 1 ? base : base + "_" + QString::number(n);
        if (!taken.count(id) && isValidId(document, "BODY", s(id)))
            return id;
    }
}

// The GraphicFile value for a mesh: relative to the graphics folder or the model's folder when
// the mesh lies inside it and the parser finds this very file by that name, else absolute.
QString graphicFileName(const QString &meshPath, const QString &modelFile,
                        const QString &graphicsRoot)
{
    const QString canonical = QFileInfo(meshPath).canonicalFilePath();
    const QString modelFolder = QFileInfo(modelFile).absolutePath();
    for (const QString &folder : {graphicsRoot, modelFolder}) {
        if (folder.isEmpty())
            continue;
        const QString relative = QDir(folder).relativeFilePath(canonical);
        if (relative.startsWith("..") || QDir::isAbsolutePath(relative))
            continue;
        const auto found = resolveMeshPath(s(relative), s(graphicsRoot), s(modelFolder));
        if (found && QFileInfo(q(*found)).canonicalFilePath() == canonical)
            return relative;
    }
    return QFileInfo(meshPath).absoluteFilePath();
}

QString repairText(MeshRepair repair)
{
    switch (repair) {
    case MeshRepair::None:
        return "As it is";
    case MeshRepair::Clockwise:
        return "Reverse its winding (Clockwise=\"true\")";
    case MeshRepair::BoundingBox:
        return "A solid box of its bounds";
    case MeshRepair::LeaveOut:
        return "Leave it out";
    }
    return {};
}

} // namespace

MeshSolid::State MeshSolid::state() const
{
    if (!closure.closed() || unit.volume == 0)
        return State::NotClosed;
    return unit.volume > 0 ? State::Solid : State::WoundInward;
}

QString MeshSolid::problem() const
{
    switch (state()) {
    case State::Solid:
        return {};
    case State::WoundInward:
        return "It is wound clockwise seen from outside (its normals point inwards), so its "
               "volume comes out negative.";
    case State::NotClosed:
        return closure.closed()
                   ? QString("It encloses no volume.")
                   : "It is not a closed, consistently wound surface, so it encloses no definite "
                     "volume: " +
                         q(closure.describe()) +
                         ". Reversing the winding would not close it; repair it in a mesh "
                         "editor to measure it.";
    }
    return {};
}

bool MeshSolid::canRepair(MeshRepair repair) const
{
    switch (repair) {
    case MeshRepair::None:
        return state() == State::Solid;
    case MeshRepair::Clockwise:
        return state() == State::WoundInward;
    case MeshRepair::BoundingBox:
        return (highest - lowest).minCoeff() > 0;
    case MeshRepair::LeaveOut:
        return true;
    }
    return false;
}

MeshRepair MeshSolid::defaultRepair() const
{
    for (MeshRepair r : {MeshRepair::None, MeshRepair::Clockwise, MeshRepair::BoundingBox})
        if (canRepair(r))
            return r;
    return MeshRepair::LeaveOut;
}

std::optional<MeshSolid> readMeshSolid(const QString &path, QString *error)
{
    std::string why;
    const auto mesh = loadTriangleMesh(s(path), MeshLimits(), why);
    if (!mesh || mesh->vertices.empty()) {
        if (error)
            *error = mesh ? "it has no vertices" : q(why);
        return std::nullopt;
    }
    MeshSolid solid;
    solid.path = QFileInfo(path).absoluteFilePath();
    solid.closure = checkClosure(*mesh);
    solid.unit = computeMassProperties(*mesh, 1.0);
    solid.lowest = solid.highest = mesh->vertices.front();
    for (const Eigen::Vector3d &v : mesh->vertices) {
        solid.lowest = solid.lowest.cwiseMin(v);
        solid.highest = solid.highest.cwiseMax(v);
    }
    return solid;
}

MassProperties bodyMassProperties(const MeshSolid &mesh, MeshRepair repair, double density)
{
    MassProperties p;
    if (repair == MeshRepair::BoundingBox) {
        // A uniform box: I11 = m (b² + c²) / 12 and so on, no products.
        const Eigen::Vector3d size = mesh.highest - mesh.lowest;
        p.volume = size.prod();
        p.mass = density * p.volume;
        p.centreOfMass = (mesh.lowest + mesh.highest) / 2;
        const Eigen::Vector3d squares = size.cwiseProduct(size);
        p.inertia = Eigen::Matrix3d::Zero();
        p.inertia(0, 0) = p.mass * (squares.y() + squares.z()) / 12;
        p.inertia(1, 1) = p.mass * (squares.x() + squares.z()) / 12;
        p.inertia(2, 2) = p.mass * (squares.x() + squares.y()) / 12;
        return p;
    }
    // Every integral is linear in the density; reversing the winding negates them all and
    // leaves the centre of mass where it is.
    const double sign = repair == MeshRepair::Clockwise ? -1.0 : 1.0;
    p.volume = sign * mesh.unit.volume;
    p.mass = sign * density * mesh.unit.mass;
    p.centreOfMass = mesh.unit.centreOfMass;
    p.inertia = sign * density * mesh.unit.inertia;
    return p;
}

double floorHeight(const XmlDocument &document)
{
    for (const XmlElement &e : document.elements) {
        if (e.name != "ENVIRONMENT")
            continue;
        for (const XmlAttribute &a : e.attributes) {
            if (!iequals(a.name, "Plane"))
                continue;
            std::vector<double> plane;
            for (const std::string &token : tokenize(a.value))
                if (auto x = parseNumber(token))
                    plane.push_back(*x);
            // a x + b y + c z = d with a = b = 0: z = d / c.
            if (plane.size() == 4 && plane[0] == 0 && plane[1] == 0 && plane[2] != 0)
                return plane[3] / plane[2];
        }
        return 0;
    }
    return 0;
}

MeshImportEdits meshImportEdits(const QString &modelText, const XmlDocument &document,
                                const QString &modelFile, const QString &graphicsRoot,
                                const MeshImportPlan &plan)
{
    MeshImportEdits result;
    const MeshImportChoices &choices = plan.choices;
    auto repairOf = [&](size_t i) {
        return i < choices.repairs.size() ? choices.repairs[i] : plan.meshes[i].defaultRepair();
    };
    auto included = [&](size_t i) {
        return repairOf(i) != MeshRepair::LeaveOut && plan.meshes[i].canRepair(repairOf(i));
    };

    // With explicit values, the lowest vertex of all the meshes goes onto the floor.
    if (choices.form == MassForm::ExplicitValues) {
        std::optional<double> lowest;
        for (size_t i = 0; i < plan.meshes.size(); ++i)
            if (included(i))
                lowest =
                    std::min(lowest.value_or(plan.meshes[i].lowest.z()), plan.meshes[i].lowest.z());
        if (lowest)
            result.lift = floorHeight(document) - *lowest;
    }

    const Insertion at = insertionPoint(document, s(modelText), "BODY", {});
    QString bodies;
    std::set<QString> taken;
    int imported = 0;
    QString onlyFile;
    for (size_t i = 0; i < plan.meshes.size(); ++i) {
        const MeshSolid &mesh = plan.meshes[i];
        if (!included(i))
            continue;
        const MeshRepair repair = repairOf(i);
        const QString id = freeId(document, idFromFileName(mesh.path), taken);
        taken.insert(id);
        result.bodyIds << id;
        ++imported;
        onlyFile = QFileInfo(mesh.path).fileName();

        const MassProperties p = bodyMassProperties(mesh, repair, choices.density);
        // Density computes from the mesh itself, which a box stands in for: those keep numbers.
        const bool density =
            choices.form == MassForm::DensityAttribute && repair != MeshRepair::BoundingBox;
        const Eigen::Vector3d position = p.centreOfMass + Eigen::Vector3d(0, 0, result.lift);
        AttributeList attributes = {
            {"ID", id},
            {"GraphicFile", graphicFileName(mesh.path, modelFile, graphicsRoot)},
            {"Scale", "1"},
            // The mesh's origin relative to the centre of mass: it draws where its file has it
            // (lifted with the body).
            {"Offset", vector3(-p.centreOfMass)},
        };
        if (repair == MeshRepair::Clockwise)
            attributes.append(qMakePair(QString("Clockwise"), QString("true")));
        attributes += AttributeList{
            {"Density", density ? number(choices.density) : QString("-1")},
            {"Mass", number(p.mass)},
            {"MOI", moi(p.inertia)},
            {"Position", vector3(position)},
            {"Quaternion", "1 0 0 0"},
            {"LinearVelocity", "0 0 0"},
            {"AngularVelocity", "0 0 0"},
        };
        bodies += "\n" + q(at.indentation) + elementText("BODY", attributes);
    }
    if (imported == 0)
        return result;
    result.edits.append({int(at.position), 0, bodies});
    result.edits.append(firstBodyEdits(document, modelText, result.bodyIds.front()));
    result.name =
        imported == 1 ? "Import Mesh " + onlyFile : QString("Import %1 Meshes").arg(imported);
    return result;
}

MeshImportDialog::MeshImportDialog(const std::vector<MeshSolid> &meshes, const QString &modelName,
                                   QWidget *parent)
    : QDialog(parent), m_meshes(meshes)
{
    setObjectName("MeshImportDialog");
    setWindowTitle("Import Meshes as Bodies");
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(QString("Each mesh becomes a BODY of %1 at its centre of mass, named "
                                     "after its file, with the mass and inertia of the solid it "
                                     "bounds.")
                                 .arg(modelName),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);

    auto *form = new QFormLayout;
    m_density = new QDoubleSpinBox(this);
    m_density->setObjectName("Density");
    m_density->setRange(0.001, 1e6);
    m_density->setDecimals(3);
    m_density->setValue(1000);
    m_density->setSuffix(" kg/m³");
    m_density->setToolTip("Uniform density of every mesh's solid (bone is about 1000–2000)");
    form->addRow("Density:", m_density);
    layout->addLayout(form);

    auto *written = new QGroupBox("Write the mass properties as", this);
    auto *writtenLayout = new QVBoxLayout(written);
    auto *explicitValues = new QRadioButton(
        "Numbers: Mass, MOI and Position (the meshes are lifted together onto the floor)", written);
    explicitValues->setObjectName("ExplicitValues");
    auto *densityAttribute =
        new QRadioButton("Density: GaitSym measures the mesh when it loads the model (the bodies "
                         "stay where the meshes' coordinates put them)",
                         written);
    densityAttribute->setObjectName("DensityAttribute");
    explicitValues->setChecked(true);
    m_form = new QButtonGroup(this);
    m_form->addButton(explicitValues, int(MassForm::ExplicitValues));
    m_form->addButton(densityAttribute, int(MassForm::DensityAttribute));
    writtenLayout->addWidget(explicitValues);
    writtenLayout->addWidget(densityAttribute);
    layout->addWidget(written);

    // Each mesh that bounds no solid: what is wrong, and what to do instead.
    QGroupBox *problems = nullptr;
    QFormLayout *problemLayout = nullptr;
    m_repairs.assign(meshes.size(), nullptr);
    for (size_t i = 0; i < meshes.size(); ++i) {
        const MeshSolid &mesh = meshes[i];
        if (mesh.state() == MeshSolid::State::Solid)
            continue;
        if (!problems) {
            problems = new QGroupBox("Meshes that bound no solid as they are", this);
            problemLayout = new QFormLayout(problems);
            layout->addWidget(problems);
        }
        const QString file = QFileInfo(mesh.path).fileName();
        auto *problem = new QLabel(mesh.problem(), problems);
        problem->setObjectName("Problem:" + file);
        problem->setWordWrap(true);
        auto *choice = new QComboBox(problems);
        choice->setObjectName("Repair:" + file);
        auto *model = qobject_cast<QStandardItemModel *>(choice->model());
        for (MeshRepair r :
             {MeshRepair::Clockwise, MeshRepair::BoundingBox, MeshRepair::LeaveOut}) {
            choice->addItem(repairText(r), int(r));
            if (!mesh.canRepair(r) && model)
                model->item(choice->count() - 1)->setEnabled(false);
        }
        choice->setCurrentIndex(choice->findData(int(mesh.defaultRepair())));
        connect(choice, &QComboBox::currentIndexChanged, this, &MeshImportDialog::updateSummary);
        m_repairs[i] = choice;
        problemLayout->addRow(file + ":", problem);
        problemLayout->addRow("Instead:", choice);
    }
    m_summary = new QLabel(this);
    m_summary->setObjectName("Summary");
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    connect(m_density, &QDoubleSpinBox::valueChanged, this, &MeshImportDialog::updateSummary);
    connect(m_form, &QButtonGroup::idClicked, this, &MeshImportDialog::updateSummary);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText("Import");
    connect(buttons, &QDialogButtonBox::accepted, this, &MeshImportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    updateSummary();
}

MeshImportChoices MeshImportDialog::choices() const
{
    MeshImportChoices c;
    c.density = m_density->value();
    c.form = MassForm(m_form->checkedId());
    for (size_t i = 0; i < m_meshes.size(); ++i)
        c.repairs.push_back(m_repairs[i] ? MeshRepair(m_repairs[i]->currentData().toInt())
                                         : MeshRepair::None);
    return c;
}

void MeshImportDialog::updateSummary()
{
    const MeshImportChoices c = choices();
    int bodies = 0;
    double mass = 0;
    for (size_t i = 0; i < m_meshes.size(); ++i) {
        if (c.repairs[i] == MeshRepair::LeaveOut || !m_meshes[i].canRepair(c.repairs[i]))
            continue;
        ++bodies;
        mass += bodyMassProperties(m_meshes[i], c.repairs[i], c.density).mass;
    }
    QString text = QString("%1 of %2 mesh(es) become bodies, %3 kg in all.")
                       .arg(bodies)
                       .arg(m_meshes.size())
                       .arg(QString::number(mass, 'g', 6));
    if (c.form == MassForm::DensityAttribute &&
        std::count(c.repairs.begin(), c.repairs.end(), MeshRepair::BoundingBox) > 0)
        text += " A box stands in for its mesh with numbers (Density=\"-1\"): Density would "
                "measure the mesh itself.";
    m_summary->setText(text);
}

void MeshImportDialog::accept()
{
    const MeshImportChoices c = choices();
    bool any = false;
    for (size_t i = 0; i < m_meshes.size(); ++i)
        any = any || (c.repairs[i] != MeshRepair::LeaveOut && m_meshes[i].canRepair(c.repairs[i]));
    if (!any) {
        QMessageBox::information(this, windowTitle(),
                                 "Every mesh is left out, so there is nothing to import.");
        return;
    }
    QDialog::accept();
}

MeshImport::MeshImport(ModelEditing *editing, QPlainTextEdit *editor, QWidget *dialogParent,
                       Hooks hooks)
    : QObject(dialogParent), m_editing(editing), m_editor(editor), m_parent(dialogParent),
      m_hooks(std::move(hooks))
{
}

QAction *MeshImport::addAction(QMenu *menu)
{
    QAction *a = menu->addAction("&Import Meshes as Bodies…", this, &MeshImport::importMeshes);
    a->setToolTip("Bodies from mesh files, with the mass properties of the solids they bound");
    connect(m_editing, &ModelEditing::availabilityChanged, a, [a](const QString &reason) {
        a->setEnabled(reason.isEmpty());
        a->setStatusTip(reason);
    });
    a->setEnabled(m_editing->unavailableReason().isEmpty());
    return a;
}

bool MeshImport::importMeshes()
{
    const QString folder =
        m_hooks.modelFile ? QFileInfo(m_hooks.modelFile()).absolutePath() : QString();
    const QStringList files = fileNamePrompts().openFileNames(
        m_parent, "Import meshes as bodies", folder, "Meshes (*.obj *.stl *.ply);;All (*)");
    return !files.isEmpty() && importFiles(files);
}

bool MeshImport::importFiles(const QStringList &files)
{
    const auto plan = prepare(files);
    return plan && importPlan(*plan);
}

std::optional<MeshImportPlan> MeshImport::prepare(const QStringList &files,
                                                  const QString &modelName)
{
    if (files.isEmpty())
        return std::nullopt;
    MeshImportPlan plan;
    QStringList unreadable;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    for (const QString &file : files) {
        QString why;
        if (auto mesh = readMeshSolid(file, &why))
            plan.meshes.push_back(std::move(*mesh));
        else
            unreadable << QFileInfo(file).fileName() + ": " + why;
    }
    QApplication::restoreOverrideCursor();
    if (!unreadable.isEmpty()) {
        QMessageBox::warning(m_parent, "Import Meshes as Bodies",
                             "Nothing was imported: these files cannot be read as meshes.\n\n" +
                                 unreadable.join("\n"));
        return std::nullopt;
    }
    QString model = modelName;
    if (model.isEmpty())
        model = m_hooks.modelFile ? QFileInfo(m_hooks.modelFile()).fileName() : "the model";
    MeshImportDialog dialog(plan.meshes, model, m_parent);
    if (dialog.exec() != QDialog::Accepted)
        return std::nullopt;
    plan.choices = dialog.choices();
    return plan;
}

bool MeshImport::importPlan(const MeshImportPlan &plan)
{
    const QString text = m_editor->toPlainText();
    if (const QString problem = modelTextProblem(text); !problem.isEmpty()) {
        QMessageBox::warning(m_parent, "Import Meshes as Bodies", problem);
        return false;
    }
    DiagnosticList problems;
    const XmlDocument document = readXmlText(s(text), "", ParseLimits(), problems);
    const QString modelFile = m_hooks.modelFile ? m_hooks.modelFile() : QString();
    const QString graphicsRoot = m_hooks.graphicsRoot ? m_hooks.graphicsRoot() : QString();
    const MeshImportEdits edits = meshImportEdits(text, document, modelFile, graphicsRoot, plan);
    if (edits.edits.isEmpty())
        return false;
    if (!m_editing->makeEdits(edits.edits, edits.name, text))
        return false;
    QString said = edits.name + ": " + edits.bodyIds.join(", ");
    if (edits.lift != 0)
        said += QString(", moved %1 m up onto the floor together").arg(number(edits.lift));
    emit message(said);
    return true;
}

} // namespace gaitsym::gui
