// SPDX-License-Identifier: GPL-3.0-or-later
// OptimiseFolder: an optimisation's output folder (docs/optimise.md): its file names, the
// checkpoint's text lines around pagmo2's bytes, the convergence log's head and the rows a
// resume keeps, and writing a file whole (a temporary file renamed into place).
#pragma once

#include "batch/OptimiserApi.h"

#include <string>
#include <utility>
#include <vector>

namespace gaitsym {

inline constexpr const char *kConvergenceFile = "convergence.tsv";
inline constexpr const char *kCheckpointFile = "checkpoint.bin";
inline constexpr const char *kConvergenceHeader =
    "generation\tevaluations\tbest\tmean\tworst\telapsed_s";
inline constexpr const char *kCheckpointMagic = "gaitsym optimise checkpoint 1";

// What the checkpoint holds besides pagmo2's state: the run's inputs, to refuse a resume with
// others, and where it had got to.
struct RunState {
    std::string templatePath, templateSha, genomePath, genomeSha, algorithm, options, corrections;
    unsigned seed = 1;
    int populationSize = 0;
    int generation = -1; // the last finished generation
    long long evaluations = 0, failed = 0, misses = 0;
    double elapsed = 0;
    double bestScore = kFailedScore;
    std::vector<double> bestGenome;
    std::string pagmoState;
};

std::string absolutePath(const std::string &path);
std::string inDir(const std::string &dir, const std::string &name);
// %a: a double written so that it is read back exactly.
std::string hexDouble(double v);
// %.17g: a double written so that it is read back exactly, in decimal.
std::string g17(double v);
// The --algorithm-option pairs as the log and the checkpoint name them ("none" for none).
std::string optionsText(const std::vector<std::pair<std::string, std::string>> &options);

// Writes a file whole: a temporary file renamed into place (QSaveFile).
bool writeAtomically(const std::string &path, const std::string &bytes, std::string &error);

// The checkpoint: its text lines, then pagmo2's bytes.
std::string checkpointBytes(const RunState &state);
bool readCheckpoint(const std::string &path, RunState &state, std::string &error);

// The convergence log's comment lines and header.
std::string convergenceHead(const RunState &state);
// The log at `path` as a resume rewrites it: the head, and the rows up to the checkpoint's
// generation (a row written after the last checkpoint is dropped).
std::string convergenceUpTo(const std::string &path, const RunState &state);

} // namespace gaitsym
