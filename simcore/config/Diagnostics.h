// SPDX-License-Identifier: GPL-3.0-or-later
// Diagnostics: located errors, warnings and notes about a model file, collected rather than
// thrown.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace gaitsym {

struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
};

// A note says something the user should know that is not a problem (a GaitSym 2014 computation
// in force, say): listed and counted apart from warnings, never made an error by --strict.
enum class Severity { Note, Warning, Error };

// One problem in an input file: where it is, which element, ID and attribute, and what was
// expected. `format()` gives the `file:line:column: error: ...` form the tools print.
struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLocation location;
    std::string element;
    std::string id;
    std::string attribute;
    std::string message;
    // The named check that found it (config/Plausibility.h), which IgnoreWarnings silences;
    // empty for the parser's own diagnostics.
    std::string check;

    std::string format() const;
};

class DiagnosticList {
public:
    void error(const SourceLocation &where, const std::string &element, const std::string &id,
               const std::string &attribute, const std::string &message);
    void warning(const SourceLocation &where, const std::string &element, const std::string &id,
                 const std::string &attribute, const std::string &message);
    void note(const SourceLocation &where, const std::string &element, const std::string &id,
              const std::string &attribute, const std::string &message);
    void add(Diagnostic d) { m_items.push_back(std::move(d)); }

    bool hasErrors() const;
    int errorCount() const;
    int warningCount() const;
    int noteCount() const;
    const std::vector<Diagnostic> &items() const { return m_items; }
    std::string formatAll() const;
    // Warnings become errors (the --strict option); notes stay notes.
    void promoteWarnings();

private:
    std::vector<Diagnostic> m_items;
};

// The one error type for user-facing problems: thrown when a model cannot be used, carrying
// every diagnostic that explains why.
class ModelError : public std::runtime_error {
public:
    explicit ModelError(DiagnosticList diagnostics);
    const DiagnosticList &diagnostics() const { return m_diagnostics; }

private:
    DiagnosticList m_diagnostics;
};

} // namespace gaitsym
