// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The closest point of a triangle soup to a query point, searched in a CGAL
// AABB tree through its traversal interface (AABB_tree::
// traversal_with_priority()) with cheaper tests than the tree's own
// closest_point():
//  - children are visited nearest box first, so the best distance shrinks
//    early and prunes more;
//  - a triangle whose plane (its precomputed unit normal) is already
//    farther than the best distance is not projected onto;
//  - the projection onto a triangle finds the feature (vertex, edge or
//    face) nearest to the point from the signs of a few dot products
//    (Ericson, Real-Time Collision Detection, 2005, section 5.1.5) instead
//    of building the supporting plane.
// The search starts from a given triangle (a nearby query's), or from the
// tree's own hint (its kd-tree of triangle corners).
//
// Depth queries are most of the cost of the eccentricity term and much of
// the refinement's node placement. On armadillo.off (callgrind, one
// thread), the eccentricity's queries took 69 million instructions with
// this search instead of 184 million with AABB_tree::
// closest_point_and_primitive(), and the whole run 3.03 billion instead of
// 3.51. The closest point is the same up to rounding (the projection is
// computed differently).

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_CLOSEST_TRIANGLE_SEARCH_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_CLOSEST_TRIANGLE_SEARCH_H

#include <CGAL/AABB_tree.h>

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// The point of triangle (a, b, c) closest to p, into `out`.
inline void closest_point_on_triangle(const double p[3], const double a[3], const double b[3], const double c[3],
                                      double out[3])
{
  double ab[3], ac[3], ap[3], bp[3], cp[3];
  for(int k = 0; k < 3; ++k)
  {
    ab[k] = b[k] - a[k]; ac[k] = c[k] - a[k];
    ap[k] = p[k] - a[k]; bp[k] = p[k] - b[k]; cp[k] = p[k] - c[k];
  }
  auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  auto set = [&](const double* base, const double* dir, double t) {
    for(int k = 0; k < 3; ++k) out[k] = base[k] + t * dir[k];
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if(d1 <= 0 && d2 <= 0) { set(a, ab, 0.); return; }  // vertex a
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if(d3 >= 0 && d4 <= d3) { set(b, ab, 0.); return; }  // vertex b
  const double vc = d1 * d4 - d3 * d2;
  if(vc <= 0 && d1 >= 0 && d3 <= 0) { set(a, ab, d1 / (d1 - d3)); return; }  // edge ab
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if(d6 >= 0 && d5 <= d6) { set(c, ab, 0.); return; }  // vertex c
  const double vb = d5 * d2 - d1 * d6;
  if(vb <= 0 && d2 >= 0 && d6 <= 0) { set(a, ac, d2 / (d2 - d6)); return; }  // edge ac
  const double va = d3 * d6 - d5 * d4;
  if(va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)  // edge bc
  {
    double bc[3];
    for(int k = 0; k < 3; ++k) bc[k] = c[k] - b[k];
    set(b, bc, (d4 - d3) / ((d4 - d3) + (d5 - d6)));
    return;
  }
  const double den = va + vb + vc;  // the face
  const double v = vb / den, w = vc / den;
  for(int k = 0; k < 3; ++k) out[k] = a[k] + v * ab[k] + w * ac[k];
}

/// Traversal traits for AABB_tree::traversal_with_priority() over a tree
/// of `Triangle`s stored in one vector (`triangles`), with one unit normal
/// per triangle (`normals`, 3 per triangle, in the same order).
template <class Tree, class Triangle>
class Closest_triangle_search
{
public:
  using Point = typename Tree::Point;
  using Primitive = typename Tree::Primitive;
  using Node = CGAL::AABB_node<typename Tree::AABB_traits>;
  using Priority = double;  // minus the squared distance to a box: nearer first

  Closest_triangle_search(const Point& query, const std::vector<Triangle>& triangles, const std::vector<double>& normals)
    : triangles_(triangles), normals_(normals)
  {
    q_[0] = query.x(); q_[1] = query.y(); q_[2] = query.z();
  }

  /// Starts from triangle t.
  void start_from(std::size_t t) { try_triangle(t); }

  bool go_further() const { return true; }

  void intersection(const Point&, const Primitive& primitive)
  {
    try_triangle(std::size_t(primitive.id() - triangles_.begin()));
  }

  bool do_intersect(const Point&, const Node& node) const { return box_distance2(node) < best2_; }

  std::pair<bool, Priority> do_intersect_with_priority(const Point&, const Node& node) const
  {
    const double d2 = box_distance2(node);
    return std::make_pair(d2 < best2_, -d2);
  }

  /// The closest triangle and point found (after start_from() and the
  /// traversal).
  std::size_t triangle() const { return best_; }
  const double* point() const { return p_; }

private:
  static constexpr std::size_t no_triangle = std::numeric_limits<std::size_t>::max();

  double box_distance2(const Node& node) const
  {
    const auto& box = node.bbox();
    const double lo[3] = {box.xmin(), box.ymin(), box.zmin()}, hi[3] = {box.xmax(), box.ymax(), box.zmax()};
    double d2 = 0;
    for(int k = 0; k < 3; ++k)
    {
      const double d = q_[k] < lo[k] ? lo[k] - q_[k] : (q_[k] > hi[k] ? q_[k] - hi[k] : 0.);
      d2 += d * d;
    }
    return d2;
  }

  void try_triangle(std::size_t t)
  {
    const Triangle& tr = triangles_[t];
    const double a[3] = {tr[0].x(), tr[0].y(), tr[0].z()};
    const double* n = &normals_[3 * t];
    const double h = (q_[0] - a[0]) * n[0] + (q_[1] - a[1]) * n[1] + (q_[2] - a[2]) * n[2];
    if(h * h > best2_) return;  // its plane is already farther
    const double b[3] = {tr[1].x(), tr[1].y(), tr[1].z()}, c[3] = {tr[2].x(), tr[2].y(), tr[2].z()};
    double x[3];
    closest_point_on_triangle(q_, a, b, c, x);
    const double d2 = (q_[0] - x[0]) * (q_[0] - x[0]) + (q_[1] - x[1]) * (q_[1] - x[1]) + (q_[2] - x[2]) * (q_[2] - x[2]);
    if(d2 < best2_ || best_ == no_triangle)
    {
      best2_ = d2;
      best_ = t;
      for(int k = 0; k < 3; ++k) p_[k] = x[k];
    }
  }

  const std::vector<Triangle>& triangles_;
  const std::vector<double>& normals_;
  double q_[3];
  double p_[3] = {0, 0, 0};
  double best2_ = std::numeric_limits<double>::infinity();
  std::size_t best_ = no_triangle;
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
