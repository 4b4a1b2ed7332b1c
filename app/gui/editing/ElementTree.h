// SPDX-License-Identifier: GPL-3.0-or-later
// ElementTree: the elements of the editor's text, grouped by kind (BODY, JOINT, MUSCLE...) and
// within a kind by Type, re-read a moment after each edit. The window's element actions (the
// Model menu) act on the element selected here or by a click in the viewport.
#pragma once

#include "RenderStyle.h"
#include "config/XmlReader.h"

#include <QSet>
#include <QString>
#include <QTimer>
#include <QWidget>

#include <optional>
#include <vector>

class QLabel;
class QPlainTextEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace gaitsym::gui {

// One element of the text: its XML name, its ID (empty for GLOBAL, ENVIRONMENT and the others
// without one) and its place among the root's children (ElementTree::document().elements).
struct ElementRef {
    QString kind;
    QString id;
    int index = -1;
};

// The list of the Scene an element of this kind is drawn from; none for the elements that are
// not drawn (GLOBAL, DRIVER, IOCONTROL...).
std::optional<render::ElementKind> drawnKind(const QString &kind);
// The XML element name of a drawn kind ("BODY" for Body).
QString elementName(render::ElementKind kind);

class ElementTree : public QWidget {
    Q_OBJECT
public:
    // How long the tree waits after an edit before it reads the text again.
    static constexpr int kDebounceMilliseconds = 300;

    explicit ElementTree(QPlainTextEdit *editor, QWidget *parent = nullptr);

    // The selected element; none when several are selected, nothing is, or the text is not
    // well-formed XML (the tree is disabled then). Its index is into document(): an edit of the
    // text that comes from code should call refresh() first, the pause may not be over.
    std::optional<ElementRef> selectedElement() const;
    // Every selected element (Ctrl or Shift + click select several), in the text's order.
    std::vector<ElementRef> selectedElements() const;
    // Selects the first element of this kind and ID (opening its groups); false when the text
    // has none. Emits selectionChanged, not elementSelected.
    bool selectElement(const QString &kind, const QString &id);
    void clearSelection();

    // Reads the editor's text now rather than after the pause.
    void refresh();
    // The text as last read well-formed (a text that is not keeps the list it had), and why
    // the text as it is now cannot be read (empty when it can).
    const XmlDocument &document() const { return m_document; }
    const QString &problem() const { return m_problem; }
    // How many elements of a kind document() has.
    int count(const QString &kind) const;

    QTreeWidget *tree() const { return m_tree; }
    QLabel *problemLabel() const { return m_problemLabel; }

signals:
    // The user selected an element (a click or the keys).
    void elementSelected(const gaitsym::gui::ElementRef &element);
    // The selection changed, by the user, by selectElement() or by a re-read of the text.
    void selectionChanged();
    // The user asked to edit an element (a double click).
    void editRequested(const gaitsym::gui::ElementRef &element);
    // The text was read again (whether or not it could be).
    void refreshed();

private:
    // What identifies a tree item across re-reads: a group by its kind (and Type), an element
    // by its kind, its ID and how many elements of that kind and ID come before it.
    struct Key {
        QString kind, type, id;
        int occurrence = 0;
    };
    static QString keyText(const Key &key, bool element);
    void rebuild();
    std::optional<ElementRef> refAt(const QTreeWidgetItem *item) const;
    void itemChosen(QTreeWidgetItem *item);

    QPlainTextEdit *m_editor;
    QTreeWidget *m_tree;
    QLabel *m_problemLabel;
    QTimer m_debounce;
    XmlDocument m_document;
    QString m_problem;
    // The groups the user closed: they stay closed when the text is read again.
    QSet<QString> m_collapsed;
    bool m_rebuilding = false;   // the tree is being filled: its signals mean nothing
    bool m_programmatic = false; // the selection is being set in code, not by the user
};

} // namespace gaitsym::gui

Q_DECLARE_METATYPE(gaitsym::gui::ElementRef)
