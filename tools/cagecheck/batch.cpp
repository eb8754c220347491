#include "batch.hpp"

#include "progress_line.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace cagecheck::cli {
namespace {

volatile sig_atomic_t interrupted = 0;
void on_interrupt(int) { interrupted = 1; }

}  // namespace

std::size_t run_batch(std::size_t count, int jobs, const std::function<std::string(std::size_t)>& work,
                      const std::function<void(std::size_t, const std::string&)>& on_result) {
  interrupted = 0;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  struct sigaction previous {};
  sigaction(SIGINT, &action, &previous);
  ProgressLine progress(count, "scenes");
  std::size_t done = 0;
  if (jobs <= 1) {
    for (std::size_t i = 0; i < count && !interrupted; ++i) {
      on_result(i, work(i));
      progress.update(++done);
    }
    progress.finish();
    sigaction(SIGINT, &previous, nullptr);
    return done;
  }
  // Items are handed out one at a time to whichever worker is free (scene times vary by orders
  // of magnitude, so a fixed split leaves one core idle while the other finishes a slow scene):
  // each worker reads the next index from its own pipe and answers on another.
  struct Worker {
    pid_t pid;
    int results;   // worker -> parent: "index\tline\n"
    int commands;  // parent -> worker: indices, 8 bytes each; closed when no work is left
    std::string buffer;
  };
  std::vector<Worker> workers;
  std::fflush(stdout);
  std::fflush(stderr);
  std::size_t next = 0;
  auto send_next = [&](Worker& w) {
    if (w.commands < 0) return;
    if (next < count && !interrupted) {
      const std::uint64_t i = next++;
      if (write(w.commands, &i, sizeof i) == static_cast<ssize_t>(sizeof i)) return;
    }
    close(w.commands);
    w.commands = -1;
  };
  for (int k = 0; k < jobs; ++k) {
    int up[2], down[2];
    if (pipe(up) != 0 || pipe(down) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      signal(SIGINT, SIG_DFL);
      close(up[0]);
      close(down[1]);
      for (const Worker& w : workers) {  // the earlier workers' pipes belong to the parent
        close(w.results);
        if (w.commands >= 0) close(w.commands);
      }
      std::uint64_t i = 0;
      while (read(down[0], &i, sizeof i) == static_cast<ssize_t>(sizeof i)) {
        const std::string line = std::to_string(i) + "\t" + work(static_cast<std::size_t>(i)) + "\n";
        std::size_t off = 0;
        while (off < line.size()) {
          const ssize_t n = write(up[1], line.data() + off, line.size() - off);
          if (n <= 0) _exit(1);
          off += static_cast<std::size_t>(n);
        }
      }
      close(up[1]);
      _exit(0);
    }
    close(up[1]);
    close(down[0]);
    workers.push_back(Worker{pid, up[0], down[1], {}});
  }
  // A worker that died must not take the parent with it (writing to its command pipe).
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  struct sigaction previous_pipe {};
  sigaction(SIGPIPE, &ignore, &previous_pipe);
  for (Worker& w : workers) send_next(w);
  std::size_t open_pipes = workers.size();
  while (open_pipes > 0 && !interrupted) {
    std::vector<pollfd> polls;
    for (const Worker& w : workers) polls.push_back(pollfd{w.results, POLLIN, 0});
    if (poll(polls.data(), polls.size(), 500) < 0) continue;  // EINTR on Ctrl-C
    for (std::size_t k = 0; k < workers.size(); ++k) {
      if (workers[k].results < 0 || !(polls[k].revents & (POLLIN | POLLHUP))) continue;
      char chunk[65536];
      const ssize_t n = read(workers[k].results, chunk, sizeof chunk);
      if (n <= 0) {
        close(workers[k].results);
        workers[k].results = -1;
        if (workers[k].commands >= 0) close(workers[k].commands);
        workers[k].commands = -1;
        --open_pipes;
        continue;
      }
      workers[k].buffer.append(chunk, static_cast<std::size_t>(n));
      std::size_t end;
      while ((end = workers[k].buffer.find('\n')) != std::string::npos) {
        const std::string line = workers[k].buffer.substr(0, end);
        workers[k].buffer.erase(0, end + 1);
        const std::size_t tab = line.find('\t');
        on_result(std::stoul(line.substr(0, tab)), line.substr(tab + 1));
        progress.update(++done);
        send_next(workers[k]);
      }
    }
  }
  for (Worker& w : workers) {
    if (interrupted) kill(w.pid, SIGTERM);
    if (w.results >= 0) close(w.results);
    if (w.commands >= 0) close(w.commands);
    waitpid(w.pid, nullptr, 0);
  }
  progress.finish();
  sigaction(SIGPIPE, &previous_pipe, nullptr);
  sigaction(SIGINT, &previous, nullptr);
  return done;
}

}  // namespace cagecheck::cli
