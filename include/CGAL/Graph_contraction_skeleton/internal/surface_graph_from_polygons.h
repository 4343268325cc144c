// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Algorithm 1, line 1: the initial graph copied from the mesh. Input is an
// indexed polygon list (what any FaceGraph, OFF, OBJ or PLY reduces to);
// polygons of more than three vertices are fan-triangulated, every vertex
// gets one third of the area of its triangles, and each vertex's neighbours
// are put in the cyclic order of its link. The input is validated here:
// every problem that would make the result meaningless is reported with
// what to do about it.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SURFACE_GRAPH_FROM_POLYGONS_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SURFACE_GRAPH_FROM_POLYGONS_H

#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {

/// \ingroup PkgGraphContractionSkeletonRef
/// Thrown when the input cannot be skeletonized; `what()` says what is wrong
/// and how to fix it.
class Invalid_input : public std::invalid_argument
{
public:
  explicit Invalid_input(const std::string& what) : std::invalid_argument(what) {}
};

namespace internal {

/// What the builder found out about the input, per connected component.
struct Input_topology
{
  std::vector<Index> component;          ///< component of each vertex
  std::size_t number_of_components = 0;
  std::vector<long> euler_characteristic;  ///< per component
  std::vector<Index> border_loops;         ///< per component
  std::vector<Index> component_vertices;   ///< per component
  std::vector<char> triangle_flipped;      ///< per triangle: orientation points inwards
  std::size_t polygons_triangulated = 0;   ///< polygons with more than three vertices
  std::size_t degenerate_triangles = 0;    ///< of zero area
  std::size_t isolated_vertices = 0;

  bool is_closed(Index c) const { return border_loops[c] == 0 && component_vertices[c] > 1; }
  /// Genus of an orientable component, or -1 for an isolated vertex.
  long genus(Index c) const
  {
    if(component_vertices[c] <= 1) return -1;
    return (2 - euler_characteristic[c] - long(border_loops[c])) / 2;
  }
  bool all_closed() const
  {
    for(Index c = 0; c < number_of_components; ++c) if(!is_closed(c)) return false;
    return true;
  }
};

class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), Index(0)); }
  Index find(Index x)
  {
    while(parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(Index a, Index b)
  {
    a = find(a); b = find(b);
    if(a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
private:
  std::vector<Index> parent_;
};

/// Fills g.xyz with the points in the frame of their bounding box: centred,
/// scaled by a power of two to a diagonal between 1/2 and 2.
inline void normalize_coordinates(const std::vector<double>& points, Surface_graph& g)
{
  const std::size_t n = points.size() / 3;
  g.xyz.resize(points.size());
  if(n == 0) return;
  double lo[3], hi[3];
  for(int k = 0; k < 3; ++k) lo[k] = hi[k] = points[k];
  for(std::size_t v = 0; v < n; ++v)
    for(int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], points[3 * v + k]);
      hi[k] = std::max(hi[k], points[3 * v + k]);
    }
  double diag2 = 0;
  for(int k = 0; k < 3; ++k)
  {
    g.origin[k] = 0.5 * (lo[k] + hi[k]);
    diag2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
  }
  g.unit = diag2 > 0 ? std::ldexp(1., -int(std::lround(0.5 * std::log2(diag2)))) : 1.;
  for(std::size_t v = 0; v < n; ++v)
    for(int k = 0; k < 3; ++k) g.xyz[3 * v + k] = (points[3 * v + k] - g.origin[k]) * g.unit;
}

// Whether polygon entry i names one of n vertices.
template <class Integer>
bool is_vertex_index(Integer i, std::size_t n)
{
  if constexpr(std::is_signed<Integer>::value)
    if(i < 0) return false;
  return std::size_t(i) < n;
}

/// Builds `g` from `points` (3 per vertex) and `polygons` (a random access
/// range of random access ranges of vertex indices, of any integer type);
/// fills `topo`. Throws Invalid_input on faces of fewer than three distinct
/// vertices, indices out of range, non-manifold edges or vertices, and
/// inconsistent orientation. The edges are not indexed: the caller
/// renumbers the vertices (renumber_vertices(), which indexes them) or calls
/// g.index_edges().
template <class PolygonRange>
void surface_graph_from_polygons(const std::vector<double>& points, const PolygonRange& polygons, Surface_graph& g,
                                 Input_topology& topo)
{
  const std::size_t n = points.size() / 3;
  g = Surface_graph();
  topo = Input_topology();
  for(double x : points)
    if(!std::isfinite(x))
      throw Invalid_input("a vertex has a coordinate that is not a finite number (NaN or infinity)");
  normalize_coordinates(points, g);

  // Triangles (fan triangulation of larger polygons).
  std::size_t triangle_count = 0;
  for(const auto& p : polygons) triangle_count += std::size(p) > 2 ? std::size(p) - 2 : 0;
  g.triangles.reserve(triangle_count);
  std::vector<Index> sorted;  // a polygon's vertices, sorted, to find repeats
  std::size_t f = 0;
  for(const auto& p : polygons)
  {
    const std::size_t k = std::size(p);
    for(std::size_t i = 0; i < k; ++i)
      if(!is_vertex_index(p[i], n))
      {
        std::ostringstream s;
        s << "face " << f << " refers to vertex " << p[i] << " but the mesh has only " << n << " vertices";
        throw Invalid_input(s.str());
      }
    auto at = [&p](std::size_t i) { return Index(p[i]); };
    // Triangles, the common case, are checked without copying.
    bool repeated;
    if(k == 3)
      repeated = at(0) == at(1) || at(1) == at(2) || at(0) == at(2);
    else
    {
      sorted.clear();
      for(std::size_t i = 0; i < k; ++i) sorted.push_back(at(i));
      std::sort(sorted.begin(), sorted.end());
      repeated = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
    }
    if(k < 3 || repeated)
    {
      std::ostringstream s;
      s << "face " << f << " has " << k << " vertices, of which fewer than three or not all distinct; "
        << "remove degenerate faces first (CGAL::Polygon_mesh_processing::remove_degenerate_faces)";
      throw Invalid_input(s.str());
    }
    if(k > 3) ++topo.polygons_triangulated;
    for(std::size_t i = 1; i + 1 < k; ++i) g.triangles.push_back({at(0), at(i), at(i + 1)});
    ++f;
  }

  // Link order: at vertex v, triangle (v, b, c) contributes the step b -> c.
  // The steps of v hold all its half-edges: v -> b is a 'from', c -> v a
  // 'to'. They are grouped per vertex by counting (CSR), with no sort of
  // the whole mesh.
  using Step = std::array<Index, 2>;
  std::vector<Index> step_begin(n + 1, 0);
  for(const auto& t : g.triangles)
    for(Index v : t) ++step_begin[v + 1];
  for(std::size_t v = 0; v < n; ++v) step_begin[v + 1] += step_begin[v];
  std::vector<Step> steps(step_begin[n]);
  {
    std::vector<Index> fill(step_begin.begin(), step_begin.end() - 1);
    for(const auto& t : g.triangles)
      for(int k = 0; k < 3; ++k) steps[fill[t[k]]++] = {t[(k + 1) % 3], t[(k + 2) % 3]};
  }
  const Index none = Index(-1);
  g.neighbour_begin.assign(n + 1, 0);
  g.link.assign(n, Link_kind::unordered);
  g.neighbours.reserve(step_begin[n]);
  std::vector<Index> next;    // per step of v: the step from its 'to', or none
  std::vector<char> reached;  // per step of v: its 'from' is the 'to' of a step
  std::size_t non_manifold = 0;
  Index first_non_manifold = 0;
  for(Index v = 0; v < n; ++v)
  {
    Step* const st = steps.data() + step_begin[v];
    const std::size_t d = step_begin[v + 1] - step_begin[v];
    if(d == 0) { g.neighbour_begin[v + 1] = g.neighbour_begin[v]; continue; }
    std::sort(st, st + d);  // by 'from'; degrees are small
    // Two steps from the same b: the half-edge v -> b is used twice. The
    // vertices come in increasing order, so this is the smallest such
    // half-edge, the one to name.
    for(std::size_t i = 1; i < d; ++i)
      if(st[i][0] == st[i - 1][0])
      {
        std::ostringstream s;
        s << "the edge between vertices " << v << " and " << st[i][0]
          << " is used twice in the same direction: the mesh is non-manifold or not consistently oriented; "
          << "repair it first (CGAL::Polygon_mesh_processing::orient_polygon_soup and "
          << "polygon_soup_to_polygon_mesh)";
        throw Invalid_input(s.str());
      }
    // Chain the steps: the one leaving each step's 'to', if any.
    next.assign(d, none);
    reached.assign(d, 0);
    for(std::size_t i = 0; i < d; ++i)
    {
      const Step* it = std::lower_bound(st, st + d, Step{st[i][1], 0});
      if(it != st + d && (*it)[0] == st[i][1]) { next[i] = Index(it - st); reached[it - st] = 1; }
    }
    // A start: a 'from' that is nobody's 'to' (border), the smallest; else
    // the smallest 'from'.
    Index first = 0;
    std::size_t starts = 0;
    for(std::size_t i = 0; i < d; ++i)
      if(!reached[i] && starts++ == 0) first = Index(i);
    // Walk the link from the start; `i` is the step leaving `cur`, if any.
    const std::size_t ring_begin = g.neighbours.size();
    const Index start = st[first][0];
    Index cur = start, i = first;
    for(std::size_t guard = 0; guard <= d; ++guard)
    {
      g.neighbours.push_back(cur);
      if(i == none) break;  // end of an open fan
      cur = st[i][1];
      i = next[i];
      if(cur == start) break;
    }
    const std::size_t ring = g.neighbours.size() - ring_begin;
    g.neighbour_begin[v + 1] = Index(g.neighbours.size());
    const bool closed = (cur == start) && ring == d;
    const bool open = starts == 1 && ring == d + 1;
    if(!closed && !open)
    {
      if(non_manifold++ == 0) first_non_manifold = v;
      continue;
    }
    g.link[v] = closed ? Link_kind::cycle : Link_kind::fan;
  }
  if(non_manifold > 0)
  {
    std::ostringstream s;
    s << "the mesh has " << non_manifold << " non-manifold vertices (the first is vertex " << first_non_manifold
      << "): their faces do not form one fan; split them first "
      << "(CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices)";
    throw Invalid_input(s.str());
  }

  // Area weights.
  g.weight.assign(n, 0.);
  std::vector<double> tri_area(g.triangles.size());
  double total_area = 0;
  for(std::size_t t = 0; t < g.triangles.size(); ++t)
  {
    const auto& f = g.triangles[t];
    const double *p = g.point(f[0]), *q = g.point(f[1]), *r = g.point(f[2]);
    double u[3], w[3];
    for(int k = 0; k < 3; ++k) { u[k] = q[k] - p[k]; w[k] = r[k] - p[k]; }
    const double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2], cz = u[0] * w[1] - u[1] * w[0];
    tri_area[t] = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    if(!(tri_area[t] > 0)) ++topo.degenerate_triangles;
    total_area += tri_area[t];
    for(int k = 0; k < 3; ++k) g.weight[f[k]] += tri_area[t] / 3.;
  }
  // Vertices with no area (isolated, or only on zero-area faces) get a tiny
  // weight so that every cluster has a well-defined centroid.
  const double floor_weight = (total_area > 0 ? total_area / double(std::max<std::size_t>(n, 1)) : 1.) * 1e-9;
  for(Index v = 0; v < n; ++v)
    if(!(g.weight[v] > floor_weight)) g.weight[v] = floor_weight;

  // Components, Euler characteristic, border loops, orientation.
  Union_find uf(n);
  for(Index v = 0; v < n; ++v)
    for(const Index* p = g.neighbours_begin(v); p != g.neighbours_end(v); ++p)
      if(*p > v) uf.unite(v, *p);
  topo.component.assign(n, 0);
  std::vector<Index> root_to_comp(n, Index(-1));
  for(Index v = 0; v < n; ++v)
  {
    const Index r = uf.find(v);
    if(root_to_comp[r] == Index(-1)) root_to_comp[r] = Index(topo.number_of_components++);
    topo.component[v] = root_to_comp[r];
  }
  const std::size_t nc = topo.number_of_components;
  topo.euler_characteristic.assign(nc, 0);
  topo.border_loops.assign(nc, 0);
  topo.component_vertices.assign(nc, 0);
  for(Index v = 0; v < n; ++v)
  {
    ++topo.component_vertices[topo.component[v]];
    ++topo.euler_characteristic[topo.component[v]];
    if(g.degree(v) == 0) ++topo.isolated_vertices;
  }
  for(Index v = 0; v < n; ++v)  // each edge once, from its smaller end
    for(const Index* p = g.neighbours_begin(v); p != g.neighbours_end(v); ++p)
      if(*p > v) --topo.euler_characteristic[topo.component[v]];
  for(const auto& t : g.triangles) ++topo.euler_characteristic[topo.component[t[0]]];
  // Border edges: at a fan vertex, those to the first and last neighbours.
  Union_find loops(n);
  std::vector<char> on_border(n, 0);
  for(Index v = 0; v < n; ++v)
    if(g.link[v] == Link_kind::fan)
    {
      loops.unite(v, g.neighbours_begin(v)[0]);
      loops.unite(v, g.neighbours_end(v)[-1]);
      on_border[v] = 1;
    }
  for(Index v = 0; v < n; ++v)
    if(on_border[v] && loops.find(v) == v) ++topo.border_loops[topo.component[v]];

  std::vector<double> volume(nc, 0.);
  for(const auto& t : g.triangles)
  {
    const double *p = g.point(t[0]), *q = g.point(t[1]), *r = g.point(t[2]);
    volume[topo.component[t[0]]] += p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
                                    p[2] * (q[0] * r[1] - q[1] * r[0]);
  }
  topo.triangle_flipped.assign(g.triangles.size(), 0);
  for(std::size_t t = 0; t < g.triangles.size(); ++t)
    topo.triangle_flipped[t] = volume[topo.component[g.triangles[t][0]]] < 0 ? 1 : 0;
}

/// The same for a polygon list of Index (and braced lists, in the tests).
inline void surface_graph_from_polygons(const std::vector<double>& points,
                                        const std::vector<std::vector<Index> >& polygons, Surface_graph& g,
                                        Input_topology& topo)
{
  surface_graph_from_polygons<std::vector<std::vector<Index> > >(points, polygons, g, topo);
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
