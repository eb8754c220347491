// A library user's program: reads a scene file, verifies it, and prints the verdict and, for an
// escape, whether the independent validator accepts the witness again. Uses only installed
// public headers.
#include <cagecheck/cagecheck.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENE\n");
    return 64;
  }
  try {
    const cagecheck::Scene scene = cagecheck::load_scene_file(argv[1]);
    const cagecheck::VerifyReport report = cagecheck::verify(scene);
    std::printf("%s\n", cagecheck::verdict_name(report.verdict));
    if (report.witness) {
      const cagecheck::WitnessCheck check =
          cagecheck::validate_witness(scene, *report.witness, report.threshold);
      std::printf("witness %s\n", check.valid ? "valid" : "rejected");
    }
    return cagecheck::verdict_exit_code(report.verdict);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
}
