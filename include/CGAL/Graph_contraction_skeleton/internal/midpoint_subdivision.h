// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Algorithm 1, line 7 (refinement), on a small mesh: the level-set slicing
// runs on a finer copy of the surface, whose map is then read back on the
// input's vertices.
//
// On a mesh of a few hundred vertices a band one local radius wide holds a
// vertex or two across (the slicing widens it to 1.5 edges at least), the
// distance along the edges overestimates the geodesic one, and the
// smoothing of the distance spreads over a good part of a cap. Ends fall
// short of their caps (a capsule of 105 vertices: 1.4 radii), short arms
// and loops collapse (CGAL's eight.off, 315 vertices: its upper loop became
// a thin triangle beside the junction). Midpoint subdivision splits every
// triangle in four without moving the surface: the original vertices keep
// their indices and positions, each edge gets its midpoint.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_MIDPOINT_SUBDIVISION_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_MIDPOINT_SUBDIVISION_H

#include <CGAL/Graph_contraction_skeleton/internal/Refined_skeleton.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>
#include <CGAL/Graph_contraction_skeleton/internal/surface_graph_from_polygons.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// `fine` (with its topology `fine_topology`): `g` with every triangle
/// split in four at its edges' midpoints. Vertex i < n of `fine` is vertex i
/// of `g`, vertex n + e the midpoint of g's edge e; coordinates are in g's
/// frame (its origin and unit). `g`'s edges must be indexed.
inline void midpoint_subdivision(const Surface_graph& g, Surface_graph& fine, Input_topology& fine_topology)
{
  const std::size_t n = g.number_of_vertices();
  std::vector<double> xyz(g.xyz);
  xyz.reserve(xyz.size() + 3 * g.edge_ends.size());
  for(const auto& e : g.edge_ends)
    for(int j = 0; j < 3; ++j) xyz.push_back(0.5 * (g.point(e[0])[j] + g.point(e[1])[j]));
  std::vector<std::vector<Index> > polygons;
  polygons.reserve(4 * g.triangles.size());
  for(std::size_t t = 0; t < g.triangles.size(); ++t)
  {
    const auto& f = g.triangles[t];
    const auto& e = g.triangle_edges[t];  // edge k joins corners k and k + 1
    const Index m0 = Index(n + e[0]), m1 = Index(n + e[1]), m2 = Index(n + e[2]);
    polygons.push_back({f[0], m0, m2});
    polygons.push_back({m0, f[1], m1});
    polygons.push_back({m2, m1, f[2]});
    polygons.push_back({m0, m1, m2});
  }
  surface_graph_from_polygons(xyz, polygons, fine, fine_topology);
  // Back to g's frame: the normalisation is a translation and a power of
  // two, so the weights only scale.
  const double scale = fine.unit / g.unit;
  fine.xyz.swap(xyz);
  for(int j = 0; j < 3; ++j) fine.origin[j] = g.origin[j];
  fine.unit = g.unit;
  for(double& w : fine.weight) w /= scale * scale;
  fine.index_edges();
}

/// Reads a skeleton made on `fine` = midpoint_subdivision(`g`) back on g:
/// the map restricted to g's vertices. A node left without one of them (its
/// piece held midpoints only) takes the vertex of g adjacent to its piece
/// nearest to its position, from a node that keeps another. A piece
/// connected through midpoints can be cut apart on g: each node keeps the
/// largest connected part of its vertices on g, and every other part joins
/// the node that most of the part's neighbours map to (a few rounds, until
/// every cluster is connected). What the slicing recorded of the vertices'
/// sight of their nodes is dropped (it was measured on the fine surface).
inline void restrict_to_coarse_vertices(const Surface_graph& g, const Surface_graph& fine, Refined_skeleton& r)
{
  const std::size_t n = g.number_of_vertices(), nodes = r.number_of_nodes();
  std::vector<Index> fine_node = r.vertex_node;
  r.vertex_node.resize(n);
  r.sight_node.clear();
  r.sees_sight_node.clear();
  std::vector<std::size_t> count(nodes, 0);
  for(Index v = 0; v < n; ++v) ++count[r.vertex_node[v]];
  for(Index a = 0; a < nodes; ++a)
  {
    if(count[a] > 0) continue;
    Index best = Index(-1);
    double best_distance = std::numeric_limits<double>::infinity();
    for(Index u = Index(n); u < fine.number_of_vertices(); ++u)
    {
      if(fine_node[u] != a) continue;
      for(const Index* q = fine.neighbours_begin(u); q != fine.neighbours_end(u); ++q)
      {
        if(*q >= n || count[r.vertex_node[*q]] < 2) continue;
        const double d = length_between(g.point(*q), r.point(a));
        if(d < best_distance) { best_distance = d; best = *q; }
      }
    }
    if(best == Index(-1)) continue;  // has_input_topology() then rejects the slicing
    --count[r.vertex_node[best]];
    r.vertex_node[best] = a;
    ++count[a];
  }
  std::vector<Index>& label = r.vertex_node;
  std::vector<char> visited(n, 0);
  std::vector<Index> order, start, around;
  std::vector<std::vector<Index> > cluster(nodes);
  for(int round = 0; round < 8; ++round)
  {
    for(auto& c : cluster) c.clear();
    for(Index v = 0; v < n; ++v) cluster[label[v]].push_back(v);
    // Every part of a cluster but its largest joins the node that most of
    // the part's neighbours outside it map to.
    std::vector<std::pair<Index, Index> > moves;  // (vertex, new node)
    for(Index a = 0; a < nodes; ++a)
    {
      connected_parts(g, cluster[a], [&](Index v) { return label[v] == a; }, visited, order, start);
      if(start.size() <= 2) continue;  // one part, or none
      std::size_t largest = 0;
      for(std::size_t k = 1; k + 1 < start.size(); ++k)
        if(start[k + 1] - start[k] > start[largest + 1] - start[largest]) largest = k;
      for(std::size_t k = 0; k + 1 < start.size(); ++k)
      {
        if(k == largest) continue;
        around.clear();
        for(Index h = start[k]; h < start[k + 1]; ++h)
          for(const Index* q = g.neighbours_begin(order[h]); q != g.neighbours_end(order[h]); ++q)
            if(label[*q] != a) around.push_back(label[*q]);
        if(around.empty()) continue;
        std::sort(around.begin(), around.end());
        Index target = around[0];
        std::size_t best_run = 0;
        for(std::size_t i = 0; i < around.size();)
        {
          std::size_t j = i;
          while(j < around.size() && around[j] == around[i]) ++j;
          if(j - i > best_run) { best_run = j - i; target = around[i]; }
          i = j;
        }
        for(Index h = start[k]; h < start[k + 1]; ++h) moves.emplace_back(order[h], target);
      }
    }
    if(moves.empty()) break;  // every cluster is connected
    for(const auto& m : moves) label[m.first] = m.second;
  }
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif // CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_MIDPOINT_SUBDIVISION_H
