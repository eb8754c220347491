#include "batch.hpp"

#include "progress_line.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace cagecheck::cli {
namespace {

volatile sig_atomic_t interrupted = 0;
void on_interrupt(int) {
  interrupted = 1;
}

using Work = std::function<std::string(std::size_t)>;
using OnResult = std::function<void(std::size_t, const std::string&)>;

// A worker process: reads indices from `commands`, answers "index\tline\n" on `results`.
[[noreturn]] void worker_loop(int commands, int results, const Work& work) {
  std::uint64_t i = 0;
  while (read(commands, &i, sizeof i) == static_cast<ssize_t>(sizeof i)) {
    const std::string line = std::to_string(i) + "\t" + work(static_cast<std::size_t>(i)) + "\n";
    std::size_t off = 0;
    while (off < line.size()) {
      const ssize_t n = write(results, line.data() + off, line.size() - off);
      if (n <= 0) _exit(1);
      off += static_cast<std::size_t>(n);
    }
  }
  close(results);
  _exit(0);
}

// Items are handed out one at a time to whichever worker is free (scene times vary by orders
// of magnitude, so a fixed split leaves one core idle while the other finishes a slow scene):
// each worker reads the next index from its own pipe and answers on another.
class WorkerPool {
 public:
  WorkerPool(std::size_t count, const Work& work, const OnResult& on_result, ProgressLine& progress)
      : count_(count), work_(work), on_result_(on_result), progress_(progress) {}

  std::size_t run(int jobs) {
    std::fflush(stdout);
    std::fflush(stderr);
    for (int k = 0; k < jobs; ++k) start_worker();
    // A worker that died must not take the parent with it (writing to its command pipe).
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    struct sigaction previous_pipe {};
    sigaction(SIGPIPE, &ignore, &previous_pipe);
    for (Worker& w : workers_) send_next(w);
    std::size_t open_pipes = workers_.size();
    while (open_pipes > 0 && !interrupted) open_pipes -= read_results();
    bool crashed = false;
    for (Worker& w : workers_) {
      if (interrupted) kill(w.pid, SIGTERM);
      if (w.results >= 0) close(w.results);
      if (w.commands >= 0) close(w.commands);
      int status = 0;
      waitpid(w.pid, &status, 0);
      // Killed by Ctrl-C (its own SIGINT, or our SIGTERM after it) is an interruption; any other
      // death (a crash, an abort) lost the scene it was on.
      const bool stopped =
          WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM);
      if (!interrupted && !stopped && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
        crashed = true;
    }
    sigaction(SIGPIPE, &previous_pipe, nullptr);
    if (crashed && !interrupted)
      throw std::runtime_error(
          "a worker process died (a crash): the scene it was on has no line; the lines before "
          "it are kept, and --resume runs it again (please report it with the scene)");
    return done_;
  }

 private:
  struct Worker {
    pid_t pid;
    int results;   // worker -> parent: "index\tline\n"
    int commands;  // parent -> worker: indices, 8 bytes each; closed when no work is left
    std::string buffer;
  };

  void start_worker() {
    int up[2], down[2];
    if (pipe(up) != 0 || pipe(down) != 0)
      throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      signal(SIGINT, SIG_DFL);
      close(up[0]);
      close(down[1]);
      for (const Worker& w : workers_) {  // the earlier workers' pipes belong to the parent
        close(w.results);
        if (w.commands >= 0) close(w.commands);
      }
      worker_loop(down[0], up[1], work_);
    }
    close(up[1]);
    close(down[0]);
    workers_.push_back(Worker{pid, up[0], down[1], {}});
  }

  void send_next(Worker& w) {
    if (w.commands < 0) return;
    if (next_ < count_ && !interrupted) {
      const std::uint64_t i = next_++;
      if (write(w.commands, &i, sizeof i) == static_cast<ssize_t>(sizeof i)) return;
    }
    close(w.commands);
    w.commands = -1;
  }

  // One poll of every worker's results; returns how many pipes closed.
  std::size_t read_results() {
    std::vector<pollfd> polls;
    for (const Worker& w : workers_) polls.push_back(pollfd{w.results, POLLIN, 0});
    if (poll(polls.data(), polls.size(), 500) < 0) return 0;  // EINTR on Ctrl-C
    std::size_t closed = 0;
    for (std::size_t k = 0; k < workers_.size(); ++k) {
      if (workers_[k].results < 0 || !(polls[k].revents & (POLLIN | POLLHUP))) continue;
      if (!read_from(workers_[k])) ++closed;
    }
    return closed;
  }

  // Reads what the worker wrote and hands on each whole line; false when its pipe closed.
  bool read_from(Worker& w) {
    char chunk[65536];
    const ssize_t n = read(w.results, chunk, sizeof chunk);
    if (n <= 0) {
      close(w.results);
      w.results = -1;
      if (w.commands >= 0) close(w.commands);
      w.commands = -1;
      return false;
    }
    w.buffer.append(chunk, static_cast<std::size_t>(n));
    std::size_t end;
    while ((end = w.buffer.find('\n')) != std::string::npos) {
      const std::string line = w.buffer.substr(0, end);
      w.buffer.erase(0, end + 1);
      const std::size_t tab = line.find('\t');
      on_result_(std::stoul(line.substr(0, tab)), line.substr(tab + 1));
      progress_.update(++done_);
      send_next(w);
    }
    return true;
  }

  std::size_t count_;
  const Work& work_;
  const OnResult& on_result_;
  ProgressLine& progress_;
  std::vector<Worker> workers_;
  std::size_t next_ = 0;
  std::size_t done_ = 0;
};

}  // namespace

std::size_t run_batch(std::size_t count, int jobs, const Work& work, const OnResult& on_result,
                      const std::string& unit) {
  if (count == 0) return 0;
  interrupted = 0;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  struct sigaction previous {};
  sigaction(SIGINT, &action, &previous);
  ProgressLine progress(count, unit);
  // Always in worker processes, even one: the running verify dies with its worker on Ctrl-C,
  // where in this process it would run on to its time limit.
  const int workers = static_cast<int>(std::min<std::size_t>(std::max(1, jobs), count));
  const std::size_t done = WorkerPool(count, work, on_result, progress).run(workers);
  progress.finish();
  sigaction(SIGINT, &previous, nullptr);
  return done;
}

bool batch_interrupted() {
  return interrupted != 0;
}

}  // namespace cagecheck::cli
