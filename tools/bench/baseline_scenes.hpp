// The scenes of the baseline comparison (issue 7, item 2): the paper's scenarios, rings around
// star-shaped objects (the generator's `star` family), narrow-passage escapes and a
// rotation-limited cage.
#pragma once

#include <cagecheck/scene/scene.hpp>

#include <string>
#include <vector>

namespace cagecheck::bench {

struct NamedScene {
  std::string name;
  Scene scene;
};

/// A C-shaped object (a 4 x 4 square with a 3 x 3 cavity) around one robot of radius 1/2 at the
/// cavity's centre, with a slot in its right wall `1 + margin` robot diameters wide: the object
/// escapes only by sliding so that the robot passes through the slot, a passage `margin`
/// diameters wider than the robot.
Scene narrow_passage(double margin);

/// A star-shaped object, radius 1 + 0.3 cos(5 a) sampled at `vertices` angles (4 decimals,
/// exact), inside `robots` equal robots evenly spaced on a ring clear of it at every orientation,
/// the gaps between neighbours narrower than the star (about 0.8, or the robots overlap): a cage
/// whose size is set by two numbers (the scaling benchmarks).
Scene ring_scene(int robots, int vertices);

/// Like ring_scene, but from the size where ring_scene's gaps narrow below 0.8 (9 robots on; its
/// robots overlap from 46 on) the ring widens so that neighbours keep a gap of 0.8 between their
/// discs (radius 0.1): formations robots can actually take, where each robot's C-obstacle meets
/// only a few neighbours' instead of nearly all of them.
Scene spread_ring_scene(int robots, int vertices);

/// A robot of radius 1/2 in the 2x2 hole of a square plate: the plate's reference point (the
/// hole's centre) reaches (1 - 1/2) sqrt 2 from its start (the robot in a corner of the hole, the
/// plate turned any way about it), so a threshold `ratio` times that reach cages it when
/// ratio >= 1 (the decisiveness and the two-process benchmarks).
Scene hole_scene(double ratio);

/// The comparison's scenes: the paper's, two bars, three narrow passages, `star_scenes` generated
/// stars and four generated escapes the first partition does not decide; `data_dir` holds
/// data/paper and data/examples.
std::vector<NamedScene> baseline_scenes(const std::string& data_dir, int star_scenes);

/// Every scene file (YAML, JSON) in the folders `dirs` of `data_dir`, sorted by path.
std::vector<std::string> corpus_files(const std::string& data_dir,
                                      const std::vector<std::string>& dirs);
/// "folder/file" of a corpus file's path (how the tables name it).
std::string corpus_name(const std::string& path);

}  // namespace cagecheck::bench
