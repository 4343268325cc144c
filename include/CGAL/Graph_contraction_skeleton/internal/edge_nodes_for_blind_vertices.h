// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The last step of the refinement, after the visible mapping: nodes added
// on the skeleton's edges for the vertices that still see no node.
//
// A vertex in a fold (the inside of a bent knee or elbow, a crease along a
// limb) may see neither its own node nor that of any neighbouring cluster,
// and yet see a point of one of its node's edges: the skeleton passes within
// sight, between two nodes. Such a point becomes a
// node, splitting the edge (the skeleton's curves, its topology and its
// leaves stay as they were), and takes those vertices as its cluster.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_EDGE_NODES_FOR_BLIND_VERTICES_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_EDGE_NODES_FOR_BLIND_VERTICES_H

#include <CGAL/Graph_contraction_skeleton/internal/Eccentricity.h>
#include <CGAL/Graph_contraction_skeleton/internal/Refined_skeleton.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/parallel_for.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>
#include <CGAL/Graph_contraction_skeleton/internal/visible_mapping.h>

#include <algorithm>
#include <array>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// Slot s of the edges of `r`, `slots` per edge: the point at
/// (s % slots + 1) / (slots + 1) of edge s / slots, into `p`.
inline void edge_slot_point(const Refined_skeleton& r, int slots, std::size_t s, double* p)
{
  const auto& e = r.edges[s / std::size_t(slots)];
  along_segment(r.point(e[0]), r.point(e[1]), double(s % std::size_t(slots) + 1) / double(slots + 1), p);
}

/// Cuts the edges of `r` at their new nodes, `added`: (slot, node) pairs
/// sorted by slot (`slots` per edge, as edge_slot_point()). Each edge becomes
/// the chain of its nodes in slot order; the edges stay sorted.
inline void cut_edges_at_slots(Refined_skeleton& r, int slots,
                               const std::vector<std::pair<std::size_t, Index> >& added)
{
  const std::size_t ne = r.edges.size();
  std::vector<std::array<Index, 2> > edges;
  edges.reserve(ne + added.size());
  std::size_t k = 0;
  for(std::size_t e = 0; e < ne; ++e)
  {
    Index previous = r.edges[e][0];
    for(; k < added.size() && added[k].first / std::size_t(slots) == e; ++k)
    {
      const Index node = added[k].second;
      edges.push_back({std::min(previous, node), std::max(previous, node)});
      previous = node;
    }
    const Index last = r.edges[e][1];
    edges.push_back({std::min(previous, last), std::max(previous, last)});
  }
  std::sort(edges.begin(), edges.end());
  r.edges.swap(edges);
}

/// Adds nodes on the edges of `r` for the vertices `v` with `blind[v]`:
/// those that do not see their node (Interior_depth::sees()), as
/// map_vertices_to_visible_nodes() leaves them; the vertices given a new
/// node are no longer blind.
/// The slots of an edge are its `slots` inner points evenly spaced (which
/// of them can be nodes: see below). Blind vertices are taken in
/// patches (connected, of one cluster, in the order of their first vertex).
/// A patch tries the slot, on its node's edges, nearest to its centroid:
/// the largest connected part of the patch's vertices that see it becomes
/// that slot's node's cluster, if the rest of their old cluster stays
/// connected (and, where the slot already has a node, if the part touches
/// its cluster); what is left of the patch tries the next slot so chosen,
/// up to `attempts` slots in all. The result does not depend on `parallel`
/// (only the visibility tests of a slot run in parallel). Returns the
/// number of nodes added.
inline std::size_t add_edge_nodes_for_blind_vertices(const Surface_graph& g, std::vector<char>& blind,
                                                     const Interior_depth& depth, bool parallel, Refined_skeleton& r,
                                                     int slots = 7, int attempts = 4)
{
  const std::size_t nn = r.number_of_nodes(), n = g.number_of_vertices(), ne = r.edges.size();
  if(nn == 0 || ne == 0 || depth.empty() || blind.size() != n) return 0;
  std::vector<Index>& label = r.vertex_node;

  // The edges of every node, and the slots: slot s = e * slots + i is the
  // point at (i + 1) / (slots + 1) from edges[e][0] to edges[e][1].
  std::vector<std::size_t> first_edge(nn + 1, 0);
  for(const auto& e : r.edges)
  {
    ++first_edge[e[0] + 1];
    ++first_edge[e[1] + 1];
  }
  for(std::size_t a = 0; a < nn; ++a) first_edge[a + 1] += first_edge[a];
  std::vector<Index> node_edges(first_edge[nn]);
  {
    std::vector<std::size_t> at(first_edge.begin(), first_edge.end() - 1);
    for(std::size_t e = 0; e < ne; ++e)
    {
      node_edges[at[r.edges[e][0]]++] = Index(e);
      node_edges[at[r.edges[e][1]]++] = Index(e);
    }
  }
  const std::size_t ns = ne * std::size_t(slots);
  auto squared_distance = [](const double* p, const double* q) {
    return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
  };
  auto slot_point = [&](std::size_t s, double* p) { edge_slot_point(r, slots, s, p); };
  // Only the slots of edges of nodes with blind vertices are tested.
  std::vector<char> node_has_blind(nn, 0);
  for(std::size_t v = 0; v < n; ++v)
    if(blind[v]) node_has_blind[label[v]] = 1;
  // A slot can be a node if it is strictly inside, at least
  // `centred_depth` times as deep as the edge's ends there (their depths
  // interpolated: where the edge runs closer to the surface than its ends,
  // a chord across a bend, a node on it would be off the medial curve), and
  // on an edge between nodes of degree at most 2: near a junction the depth
  // does not tell a node on the axis from one off it (on the generated
  // shapes, nodes there were up to a third of a radius off the true curve:
  // theta_curve's node error p95 0.144 -> 0.322, loops_10's 0.197 -> 0.249,
  // also with the slots inside the junction's largest empty ball or on the
  // junction's half of the edge left out).
  constexpr double centred_depth = 0.85;
  std::vector<char> node_needed(nn, 0);
  for(const auto& e : r.edges)
    if(node_has_blind[e[0]] || node_has_blind[e[1]]) node_needed[e[0]] = node_needed[e[1]] = 1;
  std::vector<double> node_depth(nn, 0.);
  parallel_for(nn, parallel, 16, [&](std::size_t a) {
    if(node_needed[a] && depth.is_strictly_inside(r.point(Index(a))))
      node_depth[a] = depth.clear_radius(r.point(Index(a)));
  });
  std::vector<char> slot_inside(ns, 0);
  std::vector<double> slot_clear(ns, 0.);
  parallel_for(ns, parallel, 16, [&](std::size_t s) {
    const auto& e = r.edges[s / std::size_t(slots)];
    if(!node_has_blind[e[0]] && !node_has_blind[e[1]]) return;
    if(first_edge[e[0] + 1] - first_edge[e[0]] > 2 || first_edge[e[1] + 1] - first_edge[e[1]] > 2) return;
    double p[3];
    slot_point(s, p);
    if(!depth.is_strictly_inside(p)) return;
    const double t = double(s % std::size_t(slots) + 1) / double(slots + 1);
    slot_clear[s] = depth.clear_radius(p);
    slot_inside[s] = slot_clear[s] >= centred_depth * ((1 - t) * node_depth[e[0]] + t * node_depth[e[1]]);
  });

  // Marks of a set of vertices (`mark[v] == tag`), and the scratch of
  // connected_parts().
  std::vector<Index> mark(n, no_index);
  Index tag = 0;
  std::vector<char> visited(n, 0);
  std::vector<Index> order, start;
  // Whether the vertices of node a's cluster outside `taken` are one
  // non-empty connected set. Every part of that rest touches the taken
  // vertices (the cluster was connected), so the rest is connected if the
  // taken vertices' neighbours in it are: that is tried first within a band
  // of `band_rings` rings around the taken vertices, and only if that fails
  // in the whole cluster.
  std::vector<std::size_t> cluster_size(nn, 0);
  for(std::size_t v = 0; v < n; ++v) ++cluster_size[label[v]];
  std::vector<Index> stack;
  std::vector<Index> visit(n, no_index);
  Index visit_tag = 0;
  constexpr int band_rings = 3;
  std::vector<Index> band, border;
  std::vector<Index> band_mark(n, no_index);
  Index band_tag = 0;
  auto connects = [&](Index a, Index start, bool in_band) {
    std::size_t reached = 1;
    visit[start] = visit_tag;
    stack.assign(1, start);
    while(!stack.empty())
    {
      const Index u = stack.back();
      stack.pop_back();
      for(const Index* q = g.neighbours_begin(u); q != g.neighbours_end(u); ++q)
        if(label[*q] == a && visit[*q] != visit_tag && (!in_band || band_mark[*q] == band_tag))
        {
          visit[*q] = visit_tag;
          ++reached;
          stack.push_back(*q);
        }
    }
    return reached;
  };
  auto rest_connected = [&](Index a, const std::vector<Index>& taken) {
    const std::size_t rest = cluster_size[a] - taken.size();
    if(rest == 0) return false;
    // The band and the border (the taken vertices' neighbours in the rest).
    ++band_tag;
    ++visit_tag;
    for(Index v : taken) visit[v] = visit_tag;
    border.clear();
    band.clear();
    for(Index v : taken)
      for(const Index* q = g.neighbours_begin(v); q != g.neighbours_end(v); ++q)
        if(label[*q] == a && visit[*q] != visit_tag && band_mark[*q] != band_tag)
        {
          band_mark[*q] = band_tag;
          border.push_back(*q);
          band.push_back(*q);
        }
    if(border.empty()) return false;
    for(int ring = 1, begin = 0; ring < band_rings; ++ring)
    {
      const std::size_t end = band.size();
      for(std::size_t k = std::size_t(begin); k < end; ++k)
        for(const Index* q = g.neighbours_begin(band[k]); q != g.neighbours_end(band[k]); ++q)
          if(label[*q] == a && visit[*q] != visit_tag && band_mark[*q] != band_tag)
          {
            band_mark[*q] = band_tag;
            band.push_back(*q);
          }
      begin = int(end);
    }
    connects(a, border[0], true);
    bool all = true;
    for(Index u : border) all = all && visit[u] == visit_tag;
    if(all) return true;
    ++visit_tag;
    for(Index v : taken) visit[v] = visit_tag;
    return connects(a, border[0], false) == rest;
  };

  // The patches, in the order of their first vertex.
  std::vector<Index> slot_node(ns, no_index);
  std::vector<std::pair<std::size_t, Index> > added;  // (slot, node)
  std::vector<char> in_patch(n, 0);
  std::vector<Index> patch, remaining, seers;
  std::vector<Index> part;
  std::vector<char> sees;
  constexpr std::size_t count_none = std::size_t(-1);
  for(Index v0 = 0; v0 < n; ++v0)
  {
    if(!blind[v0] || in_patch[v0]) continue;
    const Index a = label[v0];
    patch.assign(1, v0);
    in_patch[v0] = 1;
    for(std::size_t k = 0; k < patch.size(); ++k)
      for(const Index* q = g.neighbours_begin(patch[k]); q != g.neighbours_end(patch[k]); ++q)
        if(blind[*q] && !in_patch[*q] && label[*q] == a)
        {
          in_patch[*q] = 1;
          patch.push_back(*q);
        }
    std::sort(patch.begin(), patch.end());
    remaining = patch;
    const std::size_t na = first_edge[a + 1] - first_edge[a];
    std::vector<char> forbidden(na * std::size_t(slots), 0);
    for(int attempt = 0; attempt < attempts && !remaining.empty(); ++attempt)
    {
      // The slot to try: of the untried slots of a's edges that can be
      // nodes, the one nearest to the remaining vertices' centroid.
      double c[3] = {0, 0, 0};
      for(Index v : remaining)
        for(int j = 0; j < 3; ++j) c[j] += g.point(v)[j];
      for(int j = 0; j < 3; ++j) c[j] /= double(remaining.size());
      std::size_t tried = count_none, s = 0;
      double nearest = std::numeric_limits<double>::infinity();
      for(std::size_t k = 0; k < forbidden.size(); ++k)
      {
        const std::size_t slot =
          std::size_t(node_edges[first_edge[a] + k / std::size_t(slots)]) * std::size_t(slots) + k % std::size_t(slots);
        if(forbidden[k] || !slot_inside[slot]) continue;
        double p[3];
        slot_point(slot, p);
        const double d = squared_distance(p, c);
        if(d < nearest)
        {
          nearest = d;
          tried = k;
          s = slot;
        }
      }
      if(tried == count_none) break;
      forbidden[tried] = 1;
      // The remaining vertices that see it.
      double p[3];
      slot_point(s, p);
      sees.assign(remaining.size(), 0);
      parallel_for(remaining.size(), parallel, 32, [&](std::size_t i) {
        sees[i] = depth.sees(p, remaining[i], g.point(remaining[i]), slot_clear[s]);
      });
      seers.clear();
      for(std::size_t i = 0; i < remaining.size(); ++i)
        if(sees[i]) seers.push_back(remaining[i]);
      if(seers.empty()) continue;
      // Their largest connected part.
      ++tag;
      for(Index v : seers) mark[v] = tag;
      connected_parts(g, seers, [&](Index v) { return mark[v] == tag; }, visited, order, start);
      std::size_t largest = 0;
      for(std::size_t k = 1; k + 1 < start.size(); ++k)
        if(start[k + 1] - start[k] > start[largest + 1] - start[largest]) largest = k;
      part.assign(order.begin() + start[largest], order.begin() + start[largest + 1]);
      if(!rest_connected(a, part)) continue;
      Index node = slot_node[s];
      if(node != no_index)
      {
        bool touches = false;
        for(Index v : part)
          for(const Index* q = g.neighbours_begin(v); q != g.neighbours_end(v) && !touches; ++q)
            touches = label[*q] == node;
        if(!touches) continue;
      }
      else
      {
        node = Index(nn + added.size());
        slot_node[s] = node;
        added.emplace_back(s, node);
        r.xyz.insert(r.xyz.end(), p, p + 3);
        cluster_size.push_back(0);
      }
      for(Index v : part)
      {
        label[v] = node;
        blind[v] = 0;
      }
      cluster_size[a] -= part.size();
      cluster_size[node] += part.size();
      // What is left of the patch.
      ++tag;
      for(Index v : part) mark[v] = tag;
      remaining.erase(std::remove_if(remaining.begin(), remaining.end(), [&](Index v) { return mark[v] == tag; }),
                      remaining.end());
    }
  }
  if(added.empty()) return 0;

  std::sort(added.begin(), added.end());
  cut_edges_at_slots(r, slots, added);
  return added.size();
}

/// The last resort of a reliable map where clusters need not stay
/// connected, after the branches: every vertex `v` with `blind[v]` (it sees
/// no node of its own) goes to the nearest point that it sees among the
/// `candidates` points nearest to it of the `slots` inner points of every
/// edge of its component (`component`, per vertex) that are strictly
/// inside. Each point so chosen becomes a node that splits its edge (its
/// cluster: the vertices that chose it, apart from their old patches, as
/// map_blind_vertices_to_nearest_seen_nodes() leaves its vertices); a
/// vertex leaves its old cluster only while others remain (vertices in
/// order). A vertex that sees no node and no point of its node's edges may
/// still see the skeleton pass elsewhere (a fold whose skeleton runs
/// beside it: on CGAL's elk, 3 of the 9 vertices that saw no node). The
/// skeleton's curves and topology stay as they were. Only the visibility
/// tests run in parallel, so the result does not depend on `parallel`.
/// Returns the numbers of nodes added and of vertices given one; `blind` is
/// updated.
struct Edge_point_mapping
{
  std::size_t nodes = 0;
  std::size_t vertices = 0;
};
inline Edge_point_mapping
map_blind_vertices_to_nearest_seen_edge_points(const Surface_graph& g, const Interior_depth& depth, bool parallel,
                                               const std::vector<Index>& component, Refined_skeleton& r,
                                               std::vector<char>& blind, int slots = 7, std::size_t candidates = 32)
{
  Edge_point_mapping out;
  const std::size_t nn = r.number_of_nodes(), n = g.number_of_vertices(), ne = r.edges.size();
  if(nn == 0 || ne == 0 || depth.empty() || blind.size() != n) return out;
  std::vector<Index>& label = r.vertex_node;
  std::vector<Index> pending;
  for(Index v = 0; v < n; ++v)
    if(blind[v]) pending.push_back(v);
  if(pending.empty()) return out;
  std::vector<Index> node_component(nn, no_index);
  std::vector<std::size_t> size(nn, 0);
  for(Index v = 0; v < n; ++v)
  {
    node_component[label[v]] = component[v];
    ++size[label[v]];
  }
  // The slots (slot s: the point at (s % slots + 1) / (slots + 1) of edge
  // s / slots), their insideness and clear radius, made once.
  const std::size_t ns = ne * std::size_t(slots);
  std::vector<double> slot_xyz(3 * ns);
  std::vector<char> slot_inside(ns, 0);
  std::vector<double> slot_clear(ns, 0.);
  parallel_for(ns, parallel, 64, [&](std::size_t s) {
    const auto& e = r.edges[s / std::size_t(slots)];
    edge_slot_point(r, slots, s, &slot_xyz[3 * s]);
    if(node_component[e[0]] == no_index || node_component[e[0]] != node_component[e[1]]) return;
    slot_inside[s] = depth.is_strictly_inside(&slot_xyz[3 * s]);
    if(slot_inside[s]) slot_clear[s] = depth.clear_radius(&slot_xyz[3 * s]);
  });
  // Per pending vertex, the nearest slot it sees: what it sees does not
  // change as others move.
  std::vector<std::size_t> target(pending.size(), ns);
  parallel_for(pending.size(), parallel, 16, [&](std::size_t i) {
    const Index v = pending[i];
    target[i] = nearest_seen_point(depth, v, g.point(v), slot_xyz, slot_clear, ns, candidates, [&](std::size_t s) {
      return slot_inside[s] && node_component[r.edges[s / std::size_t(slots)][0]] == component[v];
    });
  });
  // The chosen slots become nodes, in slot order; their vertices move.
  std::vector<Index> slot_node(ns, no_index);
  for(std::size_t i = 0; i < pending.size(); ++i)
  {
    const Index v = pending[i];
    const std::size_t s = target[i];
    if(s == ns || size[label[v]] <= 1) continue;
    if(slot_node[s] == no_index)
    {
      slot_node[s] = Index(r.number_of_nodes());
      r.xyz.insert(r.xyz.end(), &slot_xyz[3 * s], &slot_xyz[3 * s] + 3);
      size.push_back(0);
      ++out.nodes;
    }
    --size[label[v]];
    ++size[slot_node[s]];
    label[v] = slot_node[s];
    blind[v] = 0;
    ++out.vertices;
  }
  if(out.vertices == 0) return out;
  std::vector<std::pair<std::size_t, Index> > added;  // (slot, node), by slot
  for(std::size_t s = 0; s < ns; ++s)
    if(slot_node[s] != no_index) added.emplace_back(s, slot_node[s]);
  cut_edges_at_slots(r, slots, added);
  return out;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
