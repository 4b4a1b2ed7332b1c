// SPDX-License-Identifier: GPL-3.0-or-later
// BatchCommand: `gaitsym batch`, every genome of a population evaluated over worker processes
// (or MPI ranks under mpirun), the results in a TSV that a second run continues (docs/batch.md).
#pragma once

#include <string>
#include <vector>

namespace gaitsym {

std::string batchHelpText();
// Runs `gaitsym batch` with the arguments after the word batch; returns the exit status.
int runBatchCommand(const std::vector<std::string> &arguments);

} // namespace gaitsym
