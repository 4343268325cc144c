// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Algorithm 1, line 7 (refinement), the last step: an edge that cuts a
// corner, runs beside the medial axis, or leaves the shape, gets a node on
// the medial axis.
//
// Where a tube meets another at a right angle (a ladder's rung on its rail,
// a rectangular loop's corner), the slicing's pieces can lean across the
// corner, and the edge between two of them runs diagonally past the inner
// side of the corner, close to the surface, away from both tubes' axes.
// Such an edge is split by a new node: from the point of the edge nearest to
// the surface, the climb to the deepest point (away from the closest
// surface point) reaches the corner's centre. Where the pieces lean less,
// the edge stays deep but runs beside the axis, off it by a fraction of the
// radius, on a side that changes from one copy of a mesh to the next (a
// ring's bend, a ladder's corner); the same climb then ends on the axis,
// away from the edge, and splits it too. The new node takes the
// vertices of the edge's two pieces that lie nearer to it than to their own
// node (one connected patch), so every node keeps a non-empty connected
// cluster.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_MEDIAL_EDGE_SUBDIVISION_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_MEDIAL_EDGE_SUBDIVISION_H

#include <CGAL/Graph_contraction_skeleton/internal/Refined_skeleton.h>
#include <CGAL/Graph_contraction_skeleton/internal/parallel_for.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// Splits every edge of `r` along which the shape is much thinner than at
/// its ends: where the least depth (`depth(p)`, the distance to the
/// surface) of nine points evenly spaced along it is less than `cut`
/// times the lesser depth of its two nodes. (Where a tube turns a corner the
/// edge's least depth is under a quarter of its ends'; at the saddle where
/// two thick parts fuse it is nearer one half, and a node there comes and
/// goes under 1% noise: `cut` = 0.3 tells them apart.) So is an edge beside
/// the medial axis: where the climb from that point ends more than
/// `off_axis` times the lesser depth from the edge. The new node is where
/// `climb(x)` (towards a local maximum of the depth; false if x is outside),
/// repeated while it gains, takes that point; it is kept only if it is
/// inside (`inside(p)`) at least `ratio` times as deep as that lesser
/// depth, within twice it of the
/// edge, sees both nodes (`sees(p, q)`: the segment stays inside), and the
/// two new edges both stay deeper than the old one did. Its cluster is the
/// connected patch, around the vertex nearest to it, of the edge's two
/// clusters' vertices that are nearer to it than to both nodes, plus what
/// that patch cuts off either cluster (each keeps its largest piece, and
/// the cut-off parts must be no larger than the patch); the split is not
/// made if the patch is empty, takes a whole cluster, or if fewer of its
/// vertices see the new node than saw their own (`sees_vertex(x, d, v)`:
/// whether surface vertex v is visible from x, a point inside at depth d;
/// with `parallel`, called from several threads at once: on a large mesh a
/// patch holds hundreds of thousands of vertices, and these tests were most
/// of the slicing's time). What they found is kept in r.sight_node and
/// r.sees_sight_node: the visible mapping, which asks the same of every
/// vertex's node, need not ask it again. Returns the number of nodes added.
///
/// An edge whose segment leaves the shape between its two inside nodes (the
/// outer side of a bend, the fork between two fingers) is split the same
/// way, the climb starting from just inside the surface, below the middle
/// of the part of the segment that is outside (`closest(p, q)`: the surface
/// point q closest to p), with the same tests but the distance to the edge
/// (the medial point of a bend lies farther from an edge that leaves it);
/// the new edges then stay inside.
template <class Inside, class Depth, class Closest, class Climb, class Sees, class SeesVertex>
std::size_t split_edges_off_the_medial_axis(const Surface_graph& g, Refined_skeleton& r, const Inside& inside,
                                            const Depth& depth, const Closest& closest, const Climb& climb,
                                            const Sees& sees, const SeesVertex& sees_vertex, bool parallel,
                                            double cut = 0.3, double ratio = 0.5, double off_axis = 0.15)
{
  const std::size_t n = g.number_of_vertices();
  // The least depth along the segment from a to b at `samples` inner points
  // (-1 if one is outside), and where it is.
  auto least_depth = [&](const double* a, const double* b, int samples, double* where) {
    double least = std::numeric_limits<double>::infinity();
    for(int i = 1; i <= samples; ++i)
    {
      double p[3];
      along_segment(a, b, double(i) / double(samples + 1), p);
      if(!inside(p)) return -1.;
      const double d = depth(p);
      if(d < least)
      {
        least = d;
        if(where) for(int j = 0; j < 3; ++j) where[j] = p[j];
      }
    }
    return least;
  };
  // For an edge that leaves the shape: the middle of the outside samples
  // among 17 along it, pushed through its closest surface point to a
  // quarter of `reference` inside (or half the way back, if the outside
  // point is nearer than that). False if no sample is outside or the point
  // reached is not inside.
  auto start_inside_below_outside_part = [&](const double* a, const double* b, double reference, double* x) {
    constexpr int samples = 17;
    int first = 0, last = 0;
    for(int i = 1; i <= samples; ++i)
    {
      double p[3];
      along_segment(a, b, double(i) / double(samples + 1), p);
      if(inside(p)) continue;
      if(first == 0) first = i;
      last = i;
    }
    if(first == 0) return false;
    double p[3], q[3];
    along_segment(a, b, 0.5 * double(first + last) / double(samples + 1), p);
    closest(p, q);
    const double out = length_between(p, q);
    if(!(out > 0)) return false;
    const double step = std::min(0.25 * reference, 0.5 * out);
    for(int j = 0; j < 3; ++j) x[j] = q[j] + step * (q[j] - p[j]) / out;
    return inside(x);
  };
  std::vector<char> visited(n, 0);
  std::vector<Index> order, start;
  // The vertices of every node, in increasing order, kept up to date.
  std::vector<std::vector<Index> > cluster(r.number_of_nodes());
  for(Index v = 0; v < n; ++v) cluster[r.vertex_node[v]].push_back(v);

  r.sight_node.assign(n, no_index);
  r.sees_sight_node.assign(n, 0);
  const std::vector<std::array<Index, 2> > edges = r.edges;
  std::vector<std::array<Index, 2> > kept;
  std::vector<Index> members, old;
  std::vector<std::size_t> patch;  // the new cluster's vertices, as indices in `members`
  std::vector<char> sees_new, sees_old;  // per vertex of `patch`: whether it sees m, its old node
  std::size_t added = 0;
  for(const auto& e : edges)
  {
    const Index a = e[0], b = e[1];
    std::array<double, 3> A, B;
    for(int j = 0; j < 3; ++j) { A[j] = r.point(a)[j]; B[j] = r.point(b)[j]; }
    auto keep = [&]() { kept.push_back(e); };
    if(!inside(A.data()) || !inside(B.data())) { keep(); continue; }
    const double reference = std::min(depth(A.data()), depth(B.data()));
    double m[3];
    const double least = least_depth(A.data(), B.data(), 9, m);
    if(!(least >= 0) && !start_inside_below_outside_part(A.data(), B.data(), reference, m)) { keep(); continue; }
    const bool near_surface = !(least >= cut * reference);
    // A climb takes steps of at most a quarter of its start's depth: from
    // near the surface, it takes several.
    bool climbed = true;
    for(int round = 0; round < 16 && climbed; ++round)
    {
      const double before = depth(m);
      climbed = climb(m) && depth(m) > 1.01 * before;
    }
    // The new node: inside, deep, near the edge, seeing both ends, and
    // both new edges deeper than the old one.
    double ab[3], am[3], l2 = 0, t = 0;
    for(int j = 0; j < 3; ++j) { ab[j] = B[j] - A[j]; am[j] = m[j] - A[j]; l2 += ab[j] * ab[j]; t += ab[j] * am[j]; }
    double foot[3];
    along_segment(A.data(), B.data(), l2 > 0 ? std::min(1., std::max(0., t / l2)) : 0., foot);
    if(!near_surface && !(length_between(m, foot) > off_axis * reference)) { keep(); continue; }
    if(!inside(m) || depth(m) < ratio * reference || (least >= 0 && length_between(m, foot) > 2 * reference) ||
       !sees(A.data(), m) || !sees(m, B.data()) || !(least_depth(A.data(), m, 5, nullptr) > least) ||
       !(least_depth(m, B.data(), 5, nullptr) > least))
    {
      keep();
      continue;
    }
    // Its cluster, made in place in the map (`old` keeps the members'
    // nodes, to undo it).
    members.clear();
    std::merge(cluster[a].begin(), cluster[a].end(), cluster[b].begin(), cluster[b].end(),
               std::back_inserter(members));
    std::vector<Index>& label = r.vertex_node;
    old.clear();
    for(Index v : members) old.push_back(label[v]);
    auto undo = [&]() {
      for(std::size_t i = 0; i < members.size(); ++i) label[members[i]] = old[i];
    };
    Index nearest = no_index;
    double nearest_distance = std::numeric_limits<double>::infinity();
    const Index c = Index(r.number_of_nodes());
    for(Index v : members)
    {
      const double dm = length_between(g.point(v), m);
      if(dm < length_between(g.point(v), A.data()) && dm < length_between(g.point(v), B.data()))
      {
        label[v] = c;
        if(dm < nearest_distance) { nearest_distance = dm; nearest = v; }
      }
    }
    if(nearest == no_index) { undo(); keep(); continue; }
    // Only the patch around the nearest vertex moves to c.
    auto labelled = [&](Index x) { return [&label, x](Index v) { return label[v] == x; }; };
    connected_parts(g, std::vector<Index>(1, nearest), labelled(c), visited, order, start);
    const std::size_t patch_size = order.size();
    for(Index v : order) visited[v] = 1;
    for(std::size_t i = 0; i < members.size(); ++i)
      if(label[members[i]] == c && !visited[members[i]]) label[members[i]] = old[i];
    for(Index v : order) visited[v] = 0;
    // What the patch cuts off a cluster (it was connected, so every such
    // piece touches the patch) goes with it: a and b keep their largest
    // piece.
    bool emptied = false;
    for(Index x : {a, b})
    {
      connected_parts(g, members, labelled(x), visited, order, start);
      const std::size_t count = start.size() - 1;
      if(count == 0) { emptied = true; break; }
      std::size_t largest = 0;
      for(std::size_t i = 1; i < count; ++i)
        if(start[i + 1] - start[i] > start[largest + 1] - start[largest]) largest = i;
      std::size_t cut_off = order.size() - (start[largest + 1] - start[largest]);
      if(cut_off > patch_size) { emptied = true; break; }
      for(std::size_t i = 0; i < count; ++i)
        if(i != largest)
          for(Index h = start[i]; h < start[i + 1]; ++h) label[order[h]] = c;
    }
    if(emptied) { undo(); keep(); continue; }
    // The new cluster's vertices see its node no worse than their own (a
    // and b, like m, are inside). Counts: the same whatever the threads.
    patch.clear();
    for(std::size_t i = 0; i < members.size(); ++i)
      if(label[members[i]] == c) patch.push_back(i);
    sees_new.assign(patch.size(), 0);
    sees_old.assign(patch.size(), 0);
    const double depth_m = depth(m), depth_a = depth(A.data()), depth_b = depth(B.data());
    parallel_for(patch.size(), parallel, 256, [&](std::size_t k) {
      const std::size_t i = patch[k];
      sees_new[k] = sees_vertex(m, depth_m, members[i]);
      sees_old[k] = sees_vertex(r.point(old[i]), old[i] == a ? depth_a : depth_b, members[i]);
    });
    long gained = 0;
    for(std::size_t k = 0; k < patch.size(); ++k) gained += long(sees_new[k]) - long(sees_old[k]);
    const bool split = gained >= 0;
    for(std::size_t k = 0; k < patch.size(); ++k)
    {
      const Index v = members[patch[k]];
      r.sight_node[v] = split ? c : old[patch[k]];
      r.sees_sight_node[v] = split ? sees_new[k] : sees_old[k];
    }
    if(!split) { undo(); keep(); continue; }
    r.xyz.insert(r.xyz.end(), m, m + 3);
    cluster[a].clear();
    cluster[b].clear();
    cluster.emplace_back();
    for(Index v : members) cluster[label[v]].push_back(v);
    kept.push_back({a, c});
    kept.push_back({b, c});
    ++added;
  }
  std::sort(kept.begin(), kept.end());
  r.edges.swap(kept);
  return added;
}

}  // namespace internal
}  // namespace Graph_contraction_skeleton
}  // namespace CGAL

#endif  // CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_MEDIAL_EDGE_SUBDIVISION_H
