// SPDX-License-Identifier: GPL-3.0-or-later
// ModelEditing: each command works out its edits on a fresh parse of the editor's text, makes
// them as one edit block and applies the model.
#include "ModelEditing.h"

#include "config/AttributeSchema.h"
#include "config/ModelReferences.h"
#include "config/StringGrammar.h"
#include "config/XmlReader.h"

#include <QAction>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTextDocument>
#include <QTimer>

#include <set>

namespace gaitsym::gui {

namespace {


size_t textHash(const QString &text)
{
    return size_t(qHash(text));
}

// The index of the element: the one selected when it is still of that kind and ID, else the
// first of that kind and ID; -1 when there is none.
int findElement(const XmlDocument &document, const SelectedElement &element)
{
    if (element.index >= 0 && size_t(element.index) < document.elements.size()) {
        const XmlElement &e = document.elements[size_t(element.index)];
        if (q(e.name) == element.kind && q(elementIdOf(e)) == element.id)
            return element.index;
    }
    for (size_t i = 0; i < document.elements.size(); ++i) {
        const XmlElement &e = document.elements[i];
        if (q(e.name) == element.kind && q(elementIdOf(e)) == element.id)
            return int(i);
    }
    return -1;
}

QString attributeValue(const XmlElement &element, const QString &name)
{
    for (const XmlAttribute &a : element.attributes)
        if (q(a.name) == name)
            return q(a.value);
    return {};
}

} // namespace

TextEdit attributeEdit(const XmlElement &element, const QString &name, const QString &value)
{
    for (const XmlAttribute &a : element.attributes)
        if (q(a.name) == name)
            return {int(a.valueRange.begin), int(a.valueRange.end - a.valueRange.begin),
                    xmlAttributeValue(value)};
    const std::int64_t at = element.attributes.empty()
                                ? element.startTag.begin + 1 + std::int64_t(element.name.size())
                                : element.attributes.back().valueRange.end + 1;
    return {int(at), 0, " " + name + "=\"" + xmlAttributeValue(value) + "\""};
}

QList<TextEdit> firstBodyEdits(const XmlDocument &document, const QString &text,
                               const QString &bodyId)
{
    // The first body is the one whose distance is the score and that the camera follows.
    QList<TextEdit> edits;
    for (const XmlElement &e : document.elements)
        if (e.name == "BODY")
            return edits;
    bool interface = false;
    for (const XmlElement &e : document.elements) {
        if (e.name == "GLOBAL" && attributeValue(e, "DistanceTravelledBodyID").isEmpty())
            edits.append(attributeEdit(e, "DistanceTravelledBodyID", bodyId));
        if (e.name == "INTERFACE") {
            interface = true;
            if (attributeValue(e, "TrackBodyID").isEmpty())
                edits.append(attributeEdit(e, "TrackBodyID", bodyId));
        }
    }
    if (!interface) {
        const Insertion at = insertionPoint(document, s(text), "INTERFACE", {});
        edits.append(
            {int(at.position), 0,
             "\n" + q(at.indentation) + elementText("INTERFACE", {{"TrackBodyID", bodyId}})});
    }
    return edits;
}

std::optional<SelectedElement> elementAt(const QString &text, int position)
{
    DiagnosticList problems;
    const XmlDocument document = readXmlText(s(text), "", ParseLimits(), problems);
    const qsizetype lineStart = text.lastIndexOf('\n', std::max(position - 1, 0)) + 1;
    qsizetype lineEnd = text.indexOf('\n', position);
    if (lineEnd < 0)
        lineEnd = text.size();
    for (const XmlElement &e : document.elements)
        if ((e.range.begin <= position && position <= e.range.end) ||
            (e.range.begin >= lineStart && e.range.begin < lineEnd))
            return SelectedElement{q(e.name), q(elementIdOf(e)),
                                   int(&e - document.elements.data())};
    return std::nullopt;
}

struct ModelEditing::Parsed {
    QString text;
    XmlDocument document;
};

ModelEditing::ModelEditing(QPlainTextEdit *editor, QWidget *dialogParent, Hooks hooks)
    : QObject(dialogParent), m_editor(editor), m_parent(dialogParent), m_hooks(std::move(hooks))
{
    connect(m_editor->document(), &QTextDocument::contentsChanged, this,
            &ModelEditing::updateUndoNames);
    connect(m_editor, &QPlainTextEdit::undoAvailable, this, &ModelEditing::updateUndoNames);
    connect(m_editor, &QPlainTextEdit::redoAvailable, this, &ModelEditing::updateUndoNames);
    m_availability = new QTimer(this);
    m_availability->setSingleShot(true);
    m_availability->setInterval(300);
    connect(m_availability, &QTimer::timeout, this, &ModelEditing::updateAvailability);
    connect(m_editor->document(), &QTextDocument::contentsChanged, m_availability,
            qOverload<>(&QTimer::start));
}

QString modelTextProblem(const QString &text)
{
    DiagnosticList problems;
    readXmlText(text.toStdString(), "", ParseLimits(), problems);
    for (const Diagnostic &d : problems.items()) {
        if (d.severity != Severity::Error)
            continue;
        const bool xml = d.message.find("not well formed") != std::string::npos;
        if (!xml && d.message.find("root") == std::string::npos &&
            d.message.find("empty") == std::string::npos)
            continue;
        return QString(xml ? "The model text is not well-formed XML (line %1: %2); correct it "
                             "in the editor first."
                           : "The model text is not a GaitSym model (line %1: %2); correct it "
                             "in the editor first.")
            .arg(d.location.line)
            .arg(QString::fromStdString(d.message));
    }
    return {};
}

void ModelEditing::updateAvailability()
{
    const QString reason = modelTextProblem(m_editor->toPlainText());
    if (reason == m_unavailable)
        return;
    m_unavailable = reason;
    QList<QAction *> actions = m_elementActions;
    if (m_newMenu)
        actions << m_newMenu->menuAction();
    for (QAction *a : actions) {
        a->setEnabled(reason.isEmpty());
        a->setStatusTip(reason);
    }
    emit availabilityChanged(reason);
}

void ModelEditing::addActions(QMenu *menu)
{
    QMenu *create = m_newMenu = menu->addMenu("&New Element");
    for (const ElementDescription &e : elementDescriptions()) {
        // STATE is written by model-state files, not made by hand.
        if (std::none_of(e.attributes.begin(), e.attributes.end(),
                         [](const AttributeDescription &a) { return a.use == Use::Model; }))
            continue;
        const QString kind = q(e.name);
        QAction *a =
            create->addAction("New " + kind + "…", this, [this, kind] { newElement(kind); });
        a->setToolTip(q(e.help));
    }
    auto onSelected = [this](auto command) {
        return [this, command] {
            const auto element = m_hooks.selected ? m_hooks.selected() : std::nullopt;
            if (!element) {
                emit message("Select one element in the Elements tree first");
                return;
            }
            (this->*command)(*element);
        };
    };
    QAction *edit = menu->addAction("&Edit Element…", QKeySequence("Ctrl+E"), this,
                                    onSelected(&ModelEditing::editElement));
    QAction *rename = menu->addAction("&Rename Element…", QKeySequence("F2"), this,
                                      onSelected(&ModelEditing::renameElement));
    QAction *duplicate = menu->addAction("D&uplicate Element", QKeySequence("Ctrl+D"), this,
                                         onSelected(&ModelEditing::duplicateElement));
    QAction *remove =
        menu->addAction("&Delete Element…", this, onSelected(&ModelEditing::deleteElement));
    m_elementActions = {edit, rename, duplicate, remove};
}

void ModelEditing::setUndoActions(QAction *undo, QAction *redo)
{
    m_undo = undo;
    m_redo = redo;
    updateUndoNames();
}

std::optional<ModelEditing::Parsed> ModelEditing::parse(const QString &action)
{
    Parsed parsed;
    parsed.text = m_editor->toPlainText();
    if (const QString problem = modelTextProblem(parsed.text); !problem.isEmpty()) {
        QMessageBox::warning(m_parent, action, problem);
        return std::nullopt;
    }
    DiagnosticList problems;
    parsed.document = readXmlText(s(parsed.text), "", ParseLimits(), problems);
    return parsed;
}

bool ModelEditing::newElement(const QString &kind)
{
    auto parsed = parse("New " + kind);
    if (!parsed)
        return false;
    // A model has one GLOBAL: New GLOBAL edits the one there is.
    if (kind == "GLOBAL")
        for (const XmlElement &e : parsed->document.elements)
            if (e.name == "GLOBAL")
                return editElement({kind, q(elementIdOf(e))});
    ElementDialogSetup setup = m_hooks.dialogSetup ? m_hooks.dialogSetup() : ElementDialogSetup();
    setup.modelText = parsed->text;
    setup.elementName = kind;
    setup.elementIndex = -1;
    ElementDialog dialog(setup, m_parent);
    if (dialog.exec() != QDialog::Accepted)
        return false;
    QList<TextEdit> edits = dialog.edits();
    if (kind == "BODY")
        edits.append(firstBodyEdits(parsed->document, parsed->text, dialog.elementId()));
    if (!makeEdits(edits, dialog.actionName(), parsed->text))
        return false;
    if (m_hooks.select)
        m_hooks.select({kind, dialog.elementId()});
    return true;
}

bool ModelEditing::editElement(const SelectedElement &element)
{
    auto parsed = parse("Edit " + element.kind);
    if (!parsed)
        return false;
    const int index = findElement(parsed->document, element);
    if (index < 0) {
        emit message("There is no " + element.kind + " " + element.id + " in the model text");
        return false;
    }
    ElementDialogSetup setup = m_hooks.dialogSetup ? m_hooks.dialogSetup() : ElementDialogSetup();
    setup.modelText = parsed->text;
    setup.elementIndex = index;
    ElementDialog dialog(setup, m_parent);
    if (dialog.exec() != QDialog::Accepted)
        return false;
    const QList<TextEdit> edits = dialog.edits();
    if (edits.isEmpty()) {
        emit message("Nothing changed in " + element.kind + " " + element.id);
        return false;
    }
    if (!makeEdits(edits, dialog.actionName(), parsed->text))
        return false;
    return true;
}

bool ModelEditing::renameElement(const SelectedElement &element)
{
    auto parsed = parse("Rename " + element.kind);
    if (!parsed)
        return false;
    const int index = findElement(parsed->document, element);
    if (index < 0 || element.id.isEmpty()) {
        emit message(element.kind + " has no ID to rename");
        return false;
    }
    bool ok = false;
    const QString title = "Rename " + element.kind + " " + element.id;
    const QString id =
        QInputDialog::getText(m_parent, title,
                              "New ID (every reference to it, inside position strings too, "
                              "changes with it):",
                              QLineEdit::Normal, element.id, &ok)
            .trimmed();
    if (!ok || id == element.id)
        return false;
    const std::string problem = idProblem(parsed->document, s(element.kind), s(id), size_t(index));
    if (!problem.empty()) {
        QMessageBox::warning(m_parent, title, "Cannot rename to " + id + ": " + q(problem));
        return false;
    }
    QList<TextEdit> edits;
    for (const TextReplacement &r :
         renameEdits(parsed->document, s(parsed->text), size_t(index), s(id)))
        edits.append({int(r.range.begin), int(r.range.end - r.range.begin), q(r.text)});
    if (!makeEdits(edits, "Rename " + element.kind + " " + element.id + " to " + id, parsed->text))
        return false;
    if (m_hooks.select)
        m_hooks.select({element.kind, id});
    return true;
}

bool ModelEditing::duplicateElement(const SelectedElement &element)
{
    auto parsed = parse("Duplicate " + element.kind);
    if (!parsed)
        return false;
    const int index = findElement(parsed->document, element);
    if (index < 0)
        return false;
    const XmlElement &e = parsed->document.elements[size_t(index)];
    if (element.id.isEmpty()) {
        QMessageBox::information(m_parent, "Duplicate " + element.kind,
                                 element.kind + " has no ID: a model has one GLOBAL, and a copy "
                                                "of the others would read as the same settings "
                                                "again.");
        return false;
    }
    const QString id = q(uniqueId(parsed->document, s(element.id)));
    // The element's own text, with its ID replaced.
    QString copy = parsed->text.mid(int(e.range.begin), int(e.range.end - e.range.begin));
    for (const XmlAttribute &a : e.attributes)
        if (iequals(a.name, "ID"))
            copy.replace(int(a.valueRange.begin - e.range.begin),
                         int(a.valueRange.end - a.valueRange.begin), xmlAttributeValue(id));
    QString indentation;
    for (qsizetype p = qsizetype(e.range.begin) - 1;
         p >= 0 && (parsed->text[p] == ' ' || parsed->text[p] == '\t'); --p)
        indentation.prepend(parsed->text[p]);
    if (!makeEdits({{int(e.range.end), 0, "\n" + indentation + copy}},
                   "Duplicate " + element.kind + " " + element.id, parsed->text))
        return false;
    if (m_hooks.select)
        m_hooks.select({element.kind, id});
    return true;
}

bool ModelEditing::deleteElement(const SelectedElement &element)
{
    auto parsed = parse("Delete " + element.kind);
    if (!parsed)
        return false;
    const XmlDocument &document = parsed->document;
    const int index = findElement(document, element);
    if (index < 0)
        return false;
    const QString title = ("Delete " + element.kind + " " + element.id).trimmed();
    const Dependents dependents = dependentsOf(document, s(parsed->text), size_t(index));
    std::set<size_t> doomed(dependents.elements.begin(), dependents.elements.end());
    doomed.insert(size_t(index));
    auto named = [&](size_t i) {
        const XmlElement &e = document.elements[i];
        return (q(e.name) + " " + q(elementIdOf(e))).trimmed();
    };
    // What goes with it, listed before anything is deleted.
    if (doomed.size() > 1) {
        QStringList list;
        for (size_t i : doomed)
            if (i != size_t(index))
                list << "  " + named(i);
        QMessageBox box(QMessageBox::Question, title,
                        QString("%1 elements depend on %2 and are deleted with it:")
                            .arg(list.size())
                            .arg(named(size_t(index))),
                        QMessageBox::Yes | QMessageBox::Cancel, m_parent);
        box.setInformativeText(list.join("\n") + "\n\nEdit ▸ Undo brings them all back.");
        box.button(QMessageBox::Yes)->setText("Delete All");
        box.setDefaultButton(QMessageBox::Cancel);
        if (box.exec() != QMessageBox::Yes)
            return false;
    }
    QList<TextEdit> edits;
    // The settings that named a deleted body name another one.
    if (!dependents.settings.empty()) {
        QStringList bodies;
        for (size_t i = 0; i < document.elements.size(); ++i)
            if (document.elements[i].name == "BODY" && !doomed.count(i))
                bodies << q(elementIdOf(document.elements[i]));
        QStringList settings;
        for (const IdReference &r : dependents.settings)
            settings << q(document.elements[r.element].name) + " " +
                            q(document.elements[r.element].attributes[r.attribute].name);
        if (!bodies.isEmpty()) {
            bool ok = false;
            const QString body = QInputDialog::getItem(m_parent, title,
                                                       settings.join(" and ") + " name " +
                                                           element.id + ". Which body instead?",
                                                       bodies, 0, false, &ok);
            if (!ok)
                return false;
            for (const IdReference &r : dependents.settings)
                edits.append({int(r.range.begin), int(r.range.end - r.range.begin),
                              xmlAttributeValue(body)});
        } else {
            emit message(settings.join(" and ") + " name no body now: the model cannot run "
                                                  "until a BODY is added and named there");
        }
    }
    // Each element with the white space before it on its line and that line's break.
    for (size_t i : doomed) {
        const XmlElement &e = document.elements[i];
        qsizetype begin = qsizetype(e.range.begin);
        while (begin > 0 && (parsed->text[begin - 1] == ' ' || parsed->text[begin - 1] == '\t'))
            --begin;
        if (begin > 0 && parsed->text[begin - 1] == '\n')
            --begin;
        else
            begin = qsizetype(e.range.begin);
        edits.append({int(begin), int(e.range.end - begin), QString()});
    }
    if (!makeEdits(edits, title, parsed->text))
        return false;
    return true;
}

bool ModelEditing::makeEdits(const QList<TextEdit> &edits, const QString &name,
                             const QString &basis)
{
    // The edits were worked out on `basis`: if the text changed meanwhile (a file opened while
    // a dialog was up), they would land in the wrong places.
    if (m_editor->toPlainText() != basis) {
        QMessageBox::warning(m_parent, name,
                             "The model text changed while the dialog was open, so nothing was "
                             "changed; do it again on the text as it is now.");
        return false;
    }
    const size_t before = textHash(m_editor->toPlainText());
    applyTextEdits(*m_editor, edits);
    m_steps.push_back({name, before, textHash(m_editor->toPlainText())});
    updateUndoNames();
    emit message(name);
    if (m_hooks.apply)
        m_hooks.apply();
    return true;
}

QString ModelEditing::undoName() const
{
    if (!m_editor->document()->isUndoAvailable())
        return {};
    const size_t now = textHash(m_editor->toPlainText());
    for (auto it = m_steps.rbegin(); it != m_steps.rend(); ++it)
        if (it->after == now)
            return it->name;
    return {};
}

QString ModelEditing::redoName() const
{
    if (!m_editor->document()->isRedoAvailable())
        return {};
    const size_t now = textHash(m_editor->toPlainText());
    for (auto it = m_steps.rbegin(); it != m_steps.rend(); ++it)
        if (it->before == now)
            return it->name;
    return {};
}

void ModelEditing::updateUndoNames()
{
    // A text put in whole (Open, Reload, New) ends the history, and with it the names.
    QTextDocument *document = m_editor->document();
    if (!document->isUndoAvailable() && !document->isRedoAvailable())
        m_steps.clear();
    if (m_undo) {
        const QString name = undoName();
        m_undo->setText(name.isEmpty() ? "&Undo" : "&Undo " + name);
    }
    if (m_redo) {
        const QString name = redoName();
        m_redo->setText(name.isEmpty() ? "&Redo" : "&Redo " + name);
    }
}

} // namespace gaitsym::gui
