// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_EXTRACT_GRAPH_CONTRACTION_SKELETON_FROM_POLYGON_SOUP_H
#define CGAL_EXTRACT_GRAPH_CONTRACTION_SKELETON_FROM_POLYGON_SOUP_H

#include <CGAL/Graph_contraction_skeleton/internal/skeletonization_setup.h>
#include <CGAL/Graph_contraction_skeleton/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <boost/graph/adjacency_list.hpp>

#include <chrono>
#include <cstddef>
#include <numeric>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {

/// \ingroup PkgGraphContractionSkeletonRef
/// The vertex bundle of `Polygon_soup_skeleton`: a node's position and the
/// indices of the points mapped to it.
template <class Point>
struct Polygon_soup_skeleton_vertex
{
  Point point;
  std::vector<std::size_t> vertices;
};

/// \ingroup PkgGraphContractionSkeletonRef
/// A skeleton type for `extract_graph_contraction_skeleton_from_polygon_soup()`:
/// the graph of `Graph_contraction_skeletonization::Skeleton`, with point
/// indices in `vertices` instead of mesh vertex descriptors.
template <class Point>
using Polygon_soup_skeleton = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                                    Polygon_soup_skeleton_vertex<Point> >;

} // namespace Graph_contraction_skeleton

/*!
\ingroup PkgGraphContractionSkeletonRef

Extracts the curve skeleton of the surface given by `points` and `polygons`
(each polygon a list of indices into `points`), and the node of every point,
without building a mesh data structure first.

The algorithm, its guarantees, its named parameters and its errors are those
of `extract_graph_contraction_skeleton()`: the result is the one that
function gives on the mesh whose vertices are `points`, in order, and whose
faces are `polygons`, in order, each listed from its first index (as
`CGAL::Surface_mesh` and `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()`
list them). The surface must be what such a mesh can be: manifold and
consistently oriented, with no face that repeats a vertex (checked:
`Graph_contraction_skeleton::Invalid_input` says where;
`CGAL::Polygon_mesh_processing::repair_polygon_soup()` and
`orient_polygon_soup()` mend most soups). Use it when the input comes as a
soup (a file read with `CGAL::IO::read_polygon_soup()`, a scan's
triangulation): the command-line tool took 0.319 s on refined_elephant.off
(44k vertices) when it built a `Surface_mesh` for the mesh function, 0.299 s
without.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
        `CGAL::Parallel_if_available_tag` (the default); the result does not depend on it
        nor on the number of threads
\tparam PointRange a range of points, or of the key type of `point_map`
\tparam PolygonRange a range of polygons, each a random access container of integer
        indices into `points` (`std::vector<std::vector<std::size_t> >`,
        `std::vector<std::array<int, 3> >`, ...); polygons of more than three vertices are
        fan-triangulated internally
\tparam Skeleton `Graph_contraction_skeleton::Polygon_soup_skeleton<Point>`, or any
        `boost::adjacency_list<vecS, vecS, undirectedS, B>` whose bundle `B` has a member
        `point` constructible from three doubles and a member `vertices`, a container of
        `std::size_t` with `push_back()`
\tparam PointToNodeMap a writable property map from `std::size_t` (a point's index) to
        `std::size_t` (a skeleton vertex), such as `CGAL::make_property_map(v)` for a
        `std::vector<std::size_t> v` of `points.size()` elements

\param points the surface's vertices
\param polygons the surface's faces
\param skeleton the output, cleared first; node `i` lists in `vertices` the indices of the
       points mapped to it, in increasing order
\param point_to_node receives the skeleton node of every point
\param np `point_map` (a readable property map from the value type of `PointRange` to a
       point; default: the identity) and the named parameters of
       `extract_graph_contraction_skeleton()` other than `vertex_point_map`:
       `random_seed`, `initial_seed_count`, `reduction_ratio`, `eccentricity_weight`,
       `maximum_number_of_iterations`, `node_spacing`, `connected_clusters`, `callback`,
       `verbose`

\returns the report of the run, as `extract_graph_contraction_skeleton()`'s.
\throws Graph_contraction_skeleton::Invalid_input on invalid input: a polygon of fewer than
        three distinct indices or with an index out of range, a non-manifold edge or vertex,
        inconsistent orientation, a non-finite coordinate, a parameter out of range.
No points give an empty skeleton.
*/
template <class ConcurrencyTag = Parallel_if_available_tag, class PointRange, class PolygonRange, class Skeleton,
          class PointToNodeMap, class NamedParameters = parameters::Default_named_parameters>
Graph_contraction_skeleton::Skeletonization_report
extract_graph_contraction_skeleton_from_polygon_soup(const PointRange& points, const PolygonRange& polygons,
                                                     Skeleton& skeleton, PointToNodeMap point_to_node,
                                                     const NamedParameters& np = parameters::default_values())
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#endif
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace gi = Graph_contraction_skeleton::internal;
  using Point_map = typename GetPointMap<PointRange, NamedParameters>::const_type;

  const auto start = std::chrono::steady_clock::now();
  const Point_map point_map = choose_parameter<Point_map>(get_parameter(np, internal_np::point_map));
  const Graph_contraction_skeleton::Settings settings =
    gi::settings_from_parameters(np, std::is_convertible<ConcurrencyTag, Parallel_tag>::value);
  const bool verbose = choose_parameter(get_parameter(np, internal_np::verbose), false);
  std::vector<double> xyz;
  for(const auto& x : points)
  {
    const auto& p = get(point_map, x);
    xyz.push_back(CGAL::to_double(p.x()));
    xyz.push_back(CGAL::to_double(p.y()));
    xyz.push_back(CGAL::to_double(p.z()));
  }
  gi::Skeletonization_setup setup(xyz, polygons, settings, verbose, gi::callback_from_parameters(np), start);
  Graph_contraction_skeleton::Skeletonization_report report;
  setup.core().run(report);
  std::vector<std::size_t> indices(xyz.size() / 3);
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  setup.convert_to_skeleton(skeleton, indices);
  for(std::size_t i = 0; i < indices.size(); ++i)
    put(point_to_node, i, std::size_t(setup.core().output_node_of(setup.internal_index(i))));
  return report;
}

} // namespace CGAL

#endif // CGAL_EXTRACT_GRAPH_CONTRACTION_SKELETON_FROM_POLYGON_SOUP_H
