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
// and, when they fail, splits the offending cluster so that the handle it
// swallowed becomes visible to the skeleton again.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_TOPOLOGY_CERTIFICATE_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_TOPOLOGY_CERTIFICATE_H

#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/surface_graph_from_polygons.h>

#include <algorithm>
#include <array>
#include <map>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

struct Topology_certificate
{
  bool applicable = false;             ///< no face has three clusters
  std::vector<long> cluster_genus;     ///< per cluster
  std::vector<Index> cluster_circles;  ///< boundary circles per cluster
  /// (a, b, number of circles shared) for every adjacent pair, a < b.
  std::vector<std::array<Index, 3> > pairs;
  /// The a-side vertices of every circle of every pair that shares more than
  /// one circle: (pair index, circle id, vertex).
  std::vector<std::array<Index, 3> > multi_circle_vertices;

  bool holds() const
  {
    if(!applicable) return false;
    for(long gk : cluster_genus) if(gk != 0) return false;
    for(const auto& p : pairs) if(p[2] != 1) return false;
    return true;
  }
};

/// Computes the certificate of `labels` (k clusters) on a closed surface.
inline Topology_certificate certify(const Surface_graph& g, const std::vector<Index>& label, std::size_t k)
{
  Topology_certificate cert;
  // Cut edges, indexed.
  std::vector<std::array<Index, 2> > cut;
  const std::size_t n = g.number_of_vertices();
  std::vector<long> chi(k, 0);
  for(Index v = 0; v < n; ++v)
  {
    ++chi[label[v]];
    for(const Index* p = g.neighbours_begin(v); p != g.neighbours_end(v); ++p)
    {
      if(*p < v) continue;
      if(label[*p] != label[v]) cut.push_back({v, *p});
      else --chi[label[v]];
    }
  }
  std::sort(cut.begin(), cut.end());
  auto cut_index = [&](Index a, Index b) {
    const std::array<Index, 2> e = {std::min(a, b), std::max(a, b)};
    return Index(std::lower_bound(cut.begin(), cut.end(), e) - cut.begin());
  };
  Union_find circles(cut.size());
  for(const auto& f : g.triangles)
  {
    const Index a = label[f[0]], b = label[f[1]], c = label[f[2]];
    if(a == b && b == c) { ++chi[a]; continue; }
    if(a != b && b != c && a != c) return cert;  // a triple face: not applicable
    // Two labels: the two cut edges of the face belong to one circle.
    Index e[2];
    int m = 0;
    for(int i = 0; i < 3; ++i)
      if(label[f[i]] != label[f[(i + 1) % 3]]) e[m++] = cut_index(f[i], f[(i + 1) % 3]);
    circles.unite(e[0], e[1]);
  }
  cert.applicable = true;

  // Circles per cluster and per pair.
  std::map<std::array<Index, 2>, std::vector<Index> > pair_circles;
  std::vector<Index> circle_id(cut.size(), no_index);
  for(Index i = 0; i < cut.size(); ++i)
  {
    const Index r = circles.find(i);
    if(r != i) continue;
    const Index a = label[cut[i][0]], b = label[cut[i][1]];
    pair_circles[{std::min(a, b), std::max(a, b)}].push_back(r);
  }
  cert.cluster_circles.assign(k, 0);
  for(const auto& pc : pair_circles)
  {
    cert.cluster_circles[pc.first[0]] += Index(pc.second.size());
    cert.cluster_circles[pc.first[1]] += Index(pc.second.size());
    cert.pairs.push_back({pc.first[0], pc.first[1], Index(pc.second.size())});
    if(pc.second.size() > 1)
    {
      const Index pair_index = Index(cert.pairs.size() - 1);
      for(Index i = 0; i < cut.size(); ++i)
      {
        const Index r = circles.find(i);
        auto it = std::find(pc.second.begin(), pc.second.end(), r);
        if(it == pc.second.end()) continue;
        const Index side = label[cut[i][0]] == pc.first[0] ? cut[i][0] : cut[i][1];
        cert.multi_circle_vertices.push_back({pair_index, Index(it - pc.second.begin()), side});
      }
    }
  }
  cert.cluster_genus.assign(k, 0);
  for(Index c = 0; c < k; ++c) cert.cluster_genus[c] = (2 - chi[c] - long(cert.cluster_circles[c])) / 2;
  return cert;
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

/// Repairs what the certificate names: a pair sharing several circles is
/// fixed by splitting its first cluster into one piece per circle; a
/// cluster of positive genus by splitting it in two. Returns the number of
/// clusters split. `k` is updated.
inline std::size_t repair(const Surface_graph& g, std::vector<Index>& label, std::size_t& k,
                          const Topology_certificate& cert)
{
  Index next = Index(k);
  std::vector<char> touched(k, 0);
  std::size_t splits = 0;
  // Several circles between a and b: one source set per circle, on a's side.
  std::map<Index, std::vector<std::vector<Index> > > by_pair;
  for(const auto& m : cert.multi_circle_vertices)
  {
    auto& s = by_pair[m[0]];
    if(s.size() <= m[1]) s.resize(m[1] + 1);
    s[m[1]].push_back(m[2]);
  }
  for(auto& bp : by_pair)
  {
    const Index a = cert.pairs[bp.first][0];
    if(touched[a]) continue;
    touched[a] = 1;
    split_cluster(g, label, a, bp.second, next);
    ++splits;
  }
  for(Index c = 0; c < cert.cluster_genus.size(); ++c)
  {
    if(cert.cluster_genus[c] == 0 || touched[c]) continue;
    touched[c] = 1;
    split_cluster(g, label, c, far_pair(g, label, c), next);
    ++splits;
  }
  k = next;
  return splits;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
