// SPDX-License-Identifier: GPL-3.0-or-later
// ResultsFile: a batch's results TSV. The first line is a comment with the SHA-256 of the
// template and of the population (and the corrections in force), so that a run continued with
// the same --out can tell that the rows already there came from the same inputs; then the
// header; then one line per row, in the order the rows finished, each written whole and flushed.
// When every row is there the file is rewritten in row order.
#pragma once

#include "Evaluator.h"

#include <set>
#include <string>

namespace gaitsym {

inline constexpr const char *kResultsHeader =
    "row\tfitness\tend_reason\tsim_time\tsteps\tmechanical_energy\tmetabolic_energy\tmessage";

// "# gaitsym batch template_sha256=... population_sha256=... corrections=..."
std::string resultsComment(const std::string &templateSha256, const std::string &populationSha256,
                           const std::string &corrections);

// One row's line, with its newline: numbers with %.17g (nan for a failed row), tabs and line
// breaks in the texts replaced by spaces.
std::string resultLine(int row, const EvaluationResult &result);

// What an existing results file holds. `completeBytes` is the length of its complete lines: a
// line cut short (the run was killed while writing it) is dropped before more are appended.
struct ExistingResults {
    bool exists = false;
    std::set<int> rows;
    long long completeBytes = 0;
};

// Reads the results already in `path` for a continued run. Refuses (false, with `error` naming
// the file and what differs) when the comment is not `expectedComment`, the header is not the
// results header, or a line is not a row of this population (`rowCount` rows).
bool readExistingResults(const std::string &path, const std::string &expectedComment,
                         int rowCount, ExistingResults &existing, std::string &error);

// Rewrites the file with its rows in row order (a temporary file renamed into place).
bool sortResultsFile(const std::string &path, std::string &error);

// The SHA-256 of a file's bytes in hexadecimal (empty when it cannot be read).
std::string fileSha256Hex(const std::string &path);

} // namespace gaitsym
