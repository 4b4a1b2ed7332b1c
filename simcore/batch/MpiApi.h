// SPDX-License-Identifier: GPL-3.0-or-later
// MpiApi: the few MPI calls a batch needs, as a table of plain functions that the run-time module
// libgaitsym-mpi.so (simcore/batch/MpiModule.cpp, linked with OpenMPI) fills in. `gaitsym` loads
// the module only when it was started by mpirun or srun, so a plain run never loads MPI.
#pragma once

#include <cstddef>

extern "C" {

struct GaitsymMpiApi {
    int version; // kGaitsymMpiApiVersion
    // MPI_Init_thread with MPI_THREAD_FUNNELED; rank and size of MPI_COMM_WORLD. 0 on success,
    // else a message in `error`.
    int (*initialise)(int *rank, int *size, char *error, std::size_t errorSize);
    void (*finalise)();
    // Blocking standard send of bytes with a tag. 0 on success.
    int (*send)(int destination, int tag, const void *data, int bytes);
    // Probe for a message from any rank with any tag; `wait` non-zero blocks until one comes.
    // Returns 1 when there is one (its source, tag and length filled in), 0 when not, -1 on error.
    int (*probe)(int wait, int *source, int *tag, int *bytes);
    // Receives the probed message. 0 on success.
    int (*receive)(int source, int tag, void *data, int bytes);
    // MPI_Abort on every rank; does not return.
    void (*abort)(int code);
};

inline constexpr int kGaitsymMpiApiVersion = 1;

// The module's one exported symbol.
const GaitsymMpiApi *gaitsym_mpi_api();
}

namespace gaitsym {
inline constexpr const char *kMpiModuleFile = "libgaitsym-mpi.so";
inline constexpr const char *kMpiApiSymbol = "gaitsym_mpi_api";
} // namespace gaitsym
