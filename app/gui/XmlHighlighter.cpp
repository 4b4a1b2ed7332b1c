// SPDX-License-Identifier: GPL-3.0-or-later
// XmlHighlighter: a line-by-line XML colouring, with comments spanning lines.
#include "XmlHighlighter.h"

namespace gaitsym::gui {

XmlHighlighter::XmlHighlighter(QTextDocument *document) : QSyntaxHighlighter(document)
{
    m_elementFormat.setForeground(QColor(0, 60, 160));
    m_elementFormat.setFontWeight(QFont::Bold);
    m_attributeFormat.setForeground(QColor(130, 40, 130));
    m_valueFormat.setForeground(QColor(0, 120, 40));
    m_commentFormat.setForeground(QColor(120, 120, 120));
    m_commentFormat.setFontItalic(true);
}

void XmlHighlighter::highlightBlock(const QString &text)
{
    for (auto m = m_element.globalMatch(text); m.hasNext();) {
        const auto match = m.next();
        setFormat(int(match.capturedStart()), int(match.capturedLength()), m_elementFormat);
    }
    for (auto m = m_attribute.globalMatch(text); m.hasNext();) {
        const auto match = m.next();
        setFormat(int(match.capturedStart()), int(match.capturedLength()), m_attributeFormat);
    }
    for (auto m = m_value.globalMatch(text); m.hasNext();) {
        const auto match = m.next();
        setFormat(int(match.capturedStart()), int(match.capturedLength()), m_valueFormat);
    }
    // Comments: state 1 means this block starts inside one.
    int start = previousBlockState() == 1 ? 0 : int(text.indexOf("<!--"));
    setCurrentBlockState(0);
    while (start >= 0) {
        const int end = int(text.indexOf("-->", start));
        if (end < 0) {
            setFormat(start, int(text.length()) - start, m_commentFormat);
            setCurrentBlockState(1);
            break;
        }
        setFormat(start, end + 3 - start, m_commentFormat);
        start = int(text.indexOf("<!--", end + 3));
    }
}

} // namespace gaitsym::gui
