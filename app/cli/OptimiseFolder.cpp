// SPDX-License-Identifier: GPL-3.0-or-later
// OptimiseFolder: the files of an optimisation's output folder that are read back (the
// checkpoint and the convergence log), and the writing of any of its files whole.
#include "OptimiseFolder.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStringList>

#include <cstdio>
#include <cstdlib>
#include <map>

namespace gaitsym {

std::string absolutePath(const std::string &path)
{
    return QFileInfo(QString::fromStdString(path)).absoluteFilePath().toStdString();
}

std::string inDir(const std::string &dir, const std::string &name)
{
    return QDir(QString::fromStdString(dir)).filePath(QString::fromStdString(name)).toStdString();
}

// %a: a double written so that it is read back exactly.
std::string hexDouble(double v)
{
    char text[40];
    std::snprintf(text, sizeof text, "%a", v);
    return text;
}

std::string g17(double v)
{
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

std::string optionsText(const std::vector<std::pair<std::string, std::string>> &options)
{
    std::string text;
    for (const auto &[key, value] : options)
        text += (text.empty() ? "" : " ") + key + "=" + value;
    return text.empty() ? "none" : text;
}

// Writes a file whole: a temporary file renamed into place.
bool writeAtomically(const std::string &path, const std::string &bytes, std::string &error)
{
    QSaveFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(bytes.data(), qint64(bytes.size())) != qint64(bytes.size()) || !file.commit()) {
        error = "cannot write " + path + ": " + file.errorString().toStdString();
        return false;
    }
    return true;
}

std::string checkpointBytes(const RunState &s)
{
    std::string genome;
    for (double g : s.bestGenome)
        genome += (genome.empty() ? "" : " ") + hexDouble(g);
    std::string text = std::string(kCheckpointMagic) + "\n";
    auto line = [&](const char *key, const std::string &value) {
        text += std::string(key) + "\t" + value + "\n";
    };
    line("template", s.templatePath);
    line("template_sha256", s.templateSha);
    line("genome", s.genomePath);
    line("genome_sha256", s.genomeSha);
    line("algorithm", s.algorithm);
    line("algorithm_options", s.options);
    line("corrections", s.corrections);
    line("seed", std::to_string(s.seed));
    line("population_size", std::to_string(s.populationSize));
    line("generation", std::to_string(s.generation));
    line("evaluations", std::to_string(s.evaluations));
    line("failed", std::to_string(s.failed));
    line("in_process", std::to_string(s.misses));
    line("elapsed_s", hexDouble(s.elapsed));
    line("best_score", hexDouble(s.bestScore));
    line("best_genome", genome);
    line("pagmo_bytes", std::to_string(s.pagmoState.size()));
    return text + s.pagmoState;
}

bool readCheckpoint(const std::string &path, RunState &s, std::string &error)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly)) {
        error = "cannot read " + path +
                " (a run's folder holds its checkpoint there): " + file.errorString().toStdString();
        return false;
    }
    const QByteArray bytes = file.readAll();
    std::map<std::string, std::string> values;
    qsizetype at = 0;
    bool first = true;
    while (at < bytes.size()) {
        const qsizetype end = bytes.indexOf('\n', at);
        if (end < 0)
            break;
        const std::string line = bytes.mid(at, end - at).toStdString();
        at = end + 1;
        if (first) {
            if (line != kCheckpointMagic) {
                error = path +
                        " is not a checkpoint of gaitsym optimise (expected its first "
                        "line to be \"" +
                        kCheckpointMagic + "\")";
                return false;
            }
            first = false;
            continue;
        }
        const size_t tab = line.find('\t');
        if (tab == std::string::npos)
            break;
        values[line.substr(0, tab)] = line.substr(tab + 1);
        if (line.substr(0, tab) == "pagmo_bytes")
            break;
    }
    for (const char *key : {"template", "template_sha256", "genome", "genome_sha256", "algorithm",
                            "algorithm_options", "corrections", "seed", "population_size",
                            "generation", "evaluations", "failed", "in_process", "elapsed_s",
                            "best_score", "best_genome", "pagmo_bytes"})
        if (!values.count(key)) {
            error = path + " is incomplete: expected a line " + key;
            return false;
        }
    s.templatePath = values["template"];
    s.templateSha = values["template_sha256"];
    s.genomePath = values["genome"];
    s.genomeSha = values["genome_sha256"];
    s.algorithm = values["algorithm"];
    s.options = values["algorithm_options"];
    s.corrections = values["corrections"];
    s.seed = unsigned(std::strtoul(values["seed"].c_str(), nullptr, 10));
    s.populationSize = std::atoi(values["population_size"].c_str());
    s.generation = std::atoi(values["generation"].c_str());
    s.evaluations = std::atoll(values["evaluations"].c_str());
    s.failed = std::atoll(values["failed"].c_str());
    s.misses = std::atoll(values["in_process"].c_str());
    s.elapsed = std::strtod(values["elapsed_s"].c_str(), nullptr);
    s.bestScore = std::strtod(values["best_score"].c_str(), nullptr);
    s.bestGenome.clear();
    const QStringList genes =
        QString::fromStdString(values["best_genome"]).split(' ', Qt::SkipEmptyParts);
    for (const QString &g : genes)
        s.bestGenome.push_back(std::strtod(g.toLatin1().constData(), nullptr));
    const long long size = std::atoll(values["pagmo_bytes"].c_str());
    if (size < 0 || at + size != bytes.size()) {
        error = path + " is cut short or damaged (its optimiser state is not " +
                std::to_string(size) + " bytes)";
        return false;
    }
    s.pagmoState = bytes.mid(at).toStdString();
    return true;
}

// The convergence log's comment lines and header.
std::string convergenceHead(const RunState &s)
{
    return "# gaitsym optimise\n# template: " + s.templatePath + "\n# genome: " + s.genomePath +
           "\n# algorithm: " + s.algorithm + "\n# algorithm options: " + s.options +
           "\n# seed: " + std::to_string(s.seed) +
           "\n# population size: " + std::to_string(s.populationSize) +
           "\n# corrections: " + s.corrections +
           "\n# score: maximised (pagmo minimises its negative)"
           "\n# failed evaluations score " +
           g17(kFailedScore) + " (the worst finite double)\n" + kConvergenceHeader + "\n";
}

std::string convergenceUpTo(const std::string &path, const RunState &s)
{
    std::string kept = convergenceHead(s);
    QFile log(QString::fromStdString(path));
    if (!log.open(QIODevice::ReadOnly))
        return kept;
    for (const QByteArray &line : log.readAll().split('\n')) {
        if (line.isEmpty() || line.startsWith('#') || line.startsWith("generation"))
            continue;
        bool ok = false;
        const int generation = line.left(line.indexOf('\t')).toInt(&ok);
        if (ok && generation <= s.generation && line.count('\t') == 5)
            kept += line.toStdString() + "\n";
    }
    return kept;
}

} // namespace gaitsym
