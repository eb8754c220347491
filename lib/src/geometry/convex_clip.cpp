#include "geometry/convex_clip.hpp"

namespace cagecheck::detail {

Ring clipped_convex(const Ring& ring, const HalfPlane& h) {
  Ring cut;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2& p = ring[i];
    const Point2& q = ring[(i + 1) % ring.size()];
    const Rational vp = h.value(p);
    const Rational vq = h.value(q);
    if (vp <= 0) cut.push_back(p);
    if ((vp < 0 && vq > 0) || (vp > 0 && vq < 0)) {
      const Rational t = vp / (vp - vq);
      cut.push_back(Point2{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  Ring out;  // a clip through a corner gives it twice
  for (const Point2& p : cut) {
    if (out.empty() || !(out.back() == p)) out.push_back(p);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

}  // namespace cagecheck::detail
