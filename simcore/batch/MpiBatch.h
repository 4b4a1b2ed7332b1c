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

// Rank 0: evaluates `work` over every rank, then tells the others to finish.
BatchOutcome runMpiCoordinator(const MpiSession &session, const BatchWork &work,
                               std::string &error);
// Rank 0, when it stops before any work (a refused resume, say): tells the others to finish.
void releaseMpiWorkers(const MpiSession &session);
// Ranks other than 0: evaluate rows until told to finish. Returns the process's exit status.
int runMpiWorker(const MpiSession &session, const Evaluator &evaluator);

} // namespace gaitsym
