// SPDX-License-Identifier: GPL-3.0-or-later
// Diagnostics: formatting and bookkeeping of located errors, warnings and notes.
#include "Diagnostics.h"

namespace gaitsym {

std::string Diagnostic::format() const
{
    std::string s = location.file.empty() ? std::string("<input>") : location.file;
    if (location.line > 0) {
        s += ":" + std::to_string(location.line);
        if (location.column > 0)
            s += ":" + std::to_string(location.column);
    }
    s += severity == Severity::Error     ? ": error: "
         : severity == Severity::Warning ? ": warning: "
                                         : ": note: ";
    if (!element.empty()) {
        s += element;
        if (!id.empty())
            s += " \"" + id + "\"";
        if (!attribute.empty())
            s += " attribute " + attribute;
        s += ": ";
    }
    s += message;
    if (!check.empty())
        s += " [" + check + "]";
    return s;
}

void DiagnosticList::error(const SourceLocation &where, const std::string &element,
                           const std::string &id, const std::string &attribute,
                           const std::string &message)
{
    m_items.push_back({Severity::Error, where, element, id, attribute, message, {}});
}

void DiagnosticList::warning(const SourceLocation &where, const std::string &element,
                             const std::string &id, const std::string &attribute,
                             const std::string &message)
{
    m_items.push_back({Severity::Warning, where, element, id, attribute, message, {}});
}

void DiagnosticList::note(const SourceLocation &where, const std::string &element,
                          const std::string &id, const std::string &attribute,
                          const std::string &message)
{
    m_items.push_back({Severity::Note, where, element, id, attribute, message, {}});
}

bool DiagnosticList::hasErrors() const { return errorCount() > 0; }

namespace {

int count(const std::vector<Diagnostic> &items, Severity severity)
{
    int n = 0;
    for (const auto &d : items)
        n += d.severity == severity;
    return n;
}

} // namespace

int DiagnosticList::errorCount() const { return count(m_items, Severity::Error); }
int DiagnosticList::warningCount() const { return count(m_items, Severity::Warning); }
int DiagnosticList::noteCount() const { return count(m_items, Severity::Note); }

std::string DiagnosticList::formatAll() const
{
    std::string s;
    for (const auto &d : m_items)
        s += d.format() + "\n";
    return s;
}

void DiagnosticList::promoteWarnings()
{
    for (auto &d : m_items)
        if (d.severity == Severity::Warning)
            d.severity = Severity::Error;
}

ModelError::ModelError(DiagnosticList diagnostics)
    : std::runtime_error(diagnostics.formatAll()), m_diagnostics(std::move(diagnostics))
{
}

} // namespace gaitsym
