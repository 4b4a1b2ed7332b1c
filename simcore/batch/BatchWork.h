// SPDX-License-Identifier: GPL-3.0-or-later
// BatchWork: what a batch hands to whichever engine evaluates it (worker processes on this
// machine, or MPI ranks): the rows still to do, and where their results go. The engines differ
// only in how genomes reach an Evaluator and results come back.
#pragma once

#include "ResultMessage.h"

#include <csignal>
#include <functional>
#include <memory>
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

// Worker processes that evaluate with `evaluator` (forked from this process when first needed,
// at most `jobs`), kept from one run to the next: an optimisation's generations use the same
// workers. Each is given a new row, with its genes, as soon as it sends the result of its last
// (so a slow row holds up only its own worker). A worker that dies (a crash in a row) fails that
// row with end reason worker_failed and is replaced. A stopped run ends the workers; the next
// run starts new ones.
class WorkerProcesses {
public:
    WorkerProcesses(const Evaluator &evaluator, int jobs);
    ~WorkerProcesses();
    WorkerProcesses(const WorkerProcesses &) = delete;
    WorkerProcesses &operator=(const WorkerProcesses &) = delete;

    // Evaluates work.genes (work.evaluator is not used: the workers were forked with theirs).
    BatchOutcome run(const BatchWork &work, std::string &error);

private:
    void stopAll();
    struct Workers;
    const Evaluator &m_evaluator;
    int m_jobs;
    std::unique_ptr<Workers> m_workers;
};

// Evaluates the rows of one batch in `jobs` worker processes (a WorkerProcesses of its own).
BatchOutcome runWorkerPool(const BatchWork &work, int jobs, std::string &error);

} // namespace gaitsym
