#include "closure/escape_planner.hpp"

#include <algorithm>
#include <cmath>

namespace cagecheck::detail {
namespace {

// Deeper than this, a motion's halves are not split again: it counts as blocked (the clearance
// there is within rounding of the margin, or the motion is far longer than the range).
constexpr int kMaxMotionDepth = 12;
// A new goal pose every this many samples: the goal region is a whole circle of positions and
// orientations, one root alone would make the goal tree a bush around one place.
constexpr int kSamplesPerGoal = 32;
// Clearances are measured up to this share of the object's radius only: robots farther away are
// skipped at once (most of them, at most poses), and a motion of up to twice it still passes
// whole.
constexpr double kClearanceCap = 0.25;
// About as long as one clearance evaluation among a few robots.
constexpr std::size_t kComparisonsPerEvaluation = 16;

double wrapped(double angle) {
  return angle - 2 * M_PI * std::round(angle / (2 * M_PI));
}

PlannedPose between(const PlannedPose& a, const PlannedPose& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.theta + t * wrapped(b.theta - a.theta)};
}

// How far any point of the object moves along the straight motion from a to b (rho: its radius
// about the reference point): |dp| + rho |dtheta|, the bound the clearance test uses.
double sweep(const PlannedPose& a, const PlannedPose& b, double rho) {
  return std::hypot(b.x - a.x, b.y - a.y) + rho * std::fabs(wrapped(b.theta - a.theta));
}

}  // namespace

EscapePlanner::EscapePlanner(FloatModel model, double escape_radius, double margin,
                             std::uint64_t seed)
    : model_(std::move(model)),
      escape_radius_(escape_radius),
      margin_(margin),
      // OMPL's default range for RRT-Connect: a fifth of the space's extent.
      range_(0.2 * 2 * escape_radius),
      cap_(kClearanceCap * model_.rho),
      state_(seed),
      start_tree_{{}, PoseIndex(model_.rho)},
      goal_tree_{{}, PoseIndex(model_.rho)} {}

void EscapePlanner::Tree::add(const Node& n) {
  index.add(n.pose.x, n.pose.y, wrapped(n.pose.theta));
  nodes.push_back(n);
}

// splitmix64: the same stream on every machine, no library distributions.
double EscapePlanner::uniform() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1p-53;
}

PlannedPose EscapePlanner::sample() {
  const double x = (2 * uniform() - 1) * escape_radius_;
  const double y = (2 * uniform() - 1) * escape_radius_;
  return {x, y, (2 * uniform() - 1) * M_PI};
}

double EscapePlanner::distance(const PlannedPose& a, const PlannedPose& b) const {
  return std::hypot(std::hypot(b.x - a.x, b.y - a.y), model_.rho * wrapped(b.theta - a.theta));
}

// The search's comparisons count against the budget too (kComparisonsPerEvaluation of them for
// one clearance evaluation): where the trees fill a cage, most samples lie outside it and cost a
// search and a single evaluation.
std::size_t EscapePlanner::nearest(const Tree& tree, const PlannedPose& q) {
  const std::size_t n = tree.index.nearest(q.x, q.y, wrapped(q.theta), compared_);
  spent_ += static_cast<std::int64_t>(compared_ / kComparisonsPerEvaluation);
  compared_ %= kComparisonsPerEvaluation;
  return n;
}

double EscapePlanner::clearance(const PlannedPose& p) const {
  return model_.clearance_at({p.x, p.y}, p.theta);
}

double EscapePlanner::evaluate(const PlannedPose& p) {
  ++spent_;
  return model_.clearance_at({p.x, p.y}, p.theta, cap_);
}

// Every point of the object moves at most sweep() along the motion and the clearance changes no
// faster than the points move, so the clearance stays at least (ca + cb - sweep) / 2 all along:
// when that is the margin, the motion keeps it; otherwise its halves are tested.
bool EscapePlanner::motion_free(const PlannedPose& a, double ca, const PlannedPose& b, double cb,
                                int depth) {
  if ((ca + cb - sweep(a, b, model_.rho)) / 2 >= margin_) return true;
  if (depth >= kMaxMotionDepth) return false;
  const PlannedPose m = between(a, b, 0.5);
  const double cm = evaluate(m);
  if (cm < margin_) return false;
  return motion_free(a, ca, m, cm, depth + 1) && motion_free(m, cm, b, cb, depth + 1);
}

EscapePlanner::Step EscapePlanner::extend(Tree& tree, const PlannedPose& target) {
  const std::size_t n = nearest(tree, target);
  const Node from = tree.nodes[n];
  const double d = distance(from.pose, target);
  const bool reaches = d <= range_;
  const PlannedPose to = between(from.pose, target, reaches ? 1 : range_ / d);
  const double c = evaluate(to);
  if (c < margin_ || !motion_free(from.pose, from.clearance, to, c, 0)) return Step::Trapped;
  tree.add(Node{to, static_cast<int>(n), c});
  return reaches ? Step::Reached : Step::Advanced;
}

// A goal pose: the reference point a little beyond the escape radius in a random direction, at
// a random orientation, kept if it has the margin.
void EscapePlanner::add_goal() {
  const double direction = 2 * M_PI * uniform();
  const double radius = escape_radius_ * (1 + 1e-6) + margin_;
  const PlannedPose goal{radius * std::cos(direction), radius * std::sin(direction),
                         (2 * uniform() - 1) * M_PI};
  const double c = evaluate(goal);
  if (c >= margin_) goal_tree_.add(Node{goal, -1, c});
}

std::optional<std::vector<PlannedPose>> EscapePlanner::grow(std::int64_t evaluations,
                                                            const Deadline& deadline,
                                                            std::optional<double> margin) {
  if (margin) margin_ = std::min(margin_, *margin);
  if (found_) return found_;
  if (start_tree_.nodes.empty()) {
    // A start within the margin of a contact has no room for the plan's first motion: nothing
    // is planned (until a smaller margin; contacts are released elsewhere).
    const PlannedPose start{};
    const double c = evaluate(start);
    if (c < margin_) return std::nullopt;
    start_tree_.add(Node{start, -1, c});
  }
  budget_ += evaluations;
  for (std::int64_t iteration = 0; spent_ < budget_; ++iteration) {
    if (iteration % 32 == 0) deadline.check();
    if (goal_tree_.nodes.empty() || iteration % kSamplesPerGoal == 0) {
      add_goal();
      if (goal_tree_.nodes.empty()) continue;
    }
    const bool from_start = iteration % 2 == 0;
    Tree& grown = from_start ? start_tree_ : goal_tree_;
    Tree& other = from_start ? goal_tree_ : start_tree_;
    if (extend(grown, sample()) == Step::Trapped) continue;
    // Connect: the other tree straight towards the new node, as far as it goes.
    const PlannedPose target = grown.nodes.back().pose;
    Step step = Step::Advanced;
    while (step == Step::Advanced) step = extend(other, target);
    if (step != Step::Reached) continue;
    const std::size_t a = grown.nodes.size() - 1, b = other.nodes.size() - 1;
    found_ = shortcut(from_start ? path_between(a, b) : path_between(b, a));
    return found_;
  }
  return std::nullopt;
}

// The start tree's chain to `start_node` then the goal tree's from `goal_node` to its root, with
// the angles unwrapped along the path (each motion turns the short way) and the pose the two
// trees share kept once.
std::vector<PlannedPose> EscapePlanner::path_between(std::size_t start_node,
                                                     std::size_t goal_node) const {
  std::vector<PlannedPose> path;
  const auto& from_start = start_tree_.nodes;
  const auto& from_goal = goal_tree_.nodes;
  for (int i = static_cast<int>(start_node); i >= 0;
       i = from_start[static_cast<std::size_t>(i)].parent)
    path.push_back(from_start[static_cast<std::size_t>(i)].pose);
  std::reverse(path.begin(), path.end());
  for (int i = from_goal[goal_node].parent; i >= 0;
       i = from_goal[static_cast<std::size_t>(i)].parent)
    path.push_back(from_goal[static_cast<std::size_t>(i)].pose);
  for (std::size_t i = 1; i < path.size(); ++i)
    path[i].theta = path[i - 1].theta + wrapped(path[i].theta - path[i - 1].theta);
  return path;
}

// Random shortcuts between poses of the path, each kept where its straight motion keeps the
// margin; the angles unwrapped again along what is left.
std::vector<PlannedPose> EscapePlanner::shortcut(std::vector<PlannedPose> path) {
  const std::size_t tries = std::min<std::size_t>(200, 2 * path.size());
  for (std::size_t k = 0; k < tries && path.size() > 2; ++k) {
    std::size_t i = static_cast<std::size_t>(uniform() * static_cast<double>(path.size()));
    std::size_t j = static_cast<std::size_t>(uniform() * static_cast<double>(path.size()));
    if (i > j) std::swap(i, j);
    if (j < i + 2) continue;
    if (motion_free(path[i], evaluate(path[i]), path[j], evaluate(path[j]), 0))
      path.erase(path.begin() + static_cast<std::ptrdiff_t>(i + 1),
                 path.begin() + static_cast<std::ptrdiff_t>(j));
  }
  for (std::size_t i = 1; i < path.size(); ++i)
    path[i].theta = path[i - 1].theta + wrapped(path[i].theta - path[i - 1].theta);
  return path;
}

}  // namespace cagecheck::detail
