// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The pieces of a cut of the surface into bands (Level_set_slicing.h): the
// connected sets of vertices with the same band number, numbered from 0,
// and which pieces touch. The slicing joins and splits them; every change
// rebuilds the adjacency, so that it always describes the current pieces.
// Every piece also has an identity that changes whenever its set of vertices
// does, for those who keep what they measured on a piece (Slice_nodes.h).

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_BAND_PIECES_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_BAND_PIECES_H

#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/parallel_for.h>
#include <CGAL/Graph_contraction_skeleton/internal/surface_graph_from_polygons.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

class Band_pieces
{
public:
  explicit Band_pieces(const Surface_graph& g) : g_(g) {}

  /// Cuts the surface into the connected pieces of equal `band` (one band
  /// number per vertex) and finds their adjacency.
  void cut(const std::vector<long>& band)
  {
    band_ = band;
    const std::size_t n = g_.number_of_vertices();
    Union_find uf(n);
    for(const auto& e : g_.edge_ends)
      if(band_[e[0]] == band_[e[1]]) uf.unite(e[0], e[1]);
    label_.assign(n, no_index);
    std::vector<Index> id(n, no_index);
    k_ = 0;
    for(Index v = 0; v < n; ++v)
    {
      const Index r = uf.find(v);
      if(id[r] == no_index) id[r] = Index(k_++);
      label_[v] = id[r];
    }
    identity_.resize(k_);
    for(std::uint64_t& i : identity_) i = next_identity_++;
    adjacency();
  }

  /// Where pieces meet at a point rather than along curves (three labels in
  /// one triangle: a band boundary through a saddle, or a face spanning
  /// three bands on a coarse mesh), the adjacency has a spurious cycle: such
  /// pieces are joined, so that the boundaries between pieces are disjoint
  /// circles and the certificate applies.
  void join_at_saddles()
  {
    Union_find uf(k_);
    std::size_t joins = 0;
    for(const auto& f : g_.triangles)
    {
      const Index a = label_[f[0]], b = label_[f[1]], c = label_[f[2]];
      if(a != b && b != c && a != c) { uf.unite(a, b); uf.unite(b, c); ++joins; }
    }
    if(joins > 0) join(uf);
  }

  /// Relabels the pieces by the classes of `uf` (numbered in order of their
  /// smallest piece) and rebuilds the adjacency. Returns the new label of
  /// every old piece.
  std::vector<Index> join(Union_find& uf)
  {
    std::vector<Index> id(k_, no_index);
    std::size_t next = 0;
    for(Index c = 0; c < k_; ++c)
      if(id[uf.find(c)] == no_index) id[uf.find(c)] = Index(next++);
    for(Index& l : label_) l = id[uf.find(l)];
    std::vector<Index> of_piece(k_), members(next, 0);
    for(Index c = 0; c < k_; ++c) ++members[of_piece[c] = id[uf.find(c)]];
    // A piece joined to none keeps its identity; a join is a new piece.
    std::vector<std::uint64_t> identity(next);
    for(Index c = 0; c < k_; ++c)
      if(members[of_piece[c]] == 1) identity[of_piece[c]] = identity_[c];
    for(Index c = 0; c < next; ++c)
      if(members[c] > 1) identity[c] = next_identity_++;
    identity_.swap(identity);
    k_ = next;
    adjacency();
    return of_piece;
  }

  /// Splitting: vertex `v` moves to piece `c`, an existing one or a new one
  /// numbered from size() on; add_pieces() then counts the new ones.
  void relabel(Index v, Index c)
  {
    relabelled_.push_back(label_[v]);
    relabelled_.push_back(c);
    label_[v] = c;
  }
  /// After relabel(): `count` new pieces, and the adjacency rebuilt.
  void add_pieces(std::size_t count)
  {
    k_ += count;
    // New identities for the new pieces and for those that lost or gained
    // vertices, in the order of their labels.
    std::vector<char> changed(k_, 0);
    for(Index c : relabelled_) changed[c] = 1;
    relabelled_.clear();
    identity_.resize(k_);
    for(Index c = 0; c < k_; ++c)
      if(changed[c] || c + count >= k_) identity_[c] = next_identity_++;
    adjacency();
  }

  std::size_t size() const { return k_; }
  /// The piece of vertex `v`.
  Index label(Index v) const { return label_[v]; }
  const std::vector<Index>& labels() const { return label_; }
  /// A number of piece `c` that no piece with other vertices has had or
  /// will have (cut(), a join and a split give new ones).
  std::uint64_t identity(Index c) const { return identity_[c]; }
  /// The band of vertex `v`, as cut().
  long band(Index v) const { return band_[v]; }

  std::size_t degree(Index c) const { return adj_begin_[c + 1] - adj_begin_[c]; }
  const Index* adj_begin(Index c) const { return adj_.data() + adj_begin_[c]; }
  const Index* adj_end(Index c) const { return adj_.data() + adj_begin_[c + 1]; }
  bool adjacent(Index a, Index b) const { return std::find(adj_begin(a), adj_end(a), b) != adj_end(a); }
  /// Along a chain of rings: the neighbour of ring `c` (two neighbours)
  /// other than `from`.
  Index next_on_chain(Index c, Index from) const
  {
    return adj_begin(c)[0] == from ? adj_begin(c)[1] : adj_begin(c)[0];
  }

private:
  /// Pieces are adjacent when a mesh edge joins them across one band
  /// boundary. On a coarse mesh an edge may skip a band: the pieces it joins
  /// also meet through the band between them, and counting the skip would
  /// close a spurious triangle.
  void adjacency()
  {
    std::vector<std::array<Index, 2> > pairs;
    for(const auto& e : g_.edge_ends)
    {
      const Index a = label_[e[0]], b = label_[e[1]];
      if(a == b || std::abs(band_[e[0]] - band_[e[1]]) > 1) continue;
      pairs.push_back({a, b});
      pairs.push_back({b, a});
    }
    sort_unique(pairs);  // parallel_for.h: as 64-bit keys
    adj_begin_.assign(k_ + 1, 0);
    adj_.clear();
    for(const auto& p : pairs) { ++adj_begin_[p[0] + 1]; adj_.push_back(p[1]); }
    for(std::size_t c = 0; c < k_; ++c) adj_begin_[c + 1] += adj_begin_[c];
  }

  const Surface_graph& g_;
  std::vector<long> band_;
  std::vector<Index> label_;  // per vertex, its piece
  std::size_t k_ = 0;
  std::vector<std::uint64_t> identity_;  // per piece, see identity()
  std::uint64_t next_identity_ = 0;
  std::vector<Index> relabelled_;        // pieces relabel() changed, until add_pieces()
  std::vector<Index> adj_begin_, adj_;  // per piece, its neighbours: adj_[adj_begin_[c]], ...
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
