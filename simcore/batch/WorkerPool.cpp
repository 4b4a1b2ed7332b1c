// SPDX-License-Identifier: GPL-3.0-or-later
// WorkerPool: the batch's worker processes on one machine. Each worker is this process forked
// once, after the template was read, talking to the coordinator over a socket pair: the
// coordinator sends a row's index and genes, the worker answers with its encoded result. ODE cannot
// simulate in two threads of one process here (Debian's ODE has no multi-threaded collision
// support, and its random seed is global), so parallel work is separate processes.
#include "BatchWork.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <memory>

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace gaitsym {

namespace {

constexpr std::uint32_t kQuit = 0xffffffffu;
constexpr std::uint32_t kMaxGenes = 1u << 26;

bool writeAll(int fd, const void *data, size_t size)
{
    const char *p = static_cast<const char *>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, p, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        p += n;
        size -= size_t(n);
    }
    return true;
}

bool readAll(int fd, void *data, size_t size)
{
    char *p = static_cast<char *>(data);
    while (size > 0) {
        const ssize_t n = ::read(fd, p, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        p += n;
        size -= size_t(n);
    }
    return true;
}

// The worker's side: evaluate what arrives (a row's index and its genes) until told to stop or
// the coordinator is gone.
[[noreturn]] void workerMain(const Evaluator &evaluator, int fd)
{
    // The coordinator decides when a batch stops; a worker dies with it.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    ::signal(SIGINT, SIG_IGN);
    ::signal(SIGTERM, SIG_IGN);
    if (::getppid() == 1)
        ::_exit(0);
    std::vector<double> genes;
    for (;;) {
        std::uint32_t header[2] = {0, 0}; // index, gene count
        if (!readAll(fd, &header[0], sizeof header[0]) || header[0] == kQuit ||
            !readAll(fd, &header[1], sizeof header[1]) || header[1] > kMaxGenes)
            ::_exit(0);
        genes.resize(header[1]);
        if (!readAll(fd, genes.data(), genes.size() * sizeof(double)))
            ::_exit(0);
        ResultMessage m;
        m.index = std::int32_t(header[0]);
        m.result = evaluator.evaluate(genes);
        const std::vector<char> bytes = encodeResult(m);
        const std::uint32_t size = std::uint32_t(bytes.size());
        if (!writeAll(fd, &size, sizeof size) || !writeAll(fd, bytes.data(), bytes.size()))
            ::_exit(0);
    }
}

struct Worker {
    pid_t pid = -1;
    int fd = -1;
    int row = -1; // the index it is evaluating, or -1
};

bool startWorker(const Evaluator &evaluator, Worker &worker, const std::vector<Worker> &others,
                 std::string &error)
{
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
        error = std::string("cannot make a socket pair for a worker: ") + std::strerror(errno);
        return false;
    }
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) {
        error = std::string("cannot start a worker process: ") + std::strerror(errno);
        ::close(fds[0]);
        ::close(fds[1]);
        return false;
    }
    if (pid == 0) {
        ::close(fds[0]);
        for (const Worker &w : others)
            if (w.fd >= 0)
                ::close(w.fd);
        workerMain(evaluator, fds[1]);
    }
    ::close(fds[1]);
    worker = {pid, fds[0], -1};
    return true;
}

// How a worker ended, for the message of the row it was evaluating.
std::string endOf(pid_t pid)
{
    int status = 0;
    if (::waitpid(pid, &status, 0) != pid)
        return "the worker process evaluating this row ended";
    if (WIFSIGNALED(status))
        return "the worker process evaluating this row ended with signal " +
               std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
    return "the worker process evaluating this row exited with status " +
           std::to_string(WEXITSTATUS(status));
}

} // namespace

struct WorkerProcesses::Workers {
    std::vector<Worker> list;
};

WorkerProcesses::WorkerProcesses(const Evaluator &evaluator, int jobs)
    : m_evaluator(evaluator), m_jobs(std::max(1, jobs)), m_workers(std::make_unique<Workers>())
{
    // A worker that has gone reads nothing more; the coordinator must not die of SIGPIPE.
    ::signal(SIGPIPE, SIG_IGN);
}

WorkerProcesses::~WorkerProcesses()
{
    for (Worker &w : m_workers->list) {
        if (w.fd >= 0) {
            const std::uint32_t quit = kQuit;
            writeAll(w.fd, &quit, sizeof quit);
            ::close(w.fd);
        }
        if (w.pid > 0)
            ::waitpid(w.pid, nullptr, 0);
    }
}

void WorkerProcesses::stopAll()
{
    for (Worker &w : m_workers->list) {
        if (w.pid > 0) {
            ::kill(w.pid, SIGKILL);
            ::waitpid(w.pid, nullptr, 0);
        }
        if (w.fd >= 0)
            ::close(w.fd);
        w = {};
    }
    m_workers->list.clear();
}

BatchOutcome WorkerProcesses::run(const BatchWork &work, std::string &error)
{
    std::deque<int> queue;
    for (int i = 0; i < int(work.genes.size()); ++i)
        queue.push_back(i);
    if (queue.empty())
        return BatchOutcome::Finished;
    std::vector<Worker> &workers = m_workers->list;
    // The workers are started when first needed, no more than there are rows.
    while (int(workers.size()) < std::min(m_jobs, int(queue.size()))) {
        workers.emplace_back();
        if (!startWorker(m_evaluator, workers.back(), workers, error)) {
            workers.pop_back();
            stopAll();
            return BatchOutcome::Failed;
        }
    }
    // Sends a worker its next row; a worker with none left waits for the next run.
    auto giveWork = [&](Worker &w) {
        w.row = -1;
        if (queue.empty())
            return;
        const int index = queue.front();
        queue.pop_front();
        const std::vector<double> &genes = work.genes[size_t(index)];
        const std::uint32_t header[2] = {std::uint32_t(index), std::uint32_t(genes.size())};
        w.row = index;
        // A failed write shows as the worker's end when its answer is read.
        if (writeAll(w.fd, header, sizeof header))
            writeAll(w.fd, genes.data(), genes.size() * sizeof(double));
    };
    for (Worker &w : workers)
        giveWork(w);

    auto lastTick = std::chrono::steady_clock::now();
    for (;;) {
        if (work.stop && *work.stop) {
            stopAll();
            return BatchOutcome::Stopped;
        }
        std::vector<pollfd> fds;
        std::vector<Worker *> polled;
        for (Worker &w : workers)
            if (w.fd >= 0 && w.row >= 0) {
                fds.push_back({w.fd, POLLIN, 0});
                polled.push_back(&w);
            }
        if (fds.empty())
            return BatchOutcome::Finished;
        const int ready = ::poll(fds.data(), fds.size(), 200);
        if (ready < 0 && errno != EINTR) {
            error = std::string("waiting for the workers failed: ") + std::strerror(errno);
            stopAll();
            return BatchOutcome::Failed;
        }
        for (size_t i = 0; ready > 0 && i < fds.size(); ++i) {
            if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR)))
                continue;
            Worker &w = *polled[i];
            std::uint32_t size = 0;
            std::vector<char> bytes;
            bool ok = readAll(w.fd, &size, sizeof size);
            if (ok) {
                bytes.resize(size);
                ok = readAll(w.fd, bytes.data(), size);
            }
            std::optional<ResultMessage> message;
            if (ok)
                message = decodeResult(bytes.data(), bytes.size());
            if (!message && work.stop && *work.stop)
                break; // a worker gone because the batch is being stopped is not a failed row
            if (!message) {
                // The worker died evaluating its row: that row fails, a new worker takes over.
                ResultMessage failed;
                failed.index = w.row;
                failed.result.fitness = std::numeric_limits<double>::quiet_NaN();
                failed.result.endReason = "worker_failed";
                failed.result.failed = true;
                ::close(w.fd);
                failed.result.message = endOf(w.pid);
                w = {};
                if (failed.index >= 0)
                    work.onResult(failed);
                if (!startWorker(m_evaluator, w, workers, error)) {
                    stopAll();
                    return BatchOutcome::Failed;
                }
                giveWork(w);
                continue;
            }
            work.onResult(*message);
            giveWork(w);
        }
        const auto now = std::chrono::steady_clock::now();
        if (work.tick && now - lastTick > std::chrono::milliseconds(400)) {
            lastTick = now;
            work.tick();
        }
    }
}

BatchOutcome runWorkerPool(const BatchWork &work, int jobs, std::string &error)
{
    WorkerProcesses workers(*work.evaluator, jobs);
    return workers.run(work, error);
}

} // namespace gaitsym
