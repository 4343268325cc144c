// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The surface graph: the flat, index-based view of the input on which every
// step of Algorithm 1 works. A vertex has a position, an area weight and a
// list of neighbours; when the input is a manifold mesh the neighbours are
// stored in the cyclic order of the vertex's link, which makes the "simple
// move" test of surface clustering a linear scan. Faces are optional: a point
// cloud's k-NN graph will fill the same structure without them.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SURFACE_GRAPH_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SURFACE_GRAPH_H

#include <array>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

using Index = std::uint32_t;

/// How the neighbour list of a vertex is ordered.
enum class Link_kind : unsigned char {
  unordered = 0,  ///< arbitrary order (skeleton graph, k-NN graph)
  cycle = 1,      ///< closed cyclic order around an interior mesh vertex
  fan = 2         ///< open fan around a mesh vertex on a border
};

struct Surface_graph
{
  std::vector<double> xyz;             ///< 3 coordinates per vertex
  std::vector<double> weight;          ///< area weight per vertex
  std::vector<Index> neighbour_begin;  ///< CSR offsets, size n+1
  std::vector<Index> neighbours;       ///< CSR targets
  std::vector<Link_kind> link;         ///< order of each vertex's neighbour list
  std::vector<std::array<Index, 3> > triangles;  ///< may be empty

  /// Coordinates are stored as (input - origin) * unit, with unit a power of
  /// two near 1 / (bounding box diagonal): the arithmetic then sees the same
  /// numbers, up to rounding, whatever the input's position and scale.
  double origin[3] = {0, 0, 0};
  double unit = 1;
  void to_input(const double* p, double out[3]) const
  {
    for(int k = 0; k < 3; ++k) out[k] = p[k] / unit + origin[k];
  }

  /// Edge indices, filled by index_edges(): the endpoints of every edge
  /// (smaller first), the edge of every neighbour slot (aligned with
  /// `neighbours`) and the three edges of every triangle (edge k joins
  /// corners k and k + 1).
  std::vector<std::array<Index, 2> > edge_ends;
  std::vector<Index> neighbour_edge;
  std::vector<std::array<Index, 3> > triangle_edges;
  std::vector<Index> triangle_begin;    ///< CSR offsets of vertex_triangles, size n+1
  std::vector<Index> vertex_triangles;  ///< the triangles around each vertex

  std::size_t number_of_vertices() const { return weight.size(); }

  Index edge(Index u, Index w) const
  {
    for(Index i = neighbour_begin[u]; i < neighbour_begin[u + 1]; ++i)
      if(neighbours[i] == w) return neighbour_edge[i];
    return Index(-1);
  }

  void index_edges()
  {
    const std::size_t n = neighbour_begin.empty() ? 0 : neighbour_begin.size() - 1;
    edge_ends.clear();
    neighbour_edge.assign(neighbours.size(), Index(-1));
    for(Index u = 0; u < n; ++u)
      for(Index i = neighbour_begin[u]; i < neighbour_begin[u + 1]; ++i)
      {
        const Index w = neighbours[i];
        if(w < u) continue;
        const Index e = Index(edge_ends.size());
        edge_ends.push_back({u, w});
        neighbour_edge[i] = e;
        for(Index j = neighbour_begin[w]; j < neighbour_begin[w + 1]; ++j)
          if(neighbours[j] == u) neighbour_edge[j] = e;
      }
    triangle_edges.resize(triangles.size());
    for(std::size_t t = 0; t < triangles.size(); ++t)
      for(int k = 0; k < 3; ++k) triangle_edges[t][k] = edge(triangles[t][k], triangles[t][(k + 1) % 3]);
    triangle_begin.assign(n + 1, 0);
    for(const auto& t : triangles) for(Index v : t) ++triangle_begin[v + 1];
    for(std::size_t v = 0; v < n; ++v) triangle_begin[v + 1] += triangle_begin[v];
    vertex_triangles.assign(triangle_begin[n], 0);
    std::vector<Index> fill(triangle_begin.begin(), triangle_begin.end() - 1);
    for(Index t = 0; t < triangles.size(); ++t) for(Index v : triangles[t]) vertex_triangles[fill[v]++] = t;
  }
  std::size_t degree(Index v) const { return neighbour_begin[v + 1] - neighbour_begin[v]; }
  const Index* neighbours_begin(Index v) const { return neighbours.data() + neighbour_begin[v]; }
  const Index* neighbours_end(Index v) const { return neighbours.data() + neighbour_begin[v + 1]; }
  const double* point(Index v) const { return xyz.data() + 3 * std::size_t(v); }

  bool are_adjacent(Index u, Index w) const
  {
    for(const Index* p = neighbours_begin(u); p != neighbours_end(u); ++p)
      if(*p == w) return true;
    return false;
  }

  /// Builds the CSR arrays from an edge list (each undirected edge once).
  void set_edges_unordered(std::size_t n, const std::vector<std::array<Index, 2> >& edges)
  {
    neighbour_begin.assign(n + 1, 0);
    for(const auto& e : edges) { ++neighbour_begin[e[0] + 1]; ++neighbour_begin[e[1] + 1]; }
    for(std::size_t i = 0; i < n; ++i) neighbour_begin[i + 1] += neighbour_begin[i];
    neighbours.assign(neighbour_begin[n], 0);
    std::vector<Index> fill(neighbour_begin.begin(), neighbour_begin.end() - 1);
    for(const auto& e : edges) { neighbours[fill[e[0]]++] = e[1]; neighbours[fill[e[1]]++] = e[0]; }
    link.assign(n, Link_kind::unordered);
  }
};

/// The connected parts of the subgraph induced by the vertices of `set`
/// for which `in_set(v)` holds (it must hold for every such vertex's
/// neighbours exactly when they are in that subset): part i is
/// [start[i], start[i + 1]) of `order`, each part in breadth-first order
/// from its first vertex in `set`. `visited` is per vertex, all 0 on entry
/// and on return.
template <class InSet>
void connected_parts(const Surface_graph& g, const std::vector<Index>& set, const InSet& in_set,
                     std::vector<char>& visited, std::vector<Index>& order, std::vector<Index>& start)
{
  order.clear();
  start.clear();
  for(Index s : set)
  {
    if(visited[s] || !in_set(s)) continue;
    start.push_back(Index(order.size()));
    order.push_back(s);
    visited[s] = 1;
    for(std::size_t h = start.back(); h < order.size(); ++h)
      for(const Index* q = g.neighbours_begin(order[h]); q != g.neighbours_end(order[h]); ++q)
        if(!visited[*q] && in_set(*q))
        {
          visited[*q] = 1;
          order.push_back(*q);
        }
  }
  start.push_back(Index(order.size()));
  for(Index v : order) visited[v] = 0;
}

/// Shortest distances along the edges from several sources at once
/// (Dijkstra). On entry `dist` is 0 at the `sources` and infinite at every
/// vertex they may reach; an edge from v to w is taken when `crossable(v, w)`
/// holds, at the cost `cost(v, w, i)`, where i is w's position in
/// `g.neighbours` (for costs stored per neighbour). `reached(v, w)` is called whenever w's
/// distance shrinks through v (a label to carry from the nearest source).
/// Ties in distance pop the lower index first, so the result does not depend
/// on the order of `sources`.
template <class Crossable, class Cost, class Reached>
void shortest_distances(const Surface_graph& g, const std::vector<Index>& sources, std::vector<double>& dist,
                        const Crossable& crossable, const Cost& cost, const Reached& reached)
{
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
  for(Index s : sources) queue.push(Item(dist[s], s));
  while(!queue.empty())
  {
    const Item top = queue.top();
    queue.pop();
    const Index v = top.second;
    if(top.first > dist[v]) continue;
    for(const Index* p = g.neighbours_begin(v); p != g.neighbours_end(v); ++p)
    {
      if(!crossable(v, *p)) continue;
      const double d = dist[v] + cost(v, *p, std::size_t(p - g.neighbours.data()));
      if(d < dist[*p])
      {
        dist[*p] = d;
        reached(v, *p);
        queue.push(Item(d, *p));
      }
    }
  }
}

/// Number of maximal runs of neighbours of `v` for which `in_set(neighbour)`
/// holds, where two neighbours are in one run when they are consecutive in
/// the link (ordered lists) or adjacent in the graph (unordered lists). A
/// vertex can leave a region without disconnecting it, and join another
/// without changing its topology, exactly when that count is one for both.
template <class InSet>
int count_link_runs(const Surface_graph& g, Index v, const InSet& in_set)
{
  const Index* b = g.neighbours_begin(v);
  const std::size_t k = g.degree(v);
  if(k == 0) return 0;
  const Link_kind kind = g.link[v];
  if(kind != Link_kind::unordered)
  {
    // A run starts at every neighbour in the set whose predecessor is not;
    // in a fan the first neighbour has none. Each neighbour is asked once.
    const bool first = in_set(b[0]);
    bool previous = first, all = first;
    int runs = 0;
    for(std::size_t i = 1; i < k; ++i)
    {
      const bool in = in_set(b[i]);
      all = all && in;
      if(in && !previous) ++runs;
      previous = in;
    }
    if(first && (kind == Link_kind::fan || !previous)) ++runs;  // `previous`: the last neighbour
    return (all && kind == Link_kind::cycle) ? 1 : runs;
  }
  // Unordered: connected components of the induced subgraph on the neighbours.
  Index members[64];
  int comp[64];
  std::size_t m = 0;
  for(std::size_t i = 0; i < k; ++i)
  {
    if(!in_set(b[i])) continue;
    if(m == 64) return 2;  // too large to check cheaply: be conservative
    members[m] = b[i];
    comp[m] = int(m);
    ++m;
  }
  if(m <= 1) return int(m);
  // Union-find over m members.
  auto find = [&](int x) { while(comp[x] != x) x = comp[x] = comp[comp[x]]; return x; };
  for(std::size_t i = 0; i < m; ++i)
    for(std::size_t j = i + 1; j < m; ++j)
      if(g.are_adjacent(members[i], members[j]))
      {
        const int a = find(int(i)), c = find(int(j));
        if(a != c) comp[a] = c;
      }
  int runs = 0;
  for(std::size_t i = 0; i < m; ++i) if(find(int(i)) == int(i)) ++runs;
  return runs;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
