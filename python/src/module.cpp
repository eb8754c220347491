// cagecheck._core: the library for the Python package (python/cagecheck, docs/python.md). Thin:
// scenes in and out as the library's own types, reports as the CLI's JSON and pictures as the
// CLI's SVG, so that Python and the command line say the same; the Python side builds its
// typed results from them.
#include "library_call.hpp"

#include <cagecheck/cagecheck.hpp>
#include <cagecheck/io/batch_line.hpp>
#include <cagecheck/io/crosscheck_report.hpp>
#include <cagecheck/io/decentral_report.hpp>
#include <cagecheck/io/energy_report.hpp>
#include <cagecheck/io/margin_report.hpp>
#include <cagecheck/io/mask_image.hpp>
#include <cagecheck/io/region_report.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/slice_report.hpp>
#include <cagecheck/io/svg_drawing.hpp>
#include <cagecheck/io/verify_report.hpp>
#include <cagecheck/io/witness_file.hpp>
#include <cagecheck/render/region_picture.hpp>
#include <cagecheck/render/render_svg.hpp>

#include <pybind11/stl.h>

#include <cmath>
#include <tuple>
#include <vector>

namespace py = pybind11;
using namespace cagecheck;
using cagecheck::python::library_call;

namespace {

// Options as the CLI takes them: what Python passes is checked there (cagecheck/__init__.py).
struct VerifyArgs {
  std::string mode = "certified";
  std::string threshold;  // "" : the scene's; "inf" or an exact number's text
  int slices = 360;
  int initial_arcs = 16;
  int max_arcs = 16384;
  double time_limit = 60;
  int disc_vertices = 32;
  int max_disc_vertices = 256;
  double bounds_tolerance = 0.05;
  int jobs = 1;
};

// An exact number's text (checked in Python first; a bad one raises ValueError here too).
Rational exact(const std::string& text) {
  const ParsedNumber n = parse_exact_number(text);
  if (!n.value) throw py::value_error("'" + text + "': " + n.problem);
  return *n.value;
}

std::optional<Threshold> threshold_of(const std::string& text) {
  if (text.empty()) return std::nullopt;
  if (text == "inf") return Threshold{std::nullopt};
  return Threshold{exact(text)};
}

VerifyOptions verify_options(const VerifyArgs& a) {
  VerifyOptions o;
  o.mode = a.mode == "sampled" ? VerifyMode::Sampled : VerifyMode::Certified;
  o.threshold = threshold_of(a.threshold);
  o.slices = a.slices;
  o.initial_arcs = a.initial_arcs;
  o.max_arcs = a.max_arcs;
  o.time_limit = a.time_limit;
  o.disc_vertices = a.disc_vertices;
  o.max_disc_vertices = a.max_disc_vertices;
  o.bounds_tolerance = a.bounds_tolerance;
  o.jobs = a.jobs;
  return o;
}

// `work(options)` as a library call (library_call.hpp), the options verify's from `args` with the
// call's stop flag set: what verify, the incremental verifier and a batch line share.
template <class Work>
auto with_verify_options(const VerifyArgs& args, Work&& work) {
  VerifyOptions o = verify_options(args);
  return library_call([&](const std::atomic<bool>* stop) {
    o.stop = stop;
    return work(static_cast<const VerifyOptions&>(o));
  });
}

// The options margin and energy share, as their bisections take them (checked in Python first).
template <class SearchOptions>
SearchOptions search_options(double tolerance, double time_limit, double budget, int jobs) {
  SearchOptions o;
  o.tolerance = tolerance;
  o.verify.time_limit = time_limit;
  o.verify.jobs = jobs;
  o.time_budget = budget;
  return o;
}

// A region's options as `cagecheck region` takes them (checked in Python first).
struct RegionArgs {
  std::size_t robot = 0;
  std::string box;         // "x0,y0,x1,y1" or ""
  std::string resolution;  // exact text or ""
  double time_limit = 20;
  int max_arcs = kRepeatedVerifyMaxArcs;
  double budget = 600;
  bool decentral = false;
  std::string variant = "sampled";
  double dtheta = 1;
};

RegionOptions region_options(const RegionArgs& a) {
  RegionOptions o;
  o.robot = a.robot;
  if (a.decentral) {
    o.decentral = DecentralOptions{};
    o.decentral->variant =
        a.variant == "min-width" ? DecentralVariant::MinWidth : DecentralVariant::Sampled;
    o.decentral->dtheta_degrees = a.dtheta;
  }
  std::string problem;
  if (!a.box.empty() && !(o.box = parse_region_box(a.box, problem)))
    throw py::value_error(problem.substr(2));  // "box ...", without the CLI's dashes
  if (!a.resolution.empty()) {
    o.resolution = exact(a.resolution);
    if (*o.resolution <= 0)
      throw py::value_error("resolution: must be positive, found " + a.resolution);
  }
  o.verify.time_limit = a.time_limit;
  o.verify.max_arcs = a.max_arcs;
  o.time_budget = a.budget;
  return o;
}

// A region computed a level at a time by a cluster (python/cagecheck/dask.py): the run keeps its
// own copy of the scene, which RegionRun refers to.
struct RegionRunner {
  RegionRunner(const Scene& s, const RegionArgs& a) : scene(s), run(scene, region_options(a)) {}
  Scene scene;
  RegionRun run;
};

// The cross-check's options as `cagecheck crosscheck` takes them.
CrosscheckOptions crosscheck_options(const std::string& variant, double dtheta, double time_limit,
                                     int max_arcs) {
  CrosscheckOptions o;
  o.decentral.variant =
      variant == "min-width" ? DecentralVariant::MinWidth : DecentralVariant::Sampled;
  o.decentral.dtheta_degrees = dtheta;
  o.verify.time_limit = time_limit;
  o.verify.max_arcs = max_arcs;
  return o;
}

// One verify's report as Python reads it: the CLI's JSON, the witness's exact poses (the JSON
// has doubles), and the scene it was made for (for its picture).
struct Verified {
  VerifyReport report;
  Scene scene;
};

std::vector<std::tuple<std::string, std::string, double>> exact_poses(const VerifyReport& r) {
  std::vector<std::tuple<std::string, std::string, double>> out;
  if (!r.witness) return out;
  for (const WitnessPose& p : r.witness->poses)
    out.emplace_back(to_string(p.position.x), to_string(p.position.y), p.theta);
  return out;
}

// The picture `render` draws: the world at the start beside its slice, with the escape path.
std::string verified_svg(const Verified& v) {
  PictureOptions o;
  if (v.report.witness) o.witness = *v.report.witness;
  o.caption.push_back(std::string("verify: ") + verdict_name(v.report.verdict));
  return render_svg(v.scene, identity_rotation(), o);
}

// Points as doubles, for drawing (never for a verdict: the scene keeps its exact numbers).
using Points = std::vector<std::pair<double, double>>;
Points points(const Ring& ring) {
  Points out;
  for (const Point2& p : ring) out.emplace_back(to_double(p.x), to_double(p.y));
  return out;
}

void add_scene(py::module_& m) {
  py::class_<Scene>(m, "Scene")
      .def_property_readonly("outline", [](const Scene& s) { return points(s.object.outer); })
      .def_property_readonly("holes",
                             [](const Scene& s) {
                               std::vector<Points> out;
                               for (const Ring& h : s.object.holes) out.push_back(points(h));
                               return out;
                             })
      .def_property_readonly("robots",
                             [](const Scene& s) {
                               std::vector<std::tuple<double, double, double>> out;
                               for (const Robot& r : s.robots)
                                 out.emplace_back(to_double(r.center.x), to_double(r.center.y),
                                                  to_double(r.radius));
                               return out;
                             })
      .def_property_readonly("obstacles",
                             [](const Scene& s) {
                               std::vector<Points> out;
                               for (const Obstacle& o : s.obstacles)
                                 out.push_back(points(o.vertices));
                               return out;
                             })
      .def_property_readonly("reference",
                             [](const Scene& s) {
                               return std::make_pair(to_double(s.reference.x),
                                                     to_double(s.reference.y));
                             })
      .def_property_readonly("name", [](const Scene& s) { return s.name; })
      .def_property_readonly("source", [](const Scene& s) { return s.source; })
      .def_property_readonly("robot_count", [](const Scene& s) { return s.robots.size(); })
      .def("to_yaml", &scene_to_yaml)
      .def("svg", [](const Scene& s) { return render_svg(s, identity_rotation()); });
  m.def("load_scene_file", &load_scene_file, py::arg("path"));
  // The sign of an exact number's text (-1, 0, 1), None when it is no finite number: Python
  // checks a threshold as the CLI does, exactly.
  m.def("exact_sign", [](const std::string& text) -> std::optional<int> {
    const ParsedNumber n = parse_exact_number(text);
    if (!n.value) return std::nullopt;
    return sgn(*n.value);
  });
  m.def("parse_scene", &parse_scene, py::arg("text"), py::arg("source"));
}

void add_verify(py::module_& m) {
  py::class_<VerifyArgs>(m, "VerifyArgs")
      .def(py::init<>())
      .def_readwrite("mode", &VerifyArgs::mode)
      .def_readwrite("threshold", &VerifyArgs::threshold)
      .def_readwrite("slices", &VerifyArgs::slices)
      .def_readwrite("initial_arcs", &VerifyArgs::initial_arcs)
      .def_readwrite("max_arcs", &VerifyArgs::max_arcs)
      .def_readwrite("time_limit", &VerifyArgs::time_limit)
      .def_readwrite("disc_vertices", &VerifyArgs::disc_vertices)
      .def_readwrite("max_disc_vertices", &VerifyArgs::max_disc_vertices)
      .def_readwrite("bounds_tolerance", &VerifyArgs::bounds_tolerance)
      .def_readwrite("jobs", &VerifyArgs::jobs);
  py::class_<RegionArgs>(m, "RegionArgs")
      .def(py::init<>())
      .def_readwrite("robot", &RegionArgs::robot)
      .def_readwrite("box", &RegionArgs::box)
      .def_readwrite("resolution", &RegionArgs::resolution)
      .def_readwrite("time_limit", &RegionArgs::time_limit)
      .def_readwrite("max_arcs", &RegionArgs::max_arcs)
      .def_readwrite("budget", &RegionArgs::budget)
      .def_readwrite("decentral", &RegionArgs::decentral)
      .def_readwrite("variant", &RegionArgs::variant)
      .def_readwrite("dtheta", &RegionArgs::dtheta);
  // A region a level at a time (the cluster's runner): tasks and outcomes as JSON lines.
  py::class_<RegionRunner>(m, "RegionRunner")
      .def(py::init([](const Scene& scene, const RegionArgs& args) {
        return library_call(
            [&](const std::atomic<bool>*) { return std::make_unique<RegionRunner>(scene, args); });
      }))
      .def("next_level",
           [](RegionRunner& r) {
             std::vector<std::string> out;
             for (const RegionCellTask& t : r.run.next_level()) out.push_back(region_task_json(t));
             return out;
           })
      .def("record",
           [](RegionRunner& r, const std::string& task, const std::string& outcome) {
             r.run.record(region_task_from_json(task), region_outcome_from_json(outcome));
           })
      .def("give_up",
           [](RegionRunner& r, const std::vector<std::string>& tasks, const std::string& reason) {
             std::vector<RegionCellTask> t;
             for (const std::string& s : tasks) t.push_back(region_task_from_json(s));
             r.run.give_up(t, reason);
           })
      .def("out_of_time", [](const RegionRunner& r) { return r.run.out_of_time(); })
      .def("resolution", [](const RegionRunner& r) { return to_string(r.run.resolution()); })
      .def("without", [](const RegionRunner& r) { return verdict_name(r.run.without()); })
      .def("finish", [](RegionRunner& r) {
        return library_call([&](const std::atomic<bool>*) {
          const RegionReport report = r.run.finish();
          return std::make_pair(region_report_json(report), region_svg(r.scene, report));
        });
      });
  // A cell the spent budget leaves undecided (a worker's answer once the deadline has passed).
  m.def("region_budget_outcome", [] { return region_outcome_json(region_budget_outcome()); });
  // One cell, on a worker: the run's resolution and verdict without the robot come with it.
  m.def("region_classify",
        [](const Scene& scene, const RegionArgs& args, const std::string& resolution,
           const std::string& without, const std::string& task) {
          RegionOptions o = region_options(args);
          const RegionCellTask t = region_task_from_json(task);
          const Verdict w = verdict_from_name(without).value_or(Verdict::Undecided);
          const Rational h = exact(resolution);
          return library_call([&](const std::atomic<bool>* stop) {
            o.verify.stop = stop;
            return region_outcome_json(classify_region_cell(scene, o, h, w, t));
          });
        });
  py::class_<Verified>(m, "Verified")
      .def("to_json", [](const Verified& v) { return verify_report_json(v.report); })
      .def("text", [](const Verified& v) { return verify_report_text(v.report); })
      .def("exact_poses", [](const Verified& v) { return exact_poses(v.report); })
      .def("witness_json",
           [](const Verified& v) {
             return v.report.witness ? witness_json(*v.report.witness) : std::string();
           })
      .def("svg", &verified_svg);
  m.def("verify", [](const Scene& scene, const VerifyArgs& args) {
    return with_verify_options(args, [&](const VerifyOptions& o) {
      return Verified{verify(scene, o), scene};
    });
  });
  // Verifies of one object, each started from the last cage's arcs (incremental_verifier.hpp).
  py::class_<IncrementalVerifier>(m, "IncrementalVerifier")
      .def(py::init<>())
      .def("verify",
           [](IncrementalVerifier& v, const Scene& scene, const VerifyArgs& args) {
             return with_verify_options(args, [&](const VerifyOptions& o) {
               return Verified{v.verify(scene, o), scene};
             });
           })
      .def_property_readonly("verifies", &IncrementalVerifier::verifies)
      .def_property_readonly("started_from_earlier_arcs",
                             &IncrementalVerifier::started_from_earlier_arcs)
      .def_property_readonly("earlier_escapes_reused",
                             &IncrementalVerifier::earlier_escapes_reused);
}

// Curved outlines (docs/python.md, "Curved outlines"): scenes with path data, drawings and masks
// made into scene text as `cagecheck import` makes them, and verify through inner and outer
// polygons.
void add_curved(py::module_& m) {
  py::class_<CurvedScene>(m, "CurvedScene")
      .def_property_readonly("scene", [](const CurvedScene& c) { return c.scene; })
      .def_property_readonly("has_curves", &CurvedScene::has_curves)
      .def_property_readonly("curve_count", [](const CurvedScene& c) {
        std::size_t n = c.object ? c.object->curves.size() : 0;
        for (const auto& o : c.obstacles) n += o ? o->curves.size() : 0;
        return n;
      });
  m.def("load_curved_scene_file", &load_curved_scene_file, py::arg("path"));
  m.def("parse_curved_scene", &parse_curved_scene_text, py::arg("text"), py::arg("source"));
  m.def("verify_curved",
        [](const CurvedScene& curved, const VerifyArgs& args, const std::string& tolerance) {
          const std::optional<Rational> tol =
              tolerance.empty() ? std::nullopt : std::optional<Rational>(exact(tolerance));
          return with_verify_options(args, [&](const VerifyOptions& o) {
            return Verified{verify_curved(curved, o, tol), curved.scene};
          });
        });
  m.def("svg_drawing_yaml", [](const std::string& text, const std::string& scale,
                               const std::string& units, bool y_down, const std::string& source) {
    auto r = read_svg_drawing(text, SvgImportOptions{exact(scale), units, y_down});
    if (auto* p = std::get_if<SvgDrawingProblem>(&r))
      throw SceneError(source, static_cast<int>(p->line), static_cast<int>(p->column), p->element,
                       p->message);
    return imported_scene_text(std::get<ImportedScene>(r), source);
  });
  // A mask as rows of 0/1 bytes, row 0 at the top.
  m.def("mask_yaml", [](const std::vector<std::string>& rows, const std::string& pixel_size) {
    PixelMask mask{rows.empty() ? 0 : rows[0].size(), rows.size(), {}};
    for (const std::string& row : rows) {
      if (row.size() != mask.width) throw py::value_error("mask: rows of different lengths");
      for (const char c : row) mask.set.push_back(c != 0);
    }
    auto r = mask_scene(mask, exact(pixel_size));
    if (auto* p = std::get_if<PixelRegionProblem>(&r))
      throw py::value_error("mask: pixel (row " + std::to_string(p->row) + ", column " +
                            std::to_string(p->column) + "): " + p->message);
    return imported_scene_text(std::get<ImportedScene>(r), "a mask");
  });
}

// A run over many scenes (python/cagecheck/dask.py): the line `cagecheck batch` (crosscheck)
// writes for one scene.
void add_run_lines(py::module_& m) {
  m.def("generator_families", &generator_families);
  m.def("read_scene_list", &read_scene_list, py::arg("path"));
  m.def("whole_lines", &whole_lines, py::arg("path"));
  // `--resume`: the lines of a file of this run (the same scenes, as (index, path, family, seed),
  // and the same options), or a RuntimeError naming the first line that is not.
  m.def(
      "resumable_scene_numbers",
      [](const std::string& path,
         const std::vector<std::tuple<std::uint64_t, std::string, std::string, std::uint64_t>>& run,
         const std::string& options_json) {
        RunScenes scenes;
        for (const auto& [index, file, family, seed] : run)
          scenes.emplace(index, SceneOrigin{file, family, seed});
        return resumable_scene_numbers(path, scenes, options_json);
      },
      py::arg("path"), py::arg("run"), py::arg("options_json"));
  m.def("batch_options_json",
        [](const VerifyArgs& args) { return verify_options_json(verify_options(args)); });
  m.def("crosscheck_options_json",
        [](const std::string& variant, double dtheta, double time_limit, int max_arcs) {
          return crosscheck_options_json(crosscheck_options(variant, dtheta, time_limit, max_arcs));
        });
  m.def("batch_line", [](std::uint64_t index, const std::string& path, const std::string& family,
                         std::uint64_t seed, const VerifyArgs& args) {
    return with_verify_options(args, [&](const VerifyOptions& o) {
      return batch_line_json(index, SceneOrigin{path, family, seed}, o);
    });
  });
  m.def("crosscheck_line",
        [](std::uint64_t index, const std::string& path, const std::string& family,
           std::uint64_t seed, const std::string& variant, double dtheta, double time_limit,
           int max_arcs) {
          CrosscheckOptions o = crosscheck_options(variant, dtheta, time_limit, max_arcs);
          return library_call([&](const std::atomic<bool>* stop) {
            o.verify.stop = stop;
            return crosscheck_origin_line_json(index, SceneOrigin{path, family, seed}, o);
          });
        });
}

// The text `cagecheck crosscheck` prints for its lines: both confusion matrices, every
// disagreement, and the errors counted.
std::string crosscheck_text(const std::vector<std::string>& lines) {
  CrosscheckTally tally;
  for (const std::string& line : lines) tally.add_line(line);
  return tally.text();
}

void add_other_calls(py::module_& m) {
  m.def("crosscheck_text", &crosscheck_text);
  m.def("decentral", [](const Scene& scene, const std::string& variant, double dtheta) {
    DecentralOptions o;
    o.variant = variant == "min-width" ? DecentralVariant::MinWidth : DecentralVariant::Sampled;
    o.dtheta_degrees = dtheta;
    return library_call([&](const std::atomic<bool>*) {
      return decentral_report_json(decentralized_test(scene, o));
    });
  });
  m.def("slice", [](const Scene& scene, double degrees, double tolerance) {
    return library_call([&](const std::atomic<bool>*) {
      // As `cagecheck slice --theta`: the angle taken modulo a turn before it becomes radians.
      const double radians = degrees == 0 ? 0.0 : std::remainder(degrees, 360.0) * M_PI / 180;
      return std::make_pair(slice_report_json(compute_slice_near(scene, radians, tolerance)),
                            render_svg(scene, rotation_near(radians, tolerance)));
    });
  });
  m.def("validate", [](const Scene& scene, const std::string& witness, const std::string& source,
                       const std::string& threshold) {
    const EscapeWitness w = parse_witness(witness, source);
    std::optional<Rational> d = scene.threshold;
    if (const auto t = threshold_of(threshold)) d = t->distance;
    return library_call([&](const std::atomic<bool>*) {
      const WitnessCheck c = validate_witness(scene, w, d);
      return std::make_pair(c.valid, c.problem);
    });
  });
  m.def("margin",
        [](const Scene& scene, double tolerance, double time_limit, double budget, int jobs) {
          MarginOptions o = search_options<MarginOptions>(tolerance, time_limit, budget, jobs);
          return library_call([&](const std::atomic<bool>* stop) {
            o.verify.stop = stop;
            return margin_report_json(robustness_margin(scene, o), scene);
          });
        });
  m.def("region", [](const Scene& scene, const RegionArgs& args) {
    RegionOptions o = region_options(args);
    return library_call([&](const std::atomic<bool>* stop) {
      o.verify.stop = stop;
      const RegionReport r = caging_region(scene, o);
      if (r.without == Verdict::Invalid)
        throw py::value_error("the object overlaps another robot or an obstacle at its pose");
      return std::make_pair(region_report_json(r), region_svg(scene, r));
    });
  });
  m.def("energy", [](const Scene& scene, const std::string& gx, const std::string& gy,
                     double tolerance, double time_limit, double budget, int jobs) {
    EnergyOptions o = search_options<EnergyOptions>(tolerance, time_limit, budget, jobs);
    o.gravity = Point2{exact(gx), exact(gy)};
    return library_call([&](const std::atomic<bool>* stop) {
      o.verify.stop = stop;
      return energy_report_json(escape_energy(scene, o), std::nullopt);
    });
  });
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "cagecheck's library (use the cagecheck package, not this module)";
  static py::exception<SceneError> scene_error(m, "SceneError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SceneError& e) {
      PyErr_SetString(scene_error.ptr(), e.what());
    }
  });
  add_scene(m);
  add_verify(m);
  add_other_calls(m);
  add_run_lines(m);
  add_curved(m);
}
