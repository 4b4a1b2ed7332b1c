// SPDX-License-Identifier: GPL-3.0-or-later
// GenomeTemplate: the scan for [[...]] (the first "]]" after a "[[" closes it, as GaitSym 2014's
// strstr search does), the %.17e substitution, and the way back from a model diagnostic to the
// template.
#include "GenomeTemplate.h"

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <charconv>

namespace gaitsym {

GenomeTemplate GenomeTemplate::fromText(std::string text, std::string fileName,
                                        DiagnosticList &diagnostics)
{
    GenomeTemplate t;
    t.m_fileName = std::move(fileName);
    t.m_text = std::move(text);
    t.m_lines = TextLines(t.m_text);
    t.m_usable = true;
    const std::string &s = t.m_text;
    size_t pos = 0;
    while ((pos = s.find("[[", pos)) != std::string::npos) {
        const size_t close = s.find("]]", pos + 2);
        if (close == std::string::npos) {
            // GaitSym 2014 tested the wrong pointer here and read on from address 2.
            diagnostics.error(t.locate(pos), "", "", "",
                              "this [[ has no ]] after it: a genome template's placeholder is "
                              "[[expression]]");
            t.m_usable = false;
            break;
        }
        Placeholder p;
        p.begin = pos;
        p.end = close + 2;
        p.expression0 = pos + 2;
        ExpressionError error;
        auto expression = Expression::parse(
            std::string_view(s).substr(p.expression0, close - p.expression0), error);
        if (expression) {
            p.expression = std::move(*expression);
        } else {
            diagnostics.error(t.locate(p.expression0 + size_t(error.offset)), "", "", "",
                              t.excerpt(p) + ": " + error.message);
            t.m_usable = false;
        }
        t.m_placeholders.push_back(std::move(p));
        pos = close + 2;
    }
    return t;
}

GenomeTemplate GenomeTemplate::readFile(const std::string &path, const ParseLimits &limits,
                                        DiagnosticList &diagnostics)
{
    const SourceLocation fileStart{path, 0, 0};
    GenomeTemplate failed;
    failed.m_fileName = path;
    QFileInfo info(QString::fromStdString(path));
    if (!info.exists()) {
        diagnostics.error(fileStart, "", "", "",
                          "cannot open the genome template: it does not exist");
        return failed;
    }
    if (info.isDir()) {
        diagnostics.error(fileStart, "", "", "",
                          "cannot open the genome template: it is a directory, not a file");
        return failed;
    }
    if (info.size() > limits.maxFileBytes) {
        diagnostics.error(fileStart, "", "", "",
                          "the file is " + std::to_string(info.size()) +
                              " bytes, over the limit of " + std::to_string(limits.maxFileBytes) +
                              " bytes (raise it with --max-file-size)");
        return failed;
    }
    QFile file(info.filePath());
    if (!file.open(QIODevice::ReadOnly)) {
        diagnostics.error(fileStart, "", "", "",
                          "cannot open the genome template: " + file.errorString().toStdString());
        return failed;
    }
    const QByteArray data = file.readAll();
    return fromText(std::string(data.constData(), size_t(data.size())), path, diagnostics);
}

int GenomeTemplate::constantGenesNeeded() const
{
    int needed = 0;
    for (const auto &p : m_placeholders)
        needed = std::max(needed, p.expression.constantGenesNeeded());
    return needed;
}

std::optional<Substitution> GenomeTemplate::substitute(std::span<const double> genes,
                                                       DiagnosticList &diagnostics) const
{
    if (!m_usable)
        return std::nullopt;
    Substitution out;
    out.text.reserve(m_text.size() + 24 * m_placeholders.size());
    out.spans.reserve(m_placeholders.size());
    bool ok = true;
    size_t copied = 0;
    for (const auto &p : m_placeholders) {
        out.text.append(m_text, copied, p.begin - copied);
        copied = p.end;
        ExpressionError error;
        const auto value = p.expression.evaluate(genes, error);
        if (!value) {
            // GaitSym 2014 printed "does not evaluate to number" and put 0 here.
            diagnostics.error(locate(p.expression0 + size_t(error.offset)), "", "", "",
                              excerpt(p) + ": " + error.message);
            ok = false;
            continue;
        }
        // %.17e in the "C" locale, whatever the process's locale is.
        char buffer[64];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, *value,
                                          std::chars_format::scientific, 17);
        Substitution::Span span;
        span.textBegin = out.text.size();
        span.textLength = size_t(result.ptr - buffer);
        span.templateBegin = p.begin;
        span.templateLength = p.end - p.begin;
        out.text.append(buffer, span.textLength);
        out.spans.push_back(span);
    }
    out.text.append(m_text, copied, std::string::npos);
    if (!ok)
        return std::nullopt;
    return out;
}

SourceLocation GenomeTemplate::templateLocation(const Substitution &substitution,
                                                const SourceLocation &where) const
{
    if (where.file != m_fileName || where.line <= 0)
        return where;
    const TextLines lines(substitution.text);
    const size_t offset = lines.offset(substitution.text, where.line, std::max(where.column, 1));
    // The last value that starts at or before the offset.
    const auto &spans = substitution.spans;
    const auto it =
        std::upper_bound(spans.begin(), spans.end(), offset,
                         [](size_t o, const Substitution::Span &s) { return o < s.textBegin; });
    size_t templateOffset = offset;
    if (it != spans.begin()) {
        const Substitution::Span &s = *(it - 1);
        templateOffset =
            offset < s.textBegin + s.textLength
                ? s.templateBegin
                : offset - (s.textBegin + s.textLength) + s.templateBegin + s.templateLength;
    }
    SourceLocation located = locate(templateOffset);
    if (where.column <= 0)
        located.column = where.column;
    return located;
}

DiagnosticList GenomeTemplate::relocated(const Substitution &substitution,
                                         const DiagnosticList &diagnostics) const
{
    DiagnosticList out;
    for (Diagnostic d : diagnostics.items()) {
        d.location = templateLocation(substitution, d.location);
        out.add(std::move(d));
    }
    return out;
}

ModelDescription GenomeTemplate::parseModel(std::span<const double> genes,
                                            const ParseOptions &options,
                                            Substitution *substitutionOut) const
{
    DiagnosticList problems;
    auto substitution = substitute(genes, problems);
    if (!substitution) {
        ModelDescription failed;
        failed.fileName = m_fileName;
        failed.diagnostics = std::move(problems);
        return failed;
    }
    ModelDescription model = parseModelText(substitution->text, m_fileName, options);
    model.diagnostics = relocated(*substitution, model.diagnostics);
    if (substitutionOut)
        *substitutionOut = std::move(*substitution);
    return model;
}

SourceLocation GenomeTemplate::locate(size_t offset) const
{
    const auto [line, column] = m_lines.locate(m_text, offset);
    return {m_fileName, line, column};
}

std::string GenomeTemplate::excerpt(const Placeholder &p) const
{
    // The placeholder as written, shortened and on one line.
    std::string text = m_text.substr(p.begin, p.end - p.begin);
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), '\r', ' ');
    std::replace(text.begin(), text.end(), '\t', ' ');
    if (text.size() > 60)
        text = text.substr(0, 50) + "...";
    return text;
}

} // namespace gaitsym
