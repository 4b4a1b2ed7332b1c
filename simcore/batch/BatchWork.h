// SPDX-License-Identifier: GPL-3.0-or-later
// BatchWork: what a batch hands to whichever engine evaluates it (worker processes on this
// machine, or MPI ranks): the rows still to do, and where their results go. The engines differ
// only in how genomes reach an Evaluator and results come back.
#pragma once

#include "ResultMessage.h"

#include <csignal>
#include <functional>
#include <string>
#include <vector>

namespace gaitsym {

struct BatchWork {
    const Evaluator *evaluator = nullptr;
    std::vector<std::vector<double>> genes; // one per row to do; ResultMessage::index is its place
    // Called in the coordinating process for each finished row, in the order they finish.
    std::function<void(const ResultMessage &)> onResult;
    // Called at least twice a second while the batch runs (progress lines).
    std::function<void()> tick;
    // Set (by a signal handler) to stop: no new row is started, rows in progress are dropped.
    const volatile std::sig_atomic_t *stop = nullptr;
};

enum class BatchOutcome { Finished, Stopped, Failed };

// Evaluates the rows in `jobs` worker processes, forked once and each given a new row as soon as
// it sends the result of its last (so a slow row holds up only its own worker). A worker that
// dies (a crash in a row) fails that row with end reason worker_failed and is replaced.
BatchOutcome runWorkerPool(const BatchWork &work, int jobs, std::string &error);

} // namespace gaitsym
