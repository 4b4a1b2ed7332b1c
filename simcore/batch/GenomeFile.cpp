// SPDX-License-Identifier: GPL-3.0-or-later
// GenomeFile: the genome-file and population-file readers. Numbers are read with strtod's
// syntax in the "C" locale, as GaitSym 2014's DataFile read them, but a whole token must be a
// number: where DataFile turned "abc" into 0, this is a located error.
#include "GenomeFile.h"

#include "CNumber.h"
#include "TextLines.h"

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cstdio>

namespace gaitsym {

namespace {

bool readBytes(const std::string &path, const char *what, std::int64_t maxBytes, std::string &text,
               DiagnosticList &diagnostics)
{
    const SourceLocation fileStart{path, 0, 0};
    QFileInfo info(QString::fromStdString(path));
    if (!info.exists() || info.isDir()) {
        diagnostics.error(
            fileStart, "", "", "",
            std::string("cannot open the ") + what +
                (info.exists() ? ": it is a directory, not a file" : ": it does not exist"));
        return false;
    }
    if (info.size() > maxBytes) {
        diagnostics.error(fileStart, "", "", "",
                          "the file is " + std::to_string(info.size()) +
                              " bytes, over the limit of " + std::to_string(maxBytes) + " bytes");
        return false;
    }
    QFile file(info.filePath());
    if (!file.open(QIODevice::ReadOnly)) {
        diagnostics.error(fileStart, "", "", "",
                          std::string("cannot open the ") + what + ": " +
                              file.errorString().toStdString());
        return false;
    }
    const QByteArray data = file.readAll();
    text.assign(data.constData(), size_t(data.size()));
    return true;
}

// The whitespace-separated tokens of a genome file, as DataFile::ReadNext splits them (every
// byte below 33 separates), with where each starts.
struct Token {
    std::string text;
    size_t offset = 0;
};

std::vector<Token> tokens(const std::string &text)
{
    std::vector<Token> out;
    size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && static_cast<unsigned char>(text[i]) < 33)
            ++i;
        if (i >= text.size())
            break;
        const size_t start = i;
        while (i < text.size() && static_cast<unsigned char>(text[i]) >= 33)
            ++i;
        out.push_back({text.substr(start, i - start), start});
    }
    return out;
}

std::string quoted(const std::string &token)
{
    return "\"" + (token.size() > 40 ? token.substr(0, 40) + "..." : token) + "\"";
}

} // namespace

std::optional<Genome> readGenomeText(const std::string &text, const std::string &fileName,
                                     DiagnosticList &diagnostics)
{
    const TextLines lines(text);
    auto where = [&](size_t offset) {
        const auto [line, column] = lines.locate(text, offset);
        return SourceLocation{fileName, line, column};
    };
    const std::vector<Token> t = tokens(text);
    const SourceLocation end = where(text.size());

    Genome genome;
    if (t.empty()) {
        diagnostics.error(end, "", "", "",
                          "the genome file is empty: expected the genome type (-1, or -2 with "
                          "circular-mutation flags), the gene count, then the genes");
        return std::nullopt;
    }
    const auto type = parseCInteger(t[0].text);
    if (!type || *type < INT32_MIN || *type > INT32_MAX) {
        diagnostics.error(where(t[0].offset), "", "", "",
                          "expected the genome type, a whole number (-1, or -2 with "
                          "circular-mutation flags), found " +
                              quoted(t[0].text));
        return std::nullopt;
    }
    genome.type = int(*type);
    if (t.size() < 2) {
        diagnostics.error(end, "", "", "",
                          "the file ends after the genome type: expected the gene count");
        return std::nullopt;
    }
    const auto count = parseCInteger(t[1].text);
    if (!count || *count < 0) {
        diagnostics.error(where(t[1].offset), "", "", "",
                          "expected the gene count, a whole number (0 or more), found " +
                              quoted(t[1].text));
        return std::nullopt;
    }
    const size_t columns = genome.type == -2 ? 5 : 4;
    if (genome.type == -2)
        diagnostics.warning(where(t[0].offset), "", "", "",
                            "genome type -2: each gene's fifth number, its circular-mutation "
                            "flag, is read (as GaitSym 2014's MPI workers read it); GaitSym "
                            "2014's gaitsym -m read four numbers a gene for every type, so it "
                            "misread the genes of this file after the first");
    else if (genome.type != -1)
        diagnostics.warning(where(t[0].offset), "", "", "",
                            "genome type " + std::to_string(genome.type) +
                                " is not one that GaitSym's GA writes (-1, or -2 with "
                                "circular-mutation flags); read with four numbers a gene, as "
                                "GaitSym 2014 read every type but -2");
    // Read in order, so that the first problem is the one reported; nothing is reserved
    // beyond the numbers the file has, whatever count it gives.
    const size_t genes = size_t(*count);
    const size_t available = (t.size() - 2) / columns;
    static const char *const kColumnNames[] = {"value", "low bound", "high bound",
                                               "mutation standard deviation",
                                               "circular-mutation flag"};
    genome.values.reserve(std::min(genes, available));
    genome.lowBounds.reserve(std::min(genes, available));
    genome.highBounds.reserve(std::min(genes, available));
    genome.standardDeviations.reserve(std::min(genes, available));
    for (size_t g = 0; g < genes; ++g) {
        double numbers[5] = {0, 0, 0, 0, 0};
        for (size_t c = 0; c < columns; ++c) {
            const size_t index = 2 + g * columns + c;
            if (index >= t.size()) {
                diagnostics.error(end, "", "", "",
                                  "the file ends in gene g(" + std::to_string(g) + ") of " +
                                      std::to_string(genes) + ": expected its " + kColumnNames[c] +
                                      " (a gene is " + std::to_string(columns) +
                                      " numbers: value, low bound, high bound, standard "
                                      "deviation" +
                                      (columns == 5 ? ", circular flag)" : ")"));
                return std::nullopt;
            }
            const Token &token = t[index];
            const auto v = parseCNumber(token.text);
            if (!v) {
                diagnostics.error(where(token.offset), "", "", "",
                                  "gene g(" + std::to_string(g) + "): expected its " +
                                      kColumnNames[c] + " (a number), found " + quoted(token.text));
                return std::nullopt;
            }
            numbers[c] = *v;
        }
        genome.values.push_back(numbers[0]);
        genome.lowBounds.push_back(numbers[1]);
        genome.highBounds.push_back(numbers[2]);
        genome.standardDeviations.push_back(numbers[3]);
        if (columns == 5)
            genome.circular.push_back(numbers[4] != 0);
    }
    return genome;
}

std::string genomeFileText(const Genome &like, const std::vector<double> &values)
{
    auto number = [](double v) {
        char text[40];
        std::snprintf(text, sizeof text, "%.17g", v);
        return std::string(text);
    };
    std::string text = std::to_string(like.type) + "\n" + std::to_string(values.size()) + "\n";
    for (size_t g = 0; g < values.size(); ++g) {
        text += number(values[g]);
        for (const auto *column : {&like.lowBounds, &like.highBounds, &like.standardDeviations})
            text += "\t" + number(g < column->size() ? (*column)[g] : 0.0);
        if (like.type == -2)
            text += g < like.circular.size() && like.circular[g] ? "\t1" : "\t0";
        text += "\n";
    }
    return text;
}

std::optional<Genome> readGenomeFile(const std::string &path, DiagnosticList &diagnostics,
                                     std::int64_t maxBytes)
{
    std::string text;
    if (!readBytes(path, "genome file", maxBytes, text, diagnostics))
        return std::nullopt;
    return readGenomeText(text, path, diagnostics);
}

std::optional<std::vector<PopulationRow>> readPopulationText(const std::string &text,
                                                             const std::string &fileName,
                                                             DiagnosticList &diagnostics)
{
    const TextLines lines(text);
    std::vector<PopulationRow> rows;
    int errors = 0;
    const int kMostErrorsListed = 20;
    auto error = [&](size_t offset, const std::string &message) {
        if (++errors <= kMostErrorsListed) {
            const auto [line, column] = lines.locate(text, offset);
            diagnostics.error({fileName, line, column}, "", "", "", message);
        }
    };
    size_t lineStart = 0;
    int lineNumber = 0;
    while (lineStart < text.size()) {
        ++lineNumber;
        size_t lineEnd = text.find('\n', lineStart);
        if (lineEnd == std::string::npos)
            lineEnd = text.size();
        size_t contentEnd = std::min(lineEnd, text.find('#', lineStart));
        const size_t next = lineEnd + 1;

        // Fields separated by runs of spaces and tabs holding at most one comma.
        PopulationRow row;
        row.line = lineNumber;
        size_t i = lineStart;
        bool ok = true;
        bool commaPending = false; // a comma since the last field
        auto isBlank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
        while (i < contentEnd && ok) {
            const char c = text[i];
            if (isBlank(c)) {
                ++i;
            } else if (c == ',') {
                if (row.genes.empty() || commaPending) {
                    error(i, row.genes.empty()
                                 ? "a comma before the first gene (genes are separated by tabs, "
                                   "commas or spaces)"
                                 : "an empty gene between two commas");
                    ok = false;
                }
                commaPending = true;
                ++i;
            } else {
                const size_t start = i;
                while (i < contentEnd && !isBlank(text[i]) && text[i] != ',')
                    ++i;
                const std::string token = text.substr(start, i - start);
                const auto v = parseCNumber(token);
                if (!v) {
                    error(start, "gene " + std::to_string(row.genes.size() + 1) +
                                     ": expected a number, found " + quoted(token) +
                                     (rows.empty() && row.genes.empty()
                                          ? " (a population file has no header line; "
                                            "comments start with #)"
                                          : ""));
                    ok = false;
                }
                row.genes.push_back(v.value_or(0));
                commaPending = false;
            }
        }
        if (ok && commaPending) {
            error(contentEnd, "a comma after the last gene");
            ok = false;
        }
        if (!row.genes.empty()) {
            row.row = int(rows.size()) + 1;
            rows.push_back(std::move(row));
        }
        lineStart = next;
    }
    if (errors > kMostErrorsListed)
        diagnostics.error({fileName, 0, 0}, "", "", "",
                          std::to_string(errors - kMostErrorsListed) + " more error(s) not listed");
    if (errors > 0)
        return std::nullopt;
    return rows;
}

std::optional<std::vector<PopulationRow>>
readPopulationFile(const std::string &path, DiagnosticList &diagnostics, std::int64_t maxBytes)
{
    std::string text;
    if (!readBytes(path, "population file", maxBytes, text, diagnostics))
        return std::nullopt;
    return readPopulationText(text, path, diagnostics);
}

} // namespace gaitsym
