// SPDX-License-Identifier: GPL-3.0-or-later
// MpiBatch: a batch spread over MPI ranks (mpirun -np K gaitsym batch ...). Rank 0 reads the
// population, hands rows out one at a time to whichever rank asks (dynamic load balancing: a
// slow row holds up only its own rank), evaluates rows itself between serving the others, and
// alone writes the results. The other ranks read only the template and evaluate what they are
// sent. MPI itself lives in the run-time module libgaitsym-mpi.so (MpiApi.h).
#pragma once

#include "BatchWork.h"
#include "MpiApi.h"

#include <optional>
#include <string>
#include <vector>

namespace gaitsym {

// True when this process was started by an MPI launcher (mpirun, mpiexec, srun).
bool launchedByMpi();

struct MpiSession {
    const GaitsymMpiApi *api = nullptr;
    int rank = 0;
    int size = 1;
};

// Loads the MPI module and initialises MPI. Nothing (with `error`) when the module cannot be
// loaded or MPI does not start.
std::optional<MpiSession> startMpi(std::string &error);

// The ranks that asked for work after a round of an optimisation ran out of it: they wait for
// the next round (a generation) instead of being told to finish.
struct MpiRounds {
    std::vector<int> waiting;
};

// Rank 0: evaluates `work` over every rank, then tells the others to finish; with `rounds`, it
// keeps them for the next call instead (finishMpiRounds ends them).
BatchOutcome runMpiCoordinator(const MpiSession &session, const BatchWork &work, std::string &error,
                               MpiRounds *rounds = nullptr);
// Rank 0, after the last round (or before the first): tells every other rank to finish.
void finishMpiRounds(const MpiSession &session, MpiRounds &rounds);
// Rank 0, when it stops before any work (a refused resume, say): tells the others to finish.
void releaseMpiWorkers(const MpiSession &session);
// Ranks other than 0: evaluate rows until told to finish. Returns the process's exit status.
int runMpiWorker(const MpiSession &session, const Evaluator &evaluator);

} // namespace gaitsym
