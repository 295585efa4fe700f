// Joint places: the product of maps on aligned grids, and the arm assignment for several
// objects whose product has the largest maximum.
#include <algorithm>
#include <cmath>

#include "learning/arplace.hpp"

namespace arplan::learning {

namespace {

// The offset in cells of `b`'s origin from `a`'s, or an error when the grids do not align.
Eigen::Vector2i cell_offset(const ProbabilityMap& a, const ProbabilityMap& b, size_t index) {
  const double res = a.resolution();
  if (std::abs(b.resolution() - res) > 1e-9 * res)
    throw ArplaceError("product: map " + std::to_string(index) + " has resolution " +
                       std::to_string(b.resolution()) + " m, map 0 has " + std::to_string(res) +
                       " m");
  const Eigen::Vector2d cells = (b.origin() - a.origin()) / res;
  const Eigen::Vector2d rounded = cells.array().round();
  if ((cells - rounded).cwiseAbs().maxCoeff() > 1e-6)
    throw ArplaceError(
        "product: map " + std::to_string(index) +
        "'s grid is not aligned to map 0's (origins differ by a fraction of a cell)");
  return rounded.cast<int>();
}

}  // namespace

ProbabilityMap product(const std::vector<const ProbabilityMap*>& maps) {
  if (maps.empty()) throw ArplaceError("product: no maps");
  for (size_t i = 0; i < maps.size(); ++i)
    if (!maps[i] || maps[i]->empty())
      throw ArplaceError("product: map " + std::to_string(i) + " is empty");
  const ProbabilityMap& first = *maps[0];
  // The shared rectangle, in cells of the first map's grid.
  int x0 = 0, y0 = 0, x1 = first.nx(), y1 = first.ny();
  std::vector<Eigen::Vector2i> offsets;
  for (size_t i = 0; i < maps.size(); ++i) {
    const Eigen::Vector2i o = cell_offset(first, *maps[i], i);
    offsets.push_back(o);
    x0 = std::max(x0, o.x());
    y0 = std::max(y0, o.y());
    x1 = std::min(x1, o.x() + maps[i]->nx());
    y1 = std::min(y1, o.y() + maps[i]->ny());
  }
  if (x0 >= x1 || y0 >= y1) throw ArplaceError("product: the maps do not overlap");
  ProbabilityMap out(first.centre(x0, y0), first.resolution(), x1 - x0, y1 - y0);
  out.heading = first.heading;
  std::fill(out.cells().begin(), out.cells().end(), 1.0f);
  for (size_t i = 0; i < maps.size(); ++i) {
    const ProbabilityMap& m = *maps[i];
    const int sx = x0 - offsets[i].x(), sy = y0 - offsets[i].y();
    for (int iy = 0; iy < out.ny(); ++iy) {
      const float* s = &m.cells()[static_cast<size_t>(iy + sy) * m.nx() + sx];
      float* d = &out.cells()[static_cast<size_t>(iy) * out.nx()];
      for (int ix = 0; ix < out.nx(); ++ix) d[ix] *= s[ix];
    }
  }
  return out;
}

JointPlace merge_objects(const std::vector<std::vector<const ProbabilityMap*>>& per_object) {
  const Arm arms[2] = {Arm::Left, Arm::Right};
  const size_t n = per_object.size();
  if (n == 0) throw ArplaceError("merge: no objects");
  if (n > 2)
    throw ArplaceError("merge: " + std::to_string(n) + " objects but the robot has 2 arms");
  for (size_t i = 0; i < n; ++i)
    if (per_object[i].size() != 2)
      throw ArplaceError("merge: object " + std::to_string(i) + " has " +
                         std::to_string(per_object[i].size()) + " maps, expected one per arm");
  // Every injective assignment of arms to objects, in lexicographic order of arm indices, so
  // that the first of equal maxima (left first) wins.
  std::vector<int> choice(2);
  for (int i = 0; i < 2; ++i) choice[i] = i;
  JointPlace best;
  double best_max = -1;
  bool any = false;
  do {
    std::vector<const ProbabilityMap*> maps;
    std::vector<Arm> assigned;
    bool complete = true;
    for (size_t i = 0; i < n; ++i) {
      const ProbabilityMap* m = per_object[i][choice[i]];
      if (!m) complete = false;
      maps.push_back(m);
      assigned.push_back(arms[choice[i]]);
    }
    if (complete) {
      ProbabilityMap joint = product(maps);
      const double m = joint.max();
      if (!any || m > best_max) {
        best = {std::move(joint), assigned};
        best_max = m;
        any = true;
      }
    }
    // Skip the orders of the unused arms, which repeat the same assignment.
    std::reverse(choice.begin() + static_cast<long>(n), choice.end());
  } while (std::next_permutation(choice.begin(), choice.end()));
  if (!any) throw ArplaceError("merge: no assignment of arms has a map for every object");
  return best;
}

}  // namespace arplan::learning
