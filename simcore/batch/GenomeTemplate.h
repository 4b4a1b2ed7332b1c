// SPDX-License-Identifier: GPL-3.0-or-later
// GenomeTemplate: a model file with [[expression]] placeholders (GaitSym 2014's "smart
// substitution", behaviour notes section 7), scanned once into text pieces and parsed
// expressions, then filled in for any number of genomes: each placeholder is replaced by its
// value printed with %.17e and the text is read as a model file.
#pragma once

#include "Expression.h"
#include "TextLines.h"

#include "config/Diagnostics.h"
#include "config/ModelDescription.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace gaitsym {

// A template filled in for one genome: the model text, and where each value went, so that a
// location in the text can be traced back to the template.
struct Substitution {
    struct Span {
        size_t textBegin = 0, textLength = 0;         // the value in `text`
        size_t templateBegin = 0, templateLength = 0; // its [[...]] in the template
    };
    std::string text;
    std::vector<Span> spans;
};

class GenomeTemplate {
public:
    // Scans a template's text. Problems (a [[ without ]], an expression that cannot be read)
    // are errors in `diagnostics`, located in `fileName`; usable() is false after any.
    static GenomeTemplate fromText(std::string text, std::string fileName,
                                   DiagnosticList &diagnostics);
    // Reads and scans a template file, with the model file's size limit.
    static GenomeTemplate readFile(const std::string &path, const ParseLimits &limits,
                                   DiagnosticList &diagnostics);

    bool usable() const { return m_usable; }
    const std::string &fileName() const { return m_fileName; }
    const std::string &text() const { return m_text; }
    size_t placeholderCount() const { return m_placeholders.size(); }
    // The genes the placeholders need at least, from their constant indices (g(4): 5).
    int constantGenesNeeded() const;

    // The model text for a genome, or nothing when a placeholder cannot be evaluated (a gene
    // index out of range, a value that is not a number); those errors go to `diagnostics`,
    // located at the placeholder in the template.
    std::optional<Substitution> substitute(std::span<const double> genes,
                                           DiagnosticList &diagnostics) const;

    // Where, in the template, a location in a substituted text is (a location inside a
    // substituted value is the start of its [[).
    SourceLocation templateLocation(const Substitution &substitution,
                                    const SourceLocation &where) const;

    // The same diagnostics with the locations in a substituted text moved to the template.
    DiagnosticList relocated(const Substitution &substitution,
                             const DiagnosticList &diagnostics) const;

    // Substitutes and parses: the model for a genome, every diagnostic located in the template.
    // When substitution fails, the description holds only the diagnostics. The elements'
    // own locations are in the substituted text: `substitution`, when given, receives it, so
    // that later diagnostics (build, plausibility) can be relocated too.
    ModelDescription parseModel(std::span<const double> genes, const ParseOptions &options,
                                Substitution *substitution = nullptr) const;

private:
    struct Placeholder {
        Expression expression;
        size_t begin = 0;       // the offset of "[["
        size_t end = 0;         // just past "]]"
        size_t expression0 = 0; // the offset of the expression's first character
    };

    SourceLocation locate(size_t offset) const;
    std::string excerpt(const Placeholder &p) const;

    std::string m_fileName;
    std::string m_text;
    TextLines m_lines;
    std::vector<Placeholder> m_placeholders; // in text order; text pieces lie between them
    bool m_usable = false;
};

} // namespace gaitsym
