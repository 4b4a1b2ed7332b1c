// SPDX-License-Identifier: GPL-3.0-or-later
// ResultsFile: writing, reading back and ordering a batch's results TSV.
#include "ResultsFile.h"

#include <QCryptographicHash>
#include <QFile>
#include <QSaveFile>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>
#include <optional>

namespace gaitsym {

namespace {

std::string oneLine(std::string text)
{
    for (char &c : text)
        if (c == '\t' || c == '\n' || c == '\r')
            c = ' ';
    return text;
}

std::string number(double v)
{
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

// The row number a results line starts with, or nothing.
std::optional<int> rowOf(std::string_view line)
{
    const size_t tab = line.find('\t');
    if (tab == std::string_view::npos || tab == 0)
        return std::nullopt;
    int row = 0;
    const auto [end, ec] = std::from_chars(line.data(), line.data() + tab, row);
    if (ec != std::errc() || end != line.data() + tab)
        return std::nullopt;
    return row;
}

} // namespace

std::string resultsComment(const std::string &templateSha256, const std::string &populationSha256,
                           const std::string &corrections)
{
    return "# gaitsym batch template_sha256=" + templateSha256 +
           " population_sha256=" + populationSha256 + " corrections=" + corrections;
}

std::string resultLine(int row, const EvaluationResult &r)
{
    return std::to_string(row) + "\t" + number(r.fitness) + "\t" + oneLine(r.endReason) + "\t" +
           number(r.simulationTime) + "\t" + std::to_string(r.steps) + "\t" +
           number(r.mechanicalEnergy) + "\t" + number(r.metabolicEnergy) + "\t" +
           oneLine(r.message) + "\n";
}

bool readExistingResults(const std::string &path, const std::string &expectedComment,
                         int rowCount, ExistingResults &existing, std::string &error)
{
    existing = {};
    QFile file(QString::fromStdString(path));
    if (!file.exists())
        return true;
    if (!file.open(QIODevice::ReadOnly)) {
        error = path + ": cannot be read to continue the batch (" +
                file.errorString().toStdString() + ")";
        return false;
    }
    existing.exists = true;
    const QByteArray bytes = file.readAll();
    const std::string_view text(bytes.constData(), size_t(bytes.size()));
    if (text.empty())
        return true; // made but never written to: start it again
    size_t pos = 0;
    int lineNumber = 0;
    while (pos < text.size()) {
        const size_t end = text.find('\n', pos);
        if (end == std::string_view::npos)
            break; // a line cut short: not a finished row
        const std::string_view line = text.substr(pos, end - pos);
        ++lineNumber;
        const std::string where = path + ":" + std::to_string(lineNumber) + ": ";
        if (lineNumber == 1) {
            if (line != expectedComment) {
                error = where +
                        "this results file was not made from the same template, population and "
                        "corrections (its first line is \"" +
                        std::string(line.substr(0, 300)) + "\", this run's is \"" +
                        expectedComment +
                        "\"); give another --out, or remove the file to start again";
                return false;
            }
        } else if (lineNumber == 2) {
            if (line != kResultsHeader) {
                error = where + "the second line is not the results header \"" +
                        std::string(kResultsHeader) + "\"";
                return false;
            }
        } else {
            const auto row = rowOf(line);
            if (!row || *row < 1 || *row > rowCount) {
                error = where + "this line is not a result of one of the population's " +
                        std::to_string(rowCount) + " rows";
                return false;
            }
            if (!existing.rows.insert(*row).second) {
                error = where + "row " + std::to_string(*row) + " is in the file twice";
                return false;
            }
        }
        pos = end + 1;
    }
    if (lineNumber < 2) {
        // Only a comment (or part of one) was written before the run stopped.
        existing.completeBytes = 0;
        existing.rows.clear();
        return true;
    }
    existing.completeBytes = (long long)pos;
    return true;
}

bool sortResultsFile(const std::string &path, std::string &error)
{
    QFile in(QString::fromStdString(path));
    if (!in.open(QIODevice::ReadOnly)) {
        error = path + ": " + in.errorString().toStdString();
        return false;
    }
    const QList<QByteArray> lines = in.readAll().split('\n');
    in.close();
    std::multimap<int, QByteArray> rows;
    QByteArray head;
    int index = 0;
    for (const QByteArray &line : lines) {
        if (index++ < 2) {
            head += line + '\n';
            continue;
        }
        if (line.isEmpty())
            continue;
        const auto row = rowOf(std::string_view(line.constData(), size_t(line.size())));
        rows.emplace(row.value_or(0), line);
    }
    QSaveFile out(QString::fromStdString(path));
    if (!out.open(QIODevice::WriteOnly)) {
        error = path + ": " + out.errorString().toStdString();
        return false;
    }
    out.write(head);
    for (const auto &[row, line] : rows)
        out.write(line + '\n');
    if (!out.commit()) {
        error = path + ": " + out.errorString().toStdString();
        return false;
    }
    return true;
}

std::string fileSha256Hex(const std::string &path)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!hash.addData(&file))
        return {};
    return hash.result().toHex().toStdString();
}

} // namespace gaitsym
