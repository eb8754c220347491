#include "grid_baseline.hpp"

#include <chrono>
#include <cmath>
#include <vector>

namespace cagecheck::bench {

GridResult grid_flood_fill(const PoseChecker& checker, int nxy, int nt) {
  const auto started = std::chrono::steady_clock::now();
  GridResult out;
  const Vec2 p0 = checker.start();
  const double reach = checker.escape_radius();
  const double half = 1.05 * reach;
  const double step = 2 * half / nxy;
  const std::size_t n = static_cast<std::size_t>(nxy) * nxy * nt;
  out.cells = n;
  auto index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * nxy + j) * nxy + i;
  };
  auto centre = [&](int i) { return -half + (i + 0.5) * step; };
  // Cells are tested lazily, when the fill reaches them: 0 untested, 1 free, 2 blocked.
  std::vector<unsigned char> state(n, 0);
  std::vector<unsigned char> seen(n, 0);
  auto is_free = [&](int i, int j, int k) {
    unsigned char& s = state[index(i, j, k)];
    if (s == 0) {
      s = checker.free(p0.x + centre(i), p0.y + centre(j), 2 * M_PI * k / nt) ? 1 : 2;
      if (s == 1) ++out.free_cells;
    }
    return s == 1;
  };
  const int i0 = nxy / 2, j0 = nxy / 2;  // the start lies on the corner of four cells: take one
  std::vector<std::size_t> queue{index(i0, j0, 0)};
  seen[queue.front()] = 1;  // the start pose itself is free (scene validity)
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const std::size_t c = queue[q];
    const int i = static_cast<int>(c % nxy), j = static_cast<int>((c / nxy) % nxy),
              k = static_cast<int>(c / (static_cast<std::size_t>(nxy) * nxy));
    if (std::hypot(centre(i), centre(j)) > reach) {
      out.escapes = true;
      break;
    }
    const int di[6] = {1, -1, 0, 0, 0, 0}, dj[6] = {0, 0, 1, -1, 0, 0}, dk[6] = {0, 0, 0, 0, 1, -1};
    for (int m = 0; m < 6; ++m) {
      const int a = i + di[m], b = j + dj[m], t = (k + dk[m] + nt) % nt;
      if (a < 0 || b < 0 || a >= nxy || b >= nxy) continue;
      const std::size_t e = index(a, b, t);
      if (seen[e] || !is_free(a, b, t)) continue;
      seen[e] = 1;
      queue.push_back(e);
    }
  }
  out.reached = queue.size();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace cagecheck::bench
