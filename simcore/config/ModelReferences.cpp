// SPDX-License-Identifier: GPL-3.0-or-later
// ModelReferences: the references between elements, found with the attribute schema and the
// parser's rules for reading IDs (ParseContext, ParseBody, ParseMuscle, ParseDriver,
// ParseDataTarget), and the edits built on them.
#include "ModelReferences.h"

#include "AttributeSchema.h"
#include "StringGrammar.h"

#include <QString>

#include <algorithm>
#include <cctype>
#include <limits>
#include <map>
#include <set>

namespace gaitsym {

namespace {

constexpr size_t kNone = std::numeric_limits<size_t>::max();

// The parser reads the first attribute of a name, compared without case.
size_t firstAttribute(const XmlElement &element, const std::string &name)
{
    for (size_t i = 0; i < element.attributes.size(); ++i)
        if (iequals(element.attributes[i].name, name))
            return i;
    return kNone;
}

bool hasAttribute(const XmlElement &element, const std::string &name)
{
    return firstAttribute(element, name) != kNone;
}

std::string trimmedValue(const XmlElement &element, const std::string &name)
{
    const size_t i = firstAttribute(element, name);
    return i == kNone ? std::string() : trim(element.attributes[i].value);
}

// The element's ID as the parser registers it: one token, or empty.
std::string elementId(const XmlElement &element)
{
    const std::string id = trimmedValue(element, "ID");
    return tokenize(id).size() == 1 ? id : std::string();
}

bool contains(const std::vector<std::string> &words, const std::string &word)
{
    return std::find(words.begin(), words.end(), word) != words.end();
}

// Whether elements of `kind` have an ID of their own (their schema has an Identifier).
bool hasIdentifier(const std::string &kind)
{
    const ElementDescription *description = findElementDescription(kind);
    if (!description)
        return false;
    for (const auto &a : description->attributes)
        if (a.kind == ValueKind::Identifier)
            return true;
    return false;
}

// The parser's test for a body (or marker) name at the start of a position string.
bool startsWithLetter(const std::string &token)
{
    return !token.empty() && std::isalpha(static_cast<unsigned char>(token[0])) &&
           !parseNumber(token, true);
}

bool isSpace(QChar c)
{
    // The characters std::isspace finds in the C locale, as tokenize() splits on.
    return c == u' ' || c == u'\t' || c == u'\n' || c == u'\v' || c == u'\f' || c == u'\r';
}

struct Span {
    qsizetype begin, end;
};

// The white-space separated tokens of a decoded value, as tokenize() finds them.
std::vector<Span> tokenSpans(const QString &value)
{
    std::vector<Span> spans;
    qsizetype i = 0;
    while (i < value.size()) {
        while (i < value.size() && isSpace(value[i]))
            ++i;
        const qsizetype start = i;
        while (i < value.size() && !isSpace(value[i]))
            ++i;
        if (i > start)
            spans.push_back({start, i});
    }
    return spans;
}

// For each UTF-16 unit of the decoded value, the raw extent it was read from: one character,
// a "\r\n" line end, or a whole character or predefined entity reference. Nothing when the raw
// text does not decode to `decoded` that way (an entity declared in the DTD).
std::optional<std::vector<Span>> rawExtents(const QString &raw, const QString &decoded)
{
    std::vector<Span> extents;
    extents.reserve(size_t(decoded.size()));
    qsizetype i = 0;
    while (i < raw.size()) {
        const qsizetype at = qsizetype(extents.size());
        if (raw[i] == u'&') {
            const qsizetype semicolon = raw.indexOf(u';', i);
            if (semicolon < 0)
                return std::nullopt;
            const QString name = raw.mid(i + 1, semicolon - i - 1);
            QString replacement;
            if (name.startsWith(u'#')) {
                const bool hex = name.size() > 1 && (name[1] == u'x' || name[1] == u'X');
                bool ok = false;
                const uint code = name.mid(hex ? 2 : 1).toUInt(&ok, hex ? 16 : 10);
                if (!ok || code > 0x10FFFF)
                    return std::nullopt;
                const char32_t c = char32_t(code);
                replacement = QString::fromUcs4(&c, 1);
            } else if (name == u"lt") {
                replacement = QChar(u'<');
            } else if (name == u"gt") {
                replacement = QChar(u'>');
            } else if (name == u"amp") {
                replacement = QChar(u'&');
            } else if (name == u"apos") {
                replacement = QChar(u'\'');
            } else if (name == u"quot") {
                replacement = QChar(u'"');
            } else {
                return std::nullopt;
            }
            for (qsizetype k = 0; k < replacement.size(); ++k) {
                if (at + k >= decoded.size() || decoded[at + k] != replacement[k])
                    return std::nullopt;
                extents.push_back({i, semicolon + 1});
            }
            i = semicolon + 1;
            continue;
        }
        // A line end in the raw value is read as one space (or one line feed).
        const qsizetype length =
            raw[i] == u'\r' && i + 1 < raw.size() && raw[i + 1] == u'\n' ? 2 : 1;
        if (at >= decoded.size())
            return std::nullopt;
        const bool same = decoded[at] == raw[i] || (isSpace(raw[i]) && isSpace(decoded[at]));
        if (!same)
            return std::nullopt;
        extents.push_back({i, i + length});
        i += length;
    }
    if (qsizetype(extents.size()) != decoded.size())
        return std::nullopt;
    return extents;
}

// The first element of each kind with each ID: the one the parser registers (a second is a
// duplicate, which it rejects).
class IdIndex {
public:
    explicit IdIndex(const XmlDocument &doc)
    {
        for (size_t i = 0; i < doc.elements.size(); ++i) {
            const std::string id = elementId(doc.elements[i]);
            if (!id.empty())
                m_first[doc.elements[i].name].emplace(id, i);
        }
    }
    std::optional<size_t> first(const std::string &kind, const std::string &id) const
    {
        auto k = m_first.find(kind);
        if (k == m_first.end())
            return std::nullopt;
        auto it = k->second.find(id);
        if (it == k->second.end())
            return std::nullopt;
        return it->second;
    }

private:
    std::map<std::string, std::map<std::string, size_t>> m_first;
};

std::optional<size_t> resolve(const IdIndex &index, const IdReference &reference)
{
    for (const std::string &kind : reference.kinds) {
        auto found = index.first(kind, reference.id);
        // Elements are read in file order, so only earlier ones are known (settings are checked
        // after the whole file).
        if (found && (reference.setting || *found < reference.element))
            return found;
    }
    return std::nullopt;
}

// A token of an attribute that may be an ID, and the kinds it may name.
struct Candidate {
    int token;
    std::vector<std::string> kinds;
};

// The IDs a position, direction or orientation string names, by the parser's grammar.
std::vector<Candidate> positionStringIds(const XmlElement &element, const std::string &attribute,
                                         const std::vector<std::string> &tokens)
{
    if (tokens.empty() || !startsWithLetter(tokens[0]))
        return {};
    const std::vector<std::string> body = {"BODY"}, marker = {"MARKER"};
    if (element.name == "BODY" && iequals(attribute, "Position")) {
        // "MarkerID", "Marker1 Marker2", or "BodyID x y z [x2 y2 z2]" (ParseBody bodyPosition).
        if (tokens.size() == 1)
            return {{0, marker}};
        if (tokens.size() == 2 && startsWithLetter(tokens[1]))
            return {{0, marker}, {1, marker}};
        return {{0, body}};
    }
    if (element.name == "BODY" && iequals(attribute, "Quaternion") && tokens.size() == 1)
        return {{0, marker}}; // "MarkerID" (ParseBody bodyOrientation)
    return {{0, body}};       // "BodyID ..." (ParseContext splitReference)
}

// The number `name` puts in place of the '#' of `pattern` (-1 when it has none, or one too
// large for any file to reach).
int numberIn(const std::string &pattern, const std::string &name)
{
    const size_t hash = pattern.find('#');
    if (hash == std::string::npos || name.size() < pattern.size())
        return -1;
    const std::string digits = name.substr(hash, name.size() - (pattern.size() - 1));
    if (digits.empty() || digits.size() > 6 ||
        !std::all_of(digits.begin(), digits.end(),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
        return -1;
    return std::stoi(digits);
}

// Whether the parser reads the attribute at all, rather than accepting it unread.
bool isRead(const XmlElement &element, const ElementDescription &description,
            const AttributeDescription &attribute, const std::string &name)
{
    if (attribute.use == Use::Ignored)
        return false;
    // With Density above 0 the pose comes from the mesh (ParseBody).
    if (element.name == "BODY" && (iequals(name, "Position") || iequals(name, "Quaternion"))) {
        auto density = parseNumber(trimmedValue(element, "Density"));
        if (density && *density > 0)
            return false;
    }
    // The energy data types have no target (ParseDataTarget).
    if (element.name == "DATATARGET" && (iequals(name, "Target") || iequals(name, "TargetID"))) {
        const std::string type = trimmedValue(element, "Type");
        const std::string dataType = trimmedValue(element, "DataType");
        if ((type.empty() || type == "Scalar") &&
            (dataType == "MetabolicEnergy" || dataType == "MechanicalEnergy"))
            return false;
    }
    // Numbered attributes: the parser asks for via point 0, 1, ... until one is missing, each
    // spelled without leading zeros.
    const int n = numberIn(attribute.name, name);
    if (n >= 0) {
        if (!iequals(attributeName(attribute.name, n), name))
            return false;
        for (const auto &point : description.attributes)
            if (point.kind == ValueKind::Point && point.name.find('#') != std::string::npos)
                for (int k = 0; k <= n; ++k)
                    if (!hasAttribute(element, attributeName(point.name, k)))
                        return false;
    }
    // Of attributes given in place of each other, the parser reads the first one present.
    for (const auto &group : description.groups)
        for (size_t k = 0; k < group.alternatives.size(); ++k) {
            const auto &alternative = group.alternatives[k];
            if (alternative.size() != 1 || !attributeNameMatches(alternative[0], name))
                continue;
            for (size_t j = 0; j < k; ++j)
                if (group.alternatives[j].size() == 1 &&
                    hasAttribute(element, attributeName(group.alternatives[j][0], std::max(n, 0))))
                    return false;
        }
    return true;
}

// The text, its UTF-16 form and the ID index, for one call.
struct Context {
    Context(const XmlDocument &d, const std::string &t)
        : doc(d), text(QString::fromUtf8(t.data(), qsizetype(t.size()))), index(d)
    {
    }
    const XmlDocument &doc;
    const QString text;
    const IdIndex index;

    QString raw(const XmlAttribute &attribute) const
    {
        const TextRange &r = attribute.valueRange;
        if (!r.valid() || r.end > text.size())
            return {};
        return text.mid(qsizetype(r.begin), qsizetype(r.end - r.begin));
    }

    // Where token `span` of the attribute's decoded value lies in the text; exact false when
    // only the whole value can be given.
    TextRange locate(const XmlAttribute &attribute, const QString &decoded, Span span,
                     bool &exact) const
    {
        const auto extents = rawExtents(raw(attribute), decoded);
        exact = extents.has_value() && attribute.valueRange.valid();
        if (!exact)
            return attribute.valueRange;
        const std::int64_t base = attribute.valueRange.begin;
        return {base + (*extents)[size_t(span.begin)].begin,
                base + (*extents)[size_t(span.end - 1)].end};
    }

    void referencesOf(size_t index, std::vector<IdReference> &out) const;
    std::vector<IdReference> all() const
    {
        std::vector<IdReference> references;
        for (size_t i = 0; i < doc.elements.size(); ++i)
            referencesOf(i, references);
        return references;
    }
};

void Context::referencesOf(size_t elementIndex, std::vector<IdReference> &out) const
{
    const XmlElement &element = doc.elements[elementIndex];
    const ElementDescription *description = findElementDescription(element.name);
    if (!description)
        return;
    const std::string type = trimmedValue(element, "Type");
    const std::string strap = trimmedValue(element, "Strap");
    // Read after the whole file (ModelParser): any BODY in it will do.
    const bool setting = element.name == "GLOBAL" || element.name == "INTERFACE";
    for (size_t a = 0; a < element.attributes.size(); ++a) {
        const XmlAttribute &attribute = element.attributes[a];
        if (firstAttribute(element, attribute.name) != a)
            continue;
        const AttributeDescription *d = findAttribute(*description, type, strap, attribute.name);
        if (!d)
            continue;
        const QString decoded = QString::fromStdString(attribute.value);
        const std::vector<Span> spans = tokenSpans(decoded);
        std::vector<std::string> tokens;
        for (const Span &s : spans)
            tokens.push_back(decoded.mid(s.begin, s.end - s.begin).toStdString());
        std::vector<Candidate> candidates;
        switch (d->kind) {
        case ValueKind::Reference: {
            // One name (the parser looks up the trimmed value whole).
            std::vector<std::string> kinds;
            for (const auto &w : d->words)
                if (w != "World")
                    kinds.push_back(w);
            if (tokens.size() == 1)
                candidates.push_back({0, kinds});
            break;
        }
        case ValueKind::Point:
        case ValueKind::Direction:
        case ValueKind::Orientation:
            candidates = positionStringIds(element, attribute.name, tokens);
            break;
        default:
            continue;
        }
        const bool read = isRead(element, *description, *d, attribute.name);
        for (const Candidate &c : candidates) {
            IdReference r;
            r.element = elementIndex;
            r.attribute = a;
            r.id = tokens[size_t(c.token)];
            r.token = c.token;
            r.kinds = c.kinds;
            r.setting = setting;
            r.read = read;
            // "World" is the world, unless a body took the name.
            if (r.id == "World" && !resolve(index, r))
                continue;
            r.range = locate(attribute, decoded, spans[size_t(c.token)], r.exact);
            out.push_back(std::move(r));
        }
    }
}


// The UTF-16 offset of a 1-based line and column.
std::int64_t offsetOf(const QString &text, const SourceLocation &where)
{
    qsizetype at = 0;
    for (int line = 1; line < where.line && at >= 0; ++line) {
        at = text.indexOf(u'\n', at);
        if (at >= 0)
            ++at;
    }
    return at < 0 ? -1 : at + where.column - 1;
}

// The end of the start tag that begins at `begin` (quoted values may hold '>').
std::int64_t startTagEnd(const QString &text, std::int64_t begin)
{
    QChar quote;
    for (qsizetype i = qsizetype(begin); i >= 0 && i < text.size(); ++i) {
        const QChar c = text[i];
        if (!quote.isNull()) {
            if (c == quote)
                quote = QChar();
        } else if (c == u'"' || c == u'\'') {
            quote = c;
        } else if (c == u'>') {
            return i + 1;
        }
    }
    return -1;
}

// The spaces and tabs before `position` on its line, when only they come before it.
std::string indentationAt(const QString &text, std::int64_t position)
{
    qsizetype start = qsizetype(position);
    while (start > 0 && (text[start - 1] == u' ' || text[start - 1] == u'\t'))
        --start;
    if (start > 0 && text[start - 1] != u'\n')
        return {};
    return text.mid(start, qsizetype(position) - start).toStdString();
}

} // namespace

std::vector<IdReference> findReferences(const XmlDocument &doc, const std::string &text)
{
    return Context(doc, text).all();
}

std::optional<size_t> referencedElement(const XmlDocument &doc, const IdReference &reference)
{
    return resolve(IdIndex(doc), reference);
}

std::vector<IdReference> referencesTo(const XmlDocument &doc, const std::string &text,
                                      size_t element)
{
    const Context context(doc, text);
    std::vector<IdReference> result;
    for (IdReference &r : context.all())
        if (resolve(context.index, r) == element)
            result.push_back(std::move(r));
    return result;
}

Dependents dependentsOf(const XmlDocument &doc, const std::string &text, size_t element)
{
    const Context context(doc, text);
    const std::vector<IdReference> references = context.all();
    // Who names whom, among the references the parser reads.
    std::multimap<size_t, size_t> namedBy;
    std::vector<std::pair<size_t, const IdReference *>> settings;
    for (const IdReference &r : references) {
        auto target = resolve(context.index, r);
        if (!target || !r.read)
            continue;
        if (r.setting)
            settings.emplace_back(*target, &r);
        else
            namedBy.emplace(*target, r.element);
    }
    std::set<size_t> going = {element};
    std::vector<size_t> pending = {element};
    while (!pending.empty()) {
        const size_t next = pending.back();
        pending.pop_back();
        auto [begin, end] = namedBy.equal_range(next);
        for (auto it = begin; it != end; ++it)
            if (going.insert(it->second).second)
                pending.push_back(it->second);
    }
    Dependents result;
    for (size_t i : going)
        if (i != element)
            result.elements.push_back(i);
    for (const auto &[target, reference] : settings)
        if (going.count(target))
            result.settings.push_back(*reference);
    return result;
}

std::vector<TextReplacement> renameEdits(const XmlDocument &doc, const std::string &text,
                                         size_t element, const std::string &newId)
{
    const Context context(doc, text);
    if (element >= doc.elements.size())
        return {};
    const XmlElement &e = doc.elements[element];
    const size_t idAttribute = firstAttribute(e, "ID");
    if (idAttribute == kNone || elementId(e).empty())
        return {};

    // The element's own ID, then every reference that names it.
    std::vector<IdReference> places;
    {
        IdReference own;
        own.element = element;
        own.attribute = idAttribute;
        const XmlAttribute &a = e.attributes[idAttribute];
        const QString decoded = QString::fromStdString(a.value);
        own.range = context.locate(a, decoded, tokenSpans(decoded).front(), own.exact);
        places.push_back(own);
    }
    for (IdReference &r : context.all())
        if (resolve(context.index, r) == element)
            places.push_back(std::move(r));

    const std::string escaped = escapeXmlAttribute(newId);
    std::vector<TextReplacement> edits;
    // Where a value's raw extents are unknown, the whole value is written anew, once.
    std::map<std::pair<size_t, size_t>, std::vector<int>> wholeValues;
    for (const IdReference &p : places) {
        if (p.exact)
            edits.push_back({p.range, escaped});
        else
            wholeValues[{p.element, p.attribute}].push_back(p.token);
    }
    for (auto &[where, tokens] : wholeValues) {
        const XmlAttribute &a = doc.elements[where.first].attributes[where.second];
        QString value = QString::fromStdString(a.value);
        const std::vector<Span> spans = tokenSpans(value);
        std::sort(tokens.rbegin(), tokens.rend());
        for (int t : tokens)
            value.replace(spans[size_t(t)].begin, spans[size_t(t)].end - spans[size_t(t)].begin,
                          QString::fromStdString(newId));
        edits.push_back({a.valueRange, escapeXmlAttribute(value.toStdString())});
    }
    std::sort(edits.begin(), edits.end(), [](const TextReplacement &a, const TextReplacement &b) {
        return a.range.begin < b.range.begin;
    });
    return edits;
}

std::string elementIdOf(const XmlElement &element)
{
    return elementId(element);
}

std::string idProblem(const XmlDocument &doc, const std::string &kind, const std::string &id,
                      std::optional<size_t> self)
{
    if (trim(id).empty())
        return "the ID is empty: give a name";
    if (tokenize(id).size() != 1 || trim(id) != id)
        return "\"" + id + "\" contains white space: an ID is a single word";
    if (id == "World")
        return "\"World\" stands for the world in references, so no element can be called that";
    if (!std::isalpha(static_cast<unsigned char>(id[0])))
        return "\"" + id + "\" does not start with a letter, so position strings could not name it";
    if (parseNumber(id, true))
        return "\"" + id + "\" reads as a number in position strings: choose another name";
    const std::int64_t limit = ParseLimits().maxIdLength;
    if (std::int64_t(id.size()) > limit)
        return "the ID is " + std::to_string(id.size()) + " bytes long, over the limit of " +
               std::to_string(limit);
    for (size_t i = 0; i < doc.elements.size(); ++i) {
        const XmlElement &other = doc.elements[i];
        if ((self && i == *self) || elementId(other) != id || !hasIdentifier(other.name))
            continue;
        const std::string where = " (line " + std::to_string(other.location.line) + ")";
        if (other.name == kind)
            return "another " + kind + " is already called \"" + id + "\"" + where;
        std::string taken = "a " + other.name + " is already called \"" + id + "\"" + where;
        // Where one reference may name either kind, it would name only one of them.
        for (const auto &description : elementDescriptions())
            for (const auto &a : description.attributes)
                if (a.kind == ValueKind::Reference && contains(a.words, kind) &&
                    contains(a.words, other.name))
                    return taken + ", and a " + description.name + "'s " + a.name +
                           " could name either";
        if ((kind == "BODY" && other.name == "MARKER") ||
            (kind == "MARKER" && other.name == "BODY"))
            return taken + ", and a BODY's Position could name either";
        return taken + ": elements of different kinds should not share an ID either";
    }
    return {};
}

std::string uniqueId(const XmlDocument &doc, const std::string &base)
{
    std::set<std::string> used;
    for (const auto &e : doc.elements)
        if (const std::string id = elementId(e); !id.empty())
            used.insert(id);
    if (!base.empty() && !used.count(base))
        return base;
    // "Knee_2" counts on from 2.
    std::string stem = base;
    long long next = 2;
    const size_t underscore = base.rfind('_');
    if (underscore != std::string::npos && underscore > 0 && underscore + 1 < base.size() &&
        base.size() - underscore <= 10 &&
        std::all_of(base.begin() + long(underscore) + 1, base.end(),
                    [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
        stem = base.substr(0, underscore);
        next = std::stoll(base.substr(underscore + 1)) + 1;
    }
    while (used.count(stem + "_" + std::to_string(next)))
        ++next;
    return stem + "_" + std::to_string(next);
}

Insertion insertionPoint(const XmlDocument &doc, const std::string &text, const std::string &kind,
                         const std::vector<std::string> &referencedIds)
{
    // The order of the reference manual, with each kind after the kinds it may name.
    static const std::vector<std::string> order = {
        "STATE",    "IOCONTROL",  "GLOBAL",     "INTERFACE", "ENVIRONMENT",
        "BODY",     "MARKER",     "JOINT",      "GEOM",      "MUSCLE",
        "REPORTER", "DATATARGET", "CONTROLLER", "DRIVER",    "WAREHOUSE"};
    const auto rank = [&](const std::string &name) {
        return size_t(std::find(order.begin(), order.end(), name) - order.begin());
    };
    const size_t kindRank = rank(kind);
    bool ofKind = false;
    size_t after = kNone;
    for (size_t i = 0; i < doc.elements.size(); ++i)
        if (doc.elements[i].name == kind) {
            ofKind = true;
            after = i;
        }
    // None of its kind: after the last element of the nearest kind before it in the order.
    for (size_t r = kindRank; !ofKind && r-- > 0 && after == kNone;)
        for (size_t i = 0; i < doc.elements.size(); ++i)
            if (doc.elements[i].name == order[r])
                after = i;
    // Never before an element it names.
    for (size_t i = 0; i < doc.elements.size(); ++i) {
        const std::string id = elementId(doc.elements[i]);
        if (!id.empty() && contains(referencedIds, id) && (after == kNone || i > after))
            after = i;
    }

    const QString qtext = QString::fromUtf8(text.data(), qsizetype(text.size()));
    Insertion result;
    if (after != kNone) {
        result.position = doc.elements[after].range.end;
        result.indentation = indentationAt(qtext, doc.elements[after].range.begin);
        return result;
    }
    const std::int64_t root = offsetOf(qtext, doc.rootLocation);
    result.position = root < 0 ? -1 : startTagEnd(qtext, root);
    if (!doc.elements.empty())
        result.indentation = indentationAt(qtext, doc.elements.front().range.begin);
    return result;
}

std::vector<std::string> referableIds(const XmlDocument &doc, std::int64_t before,
                                      const std::vector<std::string> &kinds)
{
    std::vector<std::string> result;
    if (contains(kinds, "World"))
        result.push_back("World");
    const IdIndex index(doc);
    for (size_t i = 0; i < doc.elements.size(); ++i) {
        const XmlElement &e = doc.elements[i];
        if (e.range.end > before)
            break;
        const std::string id = elementId(e);
        if (id.empty() || !contains(kinds, e.name) || index.first(e.name, id) != i ||
            contains(result, id))
            continue;
        result.push_back(id);
    }
    return result;
}

std::vector<std::string> referableIds(const XmlDocument &doc, size_t element,
                                      const std::string &attribute)
{
    if (element >= doc.elements.size())
        return {};
    const XmlElement &e = doc.elements[element];
    const ElementDescription *description = findElementDescription(e.name);
    if (!description)
        return {};
    const AttributeDescription *d =
        findAttribute(*description, trimmedValue(e, "Type"), trimmedValue(e, "Strap"), attribute);
    if (!d)
        return {};
    std::vector<std::string> kinds;
    if (d->kind == ValueKind::Reference)
        kinds = d->words;
    else if (d->kind == ValueKind::Point || d->kind == ValueKind::Direction ||
             d->kind == ValueKind::Orientation)
        kinds = {"BODY", "World"};
    else
        return {};
    const bool setting = e.name == "GLOBAL" || e.name == "INTERFACE";
    return referableIds(doc, setting ? std::numeric_limits<std::int64_t>::max() : e.range.begin,
                        kinds);
}

} // namespace gaitsym
