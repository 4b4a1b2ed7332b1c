// SPDX-License-Identifier: GPL-3.0-or-later
// XmlHighlighter: colours element names, attribute names, values and comments of a model file
// in the editor.
#pragma once

#include <QRegularExpression>
#include <QSyntaxHighlighter>

namespace gaitsym::gui {

class XmlHighlighter : public QSyntaxHighlighter {
public:
    explicit XmlHighlighter(QTextDocument *document);

protected:
    void highlightBlock(const QString &text) override;

private:
    QRegularExpression m_element{"</?[A-Za-z_][\\w.-]*|/?>"};
    QRegularExpression m_attribute{"[A-Za-z_][\\w.-]*(?=\\s*=)"};
    QRegularExpression m_value{"\"[^\"]*\""};
    QTextCharFormat m_elementFormat, m_attributeFormat, m_valueFormat, m_commentFormat;
};

} // namespace gaitsym::gui
