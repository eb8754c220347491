// `cagecheck import`: an SVG drawing or a PNG mask into a scene file (docs/cli.md, "import").
// The scene is read back and flattened before anything is written, so a file that verify would
// refuse is never written; its problem is told at the drawing's element.
#include "command.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"

#include <cagecheck/io/mask_image.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/svg_drawing.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace cagecheck::cli {
namespace {

struct ImportArgs {
  std::string input;
  std::string output;
  std::string pixel_size;
  bool dark_object = false;
  std::string units;
  std::string scale = "1";
  bool y_down = false;
  std::string flatten_tolerance;
  std::string name;
};

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in.gcount() == 8 && std::string(magic, 8) == "\x89PNG\r\n\x1a\n";
}

// The scene of the input, or the exit code after the error is printed.
std::variant<ImportedScene, int> imported(const ImportArgs& args) {
  const std::string& in = args.input;
  if (is_png(in)) {
    if (args.pixel_size.empty()) {
      std::cerr << "cagecheck import: a mask image needs --pixel-size (the width of a pixel in "
                   "scene units)\n";
      return kExitUsage;
    }
    std::optional<Rational> size;
    if (std::string problem; !positive_exact("--pixel-size", args.pixel_size, size, problem)) {
      std::cerr << "cagecheck import: " << problem << "\n";
      return kExitUsage;
    }
    auto mask = read_png_mask(
        in, args.dark_object ? MaskPolarity::dark_object : MaskPolarity::light_object);
    if (auto* p = std::get_if<std::string>(&mask)) {
      std::cerr << "error: " << *p << "\n";
      return kExitInvalidInput;
    }
    auto scene = mask_scene(std::get<PixelMask>(mask), *size);
    if (auto* p = std::get_if<PixelRegionProblem>(&scene)) {
      std::cerr << "error: " << in << ": pixel (column " << p->column << ", row " << p->row
                << " from the top left): " << p->message << "\n";
      return kExitInvalidInput;
    }
    return std::get<ImportedScene>(scene);
  }
  std::ifstream file(in, std::ios::binary);
  if (!file) {
    std::cerr << "error: " << in << ": cannot read the file\n";
    return kExitInvalidInput;
  }
  std::ostringstream text;
  text << file.rdbuf();
  SvgImportOptions options;
  std::optional<Rational> scale;
  std::string problem;
  // Unlike the optional numbers, --scale has a value always ("" is no number).
  if (positive_exact("--scale", args.scale, scale, problem) && !scale)
    problem = "--scale must be a positive number, found ''";
  if (!problem.empty()) {
    std::cerr << "cagecheck import: " << problem << "\n";
    return kExitUsage;
  }
  options.scale = *scale;
  options.units = args.units;
  options.y_down = args.y_down;
  auto scene = read_svg_drawing(text.str(), options);
  if (auto* p = std::get_if<SvgDrawingProblem>(&scene)) {
    std::cerr << "error: " << in << ":" << p->line << ":" << p->column << ": "
              << (p->element.empty() ? "" : p->element + ": ") << p->message << "\n";
    return kExitInvalidInput;
  }
  return std::get<ImportedScene>(scene);
}

// The drawing's element behind a scene element ("obstacles[2]"), for an error about it.
std::string drawn_as(const ImportedScene& scene, const std::string& element) {
  if (element.rfind("object", 0) == 0) return scene.object_element;
  for (std::size_t i = 0; i < scene.obstacle_elements.size(); ++i)
    if (element.rfind("obstacles[" + std::to_string(i) + "]", 0) == 0)
      return scene.obstacle_elements[i];
  return "";
}

int run_import(const ImportArgs& args) {
  auto result = imported(args);
  if (auto* code = std::get_if<int>(&result)) return *code;
  ImportedScene scene = std::get<ImportedScene>(result);
  std::optional<Rational> tolerance;
  if (std::string problem; !flatten_tolerance(args.flatten_tolerance, tolerance, problem)) {
    std::cerr << "cagecheck import: " << problem << "\n";
    return kExitUsage;
  }
  if (tolerance) scene.flatten_tolerance = tolerance;
  if (!args.name.empty()) scene.name = args.name;
  if (scene.name.empty()) scene.name = std::filesystem::path(args.input).stem().string();
  const std::string source = std::filesystem::path(args.input).filename().string();
  const std::string text = imported_scene_text(scene, source);
  try {
    const CurvedScene read = parse_curved_scene_text(text, "the imported scene");
    (void)read;
  } catch (const SceneError& e) {
    const std::string drawn = drawn_as(scene, e.element());
    std::cerr << "error: " << args.input << ": "
              << (drawn.empty() ? e.element() : drawn + ", the scene's " + e.element()) << ": "
              << e.message() << "\n";
    return kExitInvalidInput;
  }
  write_or_print(text, args.output);
  std::cerr << "imported " << source << ": the object ("
            << (scene.object_element.empty() ? "the mask" : scene.object_element) << "), "
            << scene.obstacles.size() << " obstacle(s), " << scene.robots.size() << " robot(s)"
            << (args.output.empty() ? "" : " into " + args.output) << "\n";
  return kExitOk;
}

}  // namespace

Command add_import_command(CLI::App& app) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "import", "Make a scene file from an SVG drawing or a PNG mask of the object");
  cmd->add_option("input", args->input,
                  "SVG drawing (object: id 'object' or the largest filled shape; robots: "
                  "<circle>; obstacles: the other filled shapes; reference: <circle "
                  "id=\"reference\">) or PNG mask")
      ->required();
  cmd->add_option("-o,--output", args->output, "Scene file to write (default: standard output)");
  cmd->add_option("--pixel-size", args->pixel_size,
                  "PNG: the width of a pixel in scene units (exact; required)");
  cmd->add_flag("--dark-object", args->dark_object,
                "PNG without transparency: the dark pixels are the object (default: the light "
                "ones)");
  cmd->add_option("--units", args->units,
                  "SVG: scene units m, cm, mm or in, from the root's width and viewBox (default: "
                  "the drawing's user units)");
  cmd->add_option("--scale", args->scale, "SVG: scene units per drawing unit (exact; default 1)");
  cmd->add_flag("--y-down", args->y_down,
                "SVG: keep its y axis pointing down (default: mirrored, so that y points up)");
  cmd->add_option("--flatten-tolerance", args->flatten_tolerance,
                  "Written as the scene's flatten_tolerance (default: none for SVG, two pixels "
                  "for PNG)");
  cmd->add_option("--name", args->name,
                  "The scene's name (default: the SVG's <title> or the "
                  "file's name)");
  return {cmd, [args] { return run_import(*args); }};
}

}  // namespace cagecheck::cli
