// SPDX-License-Identifier: GPL-3.0-or-later
// BatchCommand: `gaitsym batch`, every genome of a population evaluated over worker processes
// (or MPI ranks under mpirun), the results in a TSV that a second run continues (docs/batch.md).
#pragma once

#include "CommandLine.h"

#include "config/ModelDescription.h"

#include <string>
#include <vector>

namespace gaitsym {

// What batch and optimise share: the cores this process may run on (a cluster job's
// allocation, taskset), a duration for a progress line (42s, 3m05s, 2h10m), the corrections as
// the results name them, and the parse options of the plain command's options.
int availableCores();
std::string secondsText(double seconds);
std::string correctionsText(const CommandLineOptions &options);
ParseOptions parseOptionsOf(const CommandLineOptions &options);
// Whether an option is one of the plain command's that batch and optimise pass on to it (-c,
// --corrections, the input limits, ...), and whether it takes a value.
bool isForwardedOption(const std::string &option, bool *takesValue);

std::string batchHelpText();
// Runs `gaitsym batch` with the arguments after the word batch; returns the exit status.
int runBatchCommand(const std::vector<std::string> &arguments);

} // namespace gaitsym
