// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The Lloyd clustering engine shared by graph contraction (Algorithm 1,
// line 6, Eq. 1) and surface clustering (line 7, Eq. 2): grass-fire growth
// from seeds, then boundary moves of single vertices that lower an energy,
// until none does. Cluster statistics are kept in flat arrays so that the
// ACVD part of a move's energy change costs a handful of flops.
//
// Invariants kept by every move:
//  - a cluster never becomes empty;
//  - a cluster stays connected (the mover's neighbours in its cluster form
//    one run of its link);
//  - optionally (Moves), the topology of both clusters is kept (the
//    mover's neighbours in the target cluster also form one run: a
//    "simple" move), and the clusters stay compact (a move lengthens the
//    boundary between clusters by one edge at most).

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_LLOYD_CLUSTERING_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_LLOYD_CLUSTERING_H

#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

constexpr Index no_index = std::numeric_limits<Index>::max();

/// The moves Lloyd_clustering::relax() may make, beyond keeping the cluster
/// left connected and non-empty.
enum class Moves
{
  connected,  ///< no more (graph contraction, on the skeleton graph)
  simple,     ///< keeping both clusters' topology
  /// Simple, and the mover has at most one neighbour more in the cluster it
  /// leaves than in the one it joins (the boundary between clusters grows by
  /// one edge at most). Surface clustering: its eccentricity term rewards a
  /// cluster whose centroid lies deep, and a strand winding over a body has
  /// a deeper centroid than a patch of the same area, so without this rule
  /// clusters smaller than the part they lie on grow into strands one or
  /// two vertices wide (doc/quality_history.md). Used in the first attempt
  /// on closed genus-0 inputs (Coupled_contraction_and_clustering.h).
  compact
};

class Lloyd_clustering
{
public:
  explicit Lloyd_clustering(const Surface_graph& g) : g_(g) {}

  const Surface_graph& graph() const { return g_; }
  const std::vector<Index>& labels() const { return label_; }
  Index label(Index v) const { return label_[v]; }
  std::size_t number_of_clusters() const { return W_.size(); }
  double weight(Index c) const { return W_[c]; }
  Index size(Index c) const { return size_[c]; }
  const double* weighted_sum(Index c) const { return &S_[3 * std::size_t(c)]; }
  void centroid(Index c, double out[3]) const
  {
    const double w = W_[c];
    for(int k = 0; k < 3; ++k) out[k] = S_[3 * std::size_t(c) + k] / w;
  }

  /// Takes labels in [0, k) for every vertex; every cluster must be non-empty.
  void set_labels(std::vector<Index> labels, std::size_t k)
  {
    label_ = std::move(labels);
    recompute_sums(k);
  }

  /// Grass-fire growth: a breadth-first search from all seeds at once; the
  /// seed of rank i labels cluster i. A vertex that no seed reaches (a
  /// component without a seed) starts a cluster of its own.
  void grow_from_seeds(const std::vector<Index>& seeds)
  {
    const std::size_t n = g_.number_of_vertices();
    label_.assign(n, no_index);
    std::vector<Index> queue;
    queue.reserve(n);
    Index k = 0;
    for(Index s : seeds) { label_[s] = k++; queue.push_back(s); }
    std::size_t head = 0;
    auto flood = [&]() {
      for(; head < queue.size(); ++head)
      {
        const Index v = queue[head];
        for(const Index* p = g_.neighbours_begin(v); p != g_.neighbours_end(v); ++p)
          if(label_[*p] == no_index) { label_[*p] = label_[v]; queue.push_back(*p); }
      }
    };
    flood();
    for(Index v = 0; v < n; ++v)
      if(label_[v] == no_index) { label_[v] = k++; queue.push_back(v); flood(); }
    recompute_sums(k);
  }

  /// Change of the ACVD energy sum_i w_i |x_i - c|^2 if v moves from a to b.
  double acvd_delta(Index v, Index a, Index b) const
  {
    const double w = g_.weight[v];
    const double* x = g_.point(v);
    const double* Sa = &S_[3 * std::size_t(a)];
    const double* Sb = &S_[3 * std::size_t(b)];
    double sa2 = 0, sa2n = 0, sb2 = 0, sb2n = 0;
    for(int k = 0; k < 3; ++k)
    {
      const double ya = Sa[k] - w * x[k], yb = Sb[k] + w * x[k];
      sa2 += Sa[k] * Sa[k]; sa2n += ya * ya;
      sb2 += Sb[k] * Sb[k]; sb2n += yb * yb;
    }
    // E_c = Q_c - |S_c|^2 / W_c; the Q terms cancel.
    return (sa2 / W_[a] - sa2n / (W_[a] - w)) + (sb2 / W_[b] - sb2n / (W_[b] + w));
  }

  /// Boundary moves of the kind `moves` until no move lowers `energy` or
  /// `max_sweeps` is reached. `pinned[v]` forbids moving v. Returns the
  /// number of moves made.
  ///
  /// Energy: `double delta(const Lloyd_clustering&, Index v, Index a, Index b)`,
  /// `void moved(const Lloyd_clustering&, Index v, Index a, Index b)` (after),
  /// `void begin_sweep(const Lloyd_clustering&)`, `double tolerance() const`.
  template <class Energy>
  std::size_t relax(Energy& energy, const std::vector<char>* pinned, Moves moves, int max_sweeps)
  {
    const std::size_t n = g_.number_of_vertices();
    std::vector<char> active(n, 1), next(n, 0);
    std::size_t total = 0;
    Index candidates[64];
    for(int sweep = 0; sweep < max_sweeps; ++sweep)
    {
      energy.begin_sweep(*this);
      const double tol = energy.tolerance();
      std::size_t made = 0;
      for(Index v = 0; v < n; ++v)
      {
        if(!active[v]) continue;
        active[v] = 0;
        if(pinned != nullptr && (*pinned)[v]) continue;
        const Index a = label_[v];
        if(size_[a] <= 1) continue;
        // The labels of v's neighbours are read once: around a mesh vertex
        // (an ordered link of at most 64) they are kept with, as bit masks
        // over the link, who is in a; the tests below then read the masks.
        const Index* nb = g_.neighbours_begin(v);
        const std::size_t k = g_.degree(v);
        const Link_kind kind = g_.link.empty() ? Link_kind::unordered : g_.link[v];
        const bool ordered = kind != Link_kind::unordered && k <= 64;
        Index around[64];
        std::uint64_t in_a = 0;
        // Distinct neighbouring clusters, in the order they are met.
        std::size_t nc = 0;
        for(std::size_t i = 0; i < k; ++i)
        {
          const Index b = label_[nb[i]];
          if(ordered) around[i] = b;
          if(b == a)
          {
            in_a |= std::uint64_t(1) << (i & 63);
            continue;
          }
          bool seen = false;
          for(std::size_t j = 0; j < nc; ++j) seen = seen || candidates[j] == b;
          if(!seen && nc < 64) candidates[nc++] = b;
        }
        if(nc == 0) continue;
        // Whether v may leave a does not depend on where it goes: asked
        // once, before any candidate is weighed.
        if(ordered ? link_runs(in_a, k, kind) != 1 : !keeps_connected(v, a)) continue;
        auto admissible = [&](Index b) {
          if(!ordered) return admissible_given_connected(v, a, b, moves);
          std::uint64_t in_b = 0;
          for(std::size_t i = 0; i < k; ++i) in_b |= std::uint64_t(around[i] == b) << i;
          if(moves == Moves::compact && popcount(in_a) > popcount(in_b) + 1) return false;
          return moves == Moves::connected || link_runs(in_b, k, kind) == 1;
        };
        Index best = no_index;
        double best_delta = -tol;
        for(std::size_t i = 0; i < nc; ++i)
        {
          const double d = energy.delta(*this, v, a, candidates[i]);
          if(d < best_delta && admissible(candidates[i]))
          {
            best_delta = d;
            best = candidates[i];
          }
        }
        if(best == no_index) continue;
        apply_move(v, a, best);
        energy.moved(*this, v, a, best);
        ++made;
        next[v] = 1;
        for(const Index* p = g_.neighbours_begin(v); p != g_.neighbours_end(v); ++p) next[*p] = 1;
      }
      total += made;
      if(made == 0) break;
      active.swap(next);
    }
    return total;
  }

  /// Whether a stays connected without v: v's neighbours in a form one run
  /// of its link.
  bool keeps_connected(Index v, Index a) const
  {
    return count_link_runs(g_, v, [&](Index u) { return label_[u] == a; }) == 1;
  }

  void apply_move(Index v, Index a, Index b)
  {
    const double w = g_.weight[v];
    const double* x = g_.point(v);
    for(int k = 0; k < 3; ++k)
    {
      S_[3 * std::size_t(a) + k] -= w * x[k];
      S_[3 * std::size_t(b) + k] += w * x[k];
    }
    W_[a] -= w; W_[b] += w;
    --size_[a]; ++size_[b];
    label_[v] = b;
  }

private:
  static int popcount(std::uint64_t m)
  {
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_popcountll(m);
#else
    int n = 0;
    for(; m != 0; m &= m - 1) ++n;
    return n;
#endif
  }

  // count_link_runs() (Surface_graph.h) on an ordered link of k <= 64
  // neighbours, the set given as a mask (bit i: neighbour i): a run starts
  // at every member whose predecessor is not one (in a fan the first
  // neighbour has none); a whole cycle is one run.
  static int link_runs(std::uint64_t in, std::size_t k, Link_kind kind)
  {
    const std::uint64_t all = k == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << k) - 1;
    if(kind == Link_kind::cycle && in == all) return 1;
    std::uint64_t predecessor_in = in << 1;
    if(kind == Link_kind::cycle) predecessor_in |= (in >> (k - 1)) & 1;
    return popcount(in & ~predecessor_in & all);
  }

  // Whether moving v from a to b obeys `moves`, once keeps_connected(v, a)
  // holds.
  bool admissible_given_connected(Index v, Index a, Index b, Moves moves) const
  {
    if(moves == Moves::compact)
    {
      int in_a = 0, in_b = 0;
      for(const Index* p = g_.neighbours_begin(v); p != g_.neighbours_end(v); ++p)
      {
        in_a += label_[*p] == a;
        in_b += label_[*p] == b;
      }
      if(in_a > in_b + 1) return false;
    }
    if(moves != Moves::connected && count_link_runs(g_, v, [&](Index u) { return label_[u] == b; }) != 1)
      return false;
    return true;
  }

  void recompute_sums(std::size_t k)
  {
    W_.assign(k, 0.);
    S_.assign(3 * k, 0.);
    size_.assign(k, 0);
    for(Index v = 0; v < label_.size(); ++v)
    {
      const Index c = label_[v];
      const double w = g_.weight[v];
      const double* x = g_.point(v);
      W_[c] += w;
      for(int j = 0; j < 3; ++j) S_[3 * std::size_t(c) + j] += w * x[j];
      ++size_[c];
    }
  }

  const Surface_graph& g_;
  std::vector<Index> label_;
  std::vector<double> W_, S_;
  std::vector<Index> size_;
};

/// Eq. 1: the plain ACVD energy (graph contraction).
struct Acvd_energy
{
  double scale = 0;  ///< typical w * length^2, sets the tolerance
  void begin_sweep(const Lloyd_clustering&) {}
  double delta(const Lloyd_clustering& c, Index v, Index a, Index b) const { return c.acvd_delta(v, a, b); }
  void moved(const Lloyd_clustering&, Index, Index, Index) {}
  double tolerance() const { return 1e-12 * scale; }
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
