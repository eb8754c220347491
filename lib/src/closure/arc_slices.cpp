#include "closure/arc_slices.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace cagecheck::detail {

ArcSlices::ArcSlices(const Scene& scene, const SliceBuilder& builder, const ArcPartition& partition,
                     const KPoint& start, const std::optional<FT>& threshold_squared,
                     Deadline& deadline, int disc_vertices)
    : builder_(builder),
      partition_(partition),
      start_(start),
      threshold_squared_(threshold_squared),
      deadline_(deadline),
      disc_vertices_(disc_vertices) {
  for (const Robot& r : scene.robots) max_radius_ = std::max(max_radius_, to_double(r.radius));
}

namespace {

bool same_summary(const SliceSummary& a, const SliceSummary& b) {
  if (a.escaping != b.escaping || a.components.size() != b.components.size()) return false;
  for (std::size_t i = 0; i < a.components.size(); ++i) {
    const ComponentSummary& x = a.components[i];
    const ComponentSummary& y = b.components[i];
    if (x.unbounded != y.unbounded || x.farthest_squared != y.farthest_squared) return false;
  }
  return true;
}

}  // namespace

const ArcSlice& ArcSlices::slice(std::size_t arc, ArcModel model) {
  if (arc >= stored_.size()) stored_.resize(arc + 1);
  Stored& s = stored_[arc];
  const auto index = static_cast<std::size_t>(model);
  std::unique_ptr<ArcSlice>& kept = s.slice[index];
  if (!kept) {
    deadline_.check();
    // Robots placed with rounded vertices (rounded_shape.hpp): the exact placement's lazy
    // vertices cost a third of a cage proof, and an arc's sets need only contain (outer) or
    // lie in (inner) F(theta).
    const Arc& a = partition_.arc(arc);
    const int corners = corners_for(a, model);
    SliceModel m{is_inner(model) ? DiscBound::Circumscribed : DiscBound::Inscribed,
                 a.epsilon,
                 corners,
                 {},
                 true};
    if (model == ArcModel::Window || model == ArcModel::InnerWindow) m.window = window_;
    m.spread = a.spread;
    const bool feet = !is_inner(model) && builder_.robots_alone_convex();
    std::vector<RobotFootprint> footprints;
    auto data = std::make_unique<ArcSlice>(
        builder_.segments(a.sample, m, deadline_, feet ? &footprints : nullptr), deadline_);
    if (feet) data->footprints = std::move(footprints);
    data->window = m.window;
    data->boundary = data->arrangement.union_boundary();
    SliceSummary summary;
    summary.components = data->arrangement.components(start_, false);
    for (const ComponentSummary& c : summary.components) {
      summary.escaping.push_back(c.unbounded ||
                                 (threshold_squared_ && c.farthest_squared > *threshold_squared_));
    }
    if (s.summary[index]) {
      // A dropped arrangement built again: the links and searches kept name its components by
      // number, so it must be the one they were made from.
      ++rebuilt_;
      if (s.corners[index] != corners || !same_summary(*s.summary[index], summary))
        throw std::logic_error("arc slices: a rebuilt slice differs from the one dropped");
    } else {
      s.summary[index] = std::move(summary);
      s.corners[index] = corners;
    }
    alive_cells_ += cells(*data);
    kept = std::move(data);
    deadline_.set_reserve(alive_cells_ * teardown_seconds_per_cell_, teardown_seconds_per_cell_);
  }
  return *kept;
}

const SliceSummary& ArcSlices::summary(std::size_t arc, ArcModel model) {
  const auto index = static_cast<std::size_t>(model);
  if (arc >= stored_.size() || !stored_[arc].summary[index]) slice(arc, model);
  return *stored_[arc].summary[index];
}

bool ArcSlices::summarized(std::size_t arc, ArcModel model) const {
  return arc < stored_.size() && stored_[arc].summary[static_cast<std::size_t>(model)];
}

void ArcSlices::adopt_summary(std::size_t arc, ArcModel model, SliceSummary summary) {
  if (arc >= stored_.size()) stored_.resize(arc + 1);
  Stored& s = stored_[arc];
  const auto index = static_cast<std::size_t>(model);
  if (s.summary[index]) {
    if (!same_summary(*s.summary[index], summary))
      throw std::logic_error("arc slices: a slice made in another process differs from this one");
    return;
  }
  s.summary[index] = std::move(summary);
  s.corners[index] = corners_for(partition_.arc(arc), model);
}

bool ArcSlices::holds(std::size_t arc, ArcModel model) const {
  return arc < stored_.size() && stored_[arc].slice[static_cast<std::size_t>(model)];
}

void ArcSlices::drop_geometry(std::size_t arc, ArcModel model) {
  if (arc < stored_.size()) free_slice(stored_[arc].slice[static_cast<std::size_t>(model)]);
}

std::set<std::size_t> ArcSlices::double_disc_vertices() {
  disc_vertices_ *= 2;
  std::set<std::size_t> changed;
  for (std::size_t arc = 0; arc < stored_.size(); ++arc) {
    Stored& s = stored_[arc];
    for (std::size_t model = 0; model < kModels; ++model) {
      if (!s.summary[model]) continue;
      if (corners_for(partition_.arc(arc), static_cast<ArcModel>(model)) != s.corners[model]) {
        free_slice(s.slice[model]);
        s.summary[model].reset();
        changed.insert(arc);
      }
    }
  }
  return changed;
}

void ArcSlices::release(std::size_t arc) {
  if (arc >= stored_.size()) return;
  for (auto& s : stored_[arc].slice) free_slice(s);
  for (auto& s : stored_[arc].summary) s.reset();
}

double ArcSlices::cells(const ArcSlice& s) {
  return static_cast<double>(s.arrangement.vertices() + s.arrangement.edges() +
                             s.arrangement.faces());
}

// Frees a slice, measuring how long freeing takes per arrangement cell (for the reserve).
void ArcSlices::free_slice(std::unique_ptr<ArcSlice>& s) {
  if (!s) return;
  const double n = cells(*s);
  const auto t0 = std::chrono::steady_clock::now();
  s.reset();
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  alive_cells_ -= n;
  if (n > 10000)
    teardown_seconds_per_cell_ = std::max(0.5 * teardown_seconds_per_cell_, 1.5 * spent / n);
  deadline_.set_reserve(alive_cells_ * teardown_seconds_per_cell_, teardown_seconds_per_cell_);
}

// Disc polygon corners for an arc: an inscribed (circumscribed) polygon of any size keeps the
// outer (inner) set a superset (subset), so the count only sets how tight the models are. An
// arc's model already gives away epsilon around the body's corners; along the sides of a
// rotation core or swept hull, which lose far less, the polygon reaches the circle exactly
// (slice_builder.cpp), so the count need only keep the polygon's own error r (1 - cos(pi / m))
// below an eighth of epsilon for the largest modelled radius: more corners only add segments.
// A power of two from 8 up to the current refinement's count (robot shapes are cached by it);
// doubling that count rebuilds only the slices whose count it changes.
int ArcSlices::corners_for(const Arc& arc, ArcModel model) const {
  if (arc.epsilon <= 0) return disc_vertices_;
  const double e = to_double(arc.epsilon);
  const double r = arc.spread ? max_radius_ : is_inner(model) ? max_radius_ + e : max_radius_ - e;
  if (r <= 0) return disc_vertices_;  // every robot shrunk away: nothing to draw
  int m = 8;
  while (m < disc_vertices_ && r * (1 - std::cos(M_PI / m)) > e / 8) m *= 2;
  return std::min(m, disc_vertices_);
}

}  // namespace cagecheck::detail
