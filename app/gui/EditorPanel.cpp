// SPDX-License-Identifier: GPL-3.0-or-later
// EditorPanel: the editor, its find bar and its buttons.
#include "EditorPanel.h"

#include "XmlHighlighter.h"

#include <QFontDatabase>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QShortcut>
#include <QTextBlock>
#include <QVBoxLayout>

namespace gaitsym::gui {

EditorPanel::EditorPanel(QWidget *parent) : QWidget(parent)
{
    auto *v = new QVBoxLayout(this);
    v->setContentsMargins(2, 2, 2, 2);
    m_editor = new ModelEditor(this);
    m_editor->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    setWrapLines(QSettings().value("EditorWrapLines", true).toBool());
    new XmlHighlighter(m_editor->document());

    // Return finds the next match, Shift+Return the previous; Escape closes the bar.
    m_findBar = new QWidget(this);
    auto *h = new QHBoxLayout(m_findBar);
    h->setContentsMargins(0, 0, 0, 0);
    m_findText = new QLineEdit(m_findBar);
    m_findText->setObjectName("FindText");
    m_findText->setPlaceholderText("Find in the model file");
    m_findText->setClearButtonEnabled(true);
    auto *next = new QPushButton("Next", m_findBar);
    auto *previous = new QPushButton("Previous", m_findBar);
    auto *close = new QPushButton("Close", m_findBar);
    h->addWidget(m_findText, 1);
    h->addWidget(next);
    h->addWidget(previous);
    h->addWidget(close);
    m_findBar->hide();
    connect(m_findText, &QLineEdit::returnPressed, this,
            [this] { find(QGuiApplication::keyboardModifiers() & Qt::ShiftModifier); });
    connect(next, &QPushButton::clicked, this, [this] { find(false); });
    connect(previous, &QPushButton::clicked, this, [this] { find(true); });
    connect(close, &QPushButton::clicked, m_findBar, &QWidget::hide);
    new QShortcut(QKeySequence(Qt::Key_Escape), m_findBar, m_findBar, &QWidget::hide,
                  Qt::WidgetWithChildrenShortcut);

    auto *buttons = new QHBoxLayout();
    auto *apply = new QPushButton("Apply", this);
    apply->setToolTip("Load the edited text into the simulation, keeping the camera (the file "
                      "is not changed)");
    auto *save = new QPushButton("Save", this);
    auto *saveAs = new QPushButton("Save As…", this);
    buttons->addWidget(apply);
    buttons->addWidget(save);
    buttons->addWidget(saveAs);
    buttons->addStretch(1);
    v->addWidget(m_findBar);
    v->addWidget(m_editor, 1);
    v->addLayout(buttons);
    connect(apply, &QPushButton::clicked, this, &EditorPanel::applyClicked);
    connect(save, &QPushButton::clicked, this, &EditorPanel::saveClicked);
    connect(saveAs, &QPushButton::clicked, this, &EditorPanel::saveAsClicked);
}

void EditorPanel::showFindBar()
{
    m_findBar->show();
    m_findText->setFocus();
    m_findText->selectAll();
}

bool EditorPanel::find(bool backwards)
{
    const QString text = m_findText->text();
    if (text.isEmpty())
        return false;
    const QTextDocument::FindFlags flags =
        backwards ? QTextDocument::FindBackward : QTextDocument::FindFlags();
    if (m_editor->find(text, flags))
        return true;
    // Round the end (or the start) and once more.
    QTextCursor from(m_editor->document());
    from.movePosition(backwards ? QTextCursor::End : QTextCursor::Start);
    const QTextCursor found = m_editor->document()->find(text, from, flags);
    if (found.isNull()) {
        emit message("Not found: " + text);
        return false;
    }
    m_editor->setTextCursor(found);
    emit message("Found " + text + " from the " + (backwards ? "end" : "start"));
    return true;
}

void EditorPanel::setWrapLines(bool on)
{
    m_editor->setLineWrapMode(on ? QPlainTextEdit::WidgetWidth : QPlainTextEdit::NoWrap);
    QSettings().setValue("EditorWrapLines", on);
}

bool EditorPanel::wrapsLines() const
{
    return m_editor->lineWrapMode() != QPlainTextEdit::NoWrap;
}

} // namespace gaitsym::gui
