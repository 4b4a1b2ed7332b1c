// SPDX-License-Identifier: GPL-3.0-or-later
// XmlReader: reads a GAITSYMODE file into a flat list of elements with source locations.
#pragma once

#include "Diagnostics.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gaitsym {

// Input limits that protect against hostile or mistaken files; every one can be raised (from
// the command line with --max-file-size, --max-elements, --max-numbers, --max-name-length,
// --max-id-length and --max-value-length). Lengths are in bytes of UTF-8.
struct ParseLimits {
    std::int64_t maxFileBytes = 256LL * 1024 * 1024;
    std::int64_t maxElements = 1000000;
    std::int64_t maxNumbersPerAttribute = 10000000;
    // Element and attribute names.
    std::int64_t maxNameLength = 256;
    // The value of an ID attribute and of every attribute whose name ends in "ID" (references).
    std::int64_t maxIdLength = 256;
    // Any one attribute value: room for about 10 million short numbers.
    std::int64_t maxValueLength = 64LL * 1024 * 1024;
};

// Where something stands in the text, in UTF-16 code units of the decoded file from its
// start (QString and QTextDocument positions, for a text with '\n' line ends): [begin, end).
struct TextRange {
    std::int64_t begin = -1, end = -1;
    bool valid() const { return begin >= 0 && end >= begin; }
};

struct XmlAttribute {
    std::string name;
    std::string value;
    SourceLocation location;
    TextRange nameRange;
    TextRange valueRange; // the raw value between the quotes, entities not replaced
};

// One child element of the root. Nested content is not part of the format and is reported.
struct XmlElement {
    std::string name;
    SourceLocation location;
    std::vector<XmlAttribute> attributes;
    TextRange range;    // from its '<' to after its "/>" or its end tag
    TextRange startTag; // from its '<' to after the start tag's '>'
};

struct XmlDocument {
    std::string fileName;
    SourceLocation rootLocation;
    std::vector<XmlElement> elements;
};

// Reads `text` (the whole file) as a GAITSYMODE document. Problems go into `diagnostics`; the
// returned document holds whatever could be read.
XmlDocument readXmlText(const std::string &text, const std::string &fileName,
                        const ParseLimits &limits, DiagnosticList &diagnostics);

// Reads a file from disk, checking that it exists, is a regular file and fits the size limit.
XmlDocument readXmlFile(const std::string &path, const ParseLimits &limits,
                        DiagnosticList &diagnostics);

// `text` as an attribute value between quotes of either kind: & < > " and ' escaped.
std::string escapeXmlAttribute(const std::string &text);

} // namespace gaitsym
