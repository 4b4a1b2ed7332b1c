// SPDX-License-Identifier: GPL-3.0-or-later
// MpiBatch: the coordinator (rank 0) and the workers (every other rank) of a batch under MPI.
#include "MpiBatch.h"

#include "io/RuntimeModule.h"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <map>
#include <thread>

namespace gaitsym {

namespace {

enum Tag : int { kReady = 1, kTask = 2, kFinish = 3, kResult = 4 };

// Thrown from between two steps of rank 0's own row when the batch is stopped; not a
// std::exception, so the evaluator does not take it for a failure of the row.
struct StopRequested {};

std::vector<char> encodeTask(int index, const std::vector<double> &genes)
{
    std::vector<char> out;
    const std::int32_t i = index;
    appendBytes(out, &i, sizeof i);
    appendBytes(out, genes.data(), genes.size() * sizeof(double));
    return out;
}

} // namespace

bool launchedByMpi()
{
    for (const char *variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (std::getenv(variable))
            return true;
    return false;
}

std::optional<MpiSession> startMpi(std::string &error)
{
    void *symbol = loadModuleSymbol(kMpiModuleFile, kMpiApiSymbol, error);
    if (!symbol)
        return std::nullopt;
    const auto entry = reinterpret_cast<const GaitsymMpiApi *(*)()>(symbol);
    MpiSession session;
    session.api = entry();
    if (!session.api || session.api->version != kGaitsymMpiApiVersion) {
        error = std::string("the module ") + runtimeModulePath(kMpiModuleFile) +
                " is of another version of gaitsym";
        return std::nullopt;
    }
    char message[256] = {};
    if (session.api->initialise(&session.rank, &session.size, message, sizeof message) != 0) {
        error = message;
        return std::nullopt;
    }
    return session;
}

BatchOutcome runMpiCoordinator(const MpiSession &session, const BatchWork &work, std::string &error,
                               MpiRounds *rounds)
{
    const GaitsymMpiApi &mpi = *session.api;
    std::deque<int> queue;
    for (int i = 0; i < int(work.genes.size()); ++i)
        queue.push_back(i);
    std::map<int, int> busy; // rank -> the index it evaluates
    int finished = 0;        // ranks told to finish
    bool failed = false;
    auto stopping = [&] { return work.stop && *work.stop; };
    auto lastTick = std::chrono::steady_clock::now();
    auto tick = [&] {
        const auto now = std::chrono::steady_clock::now();
        if (work.tick && now - lastTick > std::chrono::milliseconds(400)) {
            lastTick = now;
            work.tick();
        }
    };
    // Answers one message from a rank: a result is recorded, and the rank gets the next row or
    // is told to finish. Returns false when nothing was waiting.
    auto serveOne = [&](bool wait) {
        int source = 0, tag = 0, bytes = 0;
        const int found = mpi.probe(wait ? 1 : 0, &source, &tag, &bytes);
        if (found < 0) {
            failed = true;
            error = "MPI_Probe failed";
            return false;
        }
        if (found == 0)
            return false;
        std::vector<char> data(size_t(std::max(bytes, 0)));
        if (mpi.receive(source, tag, data.data(), bytes) != 0) {
            failed = true;
            error = "MPI_Recv failed";
            return false;
        }
        if (tag == kResult) {
            auto message = decodeResult(data.data(), data.size());
            if (!message) {
                failed = true;
                error = "rank " + std::to_string(source) + " sent a result that cannot be read";
                return false;
            }
            busy.erase(source);
            work.onResult(*message);
        }
        if (!queue.empty() && !stopping()) {
            const int index = queue.front();
            queue.pop_front();
            const std::vector<char> task = encodeTask(index, work.genes[size_t(index)]);
            mpi.send(source, kTask, task.data(), int(task.size()));
            busy[source] = index;
        } else if (rounds) {
            rounds->waiting.push_back(source);
        } else {
            mpi.send(source, kFinish, nullptr, 0);
            ++finished;
        }
        return true;
    };
    // The ranks left waiting by the last round get this round's first rows.
    if (rounds) {
        std::vector<int> stillWaiting;
        for (int rank : rounds->waiting) {
            if (queue.empty()) {
                stillWaiting.push_back(rank);
                continue;
            }
            const int index = queue.front();
            queue.pop_front();
            const std::vector<char> task = encodeTask(index, work.genes[size_t(index)]);
            mpi.send(rank, kTask, task.data(), int(task.size()));
            busy[rank] = index;
        }
        rounds->waiting = std::move(stillWaiting);
    }
    auto serveAll = [&] {
        while (!failed && serveOne(false)) {
        }
        tick();
        if (stopping())
            throw StopRequested{};
    };

    try {
        // Rank 0 works too, serving the other ranks every 256 steps of its own row.
        while (!queue.empty() && !failed) {
            serveAll();
            if (queue.empty())
                break;
            const int index = queue.front();
            queue.pop_front();
            ResultMessage m;
            m.index = index;
            m.result = work.evaluator->evaluate(work.genes[size_t(index)], serveAll);
            work.onResult(m);
        }
        // Then waits for the rows still out, and tells every rank to finish (or, between
        // rounds, to wait).
        while (!failed && (rounds ? !busy.empty() : finished < session.size - 1)) {
            if (!serveOne(false)) {
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
                serveAll();
            }
        }
    } catch (const StopRequested &) {
        return BatchOutcome::Stopped;
    }
    return failed ? BatchOutcome::Failed : BatchOutcome::Finished;
}

void releaseMpiWorkers(const MpiSession &session)
{
    for (int rank = 1; rank < session.size; ++rank)
        session.api->send(rank, kFinish, nullptr, 0);
    // Their first message (ready) is received so that no send is left unmatched at the end.
    for (int rank = 1; rank < session.size; ++rank) {
        int source = 0, tag = 0, bytes = 0;
        if (session.api->probe(1, &source, &tag, &bytes) != 1)
            break;
        std::vector<char> data(size_t(std::max(bytes, 0)));
        session.api->receive(source, tag, data.data(), bytes);
    }
}

void finishMpiRounds(const MpiSession &session, MpiRounds &rounds)
{
    for (int rank : rounds.waiting)
        session.api->send(rank, kFinish, nullptr, 0);
    // The others have not been heard from (none is busy between rounds): their first message,
    // ready, is received and answered.
    for (size_t rank = rounds.waiting.size() + 1; rank < size_t(session.size); ++rank) {
        int source = 0, tag = 0, bytes = 0;
        if (session.api->probe(1, &source, &tag, &bytes) != 1)
            break;
        std::vector<char> data(size_t(std::max(bytes, 0)));
        session.api->receive(source, tag, data.data(), bytes);
        session.api->send(source, kFinish, nullptr, 0);
    }
    rounds.waiting.clear();
}

int runMpiWorker(const MpiSession &session, const Evaluator &evaluator)
{
    const GaitsymMpiApi &mpi = *session.api;
    mpi.send(0, kReady, nullptr, 0);
    for (;;) {
        int source = 0, tag = 0, bytes = 0;
        if (mpi.probe(1, &source, &tag, &bytes) != 1)
            return 1;
        std::vector<char> data(size_t(std::max(bytes, 0)));
        if (mpi.receive(source, tag, data.data(), bytes) != 0)
            return 1;
        if (tag == kFinish)
            return 0;
        if (tag != kTask || data.size() < sizeof(std::int32_t))
            return 1;
        ResultMessage m;
        std::memcpy(&m.index, data.data(), sizeof m.index);
        std::vector<double> genes((data.size() - sizeof m.index) / sizeof(double));
        std::memcpy(genes.data(), data.data() + sizeof m.index, genes.size() * sizeof(double));
        m.result = evaluator.evaluate(genes);
        const std::vector<char> bytesOut = encodeResult(m);
        if (mpi.send(0, kResult, bytesOut.data(), int(bytesOut.size())) != 0)
            return 1;
    }
}

} // namespace gaitsym
