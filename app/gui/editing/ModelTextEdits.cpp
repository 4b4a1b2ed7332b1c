// SPDX-License-Identifier: GPL-3.0-or-later
// ModelTextEdits: the text of an edit, found with Qt's XML reader, and its one undo step.
#include "ModelTextEdits.h"

#include "config/XmlReader.h"

#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QTextCursor>
#include <QXmlStreamReader>

#include <algorithm>

namespace gaitsym::gui {

namespace {

// A start tag's extent in the text: from '<' to just after '>'.
struct StartTag {
    int begin = -1, end = -1;
};

} // namespace

std::optional<TextEdit> ignoreWarningEdit(const QString &modelText, const QString &name,
                                          QString *why)
{
    QXmlStreamReader xml(modelText);
    StartTag root, ioControl;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        // The reader has just passed the start tag: it begins at the last '<' before here (an
        // attribute value cannot hold a '<').
        const int end = int(xml.characterOffset());
        const int begin = int(modelText.lastIndexOf('<', end - 1));
        if (begin < 0)
            continue;
        if (root.begin < 0)
            root = {begin, end};
        else if (ioControl.begin < 0 && xml.name() == QLatin1String("IOCONTROL"))
            ioControl = {begin, end};
    }
    if (xml.hasError()) {
        if (why)
            *why = QString("the editor's text is not well-formed XML (line %1: %2); correct it "
                           "first")
                       .arg(xml.lineNumber())
                       .arg(xml.errorString());
        return std::nullopt;
    }
    if (root.begin < 0) {
        if (why)
            *why = "the editor's text has no root element";
        return std::nullopt;
    }
    if (ioControl.begin < 0) {
        // A new IOCONTROL on a line of its own after the root's start tag.
        return TextEdit{root.end, 0, "\n<IOCONTROL IgnoreWarnings=\"" + name + "\"/>"};
    }
    const QString tag = modelText.mid(ioControl.begin, ioControl.end - ioControl.begin);
    static const QRegularExpression attribute(R"re(\bIgnoreWarnings\s*=\s*(["'])(.*?)\1)re",
                                              QRegularExpression::CaseInsensitiveOption |
                                                  QRegularExpression::DotMatchesEverythingOption);
    const auto m = attribute.match(tag);
    if (!m.hasMatch()) {
        // After the element name.
        const int at = ioControl.begin + int(QString("<IOCONTROL").size());
        return TextEdit{at, 0, " IgnoreWarnings=\"" + name + "\""};
    }
    const QStringList names =
        m.captured(2).split(QRegularExpression("[\\s,]+"), Qt::SkipEmptyParts);
    if (names.contains(name)) {
        if (why)
            *why = name + " is already ignored in this model";
        return std::nullopt;
    }
    const int valueEnd = ioControl.begin + int(m.capturedEnd(2));
    return TextEdit{valueEnd, 0, names.isEmpty() ? name : " " + name};
}

void applyTextEdit(QPlainTextEdit &editor, const TextEdit &edit)
{
    QTextCursor cursor(editor.document());
    cursor.beginEditBlock();
    cursor.setPosition(edit.position);
    cursor.setPosition(edit.position + edit.length, QTextCursor::KeepAnchor);
    cursor.insertText(edit.text);
    cursor.endEditBlock();
    editor.setTextCursor(cursor);
}

namespace {

// Last first, so that each edit's position still means the text before the edits.
void sortLastFirst(QList<TextEdit> &edits)
{
    std::stable_sort(edits.begin(), edits.end(),
                     [](const TextEdit &a, const TextEdit &b) { return a.position > b.position; });
}

} // namespace

void applyTextEdits(QPlainTextEdit &editor, QList<TextEdit> edits)
{
    if (edits.isEmpty())
        return;
    sortLastFirst(edits);
    QTextCursor cursor(editor.document());
    cursor.beginEditBlock();
    for (const TextEdit &edit : edits) {
        cursor.setPosition(edit.position);
        cursor.setPosition(edit.position + edit.length, QTextCursor::KeepAnchor);
        cursor.insertText(edit.text);
    }
    cursor.endEditBlock();
    // The cursor ends after the first edit in the text.
    const TextEdit &first = edits.back();
    cursor.setPosition(first.position + int(first.text.size()));
    editor.setTextCursor(cursor);
}

QString editedText(QString text, QList<TextEdit> edits)
{
    sortLastFirst(edits);
    for (const TextEdit &edit : edits)
        text.replace(edit.position, edit.length, edit.text);
    return text;
}

QString xmlAttributeValue(const QString &value)
{
    return QString::fromStdString(escapeXmlAttribute(value.toStdString()));
}

QString elementText(const QString &name, const AttributeList &attributes)
{
    QString text = "<" + name;
    for (const auto &[attribute, value] : attributes)
        text += " " + attribute + "=\"" + xmlAttributeValue(value) + "\"";
    return text + "/>";
}

} // namespace gaitsym::gui
