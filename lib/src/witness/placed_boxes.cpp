#include "witness/placed_boxes.hpp"

#include <algorithm>

namespace cagecheck::detail {

EnclosedPoint EnclosedPoint::of(const Point2& p) {
  return {DoubleInterval::of(p.x), DoubleInterval::of(p.y)};
}

std::vector<CertifiedBox> placed_boxes(const std::vector<std::vector<EnclosedPoint>>& body,
                                       const ExactRotation& r, const Point2& at) {
  const DoubleInterval c = DoubleInterval::of(r.cos), s = DoubleInterval::of(r.sin);
  const EnclosedPoint p = EnclosedPoint::of(at);
  std::vector<CertifiedBox> boxes;
  boxes.reserve(body.size());
  for (const std::vector<EnclosedPoint>& t : body) {
    CertifiedBox box;
    for (const EnclosedPoint& v : t) {
      const DoubleInterval x = c * v.x - s * v.y + p.x;
      const DoubleInterval y = s * v.x + c * v.y + p.y;
      box.xlo = std::min(box.xlo, x.lo);
      box.ylo = std::min(box.ylo, y.lo);
      box.xhi = std::max(box.xhi, x.hi);
      box.yhi = std::max(box.yhi, y.hi);
    }
    boxes.push_back(box);
  }
  return boxes;
}

}  // namespace cagecheck::detail
