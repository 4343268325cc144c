// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Node placement after convergence: a node sits at its cluster's centroid,
// which for a bent or hollow cluster can fall outside the shape. Such a node
// is moved to an interior point of its own cluster's cross-section.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_NODE_PLACEMENT_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_NODE_PLACEMENT_H

#include <CGAL/Graph_contraction_skeleton/internal/Eccentricity.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// For every cluster c with `closed[c]` whose point (3 per cluster in
/// `points`) is not strictly inside: casts from (up to 64 of) its vertices a
/// ray along the inward vertex normal to the first surface hit beyond
/// `min_distance`, and moves the point to the chord midpoint nearest to it
/// that is strictly inside. Returns the number of points moved.
inline std::size_t move_nodes_inside(const Surface_graph& g, const std::vector<Index>& label,
                                     const std::vector<char>& closed, const Interior_depth& depth,
                                     const std::vector<double>& vertex_normal, double min_distance,
                                     std::vector<double>& points)
{
  const std::size_t k = closed.size();
  if(depth.empty()) return 0;
  std::vector<std::vector<Index> > members(k);
  for(Index v = 0; v < g.number_of_vertices(); ++v) members[label[v]].push_back(v);
  std::size_t moved = 0;
  for(Index a = 0; a < k; ++a)
  {
    if(members[a].empty() || !closed[a]) continue;
    double* c = &points[3 * std::size_t(a)];
    if(depth.is_strictly_inside(c)) continue;
    const std::size_t stride = std::max<std::size_t>(1, members[a].size() / 64);
    double best[3] = {0, 0, 0}, best_d2 = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < members[a].size(); i += stride)
    {
      const Index v = members[a][i];
      const double* x = g.point(v);
      const double dir[3] = {-vertex_normal[3 * v], -vertex_normal[3 * v + 1], -vertex_normal[3 * v + 2]};
      double y[3] = {0, 0, 0};
      if(!depth.first_hit(x, dir, min_distance, y)) continue;
      const double m[3] = {0.5 * (x[0] + y[0]), 0.5 * (x[1] + y[1]), 0.5 * (x[2] + y[2])};
      const double d2 = (m[0] - c[0]) * (m[0] - c[0]) + (m[1] - c[1]) * (m[1] - c[1]) + (m[2] - c[2]) * (m[2] - c[2]);
      if(d2 < best_d2 && depth.is_strictly_inside(m)) { best_d2 = d2; for(int j = 0; j < 3; ++j) best[j] = m[j]; }
    }
    if(best_d2 < std::numeric_limits<double>::infinity())
    {
      for(int j = 0; j < 3; ++j) c[j] = best[j];
      ++moved;
    }
  }
  return moved;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
