#include "batch_pool.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace rrt_replanner::experiment {
namespace {

// A message on a worker's result pipe: a kind ('R' the unit's output, 'E' its error), the
// length, the text.
constexpr char kOutput = 'R', kError = 'E';

// All `size` bytes through `transfer` (read or write), whatever the pipe takes at a time.
template <typename Byte, typename Transfer>
bool whole(const int fd, Byte* at, size_t size, Transfer transfer) {
  while (size > 0) {
    const ssize_t done = transfer(fd, at, size);
    if (done < 0 && errno == EINTR) continue;
    if (done <= 0) return false;
    at += done;
    size -= static_cast<size_t>(done);
  }
  return true;
}

bool readAll(const int fd, void* data, const size_t size) {
  return whole(fd, static_cast<char*>(data), size, ::read);
}

bool writeAll(const int fd, const void* data, const size_t size) {
  return whole(fd, static_cast<const char*>(data), size, ::write);
}

bool sendMessage(const int fd, const char kind, const std::string& text) {
  const std::uint64_t size = text.size();
  return writeAll(fd, &kind, 1) && writeAll(fd, &size, sizeof(size)) &&
         writeAll(fd, text.data(), text.size());
}

// The worker's side: units in, outputs out, until the command closes the unit pipe.
[[noreturn]] void serve(const int units_fd, const int results_fd, const BatchWork& work) {
  std::uint64_t unit = 0;
  while (readAll(units_fd, &unit, sizeof(unit))) {
    try {
      if (!sendMessage(results_fd, kOutput, work.run(unit))) _exit(1);
    } catch (const std::exception& error) {
      sendMessage(results_fd, kError, error.what());
      _exit(1);
    }
  }
  _exit(0);
}

struct Worker {
  pid_t pid{-1};
  int units_fd{-1};    // the command writes unit numbers here
  int results_fd{-1};  // and reads outputs here
  long busy{-1};       // the position in the units list it works on, or -1
};

// The workers, killed and reaped on every way out of the batch (RAII).
class WorkerPool {
 public:
  WorkerPool(const long jobs, const BatchWork& work) {
    std::cout.flush();
    std::cerr.flush();
    // A worker that died while it was handed a unit is an error to report, not a SIGPIPE.
    previous_sigpipe_ = signal(SIGPIPE, SIG_IGN);
    const pid_t parent = getpid();
    for (long i = 0; i < jobs; ++i) start(work, parent);
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool() {
    for (Worker& w : workers_) {
      close(w.units_fd);  // a free worker reads the end of its units and exits
      close(w.results_fd);
      if (w.busy >= 0) kill(w.pid, SIGKILL);
    }
    for (const Worker& w : workers_) waitpid(w.pid, nullptr, 0);
    signal(SIGPIPE, previous_sigpipe_);
  }

  std::vector<Worker>& workers() { return workers_; }

 private:
  void start(const BatchWork& work, const pid_t parent) {
    int units[2], results[2];
    if (pipe(units) != 0) throw std::runtime_error("batch: cannot create a pipe");
    if (pipe(results) != 0) {
      close(units[0]);
      close(units[1]);
      throw std::runtime_error("batch: cannot create a pipe");
    }
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("batch: cannot fork a worker");
    if (pid == 0) {
      // Dies with the command, however it ends; holds no other worker's pipes, so that each
      // worker sees the end of its own units.
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      signal(SIGPIPE, previous_sigpipe_);
      if (getppid() != parent) _exit(1);
      for (const Worker& w : workers_) {
        close(w.units_fd);
        close(w.results_fd);
      }
      close(units[1]);
      close(results[0]);
      serve(units[0], results[1], work);
    }
    close(units[0]);
    close(results[1]);
    workers_.push_back(Worker{pid, units[1], results[0], -1});
  }

  std::vector<Worker> workers_;
  sighandler_t previous_sigpipe_{SIG_DFL};
};

// Why the worker on `unit` sent no output: its exit status or signal.
[[noreturn]] void workerLost(const Worker& worker, const std::string& unit) {
  int status = 0;
  waitpid(worker.pid, &status, 0);
  std::string how = "ended";
  if (WIFSIGNALED(status)) how = std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  if (WIFEXITED(status)) how = "exited with status " + std::to_string(WEXITSTATUS(status));
  throw std::runtime_error("worker " + std::to_string(worker.pid) + " " + how + " during " + unit);
}

// The output of the unit `unit` that worker `w` works on.
std::string receive(const Worker& w, const std::string& unit) {
  char kind = 0;
  std::uint64_t size = 0;
  if (!readAll(w.results_fd, &kind, 1) || !readAll(w.results_fd, &size, sizeof(size))) {
    workerLost(w, unit);
  }
  std::string text(size, '\0');
  if (!readAll(w.results_fd, text.data(), size)) workerLost(w, unit);
  if (kind == kError) throw std::runtime_error(unit + ": " + text);
  return text;
}

void progress(const BatchWork& work, const size_t done, const size_t total) {
  std::cerr << work.what << " unit " << done << "/" << total << "\r" << std::flush;
}

std::vector<std::string> runHere(const std::vector<size_t>& units, const BatchWork& work) {
  std::vector<std::string> outputs;
  for (const size_t unit : units) {
    outputs.push_back(work.run(unit));
    progress(work, outputs.size(), units.size());
  }
  return outputs;
}

}  // namespace

std::vector<std::string> runUnits(const std::vector<size_t>& units, const long jobs,
                                  const BatchWork& work) {
  std::vector<std::string> outputs(units.size());
  if (jobs <= 1 || units.size() <= 1) {
    outputs = runHere(units, work);
    std::cerr << std::endl;
    return outputs;
  }
  WorkerPool pool(std::min<long>(jobs, static_cast<long>(units.size())), work);
  size_t next = 0, done = 0;
  const auto hand = [&](Worker& w) {
    if (next >= units.size()) return;
    const std::uint64_t unit = units[next];
    if (!writeAll(w.units_fd, &unit, sizeof(unit))) workerLost(w, work.describe(unit));
    w.busy = static_cast<long>(next++);
  };
  for (Worker& w : pool.workers()) hand(w);
  while (done < units.size()) {
    // The busy workers only: one that ended after its last unit is no news.
    std::vector<pollfd> fds;
    std::vector<Worker*> polled;
    for (Worker& w : pool.workers()) {
      if (w.busy < 0) continue;
      fds.push_back({w.results_fd, POLLIN, 0});
      polled.push_back(&w);
    }
    if (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("batch: poll failed");
    }
    for (size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents == 0) continue;
      Worker& w = *polled[i];
      outputs[static_cast<size_t>(w.busy)] =
          receive(w, work.describe(units[static_cast<size_t>(w.busy)]));
      w.busy = -1;
      progress(work, ++done, units.size());
      hand(w);
    }
  }
  std::cerr << std::endl;
  return outputs;
}

}  // namespace rrt_replanner::experiment
