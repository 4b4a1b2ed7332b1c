// SPDX-License-Identifier: GPL-3.0-or-later
// XmlReader: QXmlStreamReader-based reading of the root's child elements, keeping the file,
// line and column of every element and attribute.
#include "XmlReader.h"

#include <QFile>
#include <QFileInfo>
#include <QString>
#include <QXmlStreamReader>

#include <algorithm>
#include <functional>

namespace gaitsym {

namespace {

// Maps character offsets of the decoded text to 1-based line and column numbers.
class LineTable {
public:
    explicit LineTable(const QString &text)
    {
        m_starts.push_back(0);
        for (qsizetype i = 0; i < text.size(); ++i)
            if (text[i] == QLatin1Char('\n'))
                m_starts.push_back(i + 1);
    }
    SourceLocation locate(const std::string &file, qsizetype offset) const
    {
        auto it = std::upper_bound(m_starts.begin(), m_starts.end(), offset);
        qsizetype lineIndex = (it - m_starts.begin()) - 1;
        return {file, int(lineIndex + 1), int(offset - m_starts[size_t(lineIndex)] + 1)};
    }

private:
    std::vector<qsizetype> m_starts;
};

bool isXmlSpace(QChar c)
{
    return c == QLatin1Char(' ') || c == QLatin1Char('\t') || c == QLatin1Char('\n') ||
           c == QLatin1Char('\r');
}

// Finds where attribute `name` starts inside the start tag text[begin, end).
qsizetype findAttribute(const QString &text, qsizetype begin, qsizetype end, const QString &name)
{
    qsizetype pos = begin;
    while (true) {
        pos = text.indexOf(name, pos);
        if (pos < 0 || pos >= end)
            return begin;
        qsizetype after = pos + name.size();
        while (after < end && isXmlSpace(text[after]))
            ++after;
        if (pos > begin && isXmlSpace(text[pos - 1]) && after < end &&
            text[after] == QLatin1Char('='))
            return pos;
        pos += 1;
    }
}

// The raw value of the attribute whose name starts at `nameBegin`: after '=' and the opening
// quote, up to the matching quote (an attribute value cannot hold its own quote character).
TextRange valueRange(const QString &text, qsizetype nameBegin, qsizetype nameLength,
                     qsizetype end)
{
    qsizetype pos = nameBegin + nameLength;
    while (pos < end && (isXmlSpace(text[pos]) || text[pos] == QLatin1Char('=')))
        ++pos;
    if (pos >= end || (text[pos] != QLatin1Char('"') && text[pos] != QLatin1Char('\'')))
        return {};
    const qsizetype close = text.indexOf(text[pos], pos + 1);
    if (close < 0 || close >= end)
        return {};
    return {pos + 1, close};
}

// At most 40 bytes of a long name or value for a message, cut at a character boundary.
std::string excerpt(const std::string &text)
{
    if (text.size() <= 40)
        return text;
    std::size_t cut = 32;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
        --cut;
    return text.substr(0, cut) + "...";
}

bool endsWithId(const std::string &name)
{
    return name.size() >= 2 && (name[name.size() - 2] == 'I' || name[name.size() - 2] == 'i') &&
           (name.back() == 'D' || name.back() == 'd');
}

// Checks the element's name and attributes against the length limits; reports the first one
// over its limit and returns false.
bool withinLengthLimits(const std::string &name, const QXmlStreamAttributes &attributes,
                        const SourceLocation &where,
                        const std::function<SourceLocation(const QString &)> &locate,
                        const ParseLimits &limits, DiagnosticList &diagnostics)
{
    auto over = [](std::size_t length, std::int64_t limit, const char *what, const char *option) {
        return "the " + std::string(what) + " is " + std::to_string(length) +
               " bytes long, over the limit of " + std::to_string(limit) +
               " bytes (raise it with " + option + ")";
    };
    if (std::int64_t(name.size()) > limits.maxNameLength) {
        diagnostics.error(
            where, excerpt(name), "", "",
            over(name.size(), limits.maxNameLength, "element name", "--max-name-length"));
        return false;
    }
    std::string id;
    for (const QXmlStreamAttribute &a : attributes)
        if (a.qualifiedName().compare(QLatin1String("ID"), Qt::CaseInsensitive) == 0)
            id = a.value().toString().toStdString();
    for (const QXmlStreamAttribute &a : attributes) {
        const std::string attribute = a.qualifiedName().toString().toStdString();
        // A UTF-16 code unit takes at most 3 bytes of UTF-8: most values need no conversion.
        const std::int64_t shortest = std::min(limits.maxValueLength, limits.maxIdLength);
        const std::size_t valueLength = a.value().size() * 3 <= shortest
                                            ? std::size_t(a.value().size())
                                            : std::size_t(a.value().toUtf8().size());
        const std::string shownId = std::int64_t(id.size()) > limits.maxIdLength ? excerpt(id) : id;
        if (std::int64_t(attribute.size()) > limits.maxNameLength) {
            diagnostics.error(locate(a.qualifiedName().toString()), name, shownId,
                              excerpt(attribute),
                              over(attribute.size(), limits.maxNameLength, "attribute name",
                                   "--max-name-length"));
            return false;
        }
        if (std::int64_t(valueLength) > limits.maxValueLength) {
            diagnostics.error(
                locate(a.qualifiedName().toString()), name, shownId, attribute,
                over(valueLength, limits.maxValueLength, "value", "--max-value-length"));
            return false;
        }
        if (endsWithId(attribute) && std::int64_t(valueLength) > limits.maxIdLength) {
            diagnostics.error(locate(a.qualifiedName().toString()), name, shownId, attribute,
                              over(valueLength, limits.maxIdLength,
                                   attribute.size() == 2 ? "ID" : "referenced ID",
                                   "--max-id-length"));
            return false;
        }
    }
    return true;
}

} // namespace

XmlDocument readXmlText(const std::string &bytes, const std::string &fileName,
                        const ParseLimits &limits, DiagnosticList &diagnostics)
{
    XmlDocument doc;
    doc.fileName = fileName;
    const SourceLocation fileStart{fileName, 1, 1};

    if (std::int64_t(bytes.size()) > limits.maxFileBytes) {
        diagnostics.error(fileStart, "", "", "",
                          "the file is " + std::to_string(bytes.size()) +
                              " bytes, over the limit of " + std::to_string(limits.maxFileBytes) +
                              " bytes (raise it with --max-file-size)");
        return doc;
    }
    if (bytes.find('\0') != std::string::npos) {
        diagnostics.error(fileStart, "", "", "",
                          "the file contains NUL bytes: it is not an XML text file");
        return doc;
    }
    bool blank = std::all_of(bytes.begin(), bytes.end(), [](char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r';
    });
    if (blank) {
        diagnostics.error(fileStart, "", "", "",
                          "the file is empty: expected an XML document with root element "
                          "GAITSYMODE");
        return doc;
    }

    const QString text = QString::fromUtf8(bytes.data(), qsizetype(bytes.size()));
    const LineTable lines(text);
    QXmlStreamReader xml(text);
    xml.setNamespaceProcessing(false);

    int depth = 0;
    bool sawRoot = false;
    constexpr int kMaxDepth = 64;
    std::vector<std::pair<std::string, SourceLocation>> open; // the elements not yet closed
    bool warnedNesting = false;
    std::int64_t count = 0;
    bool elementOpen = false; // a child of the root was opened and not yet closed
    while (!xml.atEnd()) {
        QXmlStreamReader::TokenType token = xml.readNext();
        if (token == QXmlStreamReader::StartElement) {
            ++depth;
            const qsizetype end = qsizetype(xml.characterOffset());
            qsizetype begin = text.lastIndexOf(QLatin1Char('<'), std::max<qsizetype>(0, end - 1));
            if (begin < 0)
                begin = 0;
            SourceLocation where = lines.locate(fileName, begin);
            const std::string name = xml.name().toString().toStdString();
            open.emplace_back(name, where);
            auto locateAttribute = [&](const QString &attribute) {
                return lines.locate(fileName, findAttribute(text, begin, end, attribute));
            };
            if (!withinLengthLimits(name, xml.attributes(), where, locateAttribute, limits,
                                    diagnostics))
                return doc;
            if (depth > kMaxDepth) {
                diagnostics.error(where, name, "", "",
                                  "elements are nested more than " + std::to_string(kMaxDepth) +
                                      " levels deep: a GAITSYMODE file has depth 2");
                return doc;
            }
            if (depth == 1) {
                sawRoot = true;
                doc.rootLocation = where;
                if (name != "GAITSYMODE") {
                    diagnostics.error(where, name, "", "",
                                      "the root element is <" + name +
                                          ">: expected GAITSYMODE (is this a GaitSym model file?)");
                    return doc;
                }
            } else if (depth == 2) {
                if (++count > limits.maxElements) {
                    diagnostics.error(where, name, "", "",
                                      "more than " + std::to_string(limits.maxElements) +
                                          " elements (raise the limit with --max-elements)");
                    return doc;
                }
                XmlElement element;
                element.name = name;
                element.location = where;
                element.startTag = {begin, end};
                element.range = {begin, end};
                for (const QXmlStreamAttribute &a : xml.attributes()) {
                    XmlAttribute attribute;
                    const QString qualified = a.qualifiedName().toString();
                    attribute.name = qualified.toStdString();
                    attribute.value = a.value().toString().toStdString();
                    const qsizetype at = findAttribute(text, begin, end, qualified);
                    attribute.location = lines.locate(fileName, at);
                    attribute.nameRange = {at, at + qualified.size()};
                    attribute.valueRange = valueRange(text, at, qualified.size(), end);
                    element.attributes.push_back(std::move(attribute));
                }
                doc.elements.push_back(std::move(element));
                elementOpen = true;
                warnedNesting = false;
            } else if (depth == 3 && !warnedNesting) {
                warnedNesting = true;
                diagnostics.warning(where, name, "", "",
                                    "nested elements are not part of the GAITSYMODE format; "
                                    "ignored");
            }
        } else if (token == QXmlStreamReader::EndElement) {
            // A child of the root ends after its end tag ("/>" is reported here too).
            if (depth == 2 && elementOpen) {
                doc.elements.back().range.end = qsizetype(xml.characterOffset());
                elementOpen = false;
            }
            --depth;
            if (!open.empty())
                open.pop_back();
        } else if (token == QXmlStreamReader::DTD) {
            // External entities could read other files; they have no place in a model file.
            for (const auto &entity : xml.entityDeclarations()) {
                if (!entity.systemId().isEmpty() || !entity.publicId().isEmpty()) {
                    // Point at the declaration itself.
                    qsizetype at = text.indexOf(QStringLiteral("<!ENTITY"));
                    while (at >= 0 && text.mid(at + 8, 256).trimmed().section(
                                          QLatin1Char(' '), 0, 0) != entity.name())
                        at = text.indexOf(QStringLiteral("<!ENTITY"), at + 1);
                    SourceLocation where = at >= 0 ? lines.locate(fileName, at)
                                                   : SourceLocation{fileName, int(xml.lineNumber()), 0};
                    diagnostics.error(where, "", "", "",
                                      "the DTD declares the external entity \"" +
                                          entity.name().toString().toStdString() +
                                          "\": external entities are not allowed in model files");
                    return doc;
                }
            }
        } else if (token == QXmlStreamReader::Characters && depth == 2 && !xml.isWhitespace()) {
            // Text inside an element is not part of the format.
        }
    }
    if (xml.hasError()) {
        SourceLocation where{fileName, int(xml.lineNumber()), int(xml.columnNumber())};
        std::string what = xml.errorString().toStdString();
        if (xml.error() == QXmlStreamReader::PrematureEndOfDocumentError) {
            what += " (the file is truncated or an element is not closed";
            if (!open.empty())
                what += ": <" + open.back().first + "> opened at line " +
                        std::to_string(open.back().second.line) + " is not closed";
            what += ")";
        } else if (what.find("mismatch") != std::string::npos && !open.empty()) {
            what += " (expected </" + open.back().first + ">, which closes the element opened at line " +
                    std::to_string(open.back().second.line) + ")";
        }
        diagnostics.error(where, "", "", "", "XML is not well formed: " + what);
    } else if (!sawRoot) {
        diagnostics.error(fileStart, "", "", "",
                          "no root element: expected an XML document with root GAITSYMODE");
    }
    return doc;
}

XmlDocument readXmlFile(const std::string &path, const ParseLimits &limits,
                        DiagnosticList &diagnostics)
{
    const SourceLocation fileStart{path, 0, 0};
    QFileInfo info(QString::fromStdString(path));
    if (!info.exists()) {
        diagnostics.error(fileStart, "", "", "", "cannot open the model file: it does not exist");
        return XmlDocument{path, {}, {}};
    }
    if (info.isDir()) {
        diagnostics.error(fileStart, "", "", "",
                          "cannot open the model file: it is a directory, not a file");
        return XmlDocument{path, {}, {}};
    }
    if (info.size() > limits.maxFileBytes) {
        diagnostics.error(fileStart, "", "", "",
                          "the file is " + std::to_string(info.size()) +
                              " bytes, over the limit of " + std::to_string(limits.maxFileBytes) +
                              " bytes (raise it with --max-file-size)");
        return XmlDocument{path, {}, {}};
    }
    QFile file(info.filePath());
    if (!file.open(QIODevice::ReadOnly)) {
        diagnostics.error(fileStart, "", "", "",
                          "cannot open the model file: " + file.errorString().toStdString());
        return XmlDocument{path, {}, {}};
    }
    QByteArray data = file.readAll();
    return readXmlText(std::string(data.constData(), size_t(data.size())), path, limits,
                       diagnostics);
}

std::string escapeXmlAttribute(const std::string &text)
{
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

} // namespace gaitsym
