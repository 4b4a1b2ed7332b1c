// SPDX-License-Identifier: GPL-3.0-or-later
// ModelTextEdits: edits the window makes to the model text on the user's behalf, each worked
// out against the current text and made as one step of the editor's undo history, so that the
// editor, the file and the running model never disagree and everything else the user wrote
// stays as it was, byte for byte.
#pragma once

#include <QList>
#include <QPair>
#include <QString>

#include <optional>
#include <string>

class QPlainTextEdit;

namespace gaitsym::gui {

// Between the simcore's UTF-8 strings and Qt's.
inline QString q(const std::string &text) { return QString::fromStdString(text); }
inline std::string s(const QString &text) { return text.toStdString(); }

// Replace `length` characters at `position` with `text`.
struct TextEdit {
    int position = 0;
    int length = 0;
    QString text;
};

// The edit that adds `name` to IOCONTROL IgnoreWarnings: to the first IOCONTROL's attribute
// when it has one, as a new attribute of the first IOCONTROL otherwise, or in a new IOCONTROL
// after the root's start tag when there is none. Nothing, with the reason in `why`, when the
// text is not well-formed XML or the name is already ignored.
std::optional<TextEdit> ignoreWarningEdit(const QString &modelText, const QString &name,
                                          QString *why);

// Makes the edit in the editor as one undoable step.
void applyTextEdit(QPlainTextEdit &editor, const TextEdit &edit);
// Makes the edits (positions in the text before any of them, not overlapping) as one undoable
// step.
void applyTextEdits(QPlainTextEdit &editor, QList<TextEdit> edits);
// The text with the edits made (as applyTextEdits does to the editor).
QString editedText(QString text, QList<TextEdit> edits);

// An attribute value as written between double quotes: &, <, > and " escaped.
QString xmlAttributeValue(const QString &value);

using AttributeList = QList<QPair<QString, QString>>; // name, value (unescaped), in order

// `<NAME A="1" B="2"/>`, on one line.
QString elementText(const QString &name, const AttributeList &attributes);

} // namespace gaitsym::gui
