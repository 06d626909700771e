// Small helpers shared by the parts of the Delaunay kernel (delaunay_insert.cpp,
// delaunay_constraints.cpp, delaunay_checks.cpp): slot arithmetic of Tri and exact point order.
// Internal to src/core/mesh; users include delaunay.hpp.
#pragma once
#include "geometry/vec.hpp"
#include "mesh/delaunay.hpp"

// A hint to start loading a cache line (a no-op where the compiler has no such builtin).
#if defined(__GNUC__) || defined(__clang__)
#define HYMESH_PREFETCH(address) __builtin_prefetch(address)
#else
#define HYMESH_PREFETCH(address) ((void)(address))
#endif

namespace hymesh::delaunay_detail {

inline int next3(int k) { return k == 2 ? 0 : k + 1; }
inline int prev3(int k) { return k == 0 ? 2 : k - 1; }

inline bool lex_less(Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// p collinear with a and b: does it lie strictly between them? (exact comparisons)
inline bool strictly_between(Vec2 a, Vec2 b, Vec2 p) {
  return (lex_less(a, p) && lex_less(p, b)) || (lex_less(b, p) && lex_less(p, a));
}

inline int slot_of(const Tri& t, int vertex) {
  return t.v[0] == vertex ? 0 : t.v[1] == vertex ? 1 : t.v[2] == vertex ? 2 : -1;
}

inline int slot_pointing_to(const Tri& t, int neighbour) {
  return t.nb[0] == neighbour ? 0 : t.nb[1] == neighbour ? 1 : t.nb[2] == neighbour ? 2 : -1;
}

}  // namespace hymesh::delaunay_detail
