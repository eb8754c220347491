// Trajectory files (docs/simulation.md): a YAML stream of a header document and one document per
// frame; each frame holds its scene in the scene format, read by the scene reader itself.
#include <cagecheck/geometry/number_text.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/trajectory_file.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/sim/simulate.hpp>

#include "io/file_kind.hpp"
#include "io/scene_node.hpp"
#include "io/text_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <set>
#include <sstream>

namespace cagecheck {
namespace {

constexpr const char* kFormat = "cagecheck-trajectory";

// The shortest text that reads back as the same double (docs/cli.md, "Numbers").
std::string number(double v) {
  return shortest_text(v);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

class TrajectoryReader {
 public:
  explicit TrajectoryReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& element,
                         const std::string& message) const {
    const YAML::Mark m = node.Mark();
    throw SceneError(file_, m.line >= 0 ? m.line + 1 : 1, m.column >= 0 ? m.column + 1 : 1, element,
                     message);
  }

  void keys(const YAML::Node& node, const std::string& where, const std::set<std::string>& allowed,
            const std::set<std::string>& required) const {
    if (!node.IsMap()) fail(node, where, "expected a mapping");
    for (const auto& kv : node) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) fail(kv.first, where, "unknown key '" + k + "'");
    }
    for (const std::string& k : required) {
      if (!node[k]) fail(node, where, "missing required key '" + k + "'");
    }
  }

  double real(const YAML::Node& node, const std::string& element) const {
    if (!node.IsScalar()) fail(node, element, "expected a number");
    try {
      std::size_t used = 0;
      const double v = std::stod(node.Scalar(), &used);
      if (used != node.Scalar().size()) throw std::invalid_argument("trailing text");
      return v;
    } catch (const std::exception&) {
      fail(node, element, "expected a number, found '" + node.Scalar() + "'");
    }
  }

  int integer(const YAML::Node& node, const std::string& element) const {
    const double v = real(node, element);
    if (v != static_cast<int>(v)) fail(node, element, "expected an integer");
    return static_cast<int>(v);
  }

  std::string text(const YAML::Node& node, const std::string& element) const {
    if (!node.IsScalar()) fail(node, element, "expected text");
    return node.Scalar();
  }

  Trajectory read(const std::vector<YAML::Node>& docs) const {
    if (docs.empty() || docs[0].IsNull())
      throw SceneError(file_, 1, 1, "", "empty: expected a trajectory header");
    const YAML::Node& h = docs[0];
    // Another file given where a trajectory belongs: say so, rather than name its first unknown
    // key.
    if (const auto kind = detail::file_kind(h); kind && *kind != detail::FileKind::Trajectory)
      throw SceneError(file_, 0, 0, "",
                       detail::wrong_file_message(*kind, detail::FileKind::Trajectory));
    keys(h, "header",
         {"format", "version", "source", "closure", "dt", "steps", "test_every", "goal",
          "separation", "sensor_range", "controller"},
         {"format", "version", "closure", "dt"});
    if (text(h["format"], "format") != kFormat)
      fail(h["format"], "format", std::string("expected '") + kFormat + "'");
    if (integer(h["version"], "version") != 1)
      fail(h["version"], "version",
           "unsupported trajectory version (this cagecheck reads version 1)");
    Trajectory t;
    if (h["source"]) t.source = text(h["source"], "source");
    const std::string closure = text(h["closure"], "closure");
    if (closure != "exact" && closure != "decentral")
      fail(h["closure"], "closure", "expected exact or decentral");
    t.options.closure = closure == "exact" ? ClosureTest::Exact : ClosureTest::Decentral;
    t.options.dt = real(h["dt"], "dt");
    if (h["steps"]) t.options.steps = integer(h["steps"], "steps");
    if (h["test_every"]) t.options.test_every = integer(h["test_every"], "test_every");
    if (h["separation"]) t.separation = real(h["separation"], "separation");
    if (h["sensor_range"]) t.sensor_range = real(h["sensor_range"], "sensor_range");
    if (h["goal"]) {
      const YAML::Node g = h["goal"];
      if (!g.IsSequence() || g.size() != 2) fail(g, "goal", "expected [x, y]");
      t.options.goal = Vec2{real(g[0], "goal[0]"), real(g[1], "goal[1]")};
    }
    if (h["controller"]) t.options.controller = controller(h["controller"]);
    for (std::size_t d = 1; d < docs.size(); ++d) {
      if (docs[d].IsNull()) continue;  // a trailing '---'
      t.frames.push_back(frame_document(docs[d], d));
    }
    return t;
  }

 private:
  ControllerParams controller(const YAML::Node& c) const {
    ControllerParams p;
    keys(c, "controller",
         {"k", "standoff", "sensor_range", "beta_spin", "max_speed", "transport_speed", "gain"},
         {});
    if (c["k"]) p.k = integer(c["k"], "controller.k");
    if (c["standoff"]) p.standoff = real(c["standoff"], "controller.standoff");
    if (c["sensor_range"]) p.sensor_range = real(c["sensor_range"], "controller.sensor_range");
    if (c["beta_spin"]) p.beta_spin = real(c["beta_spin"], "controller.beta_spin");
    if (c["max_speed"]) p.max_speed = real(c["max_speed"], "controller.max_speed");
    if (c["transport_speed"])
      p.transport_speed = real(c["transport_speed"], "controller.transport_speed");
    if (c["gain"]) p.gain = real(c["gain"], "controller.gain");
    return p;
  }

  // Frame document `d` (numbered from the header, 0).
  SimFrame frame_document(const YAML::Node& f, std::size_t d) const {
    const std::string where = "frame document " + std::to_string(d);
    keys(f, where, {"frame", "step", "time", "phase", "spinning", "test_says", "drift", "scene"},
         {"step", "phase", "scene"});
    SimFrame frame;
    frame.step = integer(f["step"], where + ".step");
    if (f["time"]) frame.time = real(f["time"], where + ".time");
    const auto phase = phase_from_name(text(f["phase"], where + ".phase"));
    if (!phase)
      fail(f["phase"], where + ".phase", "expected approach, search, closed, transport or arrived");
    frame.phase = *phase;
    if (f["test_says"]) frame.test_says = text(f["test_says"], where + ".test_says");
    try {
      frame.scene = detail::scene_from_node(f["scene"], file_);
    } catch (const SceneError& e) {
      throw SceneError(e.file(), e.line(), e.column(),
                       where + ".scene" + (e.element().empty() ? "" : "." + e.element()),
                       e.message());
    }
    frame.spinning.assign(frame.scene.robots.size(), false);
    if (f["spinning"]) {
      const YAML::Node s = f["spinning"];
      if (!s.IsSequence()) fail(s, where + ".spinning", "expected a list of robot indices");
      for (std::size_t k = 0; k < s.size(); ++k) {
        const int i = integer(s[k], where + ".spinning[" + std::to_string(k) + "]");
        if (i < 0 || static_cast<std::size_t>(i) >= frame.spinning.size())
          fail(s[k], where + ".spinning", "no robot " + std::to_string(i));
        frame.spinning[static_cast<std::size_t>(i)] = true;
      }
    }
    if (f["drift"]) frame.drift = drift(f["drift"], where + ".drift", frame.scene.robots.size());
    return frame;
  }

  // One exact non-negative number per robot.
  std::vector<Rational> drift(const YAML::Node& d, const std::string& where,
                              std::size_t robots) const {
    if (!d.IsSequence() || d.size() != robots)
      fail(d, where, "expected one number per robot (" + std::to_string(robots) + ")");
    std::vector<Rational> out;
    for (std::size_t i = 0; i < d.size(); ++i) {
      const std::string element = where + "[" + std::to_string(i) + "]";
      if (!d[i].IsScalar()) fail(d[i], element, "expected a number");
      const ParsedNumber n = parse_exact_number(d[i].Scalar());
      if (!n.value) fail(d[i], element, n.problem);
      if (*n.value < 0) fail(d[i], element, "a drift cannot be negative");
      out.push_back(*n.value);
    }
    return out;
  }

  std::string file_;
};

}  // namespace

std::string trajectory_to_yaml(const Trajectory& t) {
  const SimOptions& o = t.options;
  const ControllerParams& c = o.controller;
  std::ostringstream out;
  out << "# cagecheck trajectory (docs/simulation.md): a header, then one document per frame\n";
  out << "format: " << kFormat << "\nversion: 1\n";
  if (!t.source.empty()) out << "source: " << quoted(t.source) << "\n";
  out << "closure: " << closure_test_name(o.closure) << "\ndt: " << number(o.dt)
      << "\nsteps: " << o.steps << "\ntest_every: " << o.test_every << "\n";
  if (o.goal) out << "goal: [" << number(o.goal->x) << ", " << number(o.goal->y) << "]\n";
  out << "separation: " << number(t.separation) << "\nsensor_range: " << number(t.sensor_range)
      << "\n";
  out << "controller: {k: " << c.k << ", standoff: " << number(c.standoff)
      << ", sensor_range: " << number(c.sensor_range) << ", beta_spin: " << number(c.beta_spin)
      << ", max_speed: " << number(c.max_speed)
      << ", transport_speed: " << number(c.transport_speed) << ", gain: " << number(c.gain)
      << "}\n";
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const SimFrame& f = t.frames[k];
    char time[32];
    std::snprintf(time, sizeof time, "%.12g", f.time);  // step * dt, without its rounding noise
    out << "---\nframe: " << k << "\nstep: " << f.step << "\ntime: " << time
        << "\nphase: " << phase_name(f.phase) << "\n";
    out << "spinning: [";
    bool first = true;
    for (std::size_t i = 0; i < f.spinning.size(); ++i) {
      if (!f.spinning[i]) continue;
      out << (first ? "" : ", ") << i;
      first = false;
    }
    out << "]\n";
    if (!f.test_says.empty()) out << "test_says: " << f.test_says << "\n";
    if (!f.drift.empty()) {
      out << "drift: [";
      for (std::size_t i = 0; i < f.drift.size(); ++i)
        out << (i ? ", " : "") << quoted(to_string(f.drift[i]));
      out << "]\n";
    }
    out << "scene:\n";
    std::istringstream scene(scene_to_yaml(f.scene));
    for (std::string line; std::getline(scene, line);) out << "  " << line << "\n";
  }
  return out.str();
}

Trajectory load_trajectory_file(const std::string& path) {
  const std::string text = detail::read_text_file(path, "trajectory");
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(path, e.mark.line + 1, e.mark.column + 1, "", "not valid YAML: " + e.msg);
  }
  try {
    return TrajectoryReader(path).read(docs);
  } catch (const YAML::Exception& e) {
    throw SceneError(path, e.mark.line + 1, e.mark.column + 1, "",
                     "unreadable trajectory: " + e.msg);
  }
}

}  // namespace cagecheck
