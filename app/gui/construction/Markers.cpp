// SPDX-License-Identifier: GPL-3.0-or-later
// Markers: the marker commands of the Model menu, and marker files read and written. A marker's
// coordinates are always converted through its body's pose at the model's start (the BODY's
// Position and Quaternion as the parser reads them), which is the frame "BodyID x y z" means.
#include "Markers.h"

#include "ModelDocument.h"

#include "config/ModelDescription.h"
#include "config/ModelReferences.h"
#include "config/StringGrammar.h"
#include "config/XmlReader.h"

#include <QAction>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSaveFile>

#include <cmath>
#include <set>

namespace gaitsym::gui {

namespace {

// The header's column names, in order.
QStringList columnNames()
{
    return kMarkerCsvHeader.split(',');
}
constexpr qint64 kMaxMarkerFileBytes = 16 * 1024 * 1024;
constexpr int kMaxErrorsShown = 20;

// A converted point's coordinates that are only the conversion's rounding (under 1e-15 of the
// point's distance from the origin: 0 in a rotated frame comes out as 1e-17 or so) are 0.
Eigen::Vector3d withoutRounding(Eigen::Vector3d v)
{
    const double noise = 1e-15 * v.norm();
    for (int i = 0; i < 3; ++i)
        if (std::abs(v[i]) < noise)
            v[i] = 0;
    return v;
}

QString markerVector(const Eigen::Vector3d &v)
{
    const Eigen::Vector3d clean = withoutRounding(v);
    return markerNumber(clean.x()) + " " + markerNumber(clean.y()) + " " + markerNumber(clean.z());
}

// A line's fields: split at commas outside double quotes; a quoted field loses its quotes ("" is
// a quote inside one), every field its white space at the ends. Nothing, when a quote is not
// closed.
std::optional<QStringList> splitCsvLine(const QString &line)
{
    QStringList fields;
    QString field;
    bool quoted = false;
    for (qsizetype i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            fields << field.trimmed();
            field.clear();
        } else {
            field += c;
        }
    }
    if (quoted)
        return std::nullopt;
    fields << field.trimmed();
    return fields;
}

// A field as a message quotes it: "nothing" when empty, cut short when long.
QString found(const QString &field)
{
    if (field.isEmpty())
        return "nothing";
    return "\"" + (field.size() > 40 ? field.left(40) + "…" : field) + "\"";
}

QString quotedForCsv(const QString &field)
{
    if (!field.contains(',') && !field.contains('"'))
        return field;
    return '"' + QString(field).replace("\"", "\"\"") + '"';
}

// The frame of a body at the model's start: the identity for World and for a body the model
// does not have.
scene::Pose poseOf(const BodyPoses &bodies, const QString &body)
{
    auto it = bodies.find(body);
    return it == bodies.end() ? scene::Pose() : it->second;
}

Eigen::Vector3d toLocal(const scene::Pose &pose, const Eigen::Vector3d &world)
{
    return pose.orientation.conjugate() * (world - pose.position);
}

const XmlAttribute *attributeNamed(const XmlElement &element, const QString &name)
{
    for (const XmlAttribute &a : element.attributes)
        if (iequals(a.name, s(name)))
            return &a;
    return nullptr;
}

// "Marker1", "Marker2" ...: the first that no element uses.
QString freeMarkerId(const XmlDocument &document)
{
    for (int n = 1;; ++n) {
        const QString id = "Marker" + QString::number(n);
        if (isValidId(document, "MARKER", s(id)))
            return id;
    }
}

} // namespace

QString markerNumber(double value)
{
    return QString::number(value + 0.0, 'g', 15);
}

BodyPoses startPoses(const ModelDescription &model)
{
    BodyPoses poses;
    for (const BodyDescription &b : model.bodies)
        poses[q(b.id)] = scene::Pose{b.position, b.orientation};
    return poses;
}

MarkerCsv readMarkerCsv(const QString &fileName, const QString &text, const XmlDocument &document,
                        const BodyPoses &bodies)
{
    MarkerCsv result;
    const QStringList columns = columnNames();
    auto error = [&](int line, const QString &column, const QString &what) {
        result.errors << fileName + ":" + QString::number(line) + ": " +
                             (column.isEmpty() ? QString() : "column " + column + ": ") + what;
    };
    QString content = text;
    if (content.startsWith(QChar(0xfeff)))
        content.remove(0, 1);
    QStringList lines = content.split('\n');
    for (QString &line : lines)
        if (line.endsWith('\r'))
            line.chop(1);

    // The header, exactly (but for white space around the names).
    const auto header = lines.isEmpty() ? std::nullopt : splitCsvLine(lines.front());
    if (!header || header->join(',') != kMarkerCsvHeader) {
        const QString first = lines.isEmpty() ? QString() : lines.front().trimmed();
        const QString what = first.isEmpty() ? QString("an empty line") : found(first);
        QString column;
        for (qsizetype i = 0; header && i < columns.size(); ++i)
            if (i >= header->size() || header->at(i) != columns[i]) {
                column = columns[i];
                break;
            }
        error(1, column, "expected the header " + kMarkerCsvHeader + ", found " + what);
        return result;
    }

    // The model's markers by ID, and the other elements' IDs.
    std::map<QString, size_t> markers;
    std::map<QString, size_t> bodyElements;
    for (size_t i = 0; i < document.elements.size(); ++i) {
        const XmlElement &e = document.elements[i];
        const QString id = q(elementIdOf(e));
        if (e.name == "MARKER" && !markers.count(id))
            markers[id] = i;
        if (e.name == "BODY" && !bodyElements.count(id))
            bodyElements[id] = i;
    }
    const XmlDocument noElements;
    std::map<QString, int> rowOf; // IDs seen so far, and their lines

    for (qsizetype index = 1; index < lines.size(); ++index) {
        const int line = int(index) + 1;
        if (lines[index].trimmed().isEmpty())
            continue;
        const auto fields = splitCsvLine(lines[index]);
        if (!fields) {
            error(line, "", "a double quote is not closed");
            continue;
        }
        if (fields->size() != columns.size()) {
            error(line, "",
                  QString("expected %1 columns (%2), found %3")
                      .arg(columns.size())
                      .arg(kMarkerCsvHeader)
                      .arg(fields->size()));
            continue;
        }
        MarkerRow row;
        row.line = line;
        row.id = fields->at(0);
        row.bodyId = fields->at(1);
        bool good = true;

        // The ID: valid, once in the file, and a MARKER's or nobody's in the model.
        if (std::int64_t(s(row.id).size()) > ParseLimits().maxIdLength) {
            error(line, "MarkerID",
                  QString("expected an ID of at most %1 bytes, found %2 bytes")
                      .arg(ParseLimits().maxIdLength)
                      .arg(s(row.id).size()));
            good = false;
        } else if (const std::string problem = idProblem(noElements, "MARKER", s(row.id));
                   !problem.empty()) {
            error(line, "MarkerID", "expected a marker ID: " + q(problem));
            good = false;
        } else if (auto seen = rowOf.find(row.id); seen != rowOf.end()) {
            error(line, "MarkerID",
                  "\"" + row.id + "\" is the ID of line " + QString::number(seen->second) +
                      " already: expected each marker once");
            good = false;
        } else if (auto marker = markers.find(row.id); marker != markers.end()) {
            row.replaces = int(marker->second);
        } else if (const std::string taken = idProblem(document, "MARKER", s(row.id));
                   !taken.empty()) {
            error(line, "MarkerID", "expected an ID free in the model: " + q(taken));
            good = false;
        }
        if (!row.id.isEmpty())
            rowOf.emplace(row.id, line);

        // The body: World or one of the model's, before the marker it would replace.
        if (row.bodyId != "World" && !bodies.count(row.bodyId)) {
            error(line, "BodyID",
                  "expected World or a BODY of the model, found " + found(row.bodyId));
            good = false;
        } else if (row.replaces >= 0 && row.bodyId != "World" && bodyElements.count(row.bodyId) &&
                   bodyElements[row.bodyId] > size_t(row.replaces)) {
            const XmlElement &marker = document.elements[size_t(row.replaces)];
            const XmlElement &body = document.elements[bodyElements[row.bodyId]];
            error(line, "BodyID",
                  QString("the model's MARKER %1 (line %2) comes before BODY %3 (line %4): "
                          "expected a body defined before the marker")
                      .arg(row.id)
                      .arg(marker.location.line)
                      .arg(row.bodyId)
                      .arg(body.location.line));
            good = false;
        }

        const QString frame = fields->at(2).toLower();
        if (frame == "world") {
            row.frame = MarkerFrame::World;
        } else if (frame == "body") {
            row.frame = MarkerFrame::Body;
        } else {
            error(line, "Frame", "expected world or body, found " + found(fields->at(2)));
            good = false;
        }

        for (int axis = 0; axis < 3; ++axis) {
            const QString &value = fields->at(3 + axis);
            if (auto x = parseNumber(s(value))) {
                row.position[axis] = *x;
            } else {
                error(line, columns[3 + axis], "expected a finite number, found " + found(value));
                good = false;
            }
        }
        if (good)
            result.rows.push_back(row);
    }
    return result;
}

QString markerCsvText(const ModelDescription &model, MarkerFrame frame)
{
    const BodyPoses bodies = startPoses(model);
    QString text = kMarkerCsvHeader + "\n";
    for (const MarkerDescription &m : model.markers) {
        const QString body = m.bodyID.empty() ? QString("World") : q(m.bodyID);
        const Eigen::Vector3d p = withoutRounding(
            frame == MarkerFrame::World ? m.worldPosition
                                        : toLocal(poseOf(bodies, body), m.worldPosition));
        QStringList fields = {quotedForCsv(q(m.id)),
                              quotedForCsv(body),
                              frame == MarkerFrame::World ? "world" : "body",
                              markerNumber(p.x()),
                              markerNumber(p.y()),
                              markerNumber(p.z())};
        text += fields.join(',') + "\n";
    }
    return text;
}

QString markerPositionValue(const MarkerRow &row, const BodyPoses &bodies)
{
    if (row.bodyId == "World")
        return markerVector(row.position);
    const Eigen::Vector3d local = row.frame == MarkerFrame::Body
                                      ? row.position
                                      : toLocal(poseOf(bodies, row.bodyId), row.position);
    return row.bodyId + " " + markerVector(local);
}

MarkerImportEdits markerImportEdits(const QString &modelText, const XmlDocument &document,
                                    const std::vector<MarkerRow> &rows, const BodyPoses &bodies,
                                    const QString &fileName)
{
    MarkerImportEdits result;
    std::vector<std::string> onBodies;
    for (const MarkerRow &row : rows)
        if (row.replaces < 0 && row.bodyId != "World")
            onBodies.push_back(s(row.bodyId));
    const Insertion at = insertionPoint(document, s(modelText), "MARKER", onBodies);
    QString added;
    for (const MarkerRow &row : rows) {
        const QString position = markerPositionValue(row, bodies);
        if (row.replaces < 0) {
            added += "\n" + q(at.indentation) +
                     elementText("MARKER",
                                 {{"ID", row.id}, {"BodyID", row.bodyId}, {"Position", position}});
            result.added << row.id;
            continue;
        }
        // BodyID and Position replaced where the element has them; those it lacks added
        // together after its last attribute.
        const XmlElement &marker = document.elements[size_t(row.replaces)];
        TextEdit appended;
        for (const auto &[name, value] :
             AttributeList{{"BodyID", row.bodyId}, {"Position", position}}) {
            if (const XmlAttribute *a = attributeNamed(marker, name)) {
                if (q(a->value) != value)
                    result.edits.append({int(a->valueRange.begin),
                                         int(a->valueRange.end - a->valueRange.begin),
                                         xmlAttributeValue(value)});
                continue;
            }
            const TextEdit edit = attributeEdit(marker, name, value);
            appended.position = edit.position;
            appended.text += edit.text;
        }
        if (!appended.text.isEmpty())
            result.edits.append(appended);
        result.replaced << row.id;
    }
    if (!added.isEmpty() && at.position >= 0)
        result.edits.append({int(at.position), 0, added});
    const QString file = QFileInfo(fileName).fileName();
    result.name = rows.size() == 1
                      ? "Import Marker " + rows.front().id + " from " + file
                      : QString("Import %1 Markers from %2").arg(rows.size()).arg(file);
    return result;
}

// --- the commands ----------------------------------------------------------------------------

struct Markers::Model {
    QString text;
    XmlDocument document;
    ModelDescription description;
    BodyPoses bodies;
};

Markers::Markers(ModelEditing *editing, QPlainTextEdit *editor, QWidget *dialogParent, Hooks hooks)
    : QObject(dialogParent), m_editing(editing), m_editor(editor), m_parent(dialogParent),
      m_hooks(std::move(hooks))
{
}

void Markers::addActions(QMenu *menu)
{
    QList<QAction *> actions;
    QAction *create = menu->addAction("New &Marker at Cursor", QKeySequence("Ctrl+Shift+M"), this,
                                      &Markers::newMarkerAtCursor);
    create->setToolTip("A MARKER at the 3D cursor, on the body it was put on");
    QAction *move = menu->addAction("Mo&ve Marker to Cursor", this, &Markers::moveMarkerToCursor);
    move->setToolTip("The selected marker to the 3D cursor; it stays on its body");
    QAction *import = menu->addAction("Import Markers from CSV…", this, &Markers::importMarkers);
    import->setToolTip("Markers from a file of rows " + kMarkerCsvHeader);
    QAction *exportAction =
        menu->addAction("Export Markers to CSV…", this, &Markers::exportMarkers);
    exportAction->setToolTip("The model's markers into a file of rows " + kMarkerCsvHeader);
    actions << create << move << import << exportAction;
    for (QAction *a : actions) {
        connect(m_editing, &ModelEditing::availabilityChanged, a, [a](const QString &reason) {
            a->setEnabled(reason.isEmpty());
            a->setStatusTip(reason);
        });
        a->setEnabled(m_editing->unavailableReason().isEmpty());
    }
}

void Markers::refuse(const QString &action, const QString &why)
{
    QMessageBox::warning(m_parent, action, why);
    emit message(action + ": " + why);
}

std::optional<Markers::Model> Markers::readModel(const QString &action)
{
    Model model;
    model.text = m_editor->toPlainText();
    if (const QString problem = modelTextProblem(model.text); !problem.isEmpty()) {
        refuse(action, problem);
        return std::nullopt;
    }
    const QString file = m_hooks.modelFile ? m_hooks.modelFile() : QString();
    DiagnosticList ignored;
    model.document = readXmlText(s(model.text), s(file), ParseLimits(), ignored);
    ParseOptions options;
    if (m_hooks.graphicsRoot)
        options.graphicsRoot = s(m_hooks.graphicsRoot());
    model.description = parseModelText(s(model.text), s(file), options);
    model.bodies = startPoses(model.description);
    return model;
}

std::optional<Eigen::Vector3d> Markers::cursorAtStart(const Model &model, QString *body,
                                                      const QString &action)
{
    const ElementDialogSetup cursor = m_hooks.cursor ? m_hooks.cursor() : ElementDialogSetup();
    if (!cursor.cursor) {
        refuse(action, "There is no 3D cursor yet: Shift + click a body in the view to place it "
                       "first.");
        return std::nullopt;
    }
    // The cursor's point on its body as the body is now, put where the body is at the start.
    Eigen::Vector3d world = *cursor.cursor;
    *body = cursor.cursorBody.isEmpty() ? QString("World") : cursor.cursorBody;
    if (*body != "World") {
        auto start = model.bodies.find(*body);
        if (start == model.bodies.end()) {
            refuse(action, "The 3D cursor is on body " + *body +
                               ", which the model text no longer has: Apply the text and "
                               "place the cursor again.");
            return std::nullopt;
        }
        if (cursor.cursorBodyPose)
            world = start->second.toWorld(toLocal(*cursor.cursorBodyPose, world));
    }
    return world;
}

bool Markers::newMarkerAtCursor()
{
    const QString action = "New Marker at Cursor";
    const auto model = readModel(action);
    if (!model)
        return false;
    QString body;
    const auto world = cursorAtStart(*model, &body, action);
    if (!world)
        return false;
    MarkerRow row;
    row.id = freeMarkerId(model->document);
    row.bodyId = body;
    row.frame = MarkerFrame::World;
    row.position = *world;
    const std::vector<std::string> on =
        body == "World" ? std::vector<std::string>() : std::vector<std::string>{s(body)};
    const Insertion at = insertionPoint(model->document, s(model->text), "MARKER", on);
    if (at.position < 0)
        return false;
    const QString element = elementText(
        "MARKER",
        {{"ID", row.id}, {"BodyID", body}, {"Position", markerPositionValue(row, model->bodies)}});
    const QList<TextEdit> edits = {{int(at.position), 0, "\n" + q(at.indentation) + element}};
    if (!m_editing->makeEdits(edits, "New MARKER " + row.id + " at Cursor", model->text))
        return false;
    if (m_hooks.select)
        m_hooks.select(SelectedElement{"MARKER", row.id, -1});
    return true;
}

bool Markers::moveMarkerToCursor()
{
    const QString action = "Move Marker to Cursor";
    const auto selected = m_hooks.selected ? m_hooks.selected() : std::nullopt;
    if (!selected || selected->kind != "MARKER") {
        refuse(action, "Select a MARKER in the Elements tree first.");
        return false;
    }
    const auto model = readModel(action);
    if (!model)
        return false;
    // The marker as the selection names it (by its place, else by its ID).
    const XmlElement *marker = nullptr;
    const auto &elements = model->document.elements;
    if (selected->index >= 0 && size_t(selected->index) < elements.size() &&
        elements[size_t(selected->index)].name == "MARKER" &&
        q(elementIdOf(elements[size_t(selected->index)])) == selected->id)
        marker = &elements[size_t(selected->index)];
    for (size_t i = 0; !marker && i < elements.size(); ++i)
        if (elements[i].name == "MARKER" && q(elementIdOf(elements[i])) == selected->id)
            marker = &elements[i];
    if (!marker) {
        refuse(action, "The model text has no MARKER " + selected->id + ".");
        return false;
    }
    const XmlAttribute *bodyAttribute = attributeNamed(*marker, "BodyID");
    const QString body = bodyAttribute ? q(trim(bodyAttribute->value)) : QString();
    if (body.isEmpty() || (body != "World" && !model->bodies.count(body))) {
        refuse(action, QString("MARKER %1 (line %2) is on no body the model has (BodyID \"%3\"): "
                               "correct its BodyID first.")
                           .arg(selected->id)
                           .arg(marker->location.line)
                           .arg(body));
        return false;
    }
    QString cursorBody;
    const auto world = cursorAtStart(*model, &cursorBody, action);
    if (!world)
        return false;
    MarkerRow row;
    row.id = selected->id;
    row.bodyId = body;
    row.frame = MarkerFrame::World;
    row.position = *world;
    const QString position = markerPositionValue(row, model->bodies);
    const XmlAttribute *old = attributeNamed(*marker, "Position");
    const TextEdit edit =
        old ? TextEdit{int(old->valueRange.begin), int(old->valueRange.end - old->valueRange.begin),
                       xmlAttributeValue(position)}
            : attributeEdit(*marker, "Position", position);
    if (!m_editing->makeEdits({edit}, "Move MARKER " + row.id + " to Cursor", model->text))
        return false;
    if (m_hooks.select)
        m_hooks.select(SelectedElement{"MARKER", row.id, -1});
    return true;
}

bool Markers::importMarkers()
{
    const QString folder =
        m_hooks.modelFile ? QFileInfo(m_hooks.modelFile()).absolutePath() : QString();
    const QString file = fileNamePrompts().openFileName(m_parent, "Import markers from CSV", folder,
                                                        "Marker files (*.csv);;All (*)");
    return !file.isEmpty() && importFile(file);
}

bool Markers::importFile(const QString &path)
{
    const QString action = "Import Markers from CSV";
    QFile file(path);
    if (QFileInfo(path).size() > kMaxMarkerFileBytes) {
        refuse(action, QString("Nothing was imported: %1 is larger than %2 MiB, too large for a "
                               "marker file.")
                           .arg(path)
                           .arg(kMaxMarkerFileBytes / (1024 * 1024)));
        return false;
    }
    if (!file.open(QIODevice::ReadOnly)) {
        refuse(action, "Nothing was imported: cannot read " + path + ": " + file.errorString());
        return false;
    }
    const QString text = QString::fromUtf8(file.read(kMaxMarkerFileBytes));
    const auto model = readModel(action);
    if (!model)
        return false;
    const MarkerCsv csv = readMarkerCsv(path, text, model->document, model->bodies);
    if (!csv.errors.isEmpty()) {
        QStringList shown = csv.errors.mid(0, kMaxErrorsShown);
        if (csv.errors.size() > kMaxErrorsShown)
            shown << QString("… and %1 more").arg(csv.errors.size() - kMaxErrorsShown);
        QMessageBox::warning(m_parent, action,
                             QString("Nothing was imported: %1 has %2 bad row(s).\n\n%3")
                                 .arg(QFileInfo(path).fileName())
                                 .arg(csv.errors.size())
                                 .arg(shown.join("\n")));
        emit message("Nothing was imported: " + csv.errors.front());
        return false;
    }
    if (csv.rows.empty()) {
        refuse(action, "Nothing was imported: " + path + " has no markers after its header.");
        return false;
    }
    // Markers of IDs the model has are replaced only when the user says so.
    QStringList existing;
    for (const MarkerRow &row : csv.rows)
        if (row.replaces >= 0)
            existing << row.id;
    if (!existing.isEmpty()) {
        QMessageBox question(QMessageBox::Question, action,
                             QString("The model has %1 of the file's markers already: %2.")
                                 .arg(existing.size())
                                 .arg(existing.join(", ")),
                             QMessageBox::Yes | QMessageBox::Cancel, m_parent);
        question.setObjectName("MarkerReplaceQuestion");
        question.setInformativeText("Replace their bodies and positions with the file's (their "
                                    "orientations stay), and add the others?");
        question.button(QMessageBox::Yes)->setText("Replace");
        question.setDefaultButton(QMessageBox::Cancel);
        if (question.exec() != QMessageBox::Yes)
            return false;
    }
    const MarkerImportEdits edits =
        markerImportEdits(model->text, model->document, csv.rows, model->bodies, path);
    if (edits.edits.isEmpty()) {
        emit message("The model's markers are as " + QFileInfo(path).fileName() + " has them");
        return false;
    }
    if (!m_editing->makeEdits(edits.edits, edits.name, model->text))
        return false;
    QString said = edits.name;
    if (!edits.replaced.isEmpty())
        said += QString(" (%1 replaced)").arg(edits.replaced.size());
    emit message(said);
    return true;
}

bool Markers::exportMarkers()
{
    const QString action = "Export Markers to CSV";
    if (!exportableModel(action))
        return false;
    QMessageBox question(QMessageBox::Question, action,
                         "In which coordinates are the markers written?",
                         QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel, m_parent);
    question.setObjectName("MarkerExportFrame");
    question.setInformativeText("Body: each marker in its body's frame at the model's start "
                                "(Frame body). World: in world coordinates (Frame world).");
    question.button(QMessageBox::Yes)->setText("Body Coordinates");
    question.button(QMessageBox::No)->setText("World Coordinates");
    const int answer = question.exec();
    if (answer != QMessageBox::Yes && answer != QMessageBox::No)
        return false;
    const QString modelFile = m_hooks.modelFile ? m_hooks.modelFile() : QString();
    const QFileInfo model(modelFile);
    const QString suggested = modelFile.isEmpty() ? QString("markers.csv")
                                                  : model.absolutePath() + "/" +
                                                        model.completeBaseName() + "-markers.csv";
    QString path = fileNamePrompts().saveFileName(m_parent, "Export markers to CSV", suggested,
                                                  "Marker files (*.csv);;All (*)");
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += ".csv";
    return exportFile(path, answer == QMessageBox::Yes ? MarkerFrame::Body : MarkerFrame::World);
}

std::optional<Markers::Model> Markers::exportableModel(const QString &action)
{
    auto model = readModel(action);
    if (!model)
        return std::nullopt;
    // Every MARKER of the text must have been read, or the file would silently lack it.
    std::set<std::string> read;
    for (const MarkerDescription &m : model->description.markers)
        read.insert(m.id);
    for (const XmlElement &e : model->document.elements) {
        if (e.name != "MARKER" || read.count(elementIdOf(e)))
            continue;
        const int lastLine =
            e.location.line +
            int(model->text.mid(int(e.range.begin), int(e.range.end - e.range.begin)).count('\n'));
        QString why;
        for (const Diagnostic &d : model->description.diagnostics.items())
            if (why.isEmpty() && d.severity == Severity::Error &&
                d.location.line >= e.location.line && d.location.line <= lastLine)
                why = ": " + q(d.message);
        refuse(action, QString("Nothing was written: MARKER %1 (line %2) cannot be read%3. "
                               "Correct it first.")
                           .arg(q(elementIdOf(e)))
                           .arg(e.location.line)
                           .arg(why));
        return std::nullopt;
    }
    if (model->description.markers.empty()) {
        refuse(action, "Nothing was written: the model has no markers.");
        return std::nullopt;
    }
    return model;
}

bool Markers::exportFile(const QString &path, MarkerFrame frame)
{
    const auto model = exportableModel("Export Markers to CSV");
    if (!model)
        return false;
    QSaveFile file(path);
    const QByteArray bytes = markerCsvText(model->description, frame).toUtf8();
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        refuse("Export Markers to CSV", "Cannot write " + path + ": " + file.errorString());
        return false;
    }
    emit message(QString("Exported %1 markers to %2 (%3 coordinates)")
                     .arg(model->description.markers.size())
                     .arg(path)
                     .arg(frame == MarkerFrame::World ? "world" : "body"));
    return true;
}

} // namespace gaitsym::gui
