// SPDX-License-Identifier: GPL-3.0-or-later
// OptimiseCommand: `gaitsym optimise`, a pagmo2 algorithm searching a genome template's genes
// within the start genome's bounds, its genomes scored over worker processes, its output folder
// growing a generation at a time and continued with --resume (docs/optimise.md).
#pragma once

#include <string>
#include <vector>

namespace gaitsym {

std::string optimiseHelpText();
// Runs `gaitsym optimise` with the arguments after the word optimise; returns the exit status.
int runOptimiseCommand(const std::vector<std::string> &arguments);

} // namespace gaitsym
