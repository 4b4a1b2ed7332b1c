// ModelTextEdits: the text of an edit, found with Qt's XML reader, and its one undo step.
#include "ModelTextEdits.h"

#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QTextCursor>
#include <QXmlStreamReader>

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
    static const QRegularExpression attribute(
        R"re(\bIgnoreWarnings\s*=\s*(["'])(.*?)\1)re",
        QRegularExpression::CaseInsensitiveOption | QRegularExpression::DotMatchesEverythingOption);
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

} // namespace gaitsym::gui
