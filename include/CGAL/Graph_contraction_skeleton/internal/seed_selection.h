// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Seed selection on the skeleton graph (paper 3.2.1), in this order:
//  1. every node of every essential triangle (handles must survive);
//  2. every node of degree 0, 1 or 2 that lies on no inessential triangle
//     (ends and 1D chains must not shrink);
//  3. greedily by decreasing degree, a node whose 1-ring holds no seed yet,
//     so that no inessential triangle gets two greedy seeds;
//  4. random nodes until the target count is reached.
// Mandatory seeds (1, 2) are kept even when they exceed the target.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SEED_SELECTION_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SEED_SELECTION_H

#include <CGAL/Graph_contraction_skeleton/internal/Skeleton_graph.h>

#include <CGAL/Random.h>

#include <algorithm>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

struct Seed_selection
{
  std::vector<Index> seeds;          ///< in increasing node order
  std::size_t mandatory = 0;         ///< rules 1 and 2
  std::size_t greedy = 0;            ///< rule 3
  std::size_t random = 0;            ///< rule 4
};

inline Seed_selection select_seeds(const Skeleton_graph& G, std::size_t target, CGAL::Random& rng)
{
  const Surface_graph& g = G.graph;
  const std::size_t n = G.number_of_nodes();
  std::vector<char> seed(n, 0), blocked(n, 0), on_sheet(n, 0);
  Seed_selection out;

  for(const auto& t : G.inessential)
    for(Index v : t) on_sheet[v] = 1;
  for(const auto& t : G.essential)
    for(Index v : t) seed[v] = 1;
  for(Index v = 0; v < n; ++v)
    if(g.degree(v) <= 2 && !on_sheet[v]) seed[v] = 1;
  for(Index v = 0; v < n; ++v)
    if(seed[v])
    {
      ++out.mandatory;
      for(const Index* p = g.neighbours_begin(v); p != g.neighbours_end(v); ++p) blocked[*p] = 1;
    }

  // Greedy by decreasing degree; ties broken by a seeded shuffle.
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), Index(0));
  for(std::size_t i = n; i > 1; --i)
    std::swap(order[i - 1], order[std::size_t(rng.get_int(0, int(i)))]);
  std::stable_sort(order.begin(), order.end(),
                   [&](Index a, Index b) { return g.degree(a) > g.degree(b); });
  for(Index v : order)
  {
    if(seed[v] || blocked[v]) continue;
    seed[v] = 1;
    ++out.greedy;
    for(const Index* p = g.neighbours_begin(v); p != g.neighbours_end(v); ++p) blocked[*p] = 1;
  }

  // Random fill.
  std::size_t count = out.mandatory + out.greedy;
  if(count < target)
  {
    std::vector<Index> rest;
    for(Index v : order) if(!seed[v]) rest.push_back(v);
    for(std::size_t i = 0; i < rest.size() && count < target; ++i)
    {
      const std::size_t j = i + std::size_t(rng.get_int(0, int(rest.size() - i)));
      std::swap(rest[i], rest[j]);
      seed[rest[i]] = 1;
      ++count;
      ++out.random;
    }
  }
  for(Index v = 0; v < n; ++v) if(seed[v]) out.seeds.push_back(v);
  return out;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
