// ElementPlacement: positions and IDs from the reader's text ranges.
#include "ElementPlacement.h"

#include <algorithm>
#include <set>

namespace gaitsym::gui {

namespace {

// The order in which GaitSym's files usually list the kinds: a new kind goes after the kinds
// before it.
const std::vector<std::string> kKindOrder = {
    "IOCONTROL", "GLOBAL", "INTERFACE",  "ENVIRONMENT", "BODY",   "MARKER",  "JOINT",
    "GEOM",      "MUSCLE", "CONTROLLER", "DATATARGET",  "DRIVER", "REPORTER"};

// The white space before the element on its line (positions are the text's UTF-16 units).
QString indentationOf(const QString &text, std::int64_t begin)
{
    qsizetype start = qsizetype(begin);
    while (start > 0 && (text[start - 1] == ' ' || text[start - 1] == '\t'))
        --start;
    if (start == 0 || text[start - 1] == '\n')
        return text.mid(start, qsizetype(begin) - start);
    return QString();
}

} // namespace

std::string elementIdOf(const XmlElement &element)
{
    for (const auto &a : element.attributes)
        if (a.name == "ID")
            return a.value;
    return "";
}

Placement placementOf(const XmlDocument &document, const QString &text, const std::string &kind,
                      const std::vector<std::string> &referencedIds)
{
    const std::set<std::string> references(referencedIds.begin(), referencedIds.end());
    const XmlElement *after = nullptr;
    for (const XmlElement &e : document.elements)
        if (e.name == kind || references.count(elementIdOf(e)))
            after = &e;
    if (!after) {
        const auto mine = std::find(kKindOrder.begin(), kKindOrder.end(), kind);
        for (const XmlElement &e : document.elements)
            if (std::find(kKindOrder.begin(), mine, e.name) != mine)
                after = &e;
    }
    if (after)
        return {after->range.end, indentationOf(text, after->range.begin)};
    if (!document.elements.empty()) {
        // Before the first element, on a line of its own.
        const XmlElement &first = document.elements.front();
        qsizetype p = qsizetype(first.range.begin);
        while (p > 0 && text[p - 1] != '\n' && text[p - 1] != '>')
            --p;
        return {std::max<std::int64_t>(p - 1, 0), indentationOf(text, first.range.begin)};
    }
    // After the root's start tag.
    const qsizetype root = text.indexOf("<GAITSYMODE");
    const qsizetype close = root < 0 ? -1 : text.indexOf('>', root);
    return {close < 0 ? std::int64_t(text.size()) : std::int64_t(close + 1), "  "};
}

std::vector<std::string> referableIds(const XmlDocument &document, std::int64_t limit,
                                      const std::vector<std::string> &kinds)
{
    std::vector<std::string> ids;
    for (const XmlElement &e : document.elements) {
        if (e.range.begin >= limit)
            break;
        if (std::find(kinds.begin(), kinds.end(), e.name) == kinds.end())
            continue;
        const std::string id = elementIdOf(e);
        if (!id.empty() && std::find(ids.begin(), ids.end(), id) == ids.end())
            ids.push_back(id);
    }
    return ids;
}

std::string uniqueElementId(const XmlDocument &document, const std::string &base)
{
    std::set<std::string> used;
    for (const XmlElement &e : document.elements)
        used.insert(elementIdOf(e));
    for (int n = 1;; ++n) {
        const std::string id = base + std::to_string(n);
        if (!used.count(id))
            return id;
    }
}

} // namespace gaitsym::gui
