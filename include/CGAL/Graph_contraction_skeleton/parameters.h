// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Named parameters of the graph contraction skeletonization.
//
// CGAL 5.5's `Named_function_parameters` has a fixed list of members, so new
// names cannot be chained onto CGAL's own (`random_seed(1).initial_seed_count(50)`
// does not compile). The free functions here return genuine CGAL packs;
// `combine()` joins any number of packs, ours and CGAL's, into one.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_PARAMETERS_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal_np {

struct initial_seed_count_t {};
struct reduction_ratio_t {};
struct eccentricity_weight_t {};
struct maximum_number_of_iterations_t {};
struct node_spacing_t {};
struct connected_clusters_t {};

} // namespace internal_np

namespace parameters {

using CGAL::parameters::callback;
using CGAL::parameters::default_values;
using CGAL::parameters::geom_traits;
using CGAL::parameters::random_seed;
using CGAL::parameters::verbose;
using CGAL::parameters::vertex_point_map;

/// \ingroup PkgGraphContractionSkeletonNamedParameters
/// Cap on the seed target of an iteration, the `N_seeds` of Algorithm 1 (at least 1, default 200):
/// the target is `reduction_ratio` times the current node count, but no more than this.
template <typename T>
CGAL::Named_function_parameters<T, internal_np::initial_seed_count_t> initial_seed_count(const T& t)
{
  return CGAL::Named_function_parameters<T, internal_np::initial_seed_count_t>(t);
}

/// \ingroup PkgGraphContractionSkeletonNamedParameters
/// Ratio `r` of Algorithm 1 (in (0, 1], default 0.7): the seed target is `r` times the current
/// node count, capped by `initial_seed_count`.
template <typename T>
CGAL::Named_function_parameters<T, internal_np::reduction_ratio_t> reduction_ratio(const T& t)
{
  return CGAL::Named_function_parameters<T, internal_np::reduction_ratio_t>(t);
}

/// \ingroup PkgGraphContractionSkeletonNamedParameters
/// Weight of the eccentricity term of Eq. 2 (non-negative, default 1; 0 disables it).
template <typename T>
CGAL::Named_function_parameters<T, internal_np::eccentricity_weight_t> eccentricity_weight(const T& t)
{
  return CGAL::Named_function_parameters<T, internal_np::eccentricity_weight_t>(t);
}

/// \ingroup PkgGraphContractionSkeletonNamedParameters
/// Maximum number of outer iterations (positive, default 100).
template <typename T>
CGAL::Named_function_parameters<T, internal_np::maximum_number_of_iterations_t>
maximum_number_of_iterations(const T& t)
{
  return CGAL::Named_function_parameters<T, internal_np::maximum_number_of_iterations_t>(t);
}

/// \ingroup PkgGraphContractionSkeletonNamedParameters
/// Spacing of the output's nodes along tubes, in local radii (non-negative, default 1): the
/// refinement step cuts every cluster with one or two neighbours into slices this many local
/// radii long, one node each. 0 outputs one node per cluster (the paper's skeleton without
/// refinement).
template <typename T>
CGAL::Named_function_parameters<T, internal_np::node_spacing_t> node_spacing(const T& t)
{
  return CGAL::Named_function_parameters<T, internal_np::node_spacing_t>(t);
}

/// \ingroup PkgGraphContractionSkeletonNamedParameters
/// Whether every node's vertices must stay one connected patch of the surface (default `false`).
/// By default, a vertex of a closed component that sees no node of its own patch (the segment to it
/// leaves the shape) is mapped, last, to the nearest node it sees, apart from that node's patch, and
/// a large patch of vertices that see no node gets a branch (a leaf) of the refined skeleton; a
/// vertex that then still sees no node but sees the skeleton pass gets a node on that edge; with
/// `true` none of this is done and every vertex keeps the node of its patch.
template <typename T>
CGAL::Named_function_parameters<T, internal_np::connected_clusters_t> connected_clusters(const T& t)
{
  return CGAL::Named_function_parameters<T, internal_np::connected_clusters_t>(t);
}

/// \ingroup PkgGraphContractionSkeletonNamedParameters
/// Joins named-parameter packs: every parameter of `a` and of `b`. When both
/// set the same parameter, `a`'s value wins.
template <typename T, typename Tag, typename T2, typename Tag2, typename Base2>
CGAL::Named_function_parameters<T, Tag, CGAL::Named_function_parameters<T2, Tag2, Base2> >
combine(const CGAL::Named_function_parameters<T, Tag, CGAL::internal_np::No_property>& a,
        const CGAL::Named_function_parameters<T2, Tag2, Base2>& b)
{
  return CGAL::Named_function_parameters<T, Tag, CGAL::Named_function_parameters<T2, Tag2, Base2> >(a.v, b);
}

template <typename T, typename Tag, typename Base, typename T2, typename Tag2, typename Base2>
auto combine(const CGAL::Named_function_parameters<T, Tag, Base>& a,
             const CGAL::Named_function_parameters<T2, Tag2, Base2>& b)
{
  auto rest = combine(static_cast<const Base&>(a), b);
  return CGAL::Named_function_parameters<T, Tag, decltype(rest)>(a.v, rest);
}

template <typename NP1, typename NP2, typename NP3, typename... NPs>
auto combine(const NP1& a, const NP2& b, const NP3& c, const NPs&... rest)
{
  return combine(a, combine(b, c, rest...));
}

} // namespace parameters
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
