#include "closure/forked_links.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <set>
#include <sstream>

namespace cagecheck::detail {
namespace {

// Exact numbers as text: a lazy number's exact value (computed here if it was not yet), in base
// 16, read back into a kernel number with no rounding anywhere.
std::string exact_text(const FT& x) {
  return to_rational(x).get_str(16);
}

bool read_exact(std::istream& in, FT& out) {
  std::string word;
  if (!(in >> word)) return false;
  Rational r;
  if (r.set_str(word, 16) != 0) return false;
  r.canonicalize();
  out = to_ft(r);
  return true;
}

void write_summary(std::ostream& out, std::size_t arc, const SliceSummary& s) {
  out << "S " << arc << ' ' << s.components.size();
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    out << ' ' << (s.components[i].unbounded ? 1 : 0) << ' '
        << exact_text(s.components[i].farthest_squared) << ' ' << (s.escaping[i] ? 1 : 0);
  }
  out << '\n';
}

bool read_summary(std::istream& in, LinkBatch& batch) {
  std::size_t arc = 0, count = 0;
  if (!(in >> arc >> count) || count > (1u << 26)) return false;
  SliceSummary s;
  for (std::size_t i = 0; i < count; ++i) {
    int unbounded = 0, escaping = 0;
    ComponentSummary c;
    if (!(in >> unbounded) || !read_exact(in, c.farthest_squared) || !(in >> escaping))
      return false;
    c.unbounded = unbounded != 0;
    s.components.push_back(c);
    s.escaping.push_back(escaping != 0 ? 1 : 0);
  }
  batch.summaries.emplace_back(arc, std::move(s));
  return true;
}

void write_links(std::ostream& out, std::size_t a, std::size_t b,
                 const std::vector<ArcLink>& links) {
  out << "L " << a << ' ' << b << ' ' << links.size();
  for (const ArcLink& l : links) {
    out << ' ' << l.from_component << ' ' << l.to_component << ' ' << exact_text(l.point.x()) << ' '
        << exact_text(l.point.y());
  }
  out << '\n';
}

bool read_links(std::istream& in, LinkBatch& batch) {
  std::size_t a = 0, b = 0, count = 0;
  if (!(in >> a >> b >> count) || count > (1u << 26)) return false;
  std::vector<ArcLink> links;
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t from = 0, to = 0;
    FT x, y;
    if (!(in >> from >> to) || !read_exact(in, x) || !read_exact(in, y)) return false;
    links.push_back(ArcLink{from, to, KPoint(x, y)});
  }
  batch.links.emplace_back(a, b, std::move(links));
  return true;
}

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

// The copy's whole work: make the links of `pairs`, then send them and the summaries of the
// slices they were made from. Never returns.
[[noreturn]] void run_copy(int fd, ArcGraph& graph, ArcSlices& slices, ArcModel model,
                           const Pairs& pairs) {
  // Ctrl-C ends the copy at once (the parent's handler is not for it), and so does the parent's
  // end: nothing else would stop a copy whose parent was killed.
  signal(SIGINT, SIG_DFL);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  std::string text;
  try {
    LinkBatch batch;
    batch.model = model;
    std::set<std::size_t> arcs;
    for (const auto& [a, b] : pairs) {
      batch.links.emplace_back(a, b, graph.links(a, b, model));
      arcs.insert(a);
      arcs.insert(b);
    }
    for (std::size_t arc : arcs) batch.summaries.emplace_back(arc, slices.summary(arc, model));
    text = "ok\n" + link_batch_text(batch);
  } catch (const TimeLimitReached&) {
    text = "time\n";
  } catch (...) {
    text = "failed\n";
  }
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  close(fd);
  // No destructors, no atexit handlers, no flushing of the parent's stdio buffers: the copy's
  // memory goes back to the system with it.
  _exit(0);
}

struct Copy {
  pid_t pid = -1;
  int fd = -1;
  Pairs pairs;
};

// Every copy still running is killed and reaped when the call ends, however it ends.
class Copies {
 public:
  ~Copies() {
    for (Copy& c : copies_) end(c, true);
  }
  std::vector<Copy>& all() { return copies_; }
  static void end(Copy& c, bool kill_it) {
    if (c.fd >= 0) close(c.fd);
    c.fd = -1;
    if (c.pid > 0) {
      if (kill_it) kill(c.pid, SIGKILL);
      int status = 0;
      while (waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    c.pid = -1;
  }

 private:
  std::vector<Copy> copies_;
};

// All the copy sends, read as it comes; the deadline is looked at every 20 ms meanwhile.
std::string read_all(int fd, const Deadline& deadline) {
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    const int ready = poll(&p, 1, 20);
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) {
      deadline.check();
      continue;
    }
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace

std::string link_batch_text(const LinkBatch& batch) {
  std::ostringstream out;
  out << "M " << static_cast<int>(batch.model) << '\n';
  for (const auto& [arc, s] : batch.summaries) write_summary(out, arc, s);
  for (const auto& [a, b, links] : batch.links) write_links(out, a, b, links);
  out << "E\n";
  return out.str();
}

std::optional<LinkBatch> parse_link_batch(const std::string& text) {
  std::istringstream in(text);
  LinkBatch batch;
  std::string tag;
  int model = -1;
  if (!(in >> tag) || tag != "M" || !(in >> model) || model < 0 || model > 3) return std::nullopt;
  batch.model = static_cast<ArcModel>(model);
  while (in >> tag) {
    if (tag == "E") return batch;
    if (tag == "S" ? !read_summary(in, batch) : tag == "L" ? !read_links(in, batch) : true)
      return std::nullopt;
  }
  return std::nullopt;  // no end mark: cut short
}

void make_links_forked(ArcGraph& graph, ArcSlices& slices, ArcModel model, int jobs,
                       const Deadline& deadline) {
  const Pairs pairs = graph.unmade_links(model);
  if (jobs < 2 || pairs.size() < kForkedLinksMinimum) return;
  const std::size_t parts = std::min<std::size_t>(static_cast<std::size_t>(jobs), pairs.size());
  std::vector<Pairs> runs(parts);
  for (std::size_t i = 0; i < pairs.size(); ++i) runs[i * parts / pairs.size()].push_back(pairs[i]);
  Copies copies;
  for (std::size_t k = 1; k < parts; ++k) {
    int fds[2];
    if (pipe(fds) != 0) break;  // no pipe: this process makes the rest
    const pid_t pid = fork();
    if (pid == 0) {
      close(fds[0]);
      run_copy(fds[1], graph, slices, model, runs[k]);
    }
    close(fds[1]);
    if (pid < 0) {
      close(fds[0]);
      break;
    }
    copies.all().push_back(Copy{pid, fds[0], runs[k]});
  }
  // This process's own run, then the copies' (and, for a copy that failed, its run too).
  Pairs here = runs[0];
  for (std::size_t k = 1 + copies.all().size(); k < parts; ++k)
    here.insert(here.end(), runs[k].begin(), runs[k].end());
  for (const auto& [a, b] : here) graph.links(a, b, model);
  for (Copy& c : copies.all()) {
    const std::string text = read_all(c.fd, deadline);
    Copies::end(c, false);
    if (text.rfind("time\n", 0) == 0) throw TimeLimitReached{};
    std::optional<LinkBatch> batch;
    if (text.rfind("ok\n", 0) == 0) batch = parse_link_batch(text.substr(3));
    if (!batch || batch->model != model) {
      for (const auto& [a, b] : c.pairs) graph.links(a, b, model);
      continue;
    }
    for (auto& [arc, s] : batch->summaries) slices.adopt_summary(arc, model, std::move(s));
    for (auto& [a, b, links] : batch->links) graph.adopt_links(a, b, model, std::move(links));
  }
}

}  // namespace cagecheck::detail
