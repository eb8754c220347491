// The slice's free area against an independent computation (issue 5): CGAL's own convex
// decomposition, minkowski_sum_2 of convex pieces and Boolean set operations (Polygon_set_2) on
// the same robot and obstacle polygons, none of which cagecheck's slice code uses. The free
// component holding the start must have exactly the same area.
#include "support/property_support.hpp"

#include <cagecheck/geometry/disc_polygon.hpp>
#include <cagecheck/slice/free_slice.hpp>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_triangulation_decomposition_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <algorithm>
#include <cmath>
#include <list>

using namespace cagecheck;
using cagecheck::testing::generated_scenes;
using cagecheck::testing::property;

namespace {

using K = CGAL::Epeck;
using P2 = K::Point_2;
using Polygon = CGAL::Polygon_2<K>;
using PolygonWH = CGAL::Polygon_with_holes_2<K>;

P2 point(const Rational& x, const Rational& y) {
  return P2(K::FT(x), K::FT(y));
}

Polygon polygon_of(const Ring& ring, const Point2& minus) {
  Polygon p;
  for (const Point2& v : ring) p.push_back(point(v.x - minus.x, v.y - minus.y));
  if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
  return p;
}

std::list<Polygon> convex_pieces(const PolygonWH& polygon) {
  std::list<Polygon> pieces;
  CGAL::Polygon_triangulation_decomposition_2<K>()(polygon, std::back_inserter(pieces));
  return pieces;
}

// -R p for each vertex (a half turn composed with R: orientation is kept).
Polygon turned(const Polygon& p, const ExactRotation& r, bool negate) {
  const K::FT c(r.cos), s(r.sin);
  Polygon out;
  for (const P2& v : p.vertices()) {
    const K::FT x = c * v.x() - s * v.y(), y = s * v.x() + c * v.y();
    out.push_back(negate ? P2(-x, -y) : P2(x, y));
  }
  return out;
}

Polygon translated(const Polygon& p, const Point2& t) {
  Polygon out;
  for (const P2& v : p.vertices()) out.push_back(P2(v.x() + K::FT(t.x), v.y() + K::FT(t.y)));
  return out;
}

// Area of the free component holding `start`, or empty when it is unbounded: the innermost hole
// of the union that holds it (holes holding it are nested: the smallest), minus the outer areas of
// the union's pieces lying in that hole (those lying inside another such piece go with it).
std::optional<Rational> free_area_at(const CGAL::Polygon_set_2<K>& obstacles, const P2& start) {
  std::vector<PolygonWH> parts;
  obstacles.polygons_with_holes(std::back_inserter(parts));
  const Polygon* innermost = nullptr;
  for (const PolygonWH& part : parts) {
    for (const Polygon& hole : part.holes()) {
      if (hole.bounded_side(start) != CGAL::ON_BOUNDED_SIDE) continue;
      if (!innermost || CGAL::abs(hole.area()) < CGAL::abs(innermost->area())) innermost = &hole;
    }
  }
  if (!innermost) return std::nullopt;
  K::FT area = CGAL::abs(innermost->area());
  std::vector<const Polygon*> inside;
  for (const PolygonWH& other : parts) {
    if (other.is_unbounded()) continue;
    if (innermost->bounded_side(other.outer_boundary()[0]) == CGAL::ON_BOUNDED_SIDE)
      inside.push_back(&other.outer_boundary());
  }
  for (const Polygon* q : inside) {
    const bool nested = std::any_of(inside.begin(), inside.end(), [&](const Polygon* o) {
      return o != q && o->bounded_side((*q)[0]) == CGAL::ON_BOUNDED_SIDE;
    });
    if (!nested) area -= CGAL::abs(q->area());
  }
  return Rational(area.exact());
}

// The C-obstacles of one slice model, built independently of cagecheck's slice code.
std::optional<Rational> independent_free_area(const Scene& scene, const ExactRotation& r,
                                              int vertices, DiscBound bound) {
  PolygonWH body(polygon_of(scene.object.outer, scene.reference));
  for (const Ring& h : scene.object.holes) {
    Polygon hole = polygon_of(h, scene.reference);
    hole.reverse_orientation();
    body.add_hole(hole);
  }
  std::vector<Polygon> reflected;  // -R (piece of the body)
  for (const Polygon& piece : convex_pieces(body)) reflected.push_back(turned(piece, r, true));
  CGAL::Polygon_set_2<K> covered;
  std::vector<PolygonWH> sums;
  for (const Robot& robot : scene.robots) {
    const Polygon disc =
        turned(polygon_of(disc_polygon(robot.radius, vertices, bound), Point2{0, 0}), r, false);
    for (const Polygon& piece : reflected) sums.push_back(CGAL::minkowski_sum_2(piece, disc));
    for (PolygonWH& s : sums) {
      if (s.holes_begin() != s.holes_end()) throw std::logic_error("a convex sum with a hole");
    }
    for (const PolygonWH& s : sums) covered.join(translated(s.outer_boundary(), robot.center));
    sums.clear();
  }
  for (const Obstacle& o : scene.obstacles) {
    for (const Polygon& part : convex_pieces(PolygonWH(polygon_of(o.vertices, Point2{0, 0})))) {
      for (const Polygon& piece : reflected)
        covered.join(CGAL::minkowski_sum_2(part, piece).outer_boundary());
    }
  }
  return free_area_at(covered, point(scene.reference.x, scene.reference.y));
}

}  // namespace

TEST_CASE("properties: the slice's free area equals an independent Boolean computation",
          "[property][area]") {
  property("free area at an exact orientation, both disc bounds", 20, [] {
    const Scene scene = *generated_scenes();
    const ExactRotation r = cagecheck::testing::pythagorean_rotation();
    SliceOptions options;
    options.max_disc_vertices = 32;  // one model each: the polygons the comparison rebuilds
    const SliceReport slice = compute_slice(scene, r, options);
    RC_PRE(!slice.penetrating());
    for (const SliceBound* bound : {&slice.outer, &slice.inner}) {
      const std::optional<Rational> expected =
          independent_free_area(scene, r, bound->disc_vertices, bound->disc);
      RC_CLASSIFY(expected.has_value(), "bounded");
      RC_ASSERT(bound->component.start_free);
      RC_ASSERT(bound->component.area.has_value() == expected.has_value());
      if (expected) RC_ASSERT(*bound->component.area == *expected);
    }
  });
}
