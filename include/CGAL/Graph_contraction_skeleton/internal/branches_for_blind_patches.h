// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The last step of a reliable map where clusters need not stay connected:
// a branch for every part of the shape that no node sees.
//
// A protrusion shorter than the slicing's bands (a bunny's forepaw, a tail,
// a thumb's tip on a coarse hand) is a bump on its band's piece, and the
// skeleton passes it by: its vertices see no node and no point of any edge
// (the paper's own Fig. 10 loses the bunny's forelegs). Such a patch of
// blind vertices gets a node of its own, at the centre of the largest ball
// inside the shape that touches the patch's most central vertex (the
// protrusion's medial point), joined by an edge to the nearest point of the
// skeleton it sees through the inside. Where it sees none (an elephant's
// ear, a thin plate that curves away from the body), the branch bends:
// it runs through the medial points of the vertices along the surface's
// shortest path from the patch to a vertex that sees its node. The new
// branch ends in a leaf: the skeleton's topology stays as it was.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_BRANCHES_FOR_BLIND_PATCHES_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_BRANCHES_FOR_BLIND_PATCHES_H

#include <CGAL/Graph_contraction_skeleton/internal/Eccentricity.h>
#include <CGAL/Graph_contraction_skeleton/internal/Refined_skeleton.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/parallel_for.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>
#include <CGAL/Graph_contraction_skeleton/internal/shrinking_ball.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// Adds a leaf node for every connected patch of vertices `v` with
/// `blind[v]` (of closed components; they see no node) of at least
/// `min_vertices` vertices whose area (`g.weight`) is at least
/// `min_area_fraction` of their component's (so that the same parts get
/// branches whatever the mesh's resolution) and at least `min_disc_fraction`
/// of that of a disc of the ball's radius (a shallow dent in a thick part
/// is not a protrusion): the centre of the largest ball inside touching
/// the patch's most central vertex (the last one a breadth-first search from
/// the patch's rim reaches; shrinking_ball.h; where that centre is not
/// strictly inside, the next most central vertex's, up to `centre_tries`
/// of them), if it sees at least `min_vertices` of the patch. Its edge goes to the nearest
/// point of the skeleton of the same component (`component`, per vertex)
/// that it sees through the inside, among the 32 nearest of the nodes and
/// the 15 points inside every edge; a point inside an edge becomes a node
/// that splits it, and takes the vertices of the edge's two clusters that
/// are nearer to it than to their own node and see it (a point that would
/// take none is passed over). Without such a point, the branch follows the
/// surface's shortest path from the centre vertex to the nearest vertex
/// that is not blind: from the centre, the farthest medial point (the
/// shrinking ball's centre) of the path's vertices that it sees becomes an
/// inner node, and so on, at most `max_inner_nodes` times, until one sees a
/// point of the skeleton as above; failing that, the last one is joined to
/// the node that the path's end vertex sees, through the point of that line
/// of sight nearest to the node (among nine) that it sees. Every inner node
/// takes the path vertex it came from (the end vertex, for the point on its
/// line of sight); the branch is not made if that would empty a cluster.
/// Where the bent branch fails too (a lip, whose nearest skeleton points lie
/// beyond the mouth), the leaf's edge goes to the nearest point it sees
/// among all the points of the skeleton, however far. The patch's vertices
/// that see the new leaf take it as their node. No cluster is emptied.
/// `triangle_flipped`: per triangle, as in Input_topology. Patches are
/// taken in the order of their first vertex; only the visibility tests run
/// in parallel, so the result does not depend on `parallel`. Returns the
/// number of branches added; `blind` is updated.
inline std::size_t add_branches_for_blind_patches(const Surface_graph& g, const std::vector<char>& triangle_flipped,
                                                  const Interior_depth& depth, bool parallel,
                                                  const std::vector<Index>& component, Refined_skeleton& r,
                                                  std::vector<char>& blind, std::size_t min_vertices = 5,
                                                  double min_area_fraction = 2e-4, std::size_t max_inner_nodes = 8,
                                                  std::size_t centre_tries = 8, double min_disc_fraction = 0.5)
{
  const std::size_t n = g.number_of_vertices();
  if(depth.empty() || blind.size() != n || r.number_of_nodes() == 0) return 0;
  std::vector<Index>& label = r.vertex_node;
  std::vector<Index> seeds;
  for(Index v = 0; v < n; ++v)
    if(blind[v]) seeds.push_back(v);
  if(seeds.size() < min_vertices) return 0;
  std::vector<char> visited(n, 0);
  std::vector<Index> order, start;
  connected_parts(g, seeds, [&](Index v) { return blind[v] != 0; }, visited, order, start);

  const std::size_t nn0 = r.number_of_nodes();
  std::vector<Index> node_component(nn0, no_index);
  std::vector<std::size_t> size(nn0, 0);
  // Per node, its vertices, and those that have since left it (a vertex
  // is listed under every node it has had; label[] says which it has now).
  std::vector<std::vector<Index> > listed(nn0);
  std::vector<double> component_area;
  for(Index v = 0; v < n; ++v)
  {
    node_component[label[v]] = component[v];
    ++size[label[v]];
    listed[label[v]].push_back(v);
    if(component[v] >= component_area.size()) component_area.resize(component[v] + 1, 0.);
    component_area[component[v]] += g.weight[v];
  }
  std::vector<char> node_inside(nn0, 0);
  parallel_for(nn0, parallel, 64, [&](std::size_t a) { node_inside[a] = depth.is_strictly_inside(r.point(Index(a))); });
  std::vector<std::size_t> degree(nn0, 0);
  for(const auto& e : r.edges)
  {
    ++degree[e[0]];
    ++degree[e[1]];
  }

  // The point of the skeleton of component `part` nearest to `from` that
  // `from` sees through the inside, among the `most` nearest of the nodes
  // and the 15 points inside every edge, as a node (a point inside an edge
  // splits it); no_index if there is none.
  auto find_joint = [&](const double* from, Index part, std::size_t most) {
    constexpr int steps = 16;
    std::vector<std::pair<double, std::pair<std::size_t, int> > > near;  // (distance, (edge, step))
    for(std::size_t e = 0; e < r.edges.size(); ++e)
    {
      const Index a = r.edges[e][0], b = r.edges[e][1];
      if(!node_inside[a] || !node_inside[b] || node_component[a] != part) continue;
      for(int t = 0; t <= steps; ++t)
      {
        double x[3];
        along_segment(r.point(a), r.point(b), double(t) / steps, x);
        near.push_back({length_between(from, x), {e, t}});
      }
    }
    for(Index a = 0; a < r.number_of_nodes(); ++a)  // isolated nodes
      if(node_inside[a] && node_component[a] == part && degree[a] == 0)
        near.push_back({length_between(from, r.point(a)), {std::size_t(-1), int(a)}});
    const std::size_t tries = std::min(most, near.size());
    std::partial_sort(near.begin(), near.begin() + std::ptrdiff_t(tries), near.end());
    Index joint = no_index;
    for(std::size_t j = 0; j < tries && joint == no_index; ++j)
    {
      const std::size_t e = near[j].second.first;
      const int t = near[j].second.second;
      double x[3];
      if(e == std::size_t(-1))
      {
        if(!depth.crosses_surface(from, r.point(Index(t)))) joint = Index(t);
        continue;
      }
      const Index a = r.edges[e][0], b = r.edges[e][1];
      along_segment(r.point(a), r.point(b), double(t) / steps, x);
      if(depth.crosses_surface(from, x) || !depth.is_strictly_inside(x)) continue;
      if(t == 0 || t == steps)
      {
        joint = t == 0 ? a : b;
        continue;
      }
      // A point inside the edge becomes a node: it takes the vertices of
      // a's and b's clusters nearer to it than to their own node that see
      // it; without any, the edge is not split there.
      const Index j_node = Index(r.number_of_nodes());
      const double x_clear = depth.clear_radius(x);
      std::vector<Index> takers;
      for(Index end : {a, b})
        for(Index v : listed[end])
          if(label[v] == end && length_between(g.point(v), x) < length_between(g.point(v), r.point(end)))
            takers.push_back(v);
      std::sort(takers.begin(), takers.end());
      std::vector<char> taker_sees(takers.size(), 0);
      parallel_for(takers.size(), parallel, 64,
                   [&](std::size_t i) { taker_sees[i] = depth.sees(x, takers[i], g.point(takers[i]), x_clear); });
      std::size_t taken = 0;
      listed.emplace_back();
      for(std::size_t i = 0; i < takers.size(); ++i)
      {
        const Index v = takers[i];
        if(!taker_sees[i] || size[label[v]] <= 1) continue;
        --size[label[v]];
        label[v] = j_node;
        blind[v] = 0;
        listed.back().push_back(v);
        ++taken;
      }
      if(taken == 0)
      {
        listed.pop_back();
        continue;
      }
      r.xyz.insert(r.xyz.end(), x, x + 3);
      size.push_back(taken);
      node_component.push_back(part);
      node_inside.push_back(1);
      degree.push_back(2);
      r.edges[e] = {a, j_node};
      r.edges.push_back({b, j_node});
      joint = j_node;
    }
    return joint;
  };

  // The surface's shortest path (along the edges) from vertex s to the
  // nearest vertex that is not blind (of the lowest index among the
  // nearest), s first; just s if there is none.
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<Index> parent(n, no_index);
  auto shortest_path_to_seeing_vertex = [&](Index s) {
    std::vector<Index> touched{s};
    distance[s] = 0;
    shortest_distances(
      g, {s}, distance, [&](Index v, Index) { return blind[v] != 0; },
      [&](Index v, Index w, std::size_t) { return length_between(g.point(v), g.point(w)); },
      [&](Index v, Index w) {
        parent[w] = v;
        touched.push_back(w);
      });
    Index end = no_index;
    for(Index v : touched)
      if(!blind[v] && (end == no_index || distance[v] < distance[end] || (distance[v] == distance[end] && v < end)))
        end = v;
    std::vector<Index> path;
    for(Index v = end; v != no_index && v != s; v = parent[v]) path.push_back(v);
    path.push_back(s);
    std::reverse(path.begin(), path.end());
    for(Index v : touched)
    {
      distance[v] = std::numeric_limits<double>::infinity();
      parent[v] = no_index;
    }
    return path;
  };

  std::vector<Index> ring(n, no_index);  // per patch vertex, its breadth-first rank from the rim
  std::vector<char> sees;
  std::size_t added = 0;
  for(std::size_t k = 0; k + 1 < start.size(); ++k)
  {
    const Index* patch = &order[start[k]];
    const std::size_t count = start[k + 1] - start[k];
    if(count < min_vertices) continue;
    double area = 0;
    for(std::size_t i = 0; i < count; ++i) area += g.weight[patch[i]];
    if(area < min_area_fraction * component_area[component[patch[0]]]) continue;
    // The most central vertex: the last one a breadth-first search from
    // the rim (patch vertices with a neighbour outside the patch) reaches.
    std::vector<Index> queue;
    for(std::size_t i = 0; i < count; ++i)
    {
      const Index v = patch[i];
      bool rim = false;
      for(const Index* q = g.neighbours_begin(v); q != g.neighbours_end(v) && !rim; ++q) rim = !blind[*q];
      ring[v] = rim ? 0 : no_index;
      if(rim) queue.push_back(v);
    }
    if(queue.empty()) queue.push_back(patch[0]);  // a whole component is blind
    for(std::size_t h = 0; h < queue.size(); ++h)
      for(const Index* q = g.neighbours_begin(queue[h]); q != g.neighbours_end(queue[h]); ++q)
        if(blind[*q] && ring[*q] == no_index)
        {
          ring[*q] = ring[queue[h]] + 1;
          queue.push_back(*q);
        }
    for(std::size_t i = 0; i < count; ++i) ring[patch[i]] = no_index;
    // The ball, from a radius as large as the patch. At a thin tip (an
    // octopus's arm) the ball at the most central vertex does not shrink
    // (the surface closest to its centre is the vertex's own ring) and its
    // centre ends outside: then the next most central vertex's, up to
    // `centre_tries` of them.
    Index centre_vertex = no_index;
    double extent = 0, radius = 0, m[3];
    for(std::size_t t = 0; t < std::min(centre_tries, queue.size()) && centre_vertex == no_index; ++t)
    {
      const Index v = queue[queue.size() - 1 - t];
      double reach = 0, inward[3];
      for(std::size_t i = 0; i < count; ++i) reach = std::max(reach, length_between(g.point(patch[i]), g.point(v)));
      if(!inward_normal(g, triangle_flipped, v, inward)) continue;
      radius = shrinking_ball(
        g, v, inward, std::max(reach, 1e-12),
        [&depth](const double* c, double* q, Index& hint) { depth.closest_point(c, q, hint); }, 32, m);
      if(radius > 0 && depth.is_strictly_inside(m))
      {
        centre_vertex = v;
        extent = reach;
      }
    }
    if(centre_vertex == no_index || area < min_disc_fraction * M_PI * radius * radius) continue;
    const double clear = depth.clear_radius(m);
    sees.assign(count, 0);
    parallel_for(count, parallel, 64, [&](std::size_t i) { sees[i] = depth.sees(m, patch[i], g.point(patch[i]), clear); });
    std::size_t seen = 0;
    for(char s : sees) seen += s != 0;
    if(seen < min_vertices) continue;
    // The joint: the point of the component's skeleton nearest to the
    // centre that it sees through the inside (nodes, and 15 points inside
    // every edge).
    const Index part = component[centre_vertex];
    constexpr std::size_t near_tries = 32, all = std::numeric_limits<std::size_t>::max();
    Index joint = find_joint(m, part, near_tries);
    // Where no straight segment from the centre reaches the skeleton (an
    // ear: a thin, curved plate), the branch follows the surface's
    // shortest path from the centre vertex to the nearest vertex that sees
    // its node, through the medial points of the path's vertices: from the
    // centre, the farthest medial point along the path that it sees
    // becomes a node, and so on until one sees a point of the skeleton.
    // Each such node takes its own path vertex (which its ball touches).
    // Failing that, the last one joins the node the path's end vertex sees,
    // through the point of that line of sight nearest to the node that it
    // sees (among nine), which takes the end vertex.
    std::vector<std::pair<std::array<double, 3>, Index> > inner;  // the branch's inner nodes and their vertex, from the leaf on
    inner.reserve(max_inner_nodes);
    if(joint == no_index)
    {
      const std::vector<Index> path = shortest_path_to_seeing_vertex(centre_vertex);
      std::vector<std::array<double, 3> > medial(path.size(), {0., 0., 0.});
      std::vector<char> usable(path.size(), 0);
      parallel_for(path.size(), parallel, 4, [&](std::size_t i) {
        if(i == 0) return;
        const Index v = path[i];
        double in[3];
        if(!inward_normal(g, triangle_flipped, v, in)) return;
        const double rad = shrinking_ball(
          g, v, in, std::max(extent, 1e-12),
          [&depth](const double* c, double* q, Index& hint) { depth.closest_point(c, q, hint); }, 32, medial[i].data());
        usable[i] = rad > 0 && depth.is_strictly_inside(medial[i].data()) &&
                    depth.sees(medial[i].data(), v, g.point(v), depth.clear_radius(medial[i].data()));
      });
      const double* from = m;
      std::size_t at = 0;
      while(joint == no_index && inner.size() < max_inner_nodes)
      {
        std::size_t next = 0;
        for(std::size_t i = path.size(); i-- > at + 1 && next == 0;)
          if(usable[i] && size[label[path[i]]] > 1 && !depth.crosses_surface(from, medial[i].data())) next = i;
        if(next == 0) break;
        inner.push_back({medial[next], path[next]});
        at = next;
        from = inner.back().first.data();
        joint = find_joint(from, part, near_tries);
      }
      const Index u = path.back();
      if(joint == no_index && !inner.empty() && inner.back().second == u)  // the end vertex goes to the last point
      {
        inner.pop_back();
        from = inner.empty() ? m : inner.back().first.data();
      }
      if(joint == no_index && !blind[u] && inner.size() < max_inner_nodes && node_inside[label[u]] &&
         size[label[u]] > 1)
      {
        const Index end_node = label[u];
        for(int i = 9; i >= 1; --i)  // the point nearest to the node that `from` sees
        {
          std::array<double, 3> x;
          along_segment(g.point(u), r.point(end_node), 0.1 * i, x.data());
          if(!depth.is_strictly_inside(x.data()) || depth.crosses_surface(from, x.data()) ||
             depth.crosses_surface(x.data(), r.point(end_node)) ||
             !depth.sees(x.data(), u, g.point(u), depth.clear_radius(x.data())))
            continue;
          inner.push_back({x, u});
          joint = end_node;
          break;
        }
      }
      // The inner nodes' vertices must leave nodes that keep others (the
      // joint's split may have taken some since).
      std::vector<std::size_t> leaving(r.number_of_nodes(), 0);
      for(const auto& q : inner) ++leaving[label[q.second]];
      for(const auto& q : inner)
        if(size[label[q.second]] <= leaving[label[q.second]]) joint = no_index;
    }
    // Neither a near point nor a bend: the nearest point that the leaf
    // sees, however far (CGAL's man.off: the leaf in a lip sees none of the
    // hundreds of points nearest to it, beyond the mouth, but one farther
    // in the head).
    if(joint == no_index)
    {
      inner.clear();
      joint = find_joint(m, part, all);
    }
    if(joint == no_index) continue;
    // The inner nodes, from the joint towards the leaf.
    Index attach = joint;
    for(std::size_t j = inner.size(); j-- > 0;)
    {
      const Index v = inner[j].second, q = Index(r.number_of_nodes());
      --size[label[v]];
      label[v] = q;
      blind[v] = 0;
      size.push_back(1);
      listed.push_back({v});
      r.xyz.insert(r.xyz.end(), inner[j].first.begin(), inner[j].first.end());
      r.edges.push_back({attach, q});
      node_component.push_back(part);
      node_inside.push_back(1);
      degree.push_back(1);
      ++degree[attach];
      attach = q;
    }
    if(!inner.empty()) ++added;
    const Index c = Index(r.number_of_nodes());
    size.push_back(0);
    listed.emplace_back();
    for(std::size_t i = 0; i < count; ++i)
    {
      const Index v = patch[i];
      if(!sees[i] || size[label[v]] <= 1) continue;
      --size[label[v]];
      ++size[c];
      label[v] = c;
      blind[v] = 0;
      listed.back().push_back(v);
    }
    if(size[c] == 0)  // (the last inner node, if any, is then the leaf)
    {
      size.pop_back();
      listed.pop_back();
      continue;
    }
    r.xyz.insert(r.xyz.end(), m, m + 3);
    r.edges.push_back({attach, c});
    node_component.push_back(part);
    node_inside.push_back(1);
    degree.push_back(1);
    ++degree[attach];
    if(inner.empty()) ++added;
  }
  std::sort(r.edges.begin(), r.edges.end());
  return added;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
