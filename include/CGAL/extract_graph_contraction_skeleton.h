// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_EXTRACT_GRAPH_CONTRACTION_SKELETON_H
#define CGAL_EXTRACT_GRAPH_CONTRACTION_SKELETON_H

#include <CGAL/Graph_contraction_skeletonization.h>

#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {

/*!
\ingroup PkgGraphContractionSkeletonRef

Extracts the curve skeleton of `tmesh` by coupled graph contraction and
surface clustering (Jiang et al. 2013), and the node of every mesh vertex.

It is a drop-in for `CGAL::extract_mean_curvature_flow_skeleton()`: the
skeleton type is the same, and so is the meaning of `skeleton[v].point` and
`skeleton[v].vertices`. Unlike it, it accepts meshes with borders, several
components and polygonal faces, and it gives the vertex-to-node map.

What it guarantees, on a closed orientable component of genus g: the
component's skeleton is connected and has cycle rank exactly g (checked, and
repaired if the heuristic failed; the returned report says so if even that
failed), and every node lies strictly inside the shape. Always: every vertex
maps to exactly one node, every node's cluster is non-empty,
`skeleton[i].vertices` lists exactly the vertices mapped to `i`, and the
same input and `random_seed` give the same skeleton. With
`connected_clusters(true)`, every cluster is connected on the surface; by
default, a vertex that sees no node of its cluster's patch is mapped to the
nearest node it sees, apart from that node's patch (the report's
`vertices_mapped_apart` counts them), a large patch of vertices that see
no node gets a branch of its own, ending in a leaf (`branches_added`), and a
vertex that still sees no node gets one on an edge that it sees pass (the
node counted in `nodes_added_on_edges`, the vertex as mapped apart).

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
        `CGAL::Parallel_if_available_tag` (the default); the result does not depend on it
        nor on the number of threads
\tparam TriangleMesh a model of `FaceListGraph`
\tparam Skeleton `Graph_contraction_skeletonization<TriangleMesh>::Skeleton`, or any
        `boost::adjacency_list<vecS, vecS, undirectedS, B>` whose bundle `B` has `point` and
        `vertices` (such as `Mean_curvature_flow_skeletonization<TriangleMesh>::Skeleton`)
\tparam VertexToNodeMap a writable property map from the mesh's vertex descriptors to
        `std::size_t` (the skeleton's vertex descriptors)

\param tmesh the input mesh, manifold and consistently oriented
\param skeleton the output, cleared first
\param vertex_to_node receives the skeleton node of every mesh vertex
\param np the named parameters of `Graph_contraction_skeletonization`'s constructor:
       `vertex_point_map`, `random_seed`, `initial_seed_count`, `reduction_ratio`,
       `eccentricity_weight`, `maximum_number_of_iterations`, `node_spacing`, `connected_clusters`,
       `callback`, `verbose`

\returns a report of the run: convergence, topology per component, whether all nodes
         are inside, and a message when anything fell short.
\throws Graph_contraction_skeleton::Invalid_input on invalid input (see the class).
An empty mesh gives an empty skeleton.
*/
template <class ConcurrencyTag = Parallel_if_available_tag, class TriangleMesh, class Skeleton,
          class VertexToNodeMap, class NamedParameters = parameters::Default_named_parameters>
Graph_contraction_skeleton::Skeletonization_report
extract_graph_contraction_skeleton(const TriangleMesh& tmesh, Skeleton& skeleton, VertexToNodeMap vertex_to_node,
                                   const NamedParameters& np = parameters::default_values())
{
  using VPM = typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  using Traits = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  Graph_contraction_skeletonization<TriangleMesh, Traits, VPM, ConcurrencyTag> skeletonizer(tmesh, np);
  Graph_contraction_skeleton::Skeletonization_report report = skeletonizer.run();
  skeletonizer.convert_to_skeleton(skeleton);
  skeletonizer.fill_vertex_to_node_map(vertex_to_node);
  return report;
}

/// \ingroup PkgGraphContractionSkeletonRef
/// The same without the vertex-to-node map.
template <class ConcurrencyTag = Parallel_if_available_tag, class TriangleMesh, class Skeleton, class T, class Tag,
          class Base>
Graph_contraction_skeleton::Skeletonization_report
extract_graph_contraction_skeleton(const TriangleMesh& tmesh, Skeleton& skeleton,
                                   const Named_function_parameters<T, Tag, Base>& np)
{
  using VPM = typename GetVertexPointMap<TriangleMesh, Named_function_parameters<T, Tag, Base> >::const_type;
  using Traits = typename GetGeomTraits<TriangleMesh, Named_function_parameters<T, Tag, Base> >::type;
  Graph_contraction_skeletonization<TriangleMesh, Traits, VPM, ConcurrencyTag> skeletonizer(tmesh, np);
  Graph_contraction_skeleton::Skeletonization_report report = skeletonizer.run();
  skeletonizer.convert_to_skeleton(skeleton);
  return report;
}

/// \ingroup PkgGraphContractionSkeletonRef
/// The same without the vertex-to-node map and with default parameters.
template <class ConcurrencyTag = Parallel_if_available_tag, class TriangleMesh, class Skeleton>
Graph_contraction_skeleton::Skeletonization_report
extract_graph_contraction_skeleton(const TriangleMesh& tmesh, Skeleton& skeleton)
{
  return extract_graph_contraction_skeleton<ConcurrencyTag>(tmesh, skeleton, parameters::default_values());
}

} // namespace CGAL

#endif
