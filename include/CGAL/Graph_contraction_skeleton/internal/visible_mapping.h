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
#include <CGAL/Graph_contraction_skeleton/internal/Refined_skeleton.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/parallel_for.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// Where map_vertices_to_visible_nodes() starts from: which nodes are
/// strictly inside the shape, and which vertices `v` with `closed_vertex[v]`
/// do not see their node `label[v]` (Interior_depth::sees()). One segment
/// query per vertex, in parallel when asked: the costly part, which the
/// caller may make ahead of time (beside other work) and pass on.
/// Also, for every blind vertex, whether it sees the nodes of the clusters
/// of its neighbours (those the reassignment tries first).
struct Node_visibility
{
  std::vector<char> inside;   ///< per node
  std::vector<double> clear;  ///< per node inside: Interior_depth::clear_radius()
  std::vector<char> blind;    ///< per vertex

  /// Blind vertex v's entries are [first[v], first[v + 1]) of `node` and
  /// `seen`: a neighbouring cluster's node and whether v sees it.
  std::vector<std::size_t> first;
  std::vector<Index> node;
  std::vector<char> seen;

  /// Whether v sees node a, if recorded: 1 or 0; else -1 (also for an
  /// entry marked unknown, 2).
  int recorded(Index v, Index a) const
  {
    if(first.empty()) return -1;
    for(std::size_t i = first[v]; i < first[v + 1]; ++i)
      if(node[i] == a) return seen[i] == 2 ? -1 : seen[i];
    return -1;
  }
};

/// Calls `f(a)` once for every node `a` of a cluster of v's neighbours
/// other than v's own, inside the shape (`inside`, per node), in the order
/// the neighbours first show it.
template <class F>
void for_each_neighbouring_node(const Surface_graph& g, const std::vector<Index>& label,
                                const std::vector<char>& inside, Index v, const F& f)
{
  const std::size_t nn = inside.size();
  const Index* b = g.neighbours_begin(v);
  for(const Index* q = b; q != g.neighbours_end(v); ++q)
  {
    const Index a = label[*q];
    if(a == label[v] || a >= nn || !inside[a]) continue;
    bool listed = false;
    for(const Index* r = b; r != q && !listed; ++r) listed = label[*r] == a;
    if(!listed) f(a);
  }
}

/// Whether vertex v (of a closed component) does not see its node.
inline bool is_blind(const Surface_graph& g, const std::vector<char>& closed_vertex,
                     const std::vector<double>& points, const Interior_depth& depth,
                     const Node_visibility& vis, const std::vector<Index>& label, Index v)
{
  const Index a = label[v];
  return closed_vertex[v] && a < vis.inside.size() &&
         !(vis.inside[a] && depth.sees(&points[3 * std::size_t(a)], v, g.point(v), vis.clear[a]));
}

/// Insideness and clear radius of node `a`.
inline void test_node(const Interior_depth& depth, const std::vector<double>& points, Index a, Node_visibility& vis)
{
  const double* x = &points[3 * std::size_t(a)];
  vis.inside[a] = depth.is_strictly_inside(x);
  vis.clear[a] = vis.inside[a] ? depth.clear_radius(x) : 0.;
}

/// Records in `out`, whose `inside`, `clear` and `blind` are set, the
/// nodes of the clusters of every blind vertex's neighbours and whether it
/// sees them.
inline void record_neighbouring_nodes(const Surface_graph& g, const std::vector<double>& points,
                                      const Interior_depth& depth, bool parallel, const std::vector<Index>& label,
                                      Node_visibility& out)
{
  const std::size_t n = g.number_of_vertices();
  auto for_each_candidate = [&](Index v, auto&& f) { for_each_neighbouring_node(g, label, out.inside, v, f); };
  out.first.assign(n + 1, 0);
  for(Index v = 0; v < n; ++v)
  {
    std::size_t count = 0;
    if(out.blind[v]) for_each_candidate(v, [&](Index) { ++count; });
    out.first[v + 1] = out.first[v] + count;
  }
  out.node.resize(out.first[n]);
  out.seen.resize(out.first[n]);
  parallel_for(n, parallel, 256, [&](std::size_t v) {
    if(!out.blind[v]) return;
    std::size_t i = out.first[v];
    for_each_candidate(Index(v), [&](Index a) {
      out.node[i] = a;
      out.seen[i] = depth.sees(&points[3 * std::size_t(a)], Index(v), g.point(Index(v)), out.clear[a]);
      ++i;
    });
  });
}

/// Every node tested (insideness, clear radius), no vertex blind yet.
inline Node_visibility tested_nodes(std::size_t number_of_vertices, const std::vector<double>& points,
                                    const Interior_depth& depth, bool parallel)
{
  const std::size_t nn = points.size() / 3;
  Node_visibility out;
  out.inside.assign(nn, 0);
  out.clear.assign(nn, 0.);
  out.blind.assign(number_of_vertices, 0);
  if(nn == 0 || depth.empty()) return out;
  parallel_for(nn, parallel, 64, [&](std::size_t a) { test_node(depth, points, Index(a), out); });
  return out;
}

/// Insideness of every node, blindness of every vertex, and what the blind
/// ones see of their neighbouring nodes. With `measured` (a skeleton of
/// these points and labels), a vertex whose own node is its
/// `measured->sight_node` takes its sight from there.
inline Node_visibility node_visibility(const Surface_graph& g, const std::vector<char>& closed_vertex,
                                       const std::vector<double>& points, const Interior_depth& depth,
                                       bool parallel, const std::vector<Index>& label,
                                       const Refined_skeleton* measured = nullptr)
{
  const std::size_t n = g.number_of_vertices();
  Node_visibility out = tested_nodes(n, points, depth, parallel);
  if(points.empty() || depth.empty()) return out;
  const bool has_sight = measured != nullptr && measured->sight_node.size() == n;
  parallel_for(n, parallel, 256, [&](std::size_t v) {
    const Index a = label[v];
    if(has_sight && measured->sight_node[v] == a && a < out.inside.size() && out.inside[a])
      out.blind[v] = closed_vertex[v] && !measured->sees_sight_node[v];
    else
      out.blind[v] = is_blind(g, closed_vertex, points, depth, out, label, Index(v));
  });
  record_neighbouring_nodes(g, points, depth, parallel, label, out);
  return out;
}

/// node_visibility() for blind vertices already known (`blind`, per
/// vertex: those that do not see their node): only the nodes and the blind
/// vertices' neighbouring nodes are tested.
inline Node_visibility node_visibility_of_blind(const Surface_graph& g, const std::vector<double>& points,
                                                const Interior_depth& depth, bool parallel,
                                                const std::vector<Index>& label, std::vector<char> blind)
{
  Node_visibility out = tested_nodes(g.number_of_vertices(), points, depth, parallel);
  if(points.empty() || depth.empty()) return out;
  out.blind = std::move(blind);
  record_neighbouring_nodes(g, points, depth, parallel, label, out);
  return out;
}

/// Brings `vis`, made by node_visibility() for the same labels, up to date
/// after the nodes `moved` changed position (now `points`): their
/// insideness and their vertices' blindness are tested again, and what was
/// recorded of them is forgotten.
inline void update_node_visibility(Node_visibility& vis, const std::vector<Index>& moved, const Surface_graph& g,
                                   const std::vector<char>& closed_vertex, const std::vector<double>& points,
                                   const Interior_depth& depth, const std::vector<Index>& label)
{
  const std::size_t nn = points.size() / 3;
  if(moved.empty() || vis.inside.size() != nn) return;
  std::vector<char> is_moved(nn, 0);
  for(Index a : moved)
  {
    is_moved[a] = 1;
    test_node(depth, points, a, vis);
  }
  for(Index v = 0; v < g.number_of_vertices(); ++v)
    if(label[v] < nn && is_moved[label[v]]) vis.blind[v] = is_blind(g, closed_vertex, points, depth, vis, label, v);
  for(std::size_t i = 0; i < vis.node.size(); ++i)
    if(is_moved[vis.node[i]]) vis.seen[i] = 2;
}

/// Reassigns vertices `v` with `closed_vertex[v]` that do not see their node
/// `label[v]` (Interior_depth::sees()) to the cluster of a surface neighbour
/// whose node (strictly inside; `points`, 3 per node) they see, nearest node
/// first, when the move keeps both clusters connected and without new holes
/// (each is one run of v's link, as for the Lloyd moves). Sweeps in vertex
/// order until no vertex moves: a fold is taken over from its rim inwards.
/// Vertices that see no such node keep theirs. Sequential apart from the
/// first visibility test of every vertex (node_visibility(), or `known` if
/// given: it must be that of these points and labels), so the result does
/// not depend on `parallel`. Returns the number of vertices reassigned;
/// if `still_blind` is given, sets it to the vertices that still do not
/// see their node.
inline std::size_t map_vertices_to_visible_nodes(const Surface_graph& g, const std::vector<char>& closed_vertex,
                                                 const std::vector<double>& points, const Interior_depth& depth,
                                                 bool parallel, std::vector<Index>& label,
                                                 const Node_visibility* known = nullptr,
                                                 std::vector<char>* still_blind = nullptr)
{
  const std::size_t nn = points.size() / 3, n = g.number_of_vertices();
  if(nn == 0 || depth.empty()) return 0;
  Node_visibility computed;
  if(known == nullptr || known->inside.size() != nn || known->blind.size() != n)
  {
    computed = node_visibility(g, closed_vertex, points, depth, parallel, label);
    known = &computed;
  }
  const std::vector<char>& inside = known->inside;
  const std::vector<char>& blind = known->blind;
  auto sees = [&](Index v, Index a) {
    if(!inside[a]) return false;
    const int r = known->recorded(v, a);
    return r >= 0 ? r == 1 : depth.sees(&points[3 * std::size_t(a)], v, g.point(v), known->clear[a]);
  };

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
      for_each_neighbouring_node(g, label, inside, v, [&](Index a) {
        const double* x = &points[3 * std::size_t(a)];
        near.emplace_back((x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) + (x[2] - p[2]) * (x[2] - p[2]), a);
      });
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
  if(still_blind)
  {
    still_blind->assign(n, 0);
    for(std::size_t v = 0; v < n; ++v) (*still_blind)[v] = blind[v] && label[v] == before[v];
  }
  return moved;
}

/// Of the `count` points `points` (3 coordinates each) that `eligible(i)`
/// admits, the nearest to surface vertex `v` (at `p`) that it sees
/// (Interior_depth::sees(), with `clear[i]` the clear radius of point i),
/// among the `candidates` nearest; `count` if none.
template <class Eligible>
std::size_t nearest_seen_point(const Interior_depth& depth, Index v, const double* p,
                               const std::vector<double>& points, const std::vector<double>& clear, std::size_t count,
                               std::size_t candidates, const Eligible& eligible)
{
  std::vector<std::pair<double, std::size_t> > near;
  for(std::size_t i = 0; i < count; ++i)
  {
    if(!eligible(i)) continue;
    const double* x = &points[3 * i];
    const double d2 = (x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) + (x[2] - p[2]) * (x[2] - p[2]);
    near.emplace_back(d2, i);
  }
  const std::size_t k = std::min(candidates, near.size());
  std::partial_sort(near.begin(), near.begin() + std::ptrdiff_t(k), near.end());
  for(std::size_t j = 0; j < k; ++j)
    if(depth.sees(&points[3 * near[j].second], v, p, clear[near[j].second])) return near[j].second;
  return count;
}

/// The last resort of a reliable map, where clusters need not stay
/// connected: every vertex `v` with `blind[v]` (of a closed component; it
/// does not see its node `label[v]`) goes to the nearest node it sees among
/// the `candidates` nodes nearest to it that are strictly inside and whose
/// clusters lie in v's component (`component`, per vertex), if any; it then
/// lies apart from the patch of that node's cluster, and what it leaves of
/// its old cluster may fall apart too (a fold across a cluster cuts it in
/// two). Vertices leave a cluster in vertex order while others remain: none
/// is emptied. Only the visibility tests run
/// in parallel (when asked), so the result does not depend on `parallel`.
/// Returns the number of vertices moved; `blind` is updated.
inline std::size_t map_blind_vertices_to_nearest_seen_nodes(const Surface_graph& g, const std::vector<double>& points,
                                                           const Interior_depth& depth, bool parallel,
                                                           const std::vector<Index>& component,
                                                           std::vector<Index>& label, std::vector<char>& blind,
                                                           std::size_t candidates = 16)
{
  const std::size_t nn = points.size() / 3, n = g.number_of_vertices();
  if(nn == 0 || depth.empty() || blind.size() != n) return 0;
  std::vector<Index> pending;
  for(Index v = 0; v < n; ++v)
    if(blind[v]) pending.push_back(v);
  if(pending.empty()) return 0;
  const Node_visibility nodes = tested_nodes(n, points, depth, parallel);
  std::vector<Index> node_component(nn, no_index);
  std::vector<std::size_t> size(nn, 0);
  for(Index v = 0; v < n; ++v)
  {
    node_component[label[v]] = component[v];
    ++size[label[v]];
  }
  // Per pending vertex, the nearest node it sees: what it sees does not
  // change as others move.
  std::vector<Index> target(pending.size(), no_index);
  parallel_for(pending.size(), parallel, 16, [&](std::size_t i) {
    const Index v = pending[i];
    auto eligible = [&](std::size_t b) {
      return Index(b) != label[v] && nodes.inside[b] && node_component[b] == component[v];
    };
    const std::size_t a = nearest_seen_point(depth, v, g.point(v), points, nodes.clear, nn, candidates, eligible);
    if(a != nn) target[i] = Index(a);
  });
  std::size_t moved = 0;
  for(std::size_t i = 0; i < pending.size(); ++i)
  {
    const Index v = pending[i], a = target[i];
    if(a == no_index || size[label[v]] <= 1) continue;
    --size[label[v]];
    ++size[a];
    label[v] = a;
    blind[v] = 0;
    ++moved;
  }
  return moved;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
