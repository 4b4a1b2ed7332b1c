// SPDX-License-Identifier: GPL-3.0-or-later
// ElementTree: the editor's text read with the model reader into a tree of kinds, Types and IDs.
#include "ElementTree.h"

#include "config/AttributeSchema.h"

#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <map>

namespace gaitsym::gui {

namespace {

// Where a tree item keeps what it stands for.
constexpr int kKeyRole = Qt::UserRole;       // keyText() of its group or element
constexpr int kIndexRole = Qt::UserRole + 1; // an element's index in the document; groups: -1

const std::pair<const char *, render::ElementKind> kDrawnKinds[] = {
    {"BODY", render::ElementKind::Body},         {"GEOM", render::ElementKind::Geom},
    {"MUSCLE", render::ElementKind::Muscle},     {"JOINT", render::ElementKind::Joint},
    {"REPORTER", render::ElementKind::Reporter}, {"DATATARGET", render::ElementKind::DataTarget},
    {"MARKER", render::ElementKind::Marker}};

// An attribute's value by name, as the parser matches names (without regard to case).
QString attributeValue(const XmlElement &element, const char *name)
{
    for (const XmlAttribute &a : element.attributes)
        if (QString::fromStdString(a.name).compare(QLatin1String(name), Qt::CaseInsensitive) == 0)
            return QString::fromStdString(a.value).trimmed();
    return {};
}

bool isBlank(const QString &text)
{
    return std::all_of(text.begin(), text.end(), [](QChar c) { return c.isSpace(); });
}

} // namespace

std::optional<render::ElementKind> drawnKind(const QString &kind)
{
    for (const auto &[name, drawn] : kDrawnKinds)
        if (kind == QLatin1String(name))
            return drawn;
    return std::nullopt;
}

QString elementName(render::ElementKind kind)
{
    for (const auto &[name, drawn] : kDrawnKinds)
        if (drawn == kind)
            return name;
    return {};
}

ElementTree::ElementTree(QPlainTextEdit *editor, QWidget *parent)
    : QWidget(parent), m_editor(editor)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_problemLabel = new QLabel(this);
    m_problemLabel->setObjectName("ElementTreeProblem");
    m_problemLabel->setWordWrap(true);
    m_problemLabel->setContentsMargins(6, 4, 6, 4);
    m_problemLabel->setStyleSheet("background: #fff3c4;");
    m_problemLabel->hide();
    layout->addWidget(m_problemLabel);
    m_tree = new QTreeWidget(this);
    m_tree->setObjectName("ElementTree");
    m_tree->setHeaderLabels({"Element", "Line"});
    m_tree->header()->setStretchLastSection(false);
    m_tree->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_tree->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    // Several elements (Ctrl or Shift + click) for the commands that take several (Mirror).
    m_tree->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_tree->setUniformRowHeights(true);
    layout->addWidget(m_tree, 1);

    // The text is read again a moment after the typing stops.
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(kDebounceMilliseconds);
    connect(&m_debounce, &QTimer::timeout, this, &ElementTree::refresh);
    connect(m_editor->document(), &QTextDocument::contentsChanged, &m_debounce,
            qOverload<>(&QTimer::start));

    connect(m_tree, &QTreeWidget::itemSelectionChanged, this, [this] {
        if (m_rebuilding)
            return;
        emit selectionChanged();
        const QList<QTreeWidgetItem *> items = m_tree->selectedItems();
        if (!m_programmatic && !items.isEmpty())
            if (const auto ref = refAt(items.first()))
                emit elementSelected(*ref);
    });
    connect(m_tree, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem *item) {
        if (const auto ref = refAt(item))
            emit editRequested(*ref);
    });
    // The groups the user opens and closes keep that state through re-reads.
    connect(m_tree, &QTreeWidget::itemCollapsed, this, [this](QTreeWidgetItem *item) {
        if (!m_rebuilding)
            m_collapsed.insert(item->data(0, kKeyRole).toString());
    });
    connect(m_tree, &QTreeWidget::itemExpanded, this, [this](QTreeWidgetItem *item) {
        if (!m_rebuilding)
            m_collapsed.remove(item->data(0, kKeyRole).toString());
    });
    refresh();
}

QString ElementTree::keyText(const Key &key, bool element)
{
    // Kinds and Types are names without white space, and an ID with a newline is an error the
    // parser reports: '\n' separates the parts, and no element's key is a group's.
    if (!element)
        return key.type.isNull() ? key.kind : key.kind + '\n' + key.type;
    return key.kind + "\n\n" + key.id + '\n' + QString::number(key.occurrence);
}

std::optional<ElementRef> ElementTree::refAt(const QTreeWidgetItem *item) const
{
    if (!item || !m_tree->isEnabled())
        return std::nullopt;
    const int index = item->data(0, kIndexRole).toInt();
    if (index < 0 || index >= int(m_document.elements.size()))
        return std::nullopt;
    const XmlElement &e = m_document.elements[size_t(index)];
    return ElementRef{QString::fromStdString(e.name), attributeValue(e, "ID"), index};
}

std::optional<ElementRef> ElementTree::selectedElement() const
{
    const QList<QTreeWidgetItem *> items = m_tree->selectedItems();
    return items.size() == 1 ? refAt(items.first()) : std::nullopt;
}

std::vector<ElementRef> ElementTree::selectedElements() const
{
    std::vector<ElementRef> refs;
    for (const QTreeWidgetItem *item : m_tree->selectedItems())
        if (const auto ref = refAt(item))
            refs.push_back(*ref);
    std::sort(refs.begin(), refs.end(),
              [](const ElementRef &a, const ElementRef &b) { return a.index < b.index; });
    return refs;
}

int ElementTree::count(const QString &kind) const
{
    return int(std::count_if(m_document.elements.begin(), m_document.elements.end(),
                             [&](const XmlElement &e) { return e.name == kind.toStdString(); }));
}

bool ElementTree::selectElement(const QString &kind, const QString &id)
{
    QTreeWidgetItem *found = nullptr;
    const QString wanted = keyText({kind, {}, id, 0}, true);
    for (QTreeWidgetItemIterator it(m_tree); *it && !found; ++it)
        if ((*it)->data(0, kKeyRole).toString() == wanted &&
            (*it)->data(0, kIndexRole).toInt() >= 0)
            found = *it;
    if (!found || !m_tree->isEnabled())
        return false;
    m_programmatic = true;
    for (QTreeWidgetItem *p = found->parent(); p; p = p->parent())
        p->setExpanded(true);
    m_tree->setCurrentItem(found);
    m_tree->scrollToItem(found);
    m_programmatic = false;
    return true;
}

void ElementTree::clearSelection()
{
    m_programmatic = true;
    m_tree->clearSelection();
    m_programmatic = false;
}

void ElementTree::refresh()
{
    m_debounce.stop();
    const QString text = m_editor->toPlainText();
    if (isBlank(text)) {
        // No model yet: nothing to list, and nothing wrong.
        m_document = XmlDocument();
        m_problem.clear();
    } else {
        DiagnosticList diagnostics;
        XmlDocument read = readXmlText(text.toUtf8().toStdString(), "", ParseLimits(), diagnostics);
        m_problem.clear();
        for (const Diagnostic &d : diagnostics.items())
            if (d.severity == Severity::Error) {
                m_problem = QString("Line %1: %2")
                                .arg(d.location.line)
                                .arg(QString::fromStdString(d.message));
                break;
            }
        // A text that cannot be read keeps the last list, greyed, until it can.
        if (m_problem.isEmpty())
            m_document = std::move(read);
    }
    m_problemLabel->setText(m_problem.isEmpty() ? QString()
                                                : "The elements cannot be listed until the text is "
                                                  "well-formed XML. " +
                                                      m_problem);
    m_problemLabel->setVisible(!m_problem.isEmpty());
    const bool wasEnabled = m_tree->isEnabled();
    m_tree->setEnabled(m_problem.isEmpty());
    if (m_problem.isEmpty())
        rebuild();
    else if (wasEnabled)
        emit selectionChanged(); // the selection is no longer one to act on
    emit refreshed();
}

void ElementTree::rebuild()
{
    // What is selected, by key, which of it is current, and where the view was scrolled.
    QSet<QString> selectedKeys;
    for (const QTreeWidgetItem *item : m_tree->selectedItems())
        selectedKeys.insert(item->data(0, kKeyRole).toString());
    const QString currentKey =
        m_tree->currentItem() ? m_tree->currentItem()->data(0, kKeyRole).toString() : QString();
    const int scroll = m_tree->verticalScrollBar()->value();

    // Kinds in the reference manual's order, then any others as they come in the text.
    std::vector<QString> kinds;
    for (const ElementDescription &d : elementDescriptions())
        kinds.push_back(QString::fromStdString(d.name));
    for (const XmlElement &e : m_document.elements)
        if (std::find(kinds.begin(), kinds.end(), QString::fromStdString(e.name)) == kinds.end())
            kinds.push_back(QString::fromStdString(e.name));

    m_rebuilding = true;
    m_tree->clear();
    QList<QTreeWidgetItem *> selected;
    QTreeWidgetItem *current = nullptr;
    std::map<std::pair<QString, QString>, int> occurrences; // (kind, ID) seen so far
    for (const QString &kind : kinds) {
        std::vector<size_t> members;
        for (size_t i = 0; i < m_document.elements.size(); ++i)
            if (QString::fromStdString(m_document.elements[i].name) == kind)
                members.push_back(i);
        if (members.empty())
            continue;
        const ElementDescription *description = findElementDescription(kind.toStdString());
        auto *kindItem =
            new QTreeWidgetItem(m_tree, {QString("%1 (%2)").arg(kind).arg(members.size())});
        kindItem->setData(0, kKeyRole, keyText({kind, {}, {}, 0}, false));
        kindItem->setData(0, kIndexRole, -1);
        kindItem->setToolTip(0, description ? QString::fromStdString(description->help)
                                            : "Not an element this version reads");
        kindItem->setFlags(kindItem->flags() & ~Qt::ItemIsSelectable);
        // A kind with Types has a group per Type, in the order they first appear.
        const bool typed = (description && !description->types.empty()) ||
                           std::any_of(members.begin(), members.end(), [&](size_t i) {
                               return !attributeValue(m_document.elements[i], "Type").isEmpty();
                           });
        std::map<QString, QTreeWidgetItem *> typeItems;
        for (const size_t i : members) {
            const XmlElement &e = m_document.elements[i];
            QTreeWidgetItem *parent = kindItem;
            if (typed) {
                QString type = attributeValue(e, "Type");
                if (type.isEmpty())
                    type = description && !description->defaultType.empty()
                               ? QString::fromStdString(description->defaultType)
                               : "(no Type)";
                QTreeWidgetItem *&typeItem = typeItems[type];
                if (!typeItem) {
                    typeItem = new QTreeWidgetItem(kindItem, {type});
                    typeItem->setData(0, kKeyRole, keyText({kind, type, {}, 0}, false));
                    typeItem->setData(0, kIndexRole, -1);
                    typeItem->setFlags(typeItem->flags() & ~Qt::ItemIsSelectable);
                }
                parent = typeItem;
            }
            const QString id = attributeValue(e, "ID");
            const int occurrence = occurrences[{kind, id}]++;
            auto *item = new QTreeWidgetItem(
                parent, {id.isEmpty() ? kind : id, QString::number(e.location.line)});
            item->setData(0, kKeyRole, keyText({kind, {}, id, occurrence}, true));
            item->setData(0, kIndexRole, int(i));
            const QString key = item->data(0, kKeyRole).toString();
            if (selectedKeys.contains(key))
                selected.append(item);
            if (key == currentKey)
                current = item;
        }
        for (const auto &[type, item] : typeItems)
            item->setText(0, QString("%1 (%2)").arg(type).arg(item->childCount()));
    }
    // Every group open unless the user closed it.
    for (QTreeWidgetItemIterator it(m_tree); *it; ++it)
        if ((*it)->childCount() > 0)
            (*it)->setExpanded(!m_collapsed.contains((*it)->data(0, kKeyRole).toString()));
    if (selected.size() == 1) {
        m_tree->setCurrentItem(selected.front());
    } else if (!selected.isEmpty()) {
        if (current && selected.contains(current))
            m_tree->setCurrentItem(current, 0, QItemSelectionModel::NoUpdate);
        for (QTreeWidgetItem *item : selected)
            item->setSelected(true);
    }
    m_tree->verticalScrollBar()->setValue(scroll);
    m_rebuilding = false;
    // The element may be gone, or be another element now (its index moved).
    emit selectionChanged();
}

} // namespace gaitsym::gui
