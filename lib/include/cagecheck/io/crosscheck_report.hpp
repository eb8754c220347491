// The report of `crosscheck` (docs/crosscheck.md, docs/cli.md): one JSON line per scene (what a
// worker process hands back, and what --json prints), the tally of those lines and its summary,
// and the files a disagreement is kept as.
#pragma once

#include <cagecheck/decentral/crosscheck.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// Where a kept disagreement was written (empty: not written).
struct KeptFiles {
  std::string scene;
  std::string picture;
};

/// Scene number `index`'s line: name, both answers, verify's seconds and arcs (reason when
/// undecided), the disagreement's kind or null, and for a kept disagreement its size and files.
std::string crosscheck_line_json(std::size_t index, const std::string& name,
                                 const CrosscheckRecord& record, const KeptDisagreement* kept,
                                 const KeptFiles& files);
/// The line of a scene that could not be read or checked.
std::string crosscheck_error_line_json(std::size_t index, const std::string& what);

/// A kept disagreement's scene file: a comment with both answers, then the scene.
std::string disagreement_scene_file(const KeptDisagreement& kept);
/// Its picture: the world beside the slice at the start pose, both answers in the caption.
std::string disagreement_picture(const KeptDisagreement& kept);

/// Lines of crosscheck_line_json counted. Scenes outside the decentralized test's
/// preconditions are counted apart: the test's answer means nothing there, and mixing them in
/// would blame or credit it for scenes it does not claim.
class CrosscheckTally {
 public:
  /// Counts one line; returns the error of an error line.
  std::optional<std::string> add_line(const std::string& line);
  std::size_t errors() const { return errors_; }
  /// The summary line of --json: `scenes` asked for, numbered from `first`, `finished` done.
  std::string summary_json(std::size_t scenes, std::size_t first, std::size_t finished) const;
  /// Both matrices and every disagreement, for people.
  std::string text() const;

 private:
  ConfusionMatrix inside_;
  ConfusionMatrix outside_;
  std::vector<std::pair<std::size_t, std::string>> disagreements_;  // scene index, line
  std::size_t errors_ = 0;
};

}  // namespace cagecheck
