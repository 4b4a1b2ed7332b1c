// SPDX-License-Identifier: GPL-3.0-or-later
// Mirror: the dialog, the question before existing counterparts are replaced, and the edits
// simcore's planMirror works out, made as one named step of the editor's undo history.
#include "Mirror.h"

#include "config/ModelDescription.h"
#include "config/ModelReferences.h"
#include "config/StringGrammar.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

namespace gaitsym::gui {

namespace {

// The element the tree (or the editor's cursor) has selected, as an index of the document.
std::optional<size_t> selectedIndex(const XmlDocument &doc, const SelectedElement &selected)
{
    if (selected.index >= 0 && size_t(selected.index) < doc.elements.size()) {
        const XmlElement &e = doc.elements[size_t(selected.index)];
        if (q(e.name) == selected.kind && q(elementIdOf(e)) == selected.id)
            return size_t(selected.index);
    }
    for (size_t i = 0; i < doc.elements.size(); ++i)
        if (q(doc.elements[i].name) == selected.kind &&
            q(elementIdOf(doc.elements[i])) == selected.id)
            return i;
    return std::nullopt;
}

// The drivers of a muscle (their Target or TargetID names it).
std::vector<size_t> driversOf(const XmlDocument &doc, const std::string &muscle)
{
    std::vector<size_t> found;
    for (size_t i = 0; i < doc.elements.size(); ++i) {
        const XmlElement &e = doc.elements[i];
        if (e.name != "DRIVER")
            continue;
        for (const auto &a : e.attributes)
            if ((iequals(a.name, "Target") || iequals(a.name, "TargetID")) &&
                trim(a.value) == muscle)
                found.push_back(i);
    }
    return found;
}

QString listed(const QStringList &names, int most = 8)
{
    if (names.size() <= most)
        return names.join(", ");
    return names.mid(0, most).join(", ") + QString(" and %1 more").arg(names.size() - most);
}

} // namespace

MirrorDialog::MirrorDialog(const MirrorOptions &options, const QString &title, const QString &what,
                           bool written, QWidget *parent)
    : QDialog(parent), m_base(options)
{
    setObjectName("MirrorDialog");
    setWindowTitle(title);
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(
        "Mirrors " + what +
            " across the plane through the origin normal to the axis: IDs and references "
            "with the Left and Right strings swapped, points, axes, orientations, inertias and "
            "stops mirrored as the left/right sanity check compares them.",
        this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto *form = new QFormLayout;
    m_left = new QLineEdit(q(options.left), this);
    m_left->setObjectName("Left");
    m_left->setToolTip("The part of the IDs of left-side elements (IOCONTROL SanityCheckLeft)");
    m_right = new QLineEdit(q(options.right), this);
    m_right->setObjectName("Right");
    m_right->setToolTip("The part of the IDs of right-side elements (SanityCheckRight)");
    m_axis = new QComboBox(this);
    m_axis->setObjectName("Axis");
    m_axis->addItems({"x", "y", "z"});
    m_axis->setCurrentIndex(options.axis);
    m_axis->setToolTip("The world axis the mirror plane is normal to (SanityCheckAxis)");
    m_drivers = new QCheckBox("Mirror drivers too", this);
    m_drivers->setObjectName("MirrorDrivers");
    m_drivers->setChecked(options.drivers);
    m_drivers->setToolTip("Mirror the drivers of the mirrored muscles, with Left and Right "
                          "swapped in their IDs and targets");
    m_phase = new QDoubleSpinBox(this);
    m_phase->setObjectName("PhaseOffset");
    m_phase->setRange(0, 1);
    m_phase->setDecimals(4);
    m_phase->setSingleStep(0.05);
    m_phase->setValue(options.phaseOffset);
    m_phase->setSuffix(" of a cycle");
    m_phase->setToolTip("How far the mirrored drivers' patterns are shifted, as a fraction of "
                        "their cycle (Cyclic PhaseDelay, BoxCar Delay)");
    m_phase->setEnabled(options.drivers);
    connect(m_drivers, &QCheckBox::toggled, m_phase, &QWidget::setEnabled);
    form->addRow("Left string:", m_left);
    form->addRow("Right string:", m_right);
    form->addRow("Mirror axis:", m_axis);
    form->addRow(m_drivers);
    form->addRow("Phase offset:", m_phase);
    layout->addLayout(form);
    if (written) {
        auto *note = new QLabel("The model does not name its sides yet: these strings and the "
                                "axis are written into its IOCONTROL.",
                                this);
        note->setObjectName("WrittenNote");
        note->setWordWrap(true);
        layout->addWidget(note);
    }
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText("Mirror");
    connect(buttons, &QDialogButtonBox::accepted, this, &MirrorDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &MirrorDialog::reject);
    layout->addWidget(buttons);
}

MirrorOptions MirrorDialog::options() const
{
    MirrorOptions o = m_base;
    o.left = s(m_left->text().trimmed());
    o.right = s(m_right->text().trimmed());
    o.axis = m_axis->currentIndex();
    o.drivers = m_drivers->isChecked();
    o.phaseOffset = m_phase->value();
    return o;
}

void MirrorDialog::accept()
{
    const MirrorOptions o = options();
    if (o.left.empty() || o.right.empty() || o.left == o.right || tokenize(o.left).size() != 1 ||
        tokenize(o.right).size() != 1) {
        QMessageBox::warning(this, windowTitle(),
                             "The Left and Right strings must be two different parts of IDs, "
                             "without spaces.");
        return;
    }
    QDialog::accept();
}

MirrorCommand::MirrorCommand(ModelEditing *editing, QPlainTextEdit *editor, QWidget *dialogParent,
                             ModelEditing::Hooks editingHooks, Hooks hooks)
    : QObject(dialogParent), m_editing(editing), m_editor(editor), m_parent(dialogParent),
      m_editingHooks(std::move(editingHooks)), m_hooks(std::move(hooks))
{
}

void MirrorCommand::addActions(QMenu *menu)
{
    QAction *selected =
        menu->addAction("&Mirror Selected Elements…", this, &MirrorCommand::mirrorSelected);
    selected->setToolTip("Make or replace the mirrored counterparts of the elements selected in "
                         "the Elements tree (Ctrl + click selects several)");
    QAction *every =
        menu->addAction("Mirror Every &Left Element…", this, &MirrorCommand::mirrorEveryLeft);
    every->setToolTip("Make or replace the mirrored counterparts of every element whose ID "
                      "names the left side");
    for (QAction *a : {selected, every}) {
        connect(m_editing, &ModelEditing::availabilityChanged, a, [a](const QString &reason) {
            a->setEnabled(reason.isEmpty());
            a->setStatusTip(reason);
        });
        a->setEnabled(m_editing->unavailableReason().isEmpty());
    }
}

bool MirrorCommand::mirrorSelected()
{
    return run(false);
}

bool MirrorCommand::mirrorEveryLeft()
{
    return run(true);
}

bool MirrorCommand::run(bool everyLeft)
{
    const QString title = everyLeft ? "Mirror Every Left Element" : "Mirror Selected Elements";
    const QString text = m_editor->toPlainText();
    if (const QString problem = modelTextProblem(text); !problem.isEmpty()) {
        QMessageBox::warning(m_parent, title, problem);
        return false;
    }
    ParseOptions parse;
    parse.graphicsRoot = m_hooks.graphicsRoot ? s(m_hooks.graphicsRoot()) : std::string();
    const std::string modelFile = m_hooks.modelFile ? s(m_hooks.modelFile()) : std::string();
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const ModelDescription model = parseModelText(s(text), modelFile, parse);
    QApplication::restoreOverrideCursor();
    if (model.diagnostics.hasErrors()) {
        QMessageBox::warning(m_parent, title,
                             "The model text has errors, so its elements' places are not "
                             "known: correct them first (the status window lists them after "
                             "Apply).");
        return false;
    }
    const XmlDocument &doc = model.document;

    std::vector<size_t> chosen;
    QString what;
    if (!everyLeft) {
        std::vector<SelectedElement> selected;
        if (m_editingHooks.selectedAll)
            selected = m_editingHooks.selectedAll();
        else if (m_editingHooks.selected)
            if (const auto one = m_editingHooks.selected())
                selected.push_back(*one);
        QStringList names;
        for (const SelectedElement &e : selected)
            if (const auto index = selectedIndex(doc, e)) {
                chosen.push_back(*index);
                names << q(doc.elements[*index].name + " " + elementIdOf(doc.elements[*index]));
            }
        if (chosen.empty()) {
            QMessageBox::information(m_parent, title,
                                     "Select the elements to mirror in the Elements tree first "
                                     "(Ctrl + click selects several).");
            return false;
        }
        what = listed(names);
    }
    MirrorOptions defaults;
    defaults.graphicsRoot = parse.graphicsRoot;
    const bool written = !hasMirrorStrings(model);
    const MirrorOptions preset = mirrorOptionsOf(model, defaults);
    MirrorDialog dialog(preset, title,
                        everyLeft ? "every body, marker, joint, geom and muscle whose ID "
                                    "contains the Left string"
                                  : what,
                        written, m_parent);
    if (dialog.exec() != QDialog::Accepted)
        return false;
    const MirrorOptions options = dialog.options();

    std::vector<size_t> sources;
    if (everyLeft) {
        sources = leftElements(doc, options);
    } else {
        sources = chosen;
        // A muscle's drivers go with it when drivers are asked for.
        if (options.drivers)
            for (size_t c : chosen)
                if (doc.elements[c].name == "MUSCLE")
                    for (size_t d : driversOf(doc, elementIdOf(doc.elements[c])))
                        if (std::find(sources.begin(), sources.end(), d) == sources.end())
                            sources.push_back(d);
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const MirrorPlan plan = planMirror(s(text), model, sources, options);
    QApplication::restoreOverrideCursor();
    if (!plan.problem.empty()) {
        QString said = "Nothing was mirrored: " + q(plan.problem) + ".";
        if (!plan.skipped.empty()) {
            QStringList skipped;
            for (const auto &k : plan.skipped)
                skipped << q(k);
            said += "\n\n" + skipped.join("\n");
        }
        QMessageBox::warning(m_parent, title, said);
        return false;
    }

    // Existing counterparts are replaced only when the user says so.
    if (plan.replaced() > 0) {
        QStringList replaced;
        for (const auto &m : plan.elements)
            if (m.counterpart)
                replaced << q(m.kind + " " + m.id);
        const QString question = plan.replaced() == 1
                                     ? replaced.front() + " already exists."
                                     : QString("%1 of the mirrored elements exist already: %2.")
                                           .arg(plan.replaced())
                                           .arg(listed(replaced));
        const auto answer =
            QMessageBox::question(m_parent, title, question + "\n\nReplace them with the mirrors?",
                                  QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes)
            return false;
    }

    QList<TextEdit> edits;
    for (const TextReplacement &r : plan.edits)
        edits.append({int(r.range.begin), int(r.range.end - r.range.begin), q(r.text)});
    const QString name =
        plan.elements.size() == 1
            ? q("Mirror " + plan.elements[0].kind + " " + plan.elements[0].sourceId)
            : QString("Mirror %1 Elements").arg(plan.elements.size());
    if (!m_editing->makeEdits(edits, name, text))
        return false;
    QString said = QString("%1: %2 made, %3 replaced")
                       .arg(name)
                       .arg(plan.elements.size() - plan.replaced())
                       .arg(plan.replaced());
    if (written)
        said += ", IOCONTROL names the sides";
    if (!plan.skipped.empty())
        said += QString(", %1 left alone").arg(plan.skipped.size());
    emit message(said);
    return true;
}

} // namespace gaitsym::gui
