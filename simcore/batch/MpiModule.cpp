// SPDX-License-Identifier: GPL-3.0-or-later
// MpiModule: libgaitsym-mpi.so, the MPI calls of a batch run under mpirun (MpiApi.h).
#include "MpiApi.h"

// The C interface only (OpenMPI's mpi.h adds its C++ bindings in C++ otherwise).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <cstdio>
#include <cstdlib>

namespace {

int initialise(int *rank, int *size, char *error, std::size_t errorSize)
{
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        std::snprintf(error, errorSize, "MPI_Init_thread failed");
        return 1;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
    return 0;
}

void finalise()
{
    MPI_Finalize();
}

int send(int destination, int tag, const void *data, int bytes)
{
    return MPI_Send(data, bytes, MPI_BYTE, destination, tag, MPI_COMM_WORLD) == MPI_SUCCESS ? 0
                                                                                           : 1;
}

int probe(int wait, int *source, int *tag, int *bytes)
{
    MPI_Status status;
    int flag = 1;
    const int rc = wait ? MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status)
                        : MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (rc != MPI_SUCCESS)
        return -1;
    if (!flag)
        return 0;
    *source = status.MPI_SOURCE;
    *tag = status.MPI_TAG;
    MPI_Get_count(&status, MPI_BYTE, bytes);
    return 1;
}

int receive(int source, int tag, void *data, int bytes)
{
    return MPI_Recv(data, bytes, MPI_BYTE, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE) ==
                   MPI_SUCCESS
               ? 0
               : 1;
}

void abortAll(int code)
{
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
}

const GaitsymMpiApi kApi = {kGaitsymMpiApiVersion, initialise, finalise, send, probe, receive,
                            abortAll};

} // namespace

extern "C" __attribute__((visibility("default"))) const GaitsymMpiApi *gaitsym_mpi_api()
{
    return &kApi;
}
