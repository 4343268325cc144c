// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The last step of the refinement: the vertex-to-node map made reliable.
// A piece of the surface that folds (a knuckle of a fist, the inside of a
// bent elbow, a junction's saddle) has vertices that cannot see their
// piece's node: the segment between them leaves the shape. The paper calls
// a mapping reliable when those segments stay inside. Such vertices move to
// a neighbouring cluster whose node they see, keeping every cluster a
// connected patch of the surface; the skeleton itself (nodes, edges,
// topology) is unchanged.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_VISIBLE_MAPPING_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_VISIBLE_MAPPING_H

#include <CGAL/Graph_contraction_skeleton/internal/Eccentricity.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/parallel_for.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// Reassigns vertices `v` with `closed_vertex[v]` that do not see their node
/// `label[v]` (Interior_depth::sees()) to the cluster of a surface neighbour
/// whose node (strictly inside; `points`, 3 per node) they see, nearest node
/// first, when the move keeps both clusters connected and without new holes
/// (each is one run of v's link, as for the Lloyd moves). Sweeps in vertex
/// order until no vertex moves: a fold is taken over from its rim inwards.
/// Vertices that see no such node keep theirs. Sequential apart from the
/// first visibility test of every vertex, so the result does not depend on
/// `parallel`. Returns the number of vertices reassigned.
inline std::size_t map_vertices_to_visible_nodes(const Surface_graph& g, const std::vector<char>& closed_vertex,
                                                 const std::vector<double>& points, const Interior_depth& depth,
                                                 bool parallel, std::vector<Index>& label)
{
  const std::size_t nn = points.size() / 3, n = g.number_of_vertices();
  if(nn == 0 || depth.empty()) return 0;
  std::vector<char> inside(nn, 0);
  parallel_for(nn, parallel, 64, [&](std::size_t a) { inside[a] = depth.is_strictly_inside(&points[3 * a]); });
  auto sees = [&](Index v, Index a) { return inside[a] && depth.sees(&points[3 * std::size_t(a)], v, g.point(v)); };

  std::vector<char> blind(n, 0);
  parallel_for(n, parallel, 256, [&](std::size_t v) {
    blind[v] = closed_vertex[v] && label[v] < nn && !sees(Index(v), label[v]);
  });
  std::vector<Index> pending;
  for(Index v = 0; v < n; ++v)
    if(blind[v]) pending.push_back(v);

  const std::vector<Index> before(label);
  std::vector<std::pair<double, Index> > near;
  // A vertex that failed to move fails again until a neighbour's label
  // changes (its candidates, their links and what it sees depend on nothing
  // else): only such `dirty` vertices are examined again.
  std::vector<char> dirty(blind);
  for(int sweep = 0; sweep < 64; ++sweep)
  {
    std::size_t moves = 0;
    std::vector<Index> still;
    for(Index v : pending)
    {
      if(!dirty[v]) { still.push_back(v); continue; }
      dirty[v] = 0;
      const Index own = label[v];
      const double* p = g.point(v);
      near.clear();
      for(const Index* q = g.neighbours_begin(v); q != g.neighbours_end(v); ++q)
      {
        const Index a = label[*q];
        if(a == own || a >= nn || !inside[a]) continue;
        bool listed = false;
        for(const auto& c : near) listed = listed || c.second == a;
        if(listed) continue;
        const double* x = &points[3 * std::size_t(a)];
        near.emplace_back((x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) + (x[2] - p[2]) * (x[2] - p[2]), a);
      }
      std::sort(near.begin(), near.end());
      bool moved = false;
      for(const auto& c : near)
      {
        const Index a = c.second;
        if(count_link_runs(g, v, [&](Index u) { return label[u] == own; }) != 1) break;
        if(count_link_runs(g, v, [&](Index u) { return label[u] == a; }) != 1) continue;
        if(!sees(v, a)) continue;
        label[v] = a;
        moved = true;
        ++moves;
        for(const Index* q = g.neighbours_begin(v); q != g.neighbours_end(v); ++q)
          if(blind[*q]) dirty[*q] = 1;
        break;
      }
      if(!moved) still.push_back(v);
    }
    pending.swap(still);
    if(moves == 0) break;
  }
  std::size_t moved = 0;
  for(std::size_t v = 0; v < n; ++v) moved += label[v] != before[v];
  return moved;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
