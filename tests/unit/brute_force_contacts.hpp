// The reference the loop-contact tests compare find_first_contact with (test_polygon.cpp,
// test_large_inputs.cpp): every pair of edges in (loop, edge) order, decided with the exact
// predicates, the definition geometry/polygon.hpp documents. Quadratic on purpose.
#pragma once
#include "geometry/predicates.hpp"
#include "geometry/vec.hpp"
#include <optional>
#include <tuple>
#include <vector>

namespace hymesh::testing {

inline Vec2 at(const std::vector<Vec2>& loop, int i) { return loop[size_t(i % int(loop.size()))]; }

// Every pair in (loop, edge) order, the definition find_first_contact documents.
inline std::optional<std::tuple<int, int, int, int>> first_pair(const std::vector<std::vector<Vec2>>& loops) {
  for (int la = 0; la < int(loops.size()); ++la)
    for (int a = 0; a < int(loops[size_t(la)].size()); ++a)
      for (int lb = la; lb < int(loops.size()); ++lb)
        for (int b = la == lb ? a + 1 : 0; b < int(loops[size_t(lb)].size()); ++b) {
          const auto& p = loops[size_t(la)];
          const auto& q = loops[size_t(lb)];
          const int n = int(p.size());
          bool hit;
          if (la == lb && b == a + 1)
            hit = orient2d(at(p, a), at(p, b), at(p, b + 1)) == 0 && dot2(at(p, a) - at(p, b), at(p, b + 1) - at(p, b)) > 0;
          else if (la == lb && a == 0 && b == n - 1)
            hit = orient2d(at(p, 1), at(p, 0), at(p, n - 1)) == 0 && dot2(at(p, 1) - at(p, 0), at(p, n - 1) - at(p, 0)) > 0;
          else
            hit = segments_intersect(at(p, a), at(p, a + 1), at(q, b), at(q, b + 1));
          if (hit) return std::tuple{la, a, lb, b};
        }
  return std::nullopt;
}

}  // namespace hymesh::testing
