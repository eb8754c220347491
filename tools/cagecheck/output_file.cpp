#include "output_file.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace cagecheck::cli {

void check_output_file(const std::string& path) {
  const std::filesystem::path target(path);
  std::error_code ec;
  if (std::filesystem::is_directory(target, ec))
    throw OutputError(path + ": cannot write the output file: it is a directory");
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  if (!std::filesystem::is_directory(dir, ec)) {
    throw OutputError(path + ": cannot create the output file: " +
                      (std::filesystem::exists(dir, ec) ? dir.string() + " is not a directory"
                                                        : "no directory " + dir.string()));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw OutputError(path + ": cannot create the output file in " + dir.string() + ": " +
                      std::strerror(errno));
  }
}

namespace {

// Whether two paths name the same file (the output need not exist yet).
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec))
    return std::filesystem::equivalent(a, b, ec);
  const auto ca = std::filesystem::weakly_canonical(a, ec);
  const auto cb = std::filesystem::weakly_canonical(b, ec);
  return !ec && ca == cb;
}

}  // namespace

void check_output_files(const std::vector<std::string>& outputs,
                        const std::vector<std::string>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const std::string& out = outputs[i];
    if (out.empty()) continue;
    for (const std::string& in : inputs) {
      if (!in.empty() && same_file(out, in))
        throw OutputError(out + ": refusing to write the output over the input file " + in +
                          " (give another output path)");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (!outputs[j].empty() && same_file(out, outputs[j]))
        throw OutputError(out + ": given for two outputs; each needs a file of its own");
    }
    check_output_file(out);
  }
}

void warn_unless_extension(const std::string& path, const std::string& extension,
                           const std::string& kind) {
  if (path.empty() || std::filesystem::path(path).extension() == extension) return;
  std::cerr << "warning: " << path << ": writing " << kind << " into a file whose name does not "
            << "end in " << extension << "\n";
}

void make_output_directory(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw OutputError(path + ": cannot create the output directory: " + ec.message());
  if (::access(path.c_str(), W_OK) != 0) {
    throw OutputError(path + ": cannot write into the output directory: " + std::strerror(errno));
  }
}

namespace {

// Holds Ctrl-C back while a file is written and renamed: a command that stops on it (main.cpp)
// then stops only once the file is whole, and leaves no temporary file behind.
class SignalHold {
 public:
  SignalHold() {
    sigset_t interrupt;
    sigemptyset(&interrupt);
    sigaddset(&interrupt, SIGINT);
    sigprocmask(SIG_BLOCK, &interrupt, &previous_);
  }
  ~SignalHold() { sigprocmask(SIG_SETMASK, &previous_, nullptr); }
  SignalHold(const SignalHold&) = delete;
  SignalHold& operator=(const SignalHold&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  const SignalHold hold;
  const std::filesystem::path target(path);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string hidden_name = ".";
  hidden_name += target.filename().string();
  hidden_name += ".XXXXXX";
  std::string pattern = (dir / hidden_name).string();
  const int fd = mkstemp(pattern.data());
  if (fd < 0) throw OutputError(path + ": cannot create the output file: " + std::strerror(errno));
  // mkstemp creates the file for its owner only; give it the permissions any new file gets
  // (0666 less the umask), so that reports and pictures can be shared like other outputs.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      std::remove(pattern.c_str());
      throw OutputError(path + ": cannot write the output file: " + std::strerror(err));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 || std::rename(pattern.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(pattern.c_str());
    throw OutputError(path + ": cannot write the output file: " + std::strerror(err));
  }
}

void write_or_print(const std::string& text, const std::string& output) {
  if (output.empty()) {
    std::cout << text << std::flush;
    return;
  }
  try {
    write_file_atomically(output, text);
  } catch (const OutputError&) {
    std::cout << text << std::flush;
    throw;
  }
}

}  // namespace cagecheck::cli
