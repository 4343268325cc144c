// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The topology certificate of ALGORITHM.md. When no mesh face has three
// clusters, the boundaries between clusters are disjoint circles and, on a
// closed orientable component of genus g,
//
//   cycle rank = g - sum_i genus(R_i) - sum_{adjacent pairs} (circles - 1).
//
// So the skeleton has exactly g cycles iff every cluster region has genus 0
// and every two adjacent clusters share one circle. This file computes both
// (region_topology, for any clustering; region_is_simple, for one region;
// union_is_simple, the same for two clusters from their summaries), which
// also serve as the test that keeps graph contraction from changing the
// topology; and the splits that repair a violation.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_TOPOLOGY_CERTIFICATE_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_TOPOLOGY_CERTIFICATE_H

#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/surface_graph_from_polygons.h>

#include <algorithm>
#include <array>
#include <initializer_list>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// Genus of every cluster region (the union of its vertices' dual cells) on
/// a closed surface, for any clustering, triple faces allowed: genus =
/// (2 - chi - b) / 2, with chi = V - E + F of the cluster's induced
/// subcomplex and b the number of its boundary curves. A boundary curve is
/// traced through cut edges, each seen from each of its two sides: inside a
/// face, the two cut edges at a corner of the cluster are consecutive on its
/// boundary. Clusters touching a mesh border are reported as genus 0.
/// Also lists the pairs of clusters whose contact falls into several
/// separate arcs or circles: a simple graph would keep one edge for them and
/// lose the cycle they enclose.
struct Region_topology
{
  std::vector<long> genus;                        ///< per cluster
  std::vector<std::array<Index, 2> > multi_contact;  ///< pairs touching along several arcs or circles
  /// For every cut edge between the clusters of a multi-contact pair:
  /// (pair index, stretch index, endpoint in pair[0], endpoint in pair[1]).
  std::vector<std::array<Index, 4> > stretch_edges;
};

inline Region_topology region_topology(const Surface_graph& g, const std::vector<Index>& label, std::size_t k)
{
  const std::size_t n = g.number_of_vertices();
  const std::size_t ne = g.edge_ends.size();
  std::vector<long> chi(k, 0);
  std::vector<char> touches_border(k, 0);
  for(Index v = 0; v < n; ++v)
  {
    ++chi[label[v]];
    if(g.link[v] != Link_kind::cycle) touches_border[label[v]] = 1;
  }
  // Cut edges (ends in two clusters) are numbered apart: only they enter
  // the union-finds below, and with large clusters they are few; the
  // passes after the faces' run over their list only.
  std::vector<Index> cut(ne, no_index), cut_edges;
  for(Index e = 0; e < ne; ++e)
  {
    const Index a = label[g.edge_ends[e][0]], b = label[g.edge_ends[e][1]];
    if(a == b) --chi[a];
    else { cut[e] = Index(cut_edges.size()); cut_edges.push_back(e); }
  }
  const Index cuts = Index(cut_edges.size());
  // Element 2i is cut edge i seen from its first endpoint's cluster, 2i + 1
  // from the other's.
  auto element = [&](Index e, Index from) { return 2 * cut[e] + (from == g.edge_ends[e][0] ? 0 : 1); };
  Union_find boundary(2 * std::size_t(cuts));
  Union_find contact(cuts);  // cut edges of one pair, joined along their common boundary
  for(std::size_t t = 0; t < g.triangles.size(); ++t)
  {
    const auto& f = g.triangles[t];
    const auto& fe = g.triangle_edges[t];  // fe[c] joins corners c and c + 1
    const Index l[3] = {label[f[0]], label[f[1]], label[f[2]]};
    if(l[0] == l[1] && l[1] == l[2]) { ++chi[l[0]]; continue; }
    if(l[0] == l[1] || l[1] == l[2] || l[0] == l[2])
    {
      // Two labels: the face's two cut edges are one stretch of contact.
      const int odd = l[0] == l[1] ? 2 : (l[1] == l[2] ? 0 : 1);
      contact.unite(cut[fe[odd]], cut[fe[(odd + 2) % 3]]);
    }
    for(int c = 0; c < 3; ++c)
    {
      // At corner c: its edge to corner c + 1 is fe[c], to corner c + 2 is
      // fe[c + 2]; the far edge, between c + 1 and c + 2, is fe[c + 1].
      const Index a = f[c], b = f[(c + 1) % 3], d = f[(c + 2) % 3];
      const Index ab = fe[c], ad = fe[(c + 2) % 3], bd = fe[(c + 1) % 3];
      const bool cut_b = l[(c + 1) % 3] != l[c], cut_d = l[(c + 2) % 3] != l[c];
      if(cut_b && cut_d) boundary.unite(element(ab, a), element(ad, a));
      else if(cut_b) boundary.unite(element(ab, a), element(bd, d));   // d is inside, b outside
      else if(cut_d) boundary.unite(element(ad, a), element(bd, b));   // b is inside, d outside
    }
  }
  std::vector<long> loops(k, 0);
  std::vector<std::array<Index, 2> > pairs;
  for(Index i = 0; i < cuts; ++i)
  {
    const Index e = cut_edges[i];
    const Index u = g.edge_ends[e][0], w = g.edge_ends[e][1];
    if(boundary.find(2 * i) == 2 * i) ++loops[label[u]];
    if(boundary.find(2 * i + 1) == 2 * i + 1) ++loops[label[w]];
    if(contact.find(i) == i) pairs.push_back({std::min(label[u], label[w]), std::max(label[u], label[w])});
  }
  Region_topology out;
  out.genus.assign(k, 0);
  for(Index c = 0; c < k; ++c)
    out.genus[c] = touches_border[c] ? 0 : (2 - chi[c] - loops[c]) / 2;
  std::sort(pairs.begin(), pairs.end());
  for(std::size_t i = 1; i < pairs.size(); ++i)
    if(pairs[i] == pairs[i - 1] && (out.multi_contact.empty() || out.multi_contact.back() != pairs[i]))
      out.multi_contact.push_back(pairs[i]);
  if(out.multi_contact.empty()) return out;
  std::vector<Index> stretch(cuts, no_index);
  std::vector<Index> stretches_of_pair(out.multi_contact.size(), 0);
  for(Index e : cut_edges)
  {
    const Index u = g.edge_ends[e][0], w = g.edge_ends[e][1];
    const Index a = label[u], b = label[w];
    const std::array<Index, 2> key = {std::min(a, b), std::max(a, b)};
    auto it = std::lower_bound(out.multi_contact.begin(), out.multi_contact.end(), key);
    if(it == out.multi_contact.end() || *it != key) continue;
    const Index pair_index = Index(it - out.multi_contact.begin());
    const Index r = contact.find(cut[e]);
    if(stretch[r] == no_index) stretch[r] = stretches_of_pair[pair_index]++;
    const Index in_first = a == key[0] ? u : w;
    const Index in_second = in_first == u ? w : u;
    out.stretch_edges.push_back({pair_index, stretch[r], in_first, in_second});
  }
  return out;
}

/// What union_is_simple() needs to know of every cluster of a labelling:
/// the Euler characteristic of its induced subcomplex (its vertices, minus
/// the edges and plus the faces whose ends are all in it), whether it has a
/// vertex on a mesh border, and its boundary vertices (those with a
/// neighbour in another cluster). Made for all clusters at once, or one
/// cluster at a time where only a few are asked about (summarise()).
struct Cluster_summaries
{
  std::vector<long> chi;
  std::vector<char> on_border;
  std::vector<std::vector<Index> > boundary;
  std::vector<char> known;  ///< per cluster: whether the three above are filled

  /// No cluster summarised yet.
  explicit Cluster_summaries(std::size_t k) : chi(k, 0), on_border(k, 0), boundary(k), known(k, 0) {}

  /// Cluster c's summary, from its vertices [begin, end), all of them, in
  /// time proportional to their number.
  void summarise(const Surface_graph& g, const std::vector<Index>& label, Index c, const Index* begin,
                 const Index* end)
  {
    long x = 0;
    char border = 0;
    std::vector<Index>& out = boundary[c];
    out.clear();
    for(const Index* it = begin; it != end; ++it)
    {
      const Index v = *it;
      ++x;
      if(g.link[v] != Link_kind::cycle) border = 1;
      bool cut = false;
      for(const Index* p = g.neighbours_begin(v); p != g.neighbours_end(v); ++p)
        if(label[*p] != c) cut = true;
        else if(v < *p) --x;
      if(cut) out.push_back(v);
      for(Index j = g.triangle_begin[v]; j < g.triangle_begin[v + 1]; ++j)
      {
        const auto& f = g.triangles[g.vertex_triangles[j]];
        if(f[0] == v && label[f[1]] == c && label[f[2]] == c) ++x;  // counted from its first corner
      }
    }
    chi[c] = x;
    on_border[c] = border;
    known[c] = 1;
  }

  Cluster_summaries(const Surface_graph& g, const std::vector<Index>& label, std::size_t k)
    : chi(k, 0), on_border(k, 0), boundary(k), known(k, 1)
  {
    const std::size_t n = g.number_of_vertices();
    std::vector<char> is_boundary(n, 0);
    for(Index v = 0; v < n; ++v)
    {
      ++chi[label[v]];
      if(g.link[v] != Link_kind::cycle) on_border[label[v]] = 1;
    }
    for(const auto& e : g.edge_ends)
    {
      const Index a = label[e[0]], b = label[e[1]];
      if(a == b) --chi[a];
      else is_boundary[e[0]] = is_boundary[e[1]] = 1;
    }
    for(const auto& f : g.triangles)
      if(label[f[0]] == label[f[1]] && label[f[1]] == label[f[2]]) ++chi[label[f[0]]];
    for(Index v = 0; v < n; ++v)
      if(is_boundary[v]) boundary[label[v]].push_back(v);
  }

  /// Records that cluster b has joined cluster a (`label` already says so),
  /// their union having Euler characteristic `merged_chi`.
  void merge(const Surface_graph& g, const std::vector<Index>& label, Index a, Index b, long merged_chi)
  {
    std::vector<Index> kept;
    for(Index c : {a, b})
      for(Index v : boundary[c])
        for(const Index* p = g.neighbours_begin(v); p != g.neighbours_end(v); ++p)
          if(label[*p] != a)
          {
            kept.push_back(v);
            break;
          }
    boundary[a].swap(kept);
    boundary[b].clear();
    chi[a] = merged_chi;
    chi[b] = 0;
    on_border[a] = on_border[a] || on_border[b];
    on_border[b] = 0;
  }
};

namespace detail {

/// The part of the tests below that follows R's boundary. `cut` lists R's
/// cut edges (`scratch[e]` is the local index of each, and is reset to
/// no_index here); `visit` lists, each once, every vertex of R that has a
/// cut edge or a face with `counts_as_inside(f)`; such faces, all of whose
/// corners are in R, add one to `chi` (which holds R's Euler characteristic
/// without them, and is left with it). Whether R has genus 0 and touches
/// every other cluster along one stretch at most; regions `on_border` pass.
template <class In, class Counts_as_inside>
bool boundary_is_simple(const Surface_graph& g, const std::vector<Index>& label, const In& in,
                        std::initializer_list<const std::vector<Index>*> visit, const Counts_as_inside& counts_as_inside,
                        const std::vector<Index>& cut, std::vector<Index>& scratch, bool on_border, long& chi)
{
  Union_find boundary(cut.size()), contact(cut.size());
  for(const std::vector<Index>* vertices : visit)
    for(Index v : *vertices)
      for(Index j = g.triangle_begin[v]; j < g.triangle_begin[v + 1]; ++j)
      {
        const Index t = g.vertex_triangles[j];
        const auto& f = g.triangles[t];
        const auto& fe = g.triangle_edges[t];
        // Visit each face once, from its first corner in R.
        int first = 0;
        while(!in(f[first])) ++first;
        if(f[first] != v) continue;
        const bool r[3] = {in(f[0]), in(f[1]), in(f[2])};
        const int inside = int(r[0]) + int(r[1]) + int(r[2]);
        if(inside == 3)
        {
          if(counts_as_inside(f)) ++chi;
          continue;
        }
        if(inside == 2)
        {
          // The corner outside: its two edges are one stretch of R's boundary.
          const int o = !r[0] ? 0 : (!r[1] ? 1 : 2);
          const Index e1 = scratch[fe[o]], e2 = scratch[fe[(o + 2) % 3]];
          boundary.unite(e1, e2);
          contact.unite(e1, e2);  // the face has two labels: R and the outside corner's
        }
        else
        {
          // One corner in R: its two edges are consecutive on R's boundary;
          // they touch one cluster along one stretch if the two other corners
          // share a label.
          const int c = r[0] ? 0 : (r[1] ? 1 : 2);
          const Index e1 = scratch[fe[c]], e2 = scratch[fe[(c + 2) % 3]];
          boundary.unite(e1, e2);
          if(label[f[(c + 1) % 3]] == label[f[(c + 2) % 3]]) contact.unite(e1, e2);
        }
      }
  long loops = 0;
  std::vector<Index> stretch_owner;  // the outside cluster of each contact stretch
  for(Index i = 0; i < cut.size(); ++i)
  {
    if(boundary.find(i) == i) ++loops;
    if(contact.find(i) == i)
    {
      const auto& e = g.edge_ends[cut[i]];
      stretch_owner.push_back(in(e[0]) ? label[e[1]] : label[e[0]]);
    }
  }
  for(Index e : cut) scratch[e] = no_index;
  if(on_border) return true;
  if((2 - chi - loops) / 2 != 0) return false;
  std::sort(stretch_owner.begin(), stretch_owner.end());
  return std::adjacent_find(stretch_owner.begin(), stretch_owner.end()) == stretch_owner.end();
}

} // namespace detail

/// The topology test of one region only, in time proportional to its size:
/// whether the union R of the clusters `a` and `b` (a == b for a single
/// cluster) has genus 0 and touches every other cluster along one stretch at
/// most. `members` lists R's vertices. Regions on a mesh border pass.
/// `scratch` must have one entry per edge, all no_index; it is left so.
inline bool region_is_simple(const Surface_graph& g, const std::vector<Index>& label, Index a, Index b,
                             const std::vector<Index>& members, std::vector<Index>& scratch)
{
  auto in = [&](Index v) { return label[v] == a || label[v] == b; };
  for(Index v : members)
    if(g.link[v] != Link_kind::cycle) return true;
  long chi = long(members.size());
  std::vector<Index> cut;  // local cut edges, scratch[e] = local index
  for(Index v : members)
  {
    for(Index i = g.neighbour_begin[v]; i < g.neighbour_begin[v + 1]; ++i)
    {
      const Index w = g.neighbours[i], e = g.neighbour_edge[i];
      if(in(w)) { if(v < w) --chi; }
      else if(scratch[e] == no_index) { scratch[e] = Index(cut.size()); cut.push_back(e); }
    }
  }
  return detail::boundary_is_simple(g, label, in, {&members}, [](const std::array<Index, 3>&) { return true; },
                                    cut, scratch, false, chi);
}

/// region_is_simple() for the union R of two distinct clusters `a` and `b`,
/// from their summaries, in time proportional to their boundaries: R's
/// Euler characteristic is theirs, minus the edges and plus the faces that
/// join them (`merged_chi`, set in every case), and every cut edge of R and
/// every face across its boundary or joining a and b has a corner on a's or
/// b's boundary.
inline bool union_is_simple(const Surface_graph& g, const std::vector<Index>& label, Index a, Index b,
                            const Cluster_summaries& summaries, std::vector<Index>& scratch, long& merged_chi)
{
  auto in = [&](Index v) { return label[v] == a || label[v] == b; };
  merged_chi = summaries.chi[a] + summaries.chi[b];
  std::vector<Index> cut;  // R's cut edges, scratch[e] = local index
  for(Index c : {a, b})
    for(Index v : summaries.boundary[c])
      for(Index i = g.neighbour_begin[v]; i < g.neighbour_begin[v + 1]; ++i)
      {
        const Index w = g.neighbours[i], e = g.neighbour_edge[i];
        if(in(w)) { if(c == a && label[w] == b) --merged_chi; }  // an edge joining a and b, counted from a
        else if(scratch[e] == no_index) { scratch[e] = Index(cut.size()); cut.push_back(e); }
      }
  const auto joins_a_and_b = [&](const std::array<Index, 3>& f) {
    return label[f[0]] != label[f[1]] || label[f[1]] != label[f[2]];
  };
  return detail::boundary_is_simple(g, label, in, {&summaries.boundary[a], &summaries.boundary[b]}, joins_a_and_b,
                                    cut, scratch, summaries.on_border[a] || summaries.on_border[b], merged_chi);
}

/// Splits cluster `c` into the Voronoi regions (breadth-first, inside the
/// cluster) of the given source sets; the first region keeps label `c`, the
/// others get new labels from `next_label` on. Every region is connected.
inline void split_cluster(const Surface_graph& g, std::vector<Index>& label, Index c,
                          const std::vector<std::vector<Index> >& sources, Index& next_label)
{
  const std::size_t n = g.number_of_vertices();
  std::vector<Index> part(n, no_index), queue;
  for(std::size_t s = 0; s < sources.size(); ++s)
    for(Index v : sources[s])
      if(label[v] == c && part[v] == no_index) { part[v] = Index(s); queue.push_back(v); }
  for(std::size_t head = 0; head < queue.size(); ++head)
  {
    const Index v = queue[head];
    for(const Index* p = g.neighbours_begin(v); p != g.neighbours_end(v); ++p)
      if(label[*p] == c && part[*p] == no_index) { part[*p] = part[v]; queue.push_back(*p); }
  }
  std::vector<Index> new_label(sources.size(), no_index);
  new_label[0] = c;
  for(Index v : queue)
  {
    Index& l = new_label[part[v]];
    if(l == no_index) l = next_label++;
    label[v] = l;
  }
}

/// Two far-apart vertices of cluster c (a double breadth-first sweep).
inline std::vector<std::vector<Index> > far_pair(const Surface_graph& g, const std::vector<Index>& label, Index c)
{
  const std::size_t n = g.number_of_vertices();
  Index start = no_index;
  for(Index v = 0; v < n && start == no_index; ++v) if(label[v] == c) start = v;
  auto farthest = [&](Index s) {
    std::vector<char> seen(n, 0);
    std::vector<Index> queue(1, s);
    seen[s] = 1;
    for(std::size_t h = 0; h < queue.size(); ++h)
      for(const Index* p = g.neighbours_begin(queue[h]); p != g.neighbours_end(queue[h]); ++p)
        if(label[*p] == c && !seen[*p]) { seen[*p] = 1; queue.push_back(*p); }
    return queue.back();
  };
  const Index a = farthest(start), b = farthest(a);
  return {{a}, {b}};
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
