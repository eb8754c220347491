#include "batch.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace cagecheck::cli {
namespace {

volatile sig_atomic_t interrupted = 0;
void on_interrupt(int) { interrupted = 1; }

class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), shown_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}
  void update(std::size_t done) const {
    if (!shown_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
    const int width = 30;
    const int filled = total_ ? static_cast<int>(width * done / total_) : width;
    std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu  %.2f scenes/s  ETA %dm%02ds ", filled,
                 "==============================", width - filled, "", done, total_, rate,
                 static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
    std::fflush(stderr);
  }
  void finish() const {
    if (shown_) std::fprintf(stderr, "\n");
  }

 private:
  std::size_t total_;
  bool shown_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

std::size_t run_batch(std::size_t count, int jobs, const std::function<std::string(std::size_t)>& work,
                      const std::function<void(std::size_t, const std::string&)>& on_result) {
  interrupted = 0;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  struct sigaction previous {};
  sigaction(SIGINT, &action, &previous);
  const Progress progress(count);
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
  struct Worker {
    pid_t pid;
    int fd;
    std::string buffer;
  };
  std::vector<Worker> workers;
  std::fflush(stdout);
  std::fflush(stderr);
  for (int k = 0; k < jobs; ++k) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      signal(SIGINT, SIG_DFL);
      close(fds[0]);
      for (std::size_t i = static_cast<std::size_t>(k); i < count; i += static_cast<std::size_t>(jobs)) {
        const std::string line = std::to_string(i) + "\t" + work(i) + "\n";
        std::size_t off = 0;
        while (off < line.size()) {
          const ssize_t n = write(fds[1], line.data() + off, line.size() - off);
          if (n <= 0) _exit(1);
          off += static_cast<std::size_t>(n);
        }
      }
      close(fds[1]);
      _exit(0);
    }
    close(fds[1]);
    workers.push_back(Worker{pid, fds[0], {}});
  }
  std::size_t open_pipes = workers.size();
  while (open_pipes > 0 && !interrupted) {
    std::vector<pollfd> polls;
    for (const Worker& w : workers) polls.push_back(pollfd{w.fd, POLLIN, 0});
    if (poll(polls.data(), polls.size(), 500) < 0) continue;  // EINTR on Ctrl-C
    for (std::size_t k = 0; k < workers.size(); ++k) {
      if (workers[k].fd < 0 || !(polls[k].revents & (POLLIN | POLLHUP))) continue;
      char chunk[65536];
      const ssize_t n = read(workers[k].fd, chunk, sizeof chunk);
      if (n <= 0) {
        close(workers[k].fd);
        workers[k].fd = -1;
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
      }
    }
  }
  for (Worker& w : workers) {
    if (interrupted) kill(w.pid, SIGTERM);
    if (w.fd >= 0) close(w.fd);
    waitpid(w.pid, nullptr, 0);
  }
  progress.finish();
  sigaction(SIGINT, &previous, nullptr);
  return done;
}

}  // namespace cagecheck::cli
