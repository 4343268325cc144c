// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The skeleton the refinement (Algorithm 1, line 7) outputs, as flat arrays.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_REFINED_SKELETON_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_REFINED_SKELETON_H

#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// The output skeleton: nodes, edges and the node of every surface vertex.
struct Refined_skeleton
{
  std::vector<double> xyz;                  ///< 3 per node
  std::vector<std::array<Index, 2> > edges; ///< (a, b) with a < b, sorted, unique
  std::vector<Index> vertex_node;           ///< per surface vertex

  /// Per surface vertex, if not empty: a node (no_index: none) and whether
  /// the vertex sees it (Interior_depth::sees()), as measured where the node
  /// is now; the visible mapping takes the answer over for the vertex's
  /// own node instead of measuring it again.
  std::vector<Index> sight_node;
  std::vector<char> sees_sight_node;

  std::size_t number_of_nodes() const { return xyz.size() / 3; }
  const double* point(Index a) const { return &xyz[3 * std::size_t(a)]; }
};

}  // namespace internal
}  // namespace Graph_contraction_skeleton
}  // namespace CGAL

#endif  // CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_REFINED_SKELETON_H
