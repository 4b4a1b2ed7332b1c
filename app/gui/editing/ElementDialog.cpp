// SPDX-License-Identifier: GPL-3.0-or-later
// ElementDialog: one form row per described attribute of the element's Type and Strap, the
// parser's word on the text OK would make, and the small plot of a driver's value.
#include "ElementDialog.h"

#include "config/AttributeSchema.h"
#include "config/ModelDescription.h"
#include "config/ModelReferences.h"
#include "config/StringGrammar.h"
#include "config/XmlReader.h"
#include "model/drivers/Driver.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>

#include <cmath>
#include <map>
#include <set>

namespace gaitsym::gui {

namespace {


bool startsWithLetter(const std::string &token)
{
    return !token.empty() && std::isalpha(static_cast<unsigned char>(token[0]));
}

// Whether `text` is a value of the kind as it stands (for prefilling a default).
bool isPlainValue(const AttributeDescription &a, const std::string &text)
{
    const auto tokens = tokenize(text);
    auto allNumbers = [&] {
        for (const auto &t : tokens)
            if (!parseNumber(t))
                return false;
        return !tokens.empty();
    };
    switch (a.kind) {
    case ValueKind::Number:
    case ValueKind::PositiveNumber:
    case ValueKind::Integer:
        return tokens.size() == 1 && parseNumber(tokens[0]);
    case ValueKind::NumberOrInfinity:
        return tokens.size() == 1 && parseNumber(tokens[0], true);
    case ValueKind::Angle:
        return tokens.size() == 1 && parseAngleToken(tokens[0]);
    case ValueKind::Boolean:
        return parseBoolean(text).has_value();
    case ValueKind::Choice:
        return std::find(a.words.begin(), a.words.end(), text) != a.words.end();
    case ValueKind::Vector3:
        return tokens.size() == 3 && allNumbers();
    case ValueKind::NumberList:
        return allNumbers() && (a.count == 0 || int(tokens.size()) == a.count);
    default:
        return false;
    }
}

// The attribute naming the body whose frame a point of this element is in, when the value is
// given without a body: JOINT anchors are on Body1, a muscle's points on their own bodies.
QString frameBodyAttribute(const QString &element, const QString &attribute)
{
    if (element == "JOINT")
        return "Body1ID";
    if (element == "GEOM" || element == "MARKER" || element == "REPORTER")
        return "BodyID";
    if (element != "MUSCLE")
        return {};
    if (attribute == "Origin" || attribute == "Insertion" || attribute == "MidPoint")
        return attribute + "BodyID";
    if (attribute.startsWith("Cylinder"))
        return "CylinderBodyID";
    if (attribute.startsWith("ViaPoint"))
        return "ViaPointBody" + attribute.mid(8);
    return {};
}

// Whether GaitSym 2014 reads this attribute as plain numbers in OldStyleInputs mode
// (behaviour notes 2.2): joint anchors and axes (not AMotor's Axis), geom and muscle points.
bool plainNumbersInOldStyle(const QString &element, const QString &attribute)
{
    if (element == "JOINT")
        return attribute != "Axis";
    return element == "GEOM" || element == "MUSCLE";
}

// "Joint1", "Joint2" ...: the first that no element uses.
QString newId(const XmlDocument &document, const QString &kind)
{
    const QString base = kind.left(1) + kind.mid(1).toLower();
    for (int n = 1;; ++n)
        if (isValidId(document, s(kind), s(base + QString::number(n))))
            return base + QString::number(n);
}

struct Field {
    QString name; // the attribute, with '#' replaced by its index
    const AttributeDescription *description = nullptr;
    QWidget *widget = nullptr;
    QLabel *message = nullptr;
    std::function<QString()> value; // as written; empty: not written
};

} // namespace

struct ElementDialog::Private {
    ElementDialogSetup setup;
    const ElementDescription *description = nullptr;
    XmlDocument document;
    const XmlElement *element = nullptr; // the element edited, or null for a new one
    QString name;                        // the element's kind
    QString type, strap;
    bool oldStyle = true;

    QComboBox *typeBox = nullptr, *strapBox = nullptr;
    QSpinBox *viaCount = nullptr;
    QFormLayout *kinds = nullptr; // Type, Strap and the number of via points
    QWidget *formHost = nullptr;
    QFormLayout *form = nullptr;
    QLabel *groupNotes = nullptr;
    QListWidget *problemList = nullptr;
    QChart *plot = nullptr;
    QLineSeries *plotSeries = nullptr;
    QTimer checkTimer;
    std::vector<Field> fields;
    // Values typed so far by attribute name, kept when the Type changes.
    std::map<QString, QString> typed;
    std::vector<Diagnostic> problems;
    std::vector<QString> ownProblems; // forms GaitSym 2014 would read differently
    std::vector<QString> ownNotes;
    // The errors the element had before this dialog ("attribute|message"): listed, but they do
    // not stop OK, so that a file can be mended one value at a time.
    std::set<std::string> originalErrors;
    std::map<std::string, scene::Pose> startPoses; // bodies at the model's start, by ID
    // The model's markers at its start, for points and axes taken from them.
    struct MarkerPoint {
        QString id, body;
        Eigen::Vector3d world;
    };
    std::vector<MarkerPoint> markers;
    bool hasMarkers = false; // the text has a MARKER element

    // The element's attributes by name, in any case (as the parser reads them).
    const XmlAttribute *originalAttribute(const QString &attribute) const
    {
        if (!element)
            return nullptr;
        for (const auto &a : element->attributes)
            if (iequals(a.name, s(attribute)))
                return &a;
        return nullptr;
    }
    QString original(const QString &attribute) const
    {
        const XmlAttribute *a = originalAttribute(attribute);
        return a ? q(a->value) : QString();
    }
    bool hasOriginal(const QString &attribute) const { return originalAttribute(attribute); }
    QString fieldValue(const QString &attribute) const
    {
        for (const Field &f : fields)
            if (f.name == attribute)
                return f.value();
        return {};
    }
    // The position in the text before which an element may be referred to.
    std::int64_t referenceLimit() const
    {
        return element ? element->range.begin : std::numeric_limits<std::int64_t>::max();
    }
};

ElementDialog::ElementDialog(ElementDialogSetup setup, QWidget *parent)
    : QDialog(parent), d(std::make_unique<Private>())
{
    d->setup = std::move(setup);
    DiagnosticList ignored;
    d->document = readXmlText(s(d->setup.modelText), s(d->setup.fileName), ParseLimits(), ignored);
    if (d->setup.elementIndex >= 0 && size_t(d->setup.elementIndex) < d->document.elements.size())
        d->element = &d->document.elements[size_t(d->setup.elementIndex)];
    d->name = d->element ? q(d->element->name) : d->setup.elementName;
    d->hasMarkers = std::any_of(d->document.elements.begin(), d->document.elements.end(),
                                [](const XmlElement &e) { return e.name == "MARKER"; });
    d->description = findElementDescription(s(d->name));
    setObjectName("ElementDialog");
    setWindowTitle(d->element ? ("Edit " + d->name + " " + q(elementIdOf(*d->element))).trimmed()
                              : "New " + d->name);

    auto *layout = new QVBoxLayout(this);
    if (!d->description) {
        layout->addWidget(new QLabel(d->name + " is not an element this version describes"));
        auto *box = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
        connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
        layout->addWidget(box);
        return;
    }
    auto *help = new QLabel(q(d->description->help), this);
    help->setWordWrap(true);
    layout->addWidget(help);

    // Type and Strap choose the rows.
    auto *kinds = d->kinds = new QFormLayout();
    d->type = d->element ? d->original("Type") : d->setup.type;
    if (d->type.isEmpty())
        d->type = q(d->description->defaultType.empty() && !d->description->types.empty()
                        ? d->description->types.front()
                        : d->description->defaultType);
    if (!d->description->types.empty()) {
        d->typeBox = new QComboBox(this);
        d->typeBox->setObjectName("Type");
        for (const auto &t : d->description->types)
            d->typeBox->addItem(q(t));
        if (d->typeBox->findText(d->type) < 0)
            d->typeBox->addItem(d->type);
        d->typeBox->setCurrentText(d->type);
        kinds->addRow("Type", d->typeBox);
    }
    if (!d->description->straps.empty()) {
        d->strap = d->element ? d->original("Strap") : d->setup.strap;
        if (d->strap.isEmpty())
            d->strap = q(d->description->straps.front());
        d->strapBox = new QComboBox(this);
        d->strapBox->setObjectName("Strap");
        for (const auto &t : d->description->straps)
            d->strapBox->addItem(q(t));
        if (d->strapBox->findText(d->strap) < 0)
            d->strapBox->addItem(d->strap);
        d->strapBox->setCurrentText(d->strap);
        kinds->addRow("Strap", d->strapBox);
    }
    // How many via points an NPoint strap has.
    d->viaCount = new QSpinBox(this);
    d->viaCount->setObjectName("ViaPointCount");
    d->viaCount->setRange(1, 99);
    int vias = 0;
    if (d->element)
        while (d->hasOriginal("ViaPoint" + QString::number(vias)))
            ++vias;
    d->viaCount->setValue(std::max(vias, 1));
    d->viaCount->setToolTip("The number of via points of an NPoint strap");
    kinds->addRow("Via points", d->viaCount);
    layout->addLayout(kinds);

    auto *scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    d->formHost = new QWidget(scroll);
    d->form = new QFormLayout(d->formHost);
    scroll->setWidget(d->formHost);
    layout->addWidget(scroll, 1);
    d->groupNotes = new QLabel(this);
    d->groupNotes->setWordWrap(true);
    layout->addWidget(d->groupNotes);

    if (d->name == "DRIVER") {
        d->plot = new QChart();
        d->plotSeries = new QLineSeries();
        d->plot->addSeries(d->plotSeries);
        d->plot->legend()->hide();
        auto *x = new QValueAxis(), *y = new QValueAxis();
        x->setTitleText("time (s)");
        d->plot->addAxis(x, Qt::AlignBottom);
        d->plot->addAxis(y, Qt::AlignLeft);
        d->plotSeries->attachAxis(x);
        d->plotSeries->attachAxis(y);
        auto *view = new QChartView(d->plot, this);
        view->setObjectName("DriverPlot");
        view->setMinimumHeight(140);
        view->setRenderHint(QPainter::Antialiasing);
        layout->addWidget(view);
    }

    layout->addWidget(new QLabel("What the parser says of this element:", this));
    d->problemList = new QListWidget(this);
    d->problemList->setObjectName("ElementProblems");
    d->problemList->setMaximumHeight(110);
    layout->addWidget(d->problemList);
    auto *box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(box, &QDialogButtonBox::accepted, this, &ElementDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(box);

    d->checkTimer.setSingleShot(true);
    d->checkTimer.setInterval(200);
    connect(&d->checkTimer, &QTimer::timeout, this, [this] { check(); });
    auto rebuild = [this] {
        for (const Field &f : d->fields)
            d->typed[f.name] = f.value();
        if (d->typeBox)
            d->type = d->typeBox->currentText();
        if (d->strapBox)
            d->strap = d->strapBox->currentText();
        buildForm();
        check();
    };
    if (d->typeBox)
        connect(d->typeBox, &QComboBox::currentTextChanged, this, rebuild);
    if (d->strapBox)
        connect(d->strapBox, &QComboBox::currentTextChanged, this, rebuild);
    connect(d->viaCount, &QSpinBox::valueChanged, this, rebuild);
    buildForm();
    if (d->element) {
        // What the parser says of the element as the file has it now.
        check();
        for (const Diagnostic &p : d->problems)
            if (p.severity == Severity::Error)
                d->originalErrors.insert(p.attribute + "|" + p.message);
    }
    check();
    resize(620, 680);
}

ElementDialog::~ElementDialog() = default;

QString ElementDialog::elementName() const
{
    return d->name;
}

QString ElementDialog::elementId() const
{
    const QString id = d->fieldValue("ID");
    return id.isEmpty() && d->element ? d->original("ID") : id;
}

QString ElementDialog::actionName() const
{
    const QString id = elementId();
    return (d->element ? "Edit " : "Create ") + d->name + (id.isEmpty() ? "" : " " + id);
}

QStringList ElementDialog::problems() const
{
    QStringList list;
    for (int i = 0; i < d->problemList->count(); ++i)
        list << d->problemList->item(i)->text();
    return list;
}

bool ElementDialog::hasErrors() const
{
    if (!d->ownProblems.empty())
        return true;
    return std::any_of(d->problems.begin(), d->problems.end(), [this](const Diagnostic &p) {
        return p.severity == Severity::Error &&
               !d->originalErrors.count(p.attribute + "|" + p.message);
    });
}

QWidget *ElementDialog::field(const QString &attribute) const
{
    for (const Field &f : d->fields)
        if (f.name == attribute)
            return f.widget;
    if (attribute == "Type")
        return d->typeBox;
    if (attribute == "Strap")
        return d->strapBox;
    return nullptr;
}

void ElementDialog::accept()
{
    d->checkTimer.stop();
    check();
    if (hasErrors()) {
        d->problemList->setFocus();
        for (const Field &f : d->fields)
            if (!f.message->isHidden()) {
                f.widget->setFocus();
                break;
            }
        return;
    }
    QDialog::accept();
}

// --- the form -------------------------------------------------------------------------------

// Attributes a file may spell in two ways (Target and TargetID): the dialog shows one.
static bool isOtherSpelling(const ElementDescription &e, const std::string &type,
                            const std::string &strap, const AttributeDescription &a,
                            const std::function<bool(const QString &)> &present)
{
    for (const AttributeGroup *g : groupsFor(e, type, strap)) {
        bool spellings = g->alternatives.size() > 1;
        for (const auto &alternative : g->alternatives)
            spellings = spellings && alternative.size() == 1;
        if (!spellings)
            continue;
        int mine = -1;
        for (size_t i = 0; i < g->alternatives.size(); ++i)
            if (g->alternatives[i][0] == a.name)
                mine = int(i);
        if (mine < 0)
            continue;
        // The one the element uses; else GaitSym 2014's name; else the first.
        int chosen = -1;
        for (size_t i = 0; i < g->alternatives.size() && chosen < 0; ++i)
            if (present(q(g->alternatives[i][0])))
                chosen = int(i);
        for (size_t i = 0; i < g->alternatives.size() && chosen < 0; ++i)
            if (const AttributeDescription *other =
                    findAttribute(e, type, strap, attributeName(g->alternatives[i][0])))
                if (other->help.find("GaitSym 2014's name") != std::string::npos)
                    chosen = int(i);
        if (chosen < 0)
            chosen = 0;
        return mine != chosen;
    }
    return false;
}

void ElementDialog::buildForm()
{
    while (d->form->rowCount() > 0)
        d->form->removeRow(0);
    d->fields.clear();
    const std::string type = s(d->type), strap = s(d->strap);
    const bool nPoint = d->strap == "NPoint";
    d->kinds->setRowVisible(d->viaCount, nPoint);
    const int vias = d->viaCount->value();

    QStringList notes;
    for (const AttributeGroup *g : groupsFor(*d->description, type, strap))
        notes << q(g->help) + (g->presence == Presence::Required ? " (one is needed)" : "");
    d->groupNotes->setText(notes.join("\n"));
    d->groupNotes->setVisible(!notes.isEmpty());

    for (const AttributeDescription *a : attributesFor(*d->description, type, strap)) {
        if (a->name == "Type" || a->name == "Strap" || a->use != Use::Model)
            continue;
        const bool indexed = a->name.find('#') != std::string::npos;
        for (int index = 0; index < (indexed ? vias : 1); ++index) {
            const QString name = q(attributeName(a->name, index));
            const std::string pattern = a->name;
            if (isOtherSpelling(*d->description, type, strap, *a, [&](const QString &n) {
                    // The spelling in use for this index.
                    const QString concrete =
                        pattern.find('#') == std::string::npos ? n : q(attributeName(s(n), index));
                    return d->hasOriginal(concrete) || !d->typed[concrete].isEmpty();
                }))
                continue;

            Field f;
            f.name = name;
            f.description = a;
            QString initial;
            if (d->typed.count(name))
                initial = d->typed[name];
            else if (d->element)
                initial = d->original(name);
            else if (a->kind == ValueKind::Identifier)
                initial = newId(d->document, d->name);
            else if (isAlwaysWritten(*a) && isPlainValue(*a, a->defaultValue))
                initial = q(a->defaultValue);

            QString tip = q(a->help);
            if (!a->defaultValue.empty())
                tip += "\nDefault: " + q(a->defaultValue);
            if (a->presence == Presence::RequiredIn2014)
                tip += "\nGaitSym 2014 requires it, so it is always written";
            QWidget *widget = nullptr;
            if (a->kind == ValueKind::Reference || a->kind == ValueKind::Choice ||
                a->kind == ValueKind::Boolean) {
                auto *box = new QComboBox(d->formHost);
                if (!isRequired(*a))
                    box->addItem(a->defaultValue.empty() ? QString("(none)")
                                                         : "(default: " + q(a->defaultValue) + ")",
                                 QString());
                QStringList words;
                if (a->kind == ValueKind::Boolean)
                    words = {"true", "false"};
                else if (a->kind == ValueKind::Choice)
                    for (const auto &w : a->words)
                        words << q(w);
                else {
                    std::vector<std::string> kinds;
                    for (const auto &w : a->words)
                        if (w == "World")
                            words << "World";
                        else
                            kinds.push_back(w);
                    const auto ids =
                        d->element
                            ? referableIds(d->document, size_t(d->setup.elementIndex), s(name))
                            : referableIds(d->document, d->referenceLimit(), kinds);
                    for (const auto &id : ids)
                        words << q(id);
                }
                for (const QString &w : words)
                    box->addItem(w, w);
                // A new element's required reference: the first element not yet chosen by the
                // fields above (a joint's two bodies), rather than World.
                if (initial.isEmpty() && !d->element && isRequired(*a) &&
                    a->kind == ValueKind::Reference) {
                    for (const QString &w : words)
                        if (w != "World" && initial.isEmpty() &&
                            std::none_of(d->fields.begin(), d->fields.end(),
                                         [&](const Field &other) { return other.value() == w; }))
                            initial = w;
                }
                // A value as the file has it stays a choice (a reference to nothing says so).
                if (!initial.isEmpty() && box->findData(initial) < 0)
                    box->addItem(a->kind == ValueKind::Reference ? initial + " (not found)"
                                                                 : initial,
                                 initial);
                box->setCurrentIndex(std::max(0, box->findData(initial)));
                f.value = [box] { return box->currentData().toString(); };
                connect(box, &QComboBox::currentIndexChanged, this,
                        [this] { d->checkTimer.start(); });
                widget = box;
            } else {
                auto *line = new QLineEdit(d->formHost);
                line->setMaxLength(std::numeric_limits<int>::max()); // long value lists
                line->setText(initial);
                if (!a->defaultValue.empty())
                    line->setPlaceholderText("default: " + q(a->defaultValue));
                f.value = [line] { return line->text(); };
                connect(line, &QLineEdit::textEdited, this, [this] { d->checkTimer.start(); });
                widget = line;
            }
            widget->setObjectName(name);
            if (a->kind == ValueKind::Identifier && d->element) {
                // A changed ID would leave every reference behind: Rename changes them too.
                static_cast<QLineEdit *>(widget)->setReadOnly(true);
                tip += "\nTo change it, use Model ▸ Rename Element… (F2), which changes every "
                       "reference to it too";
            }
            widget->setToolTip(tip);

            // Points can be taken from the 3D cursor, and axes as the direction from the
            // element's first point (a hinge's anchor, a cylinder's position) to it.
            QWidget *fieldWidget = widget;
            const bool direction =
                a->kind == ValueKind::Direction &&
                std::any_of(d->fields.begin(), d->fields.end(), [&](const Field &f) {
                    return f.description->kind == ValueKind::Point &&
                           frameBodyAttribute(d->name, f.name) == frameBodyAttribute(d->name, name);
                });
            // Points in metres (not velocities) and axes can be taken from markers too.
            const bool fromMarkers =
                (a->kind == ValueKind::Point && a->unit == "m") || a->kind == ValueKind::Direction;
            if (a->kind == ValueKind::Point || direction || fromMarkers) {
                auto *row = new QWidget(d->formHost);
                auto *h = new QHBoxLayout(row);
                h->setContentsMargins(0, 0, 0, 0);
                h->addWidget(widget, 1);
                fieldWidget = row;
                if (fromMarkers) {
                    const bool axis = a->kind == ValueKind::Direction;
                    auto *marker = new QToolButton(row);
                    marker->setText(axis ? "From Markers…" : "From Marker…");
                    marker->setObjectName(name + "FromMarker");
                    marker->setEnabled(d->hasMarkers);
                    QString markerTip = axis ? "The direction from one marker to another"
                                             : "A marker's position (its coordinates are copied)";
                    if (!d->hasMarkers)
                        markerTip += " (the model has no markers yet: Model ▸ New Marker at "
                                     "Cursor makes one)";
                    marker->setToolTip(markerTip);
                    auto *line = static_cast<QLineEdit *>(widget);
                    connect(marker, &QToolButton::clicked, this,
                            [this, line, name, axis] { useMarkers(line, name, axis); });
                    h->addWidget(marker);
                }
            }
            if (a->kind == ValueKind::Point || direction) {
                auto *h = static_cast<QHBoxLayout *>(fieldWidget->layout());
                auto *row = fieldWidget;
                auto *use = new QToolButton(row);
                use->setText("Use Cursor");
                use->setObjectName(name + "UseCursor");
                use->setPopupMode(QToolButton::InstantPopup);
                auto *menu = new QMenu(use);
                auto *line = static_cast<QLineEdit *>(widget);
                menu->addAction(
                    direction ? "Towards the Cursor, in World Coordinates" : "In World Coordinates",
                    this,
                    [this, line, name, direction] { useCursor(line, name, false, direction); });
                menu->addAction(direction ? "Towards the Cursor, in Its Body's Coordinates"
                                          : "In Its Body's Coordinates",
                                this, [this, line, name, direction] {
                                    useCursor(line, name, true, direction);
                                });
                use->setMenu(menu);
                use->setEnabled(d->setup.cursor.has_value());
                QString useTip = direction ? "The direction from this element's first point to "
                                             "the 3D cursor"
                                           : "The 3D cursor's position";
                if (!d->setup.cursor)
                    useTip += " (Shift + click a body in the view to place the cursor first)";
                use->setToolTip(useTip);
                h->insertWidget(1, use);
            }
            auto *cell = new QWidget(d->formHost);
            auto *v = new QVBoxLayout(cell);
            v->setContentsMargins(0, 0, 0, 0);
            v->setSpacing(1);
            v->addWidget(fieldWidget);
            f.message = new QLabel(cell);
            f.message->setWordWrap(true);
            f.message->setStyleSheet("color: #b00020");
            f.message->hide();
            v->addWidget(f.message);
            QString labelText = name;
            if (!a->unit.empty())
                labelText += " (" + q(a->unit) + ")";
            auto *label = new QLabel(labelText, d->formHost);
            label->setToolTip(tip);
            if (isAlwaysWritten(*a)) {
                QFont bold = label->font();
                bold.setBold(true);
                label->setFont(bold);
            }
            label->setBuddy(widget);
            f.widget = widget;
            d->form->addRow(label, cell);
            d->fields.push_back(std::move(f));
        }
    }
}

// --- what OK writes -------------------------------------------------------------------------

AttributeList ElementDialog::attributes() const
{
    AttributeList list;
    if (!d->description)
        return list;
    const std::string type = s(d->type), strap = s(d->strap);
    const int vias = d->viaCount->value();
    // Whether an attribute of the element stays when the dialog does not show it: what this
    // version does not describe, and the model-state attributes, stay; what another Type or
    // Strap would use, and via points past the count, go.
    auto stays = [&](const std::string &attribute) {
        bool described = false;
        for (const auto &a : d->description->attributes)
            if (attributeNameMatches(a.name, attribute))
                described = true;
        if (!described)
            return true;
        const AttributeDescription *now = findAttribute(*d->description, type, strap, attribute);
        if (!now)
            return false;
        if (now->name.find('#') != std::string::npos) {
            const auto digits = attribute.find_first_of("0123456789");
            const int index =
                digits == std::string::npos ? 0 : std::atoi(attribute.c_str() + digits);
            return index < vias;
        }
        return now->use != Use::Model;
    };
    std::map<QString, QString> values;
    for (const Field &f : d->fields)
        values[f.name] = f.value();
    if (d->typeBox)
        values["Type"] = d->type;
    if (d->strapBox)
        values["Strap"] = d->strap;

    // Names compare in any case, as the parser reads them.
    std::set<QString> written;
    auto key = [](const QString &name) { return name.toLower(); };
    if (d->element) {
        // The element's own order and spelling, with each value as the dialog has it; a value
        // that differs only in white space at its ends is the file's, untouched.
        for (const auto &a : d->element->attributes) {
            const QString name = q(a.name);
            written.insert(key(name));
            auto it = std::find_if(values.begin(), values.end(),
                                   [&](const auto &v) { return key(v.first) == key(name); });
            if (it != values.end()) {
                QString value = it->second;
                if (value.trimmed() == q(a.value).trimmed())
                    value = q(a.value);
                if (!value.trimmed().isEmpty())
                    list.append({name, value});
            } else if (stays(a.name)) {
                list.append({name, q(a.value)});
            }
        }
    }
    // Then the new ones: ID, Type and Strap first, the rest in the form's order.
    for (const QString &first : {QString("ID"), QString("Type"), QString("Strap")})
        if (!written.count(key(first)) && values.count(first) &&
            !values[first].trimmed().isEmpty()) {
            list.append({first, values[first].trimmed()});
            written.insert(key(first));
        }
    for (const Field &f : d->fields)
        if (!written.count(key(f.name)) && !f.value().trimmed().isEmpty()) {
            list.append({f.name, f.value().trimmed()});
            written.insert(key(f.name));
        }
    return list;
}

QList<TextEdit> ElementDialog::edits() const
{
    const AttributeList now = attributes();
    if (!d->element) {
        std::vector<std::string> references;
        for (const auto &[name, value] : now) {
            const auto tokens = tokenize(s(value));
            if (!tokens.empty() && startsWithLetter(tokens[0]) && name != "ID")
                references.push_back(tokens[0]);
        }
        const Insertion at =
            insertionPoint(d->document, s(d->setup.modelText), s(d->name), references);
        if (at.position < 0)
            return {}; // no root element to put it in (the commands refuse such a text)
        return {
            TextEdit{int(at.position), 0, "\n" + q(at.indentation) + elementText(d->name, now)}};
    }
    QList<TextEdit> edits;
    const XmlElement &e = *d->element;
    std::map<QString, QString> values;
    for (const auto &[name, value] : now)
        values[name] = value;
    const QString &text = d->setup.modelText;
    std::int64_t lastValueEnd = -1;
    for (size_t i = 0; i < e.attributes.size(); ++i) {
        const XmlAttribute &a = e.attributes[i];
        lastValueEnd = a.valueRange.end;
        auto it = values.find(q(a.name));
        if (it == values.end()) {
            // Removed: from the white space before its name to its closing quote.
            std::int64_t begin = a.nameRange.begin;
            while (begin > 0 && text[int(begin - 1)].isSpace())
                --begin;
            edits.append({int(begin), int(a.valueRange.end + 1 - begin), QString()});
        } else if (it->second != q(a.value)) {
            edits.append({int(a.valueRange.begin), int(a.valueRange.end - a.valueRange.begin),
                          xmlAttributeValue(it->second)});
        }
    }
    // New attributes after the last one (or the element's name).
    QString added;
    for (const auto &[name, value] : now) {
        bool had = false;
        for (const auto &a : e.attributes)
            had = had || q(a.name) == name;
        if (!had)
            added += " " + name + "=\"" + xmlAttributeValue(value) + "\"";
    }
    if (!added.isEmpty()) {
        const std::int64_t at = lastValueEnd >= 0
                                    ? lastValueEnd + 1
                                    : e.startTag.begin + 1 + std::int64_t(e.name.size());
        edits.append({int(at), 0, added});
    }
    return edits;
}

// --- checking -------------------------------------------------------------------------------

void ElementDialog::check()
{
    if (!d->description)
        return;
    const QList<TextEdit> changes = edits();
    if (!d->element && changes.isEmpty())
        return;
    const QString candidate = editedText(d->setup.modelText, changes);
    // Where the element stands in the candidate text.
    std::int64_t begin = 0, end = 0;
    if (!d->element) {
        const TextEdit &insert = changes.front();
        begin = insert.position + 1;
        end = insert.position + insert.text.size();
        while (begin < end && candidate[int(begin)].isSpace())
            ++begin;
    } else {
        begin = d->element->range.begin;
        end = d->element->range.end;
        for (const TextEdit &e : changes)
            end += e.text.size() - e.length;
    }
    const int firstLine = int(candidate.left(int(begin)).count('\n')) + 1;
    const int lastLine = firstLine + int(candidate.mid(int(begin), int(end - begin)).count('\n'));

    // OldStyleInputs at the element's place: the last IOCONTROL before it that sets it.
    DiagnosticList ignored;
    const XmlDocument candidateDocument =
        readXmlText(s(candidate), s(d->setup.fileName), ParseLimits(), ignored);
    d->oldStyle = true;
    for (const XmlElement &e : candidateDocument.elements) {
        if (e.range.begin >= begin)
            break;
        if (e.name == "IOCONTROL")
            for (const auto &a : e.attributes)
                if (iequals(a.name, "OldStyleInputs"))
                    if (auto b = parseBoolean(a.value))
                        d->oldStyle = *b;
    }

    ParseOptions options;
    options.graphicsRoot = s(d->setup.graphicsRoot);
    const ModelDescription model = parseModelText(s(candidate), s(d->setup.fileName), options);
    d->problems.clear();
    for (const Diagnostic &p : model.diagnostics.items())
        if (p.location.line >= firstLine && p.location.line <= lastLine &&
            (p.location.file.empty() || p.location.file == s(d->setup.fileName)))
            d->problems.push_back(p);
    d->startPoses.clear();
    for (const BodyDescription &b : model.bodies)
        d->startPoses[b.id] = scene::Pose{b.position, b.orientation};
    d->markers.clear();
    for (const MarkerDescription &m : model.markers)
        d->markers.push_back(
            {q(m.id), m.bodyID.empty() ? QString("World") : q(m.bodyID), m.worldPosition});

    // Forms that GaitSym 2014 reads differently are not written.
    d->ownProblems.clear();
    std::map<QString, QString> own;
    for (const Field &f : d->fields) {
        const ValueKind kind = f.description->kind;
        if (kind != ValueKind::Point && kind != ValueKind::Direction &&
            kind != ValueKind::Orientation)
            continue;
        // What the user has not changed stays as the file has it.
        if (d->element && f.value().trimmed() == d->original(f.name).trimmed())
            continue;
        const auto tokens = tokenize(s(f.value()));
        if (tokens.empty() || !startsWithLetter(tokens[0]))
            continue;
        QString problem;
        if (d->oldStyle && plainNumbersInOldStyle(d->name, f.name))
            problem = "with OldStyleInputs (in force here: no IOCONTROL before this element sets "
                      "OldStyleInputs=\"false\"), GaitSym 2014 reads plain numbers here, in the "
                      "frame of " +
                      frameBodyAttribute(d->name, f.name) + "; give x y z without a body ID";
        else if (kind == ValueKind::Orientation && tokens.size() > 1 &&
                 (d->name == "GEOM" || d->name == "REPORTER" || d->name == "MARKER") &&
                 (tokens[1].back() == 'd' || tokens[1].back() == 'r'))
            problem = "GaitSym 2014 reads no angle ending in d or r after a body ID here; give "
                      "the quaternion as w x y z after the body ID";
        if (!problem.isEmpty()) {
            own[f.name] = problem;
            d->ownProblems.push_back(f.name + ": " + problem);
        }
    }

    // What GaitSym 2014 requires is always written: a field emptied (or never filled) is
    // refused rather than left out.
    for (const Field &f : d->fields) {
        if (f.description->presence != Presence::RequiredIn2014 || !f.value().trimmed().isEmpty())
            continue;
        if (d->element && !d->hasOriginal(f.name))
            continue; // the file never had it: not this edit's doing
        QString problem = "GaitSym 2014 requires " + f.name +
                          ", so it is always written; give a "
                          "value";
        if (f.name.contains("Stop") && d->name == "JOINT")
            problem += " (a hinge stop at or beyond ±π, such as -4 and 4, stops nothing)";
        own[f.name] = problem;
        d->ownProblems.push_back(f.name + ": " + problem);
    }
    // Axes that GaitSym 2014 converted as points (docs/compatibility.md): said, not refused.
    d->ownNotes.clear();
    for (const Field &f : d->fields)
        if ((f.name == "CylinderAxis" || (d->name == "JOINT" && f.name == "Axis") ||
             (d->name == "REPORTER" && (f.name == "Axis" || f.name == "DirectionAxis"))) &&
            !f.value().trimmed().isEmpty() &&
            !(d->element && f.value().trimmed() == d->original(f.name).trimmed()))
            d->ownNotes.push_back(f.name + ": GaitSym 2014 converted this axis as a point (a "
                                           "relative one shifted by the body's position); this "
                                           "version reads a direction, so the two read it alike "
                                           "only for a body at the origin");

    // The list, and each field's own message.
    d->problemList->clear();
    for (const QString &p : d->ownProblems) {
        auto *item = new QListWidgetItem("error: " + p, d->problemList);
        item->setForeground(QColor(176, 0, 32));
    }
    for (const QString &p : d->ownNotes)
        new QListWidgetItem("note: " + p, d->problemList);
    std::map<QString, QString> byField = own;
    for (const Diagnostic &p : d->problems) {
        const QString severity = p.severity == Severity::Error     ? "error"
                                 : p.severity == Severity::Warning ? "warning"
                                                                   : "note";
        QString text = severity + ": ";
        if (!p.attribute.empty())
            text += q(p.attribute) + ": ";
        text += q(p.message);
        const bool already =
            p.severity == Severity::Error && d->originalErrors.count(p.attribute + "|" + p.message);
        if (already)
            text += " (already in the file)";
        auto *item = new QListWidgetItem(text, d->problemList);
        if (p.severity == Severity::Error) {
            item->setForeground(QColor(176, 0, 32));
            if (!p.attribute.empty() && !byField.count(q(p.attribute)))
                byField[q(p.attribute)] = q(p.message);
        }
    }
    if (d->problemList->count() == 0)
        new QListWidgetItem("No problems", d->problemList);
    for (Field &f : d->fields) {
        auto it = byField.find(f.name);
        f.message->setVisible(it != byField.end());
        if (it != byField.end())
            f.message->setText(it->second);
    }

    // The driver's value over one cycle, or over the run.
    if (d->plotSeries) {
        QList<QPointF> points;
        const std::string id = s(elementId());
        for (const DriverDescription &desc : model.drivers) {
            if (desc.id != id)
                continue;
            std::unique_ptr<Driver> driver = createDriver(desc, nullptr);
            double span = driver->cycleTime() > 0 ? driver->cycleTime() : model.global.timeLimit;
            if (!(span > 0) || !std::isfinite(span))
                span = 1;
            const int samples = 400;
            for (int i = 0; i <= samples; ++i) {
                const double t = span * i / samples;
                points.append({t, driver->value(t)});
            }
        }
        d->plotSeries->replace(points);
        double low = 0, high = 1, last = 1;
        for (const QPointF &p : points) {
            low = std::min(low, p.y());
            high = std::max(high, p.y());
            last = p.x();
        }
        d->plot->axes(Qt::Horizontal).front()->setRange(0, last);
        d->plot->axes(Qt::Vertical).front()->setRange(low, high + 0.05 * (high - low));
    }
}

QString ElementDialog::frameBodyOf(const QString &attribute, const QString &fallback) const
{
    const QString bodyAttribute = frameBodyAttribute(d->name, attribute);
    QString body = bodyAttribute.isEmpty() ? QString() : d->fieldValue(bodyAttribute);
    // A via point's body in its other spelling (ViaPoint0BodyID).
    if (body.isEmpty() && bodyAttribute.startsWith("ViaPointBody"))
        body = d->fieldValue("ViaPoint" + bodyAttribute.mid(12) + "BodyID");
    return body.isEmpty() ? fallback : body;
}

QString ElementDialog::valueText(const QString &attribute, const Eigen::Vector3d &value,
                                 bool bodyFrame, bool direction, const QString &fallback,
                                 int digits) const
{
    auto format = [digits](Eigen::Vector3d v) {
        if (digits <= 0)
            return q(formatVector(v));
        // A coordinate that is only a conversion's rounding (1e-17 for a 0 in a turned frame)
        // is 0.
        const double noise = 1e-15 * v.norm();
        for (int i = 0; i < 3; ++i)
            if (std::abs(v[i]) < noise)
                v[i] = 0;
        return QString::number(v.x() + 0.0, 'g', digits) + " " +
               QString::number(v.y() + 0.0, 'g', digits) + " " +
               QString::number(v.z() + 0.0, 'g', digits);
    };
    const QString body = frameBodyOf(attribute, fallback);
    const bool plain = d->oldStyle && plainNumbersInOldStyle(d->name, attribute);
    auto it = d->startPoses.find(s(body));
    const scene::Pose *pose = it == d->startPoses.end() ? nullptr : &it->second;
    // In a body's frame: a point relative to its origin, a direction turned only.
    auto inFrame = [&](const scene::Pose &p) -> Eigen::Vector3d {
        return p.orientation.conjugate() *
               (direction ? value : Eigen::Vector3d(value - p.position));
    };
    if (plain) {
        // Old style: plain numbers in the frame of the element's body.
        if (pose)
            return format(inFrame(*pose));
        if (body == "World" || body.isEmpty())
            return format(value);
        return {};
    }
    if (bodyFrame && pose)
        return body + " " + format(inFrame(*pose));
    if (bodyFrame && body == "World")
        return "World " + format(value); // the world's frame is its own
    if (!bodyFrame)
        return format(value);
    return {};
}

void ElementDialog::useCursor(QLineEdit *line, const QString &attribute, bool bodyFrame,
                              bool direction)
{
    if (!d->setup.cursor)
        return;
    // The cursor's point on the body it was put on, where that body is at the model's start.
    Eigen::Vector3d world = *d->setup.cursor;
    if (auto start = d->startPoses.find(s(d->setup.cursorBody));
        start != d->startPoses.end() && d->setup.cursorBodyPose) {
        const scene::Pose &now = *d->setup.cursorBodyPose;
        const Eigen::Vector3d local = now.orientation.conjugate() * (world - now.position);
        world = start->second.toWorld(local);
    }
    auto poseOf = [&](const QString &id) -> const scene::Pose * {
        auto it = d->startPoses.find(s(id));
        return it == d->startPoses.end() ? nullptr : &it->second;
    };

    Eigen::Vector3d value = world;
    if (direction) {
        // From the element's first point on the same body (a hinge's anchor, a cylinder's
        // position), read as the parser reads it, to the cursor.
        std::optional<Eigen::Vector3d> from;
        for (const Field &f : d->fields) {
            if (f.description->kind != ValueKind::Point ||
                frameBodyAttribute(d->name, f.name) != frameBodyAttribute(d->name, attribute))
                continue;
            auto tokens = tokenize(s(f.value()));
            const scene::Pose *frame = nullptr;
            if (!tokens.empty() && startsWithLetter(tokens[0])) {
                frame = poseOf(q(tokens[0]));
                tokens.erase(tokens.begin());
            } else if (d->oldStyle && plainNumbersInOldStyle(d->name, f.name)) {
                frame = poseOf(frameBodyOf(f.name, d->setup.cursorBody));
            }
            std::vector<double> numbers;
            for (const auto &t : tokens)
                if (auto n = parseNumber(t))
                    numbers.push_back(*n);
            if (numbers.size() == 3) {
                const Eigen::Vector3d p(numbers[0], numbers[1], numbers[2]);
                from = frame ? frame->toWorld(p) : p;
            }
            break;
        }
        if (!from || (world - *from).norm() == 0)
            return;
        value = (world - *from).normalized();
    }
    const QString text = valueText(attribute, value, bodyFrame, direction, d->setup.cursorBody, 0);
    if (text.isEmpty())
        return;
    line->setText(text);
    d->checkTimer.start();
}

void ElementDialog::useMarkers(QLineEdit *line, const QString &attribute, bool direction)
{
    if (d->markers.empty())
        return;
    QDialog chooser(this);
    chooser.setObjectName("MarkerChoiceDialog");
    chooser.setWindowTitle(direction ? attribute + " from Two Markers"
                                     : attribute + " from a Marker");
    auto *layout = new QVBoxLayout(&chooser);
    auto *intro = new QLabel(
        direction ? "The direction from the first marker to the second, where they are at the "
                    "model's start. Their coordinates are copied: the element does not refer to "
                    "the markers."
                  : "The marker's point at the model's start. Its coordinates are copied: the "
                    "element does not refer to the marker.",
        &chooser);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto *form = new QFormLayout;
    auto markerBox = [&](const QString &name) {
        auto *box = new QComboBox(&chooser);
        box->setObjectName(name);
        for (const auto &m : d->markers)
            box->addItem(m.id + " (on " + m.body + ")", m.id);
        return box;
    };
    QComboBox *first = markerBox(direction ? "FirstMarker" : "Marker");
    QComboBox *second = nullptr;
    form->addRow(direction ? "From:" : "Marker:", first);
    if (direction) {
        second = markerBox("SecondMarker");
        second->setCurrentIndex(d->markers.size() > 1 ? 1 : 0);
        form->addRow("To:", second);
    }
    auto *frame = new QComboBox(&chooser);
    frame->setObjectName("Coordinates");
    frame->addItem("World coordinates", "world");
    frame->addItem("Its body's coordinates", "body");
    frame->setCurrentIndex(1);
    form->addRow("Written in:", frame);
    layout->addLayout(form);
    auto *problem = new QLabel(&chooser);
    problem->setObjectName("MarkerChoiceProblem");
    problem->setWordWrap(true);
    problem->setStyleSheet("color: #b00020");
    problem->hide();
    layout->addWidget(problem);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &chooser);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::rejected, &chooser, &QDialog::reject);

    auto markerOf = [this](const QComboBox *box) {
        const QString id = box->currentData().toString();
        for (const auto &m : d->markers)
            if (m.id == id)
                return m;
        return d->markers.front();
    };
    QString text;
    connect(buttons, &QDialogButtonBox::accepted, &chooser, [&] {
        const auto from = markerOf(first);
        Eigen::Vector3d value = from.world;
        if (direction) {
            const auto to = markerOf(second);
            if ((to.world - from.world).norm() == 0) {
                problem->setText(from.id + " and " + to.id +
                                 " are at the same point, so they give no direction: choose two "
                                 "markers apart");
                problem->show();
                return;
            }
            value = (to.world - from.world).normalized();
        }
        const bool bodyFrame = frame->currentData().toString() == "body";
        text = valueText(attribute, value, bodyFrame, direction, from.body, 15);
        if (text.isEmpty()) {
            problem->setText("The element's body " + frameBodyOf(attribute, from.body) +
                             " is not in the model, so nothing can be written in its "
                             "coordinates: choose world coordinates, or its body first");
            problem->show();
            return;
        }
        chooser.accept();
    });
    if (chooser.exec() != QDialog::Accepted || text.isEmpty())
        return;
    line->setText(text);
    d->checkTimer.start();
}

} // namespace gaitsym::gui
