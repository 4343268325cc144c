// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The skeleton graph G, derived from a clustering of the surface (Algorithm
// 1, line 8): one node per cluster at its area-weighted centroid, an edge
// between clusters that share a mesh edge, and the triangles of G told
// apart: inessential when some mesh face has its three vertices in the three
// clusters (a 2D sheet that may still contract), essential otherwise (the
// three clusters surround a handle).

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SKELETON_GRAPH_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SKELETON_GRAPH_H

#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

struct Skeleton_graph
{
  /// Nodes are clusters; `graph.xyz` are centroids and `graph.weight` the
  /// node weights of Eq. 1.
  Surface_graph graph;
  std::vector<double> cluster_area;
  std::vector<std::array<Index, 3> > essential;    ///< sorted node triples
  std::vector<std::array<Index, 3> > inessential;  ///< sorted node triples

  std::size_t number_of_nodes() const { return cluster_area.size(); }
  std::size_t number_of_edges() const { return graph.neighbours.size() / 2; }
  bool converged() const { return inessential.empty(); }

  /// Builds G from a clustering of `surface` (labels in [0, k)); the large
  /// sorts run in parallel when `parallel` is set, with the same result.
  void build(const Surface_graph& surface, const Lloyd_clustering& clustering, bool parallel = false)
  {
    const std::size_t k = clustering.number_of_clusters();
    const std::vector<Index>& label = clustering.labels();
    cluster_area.resize(k);
    graph.xyz.resize(3 * k);
    for(Index c = 0; c < k; ++c)
    {
      cluster_area[c] = clustering.weight(c);
      clustering.centroid(c, &graph.xyz[3 * std::size_t(c)]);
    }

    // Edges: one per pair of clusters joined by a mesh edge. Mesh edges and
    // faces come grouped by vertex, so a pair or triple is often the one
    // just collected: it is not collected twice (the sets are the same,
    // with less to sort).
    using Pair = std::array<Index, 2>;
    using Triple = std::array<Index, 3>;
    const bool identity = is_identity(label, k);
    const std::vector<Pair> edges =
      identity ? sorted_mesh_edges(surface)
               : parallel_collect_set<Pair>(surface.edge_ends.size(), parallel,
                                            [&](std::size_t e, std::vector<Pair>& out) {
                                              const Index a = label[surface.edge_ends[e][0]];
                                              const Index b = label[surface.edge_ends[e][1]];
                                              if(a == b) return;
                                              const Pair p = {std::min(a, b), std::max(a, b)};
                                              if(out.empty() || out.back() != p) out.push_back(p);
                                            });
    graph.set_edges_unordered(k, edges);
    for(Index c = 0; c < k; ++c)
      std::sort(graph.neighbours.begin() + graph.neighbour_begin[c],
                graph.neighbours.begin() + graph.neighbour_begin[c + 1]);

    // Inessential triangles: faces with three distinct labels.
    inessential =
      identity ? sorted_mesh_triangles(surface)
               : parallel_collect_set<Triple>(surface.triangles.size(), parallel,
                                              [&](std::size_t i, std::vector<Triple>& out) {
                                                const auto& f = surface.triangles[i];
                                                Triple t = {label[f[0]], label[f[1]], label[f[2]]};
                                                if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return;
                                                std::sort(t.begin(), t.end());
                                                if(out.empty() || out.back() != t) out.push_back(t);
                                              });

    // Essential triangles: 3-cliques of G that no face realises. The loops
    // below meet the cliques in lexicographic order, the order of the
    // sorted `inessential`: one pass along it tells them apart, where a
    // binary search per clique took half of this function's time on the
    // mesh's own graph.
    essential.clear();
    graph.triangles.clear();
    graph.triangles.reserve(inessential.size());
    auto face = inessential.cbegin();
    for(Index a = 0; a < k; ++a)
      for(const Index* pb = graph.neighbours_begin(a); pb != graph.neighbours_end(a); ++pb)
      {
        const Index b = *pb;
        if(b <= a) continue;
        // Intersect the sorted neighbour lists of a and b above b.
        const Index *pa = graph.neighbours_begin(a), *ea = graph.neighbours_end(a);
        const Index *qb = graph.neighbours_begin(b), *eb = graph.neighbours_end(b);
        while(pa != ea && qb != eb)
        {
          if(*pa < *qb) ++pa;
          else if(*qb < *pa) ++qb;
          else
          {
            const Index c = *pa;
            if(c > b)
            {
              const std::array<Index, 3> t = {a, b, c};
              graph.triangles.push_back(t);
              while(face != inessential.cend() && *face < t) ++face;
              if(face == inessential.cend() || *face != t) essential.push_back(t);
            }
            ++pa; ++qb;
          }
        }
      }

    compute_node_weights();
  }

private:
  // Whether every vertex is its own cluster (the start of every attempt):
  // then G is the mesh, and its sorted edges and faces come from each
  // vertex's few neighbours and faces, without a sort of them all.
  static bool is_identity(const std::vector<Index>& label, std::size_t k)
  {
    if(label.size() != k) return false;
    for(Index v = 0; v < k; ++v)
      if(label[v] != v) return false;
    return true;
  }

  // The mesh edges (u, w), u < w, in lexicographic order.
  static std::vector<std::array<Index, 2> > sorted_mesh_edges(const Surface_graph& g)
  {
    std::vector<std::array<Index, 2> > out;
    out.reserve(g.neighbours.size() / 2);
    for(Index u = 0; u < g.number_of_vertices(); ++u)
    {
      const std::size_t first = out.size();
      for(const Index* p = g.neighbours_begin(u); p != g.neighbours_end(u); ++p)
        if(*p > u) out.push_back({u, *p});
      std::sort(out.begin() + std::ptrdiff_t(first), out.end());
      out.erase(std::unique(out.begin() + std::ptrdiff_t(first), out.end()), out.end());
    }
    return out;
  }

  // The faces with three distinct vertices, corners sorted, in
  // lexicographic order, each once: from each vertex, the faces of which
  // it is the smallest corner.
  static std::vector<std::array<Index, 3> > sorted_mesh_triangles(const Surface_graph& g)
  {
    std::vector<std::array<Index, 3> > out;
    out.reserve(g.triangles.size());
    for(Index u = 0; u < g.number_of_vertices(); ++u)
    {
      const std::size_t first = out.size();
      for(Index j = g.triangle_begin[u]; j < g.triangle_begin[u + 1]; ++j)
      {
        std::array<Index, 3> t = g.triangles[g.vertex_triangles[j]];
        if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
        std::sort(t.begin(), t.end());
        if(t[0] == u) out.push_back(t);
      }
      std::sort(out.begin() + std::ptrdiff_t(first), out.end());
      out.erase(std::unique(out.begin() + std::ptrdiff_t(first), out.end()), out.end());
    }
    return out;
  }

  // Eq. 1: w_i = 1 / (area of the G-triangles around node i), normalised by
  // the mean triangle area so that it does not depend on the mesh's scale;
  // a node with no triangle weighs 1e6.
  void compute_node_weights()
  {
    const std::size_t k = number_of_nodes();
    std::vector<double> ring_area(k, 0.);
    double total = 0;
    for(const auto& t : graph.triangles)
    {
      const double *p = graph.point(t[0]), *q = graph.point(t[1]), *r = graph.point(t[2]);
      double u[3], w[3];
      for(int m = 0; m < 3; ++m) { u[m] = q[m] - p[m]; w[m] = r[m] - p[m]; }
      const double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2],
                   cz = u[0] * w[1] - u[1] * w[0];
      const double area = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
      for(int m = 0; m < 3; ++m) ring_area[t[m]] += area;
      total += area;
    }
    const double mean = graph.triangles.empty() ? 1. : total / double(graph.triangles.size());
    graph.weight.resize(k);
    for(std::size_t i = 0; i < k; ++i)
      graph.weight[i] = ring_area[i] > 1e-300 * mean && mean > 0 ? mean / ring_area[i] : 1e6;
    // Degenerate triangles of zero area leave ring_area at 0: they weigh 1e6.
  }
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
