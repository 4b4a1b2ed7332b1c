// SPDX-License-Identifier: GPL-3.0-or-later
// WorkerPool: the batch's worker processes on one machine. Each worker is this process forked
// once, after the template was read, talking to the coordinator over a socket pair: the
// coordinator sends a row's index, the worker answers with its encoded result. ODE cannot
// simulate in two threads of one process here (Debian's ODE has no multi-threaded collision
// support, and its random seed is global), so parallel work is separate processes.
#include "BatchWork.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace gaitsym {

namespace {

constexpr std::uint32_t kQuit = 0xffffffffu;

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

// The worker's side: evaluate what arrives until told to stop or the coordinator is gone.
[[noreturn]] void workerMain(const BatchWork &work, int fd)
{
    // The coordinator decides when a batch stops; a worker dies with it.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    ::signal(SIGINT, SIG_IGN);
    ::signal(SIGTERM, SIG_IGN);
    if (::getppid() == 1)
        ::_exit(0);
    for (;;) {
        std::uint32_t index = 0;
        if (!readAll(fd, &index, sizeof index) || index == kQuit ||
            index >= work.genes.size())
            ::_exit(0);
        ResultMessage m;
        m.index = std::int32_t(index);
        m.result = work.evaluator->evaluate(work.genes[index]);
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

bool startWorker(const BatchWork &work, Worker &worker, const std::vector<Worker> &others,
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
        workerMain(work, fds[1]);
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

BatchOutcome runWorkerPool(const BatchWork &work, int jobs, std::string &error)
{
    std::deque<int> queue;
    for (int i = 0; i < int(work.genes.size()); ++i)
        queue.push_back(i);
    if (queue.empty())
        return BatchOutcome::Finished;
    jobs = std::max(1, std::min(jobs, int(queue.size())));

    // A worker that has gone writes nothing more; the coordinator must not die of SIGPIPE.
    ::signal(SIGPIPE, SIG_IGN);
    std::vector<Worker> workers(static_cast<size_t>(jobs));
    auto stopAll = [&] {
        for (Worker &w : workers) {
            if (w.pid > 0) {
                ::kill(w.pid, SIGKILL);
                ::waitpid(w.pid, nullptr, 0);
            }
            if (w.fd >= 0)
                ::close(w.fd);
            w = {};
        }
    };
    auto giveWork = [&](Worker &w) {
        if (queue.empty()) {
            const std::uint32_t quit = kQuit;
            writeAll(w.fd, &quit, sizeof quit);
            ::close(w.fd);
            ::waitpid(w.pid, nullptr, 0);
            w = {};
            return;
        }
        const int index = queue.front();
        queue.pop_front();
        const std::uint32_t message = std::uint32_t(index);
        w.row = index;
        // A failed write shows as the worker's end when its answer is read.
        writeAll(w.fd, &message, sizeof message);
    };
    for (Worker &w : workers) {
        if (!startWorker(work, w, workers, error)) {
            stopAll();
            return BatchOutcome::Failed;
        }
        giveWork(w);
    }

    auto lastTick = std::chrono::steady_clock::now();
    for (;;) {
        if (work.stop && *work.stop) {
            stopAll();
            return BatchOutcome::Stopped;
        }
        std::vector<pollfd> fds;
        std::vector<Worker *> polled;
        for (Worker &w : workers)
            if (w.fd >= 0) {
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
                if (!queue.empty()) {
                    if (!startWorker(work, w, workers, error)) {
                        stopAll();
                        return BatchOutcome::Failed;
                    }
                    giveWork(w);
                }
                continue;
            }
            w.row = -1;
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

} // namespace gaitsym
