// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The step-by-step interface to curve skeleton extraction by coupled graph
// contraction and surface clustering (Jiang et al., Graphical Models 2013).

#ifndef CGAL_GRAPH_CONTRACTION_SKELETONIZATION_H
#define CGAL_GRAPH_CONTRACTION_SKELETONIZATION_H

#include <CGAL/Graph_contraction_skeleton/internal/skeletonization_setup.h>
#include <CGAL/Graph_contraction_skeleton/parameters.h>

#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/tags.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_traits.hpp>

#include <array>
#include <chrono>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {

/*!
\ingroup PkgGraphContractionSkeletonRef

Computes the curve skeleton of a surface mesh one outer iteration at a time,
by Algorithm 1 of Jiang et al. (2013): the skeleton graph starts as a copy of
the mesh; each iteration selects seeds on it, contracts it by Lloyd
relaxation around them (Eq. 1), and re-optimises the surface clusters with an
eccentricity term (Eq. 2) that makes them rings around the shape's tubes. It
stops when the graph has no inessential triangle left: a 1D graph.

After each `step()` the current skeleton graph (nodes, edges, essential and
inessential triangles) and the clusters can be read. `run()` iterates to
convergence, *certifies* the topology (on a closed component of genus g the
skeleton is connected and has exactly g independent cycles, or the report
says which component fails and why) and *refines* the graph: the surface is
cut into bands of a distance measured in local radii, `node_spacing` wide,
and every connected piece of a band is a node (a ring at the centre of its
cross-section, an end at its cap's centre, a junction at the centre of its
largest inscribed ball). The refined skeleton is kept only if it has the
certified topology (else the converged graph is output); where the
iterations stalled in every attempt, it is kept if it has the input's
topology (per component, one piece with genus-many cycles). Last, a vertex
that does not see its piece's node (the segment between them leaves the
shape) moves to a neighbouring cluster whose node it sees, where that keeps
the clusters connected; unless `connected_clusters` is set, a vertex that
still sees no node of its patch then goes to the nearest node it sees, apart
from that node's patch, a large patch of vertices that see no node gets a
leaf of its own on the refined skeleton, and a vertex that still sees no node
gets one on an edge that it sees pass. Where the slicing is not kept but
the iterations converged, the converged graph is made reliable the same way
and output as the refined skeleton (with nodes on edges and branches where
they are needed); with `node_spacing(0)`, or where the iterations were
stopped, or stalled with no slicing of the input's topology, only the map of
the converged graph's clusters is reassigned so, in `node_of()`. From then on
the accessors below describe the refined skeleton, and the clusters are its
pieces after that reassignment.

\tparam TriangleMesh a model of `FaceListGraph` (faces of any degree >= 3 are
        accepted and fan-triangulated internally)
\tparam Traits a model of `Kernel`; default: the kernel of the vertex point map's points
\tparam VertexPointMap a readable property map from vertices to points; default:
        the internal `vertex_point` map
\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
        `CGAL::Parallel_if_available_tag` (the default: parallel when CGAL is linked with TBB).
        The skeleton and the map do not depend on it, nor on the number of threads.

\pre The mesh is manifold and consistently oriented (checked: `Graph_contraction_skeleton::Invalid_input`).
*/
template <class TriangleMesh, class Traits_ = Default, class VertexPointMap_ = Default,
          class ConcurrencyTag = Parallel_if_available_tag>
class Graph_contraction_skeletonization
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#endif

public:
  /// \name Types
  /// @{
  using VertexPointMap = typename Default::Get<
    VertexPointMap_, typename boost::property_map<TriangleMesh, boost::vertex_point_t>::const_type>::type;
  using Traits = typename Default::Get<
    Traits_, typename Kernel_traits<typename boost::property_traits<VertexPointMap>::value_type>::Kernel>::type;
  using Point = typename Traits::Point_3;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  /// The vertex bundle of `Skeleton`, as in `Mean_curvature_flow_skeletonization`.
  struct Vmap
  {
    Point point;
    std::vector<vertex_descriptor> vertices;
  };
  /// The skeleton type, the same as `Mean_curvature_flow_skeletonization<TriangleMesh>::Skeleton`.
  using Skeleton = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, Vmap>;
  using Report = Graph_contraction_skeleton::Skeletonization_report;
  using Progress = Graph_contraction_skeleton::Progress;
  /// @}

  /*!
  Prepares the skeletonization of `tmesh`, which must outlive this object.

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tmesh`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tmesh)`}
    \cgalParamNEnd
    \cgalParamNBegin{random_seed}
      \cgalParamDescription{seed of the random choices; the same input and seed give the same skeleton}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{initial_seed_count}
      \cgalParamDescription{cap `N_seeds` on the seed target of an iteration}
      \cgalParamDefault{200}
    \cgalParamNEnd
    \cgalParamNBegin{reduction_ratio}
      \cgalParamDescription{factor `r` in (0, 1]: the seed target is `r` times the current node
                            count, capped by `initial_seed_count`}
      \cgalParamDefault{0.7}
    \cgalParamNEnd
    \cgalParamNBegin{eccentricity_weight}
      \cgalParamDescription{weight of the eccentricity term of Eq. 2, non-negative}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_number_of_iterations}
      \cgalParamDescription{bound on the outer iterations of `run()`}
      \cgalParamDefault{100}
    \cgalParamNEnd
    \cgalParamNBegin{node_spacing}
      \cgalParamDescription{spacing of the refined skeleton's nodes along tubes, in local radii; 0 skips the refinement and keeps one node per converged cluster}
      \cgalParamType{double, at least 0}
      \cgalParamDefault{1}
    \cgalParamNEnd
    \cgalParamNBegin{connected_clusters}
      \cgalParamDescription{whether every node's vertices must stay one connected patch of the surface;
                            if `false`, a vertex that sees no node of its patch is mapped, last, to the
                            nearest node it sees (of the 16 nearest), apart from that node's patch, and
                            what it leaves of its old patch may fall apart too; a large patch of
                            vertices that see no node gets a branch of the refined skeleton, ending in a leaf;
                            and a vertex that still sees no node gets one on an edge it sees (of the 32
                            nearest of seven points inside every edge)}
      \cgalParamType{bool}
      \cgalParamDefault{false}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{a callable `bool(const Graph_contraction_skeleton::Progress&)` called after
                            each iteration of `run()`; returning `false` stops it cleanly}
      \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{verbose}
      \cgalParamDescription{print progress to `std::cerr`}
      \cgalParamDefault{false}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws Graph_contraction_skeleton::Invalid_input when the mesh is non-manifold,
          inconsistently oriented, has degenerate faces or non-finite coordinates,
          or a parameter is out of range.
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Graph_contraction_skeletonization(const TriangleMesh& tmesh,
                                             const NamedParameters& np = parameters::default_values())
    : tmesh_(tmesh)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    namespace gi = Graph_contraction_skeleton::internal;

    const VertexPointMap vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(vertex_point, tmesh));
    const Graph_contraction_skeleton::Settings settings =
      gi::settings_from_parameters(np, std::is_convertible<ConcurrencyTag, Parallel_tag>::value);
    const bool verbose = choose_parameter(get_parameter(np, internal_np::verbose), false);
    // The mesh as points and polygons, vertices numbered in the mesh's order.
    const auto start = std::chrono::steady_clock::now();
    vertex_index_ = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tmesh_);
    std::vector<double> xyz;
    for(vertex_descriptor v : vertices(tmesh_))
    {
      put(vertex_index_, v, vertices_.size());
      vertices_.push_back(v);
      const auto& p = get(vpm, v);
      xyz.push_back(CGAL::to_double(p.x()));
      xyz.push_back(CGAL::to_double(p.y()));
      xyz.push_back(CGAL::to_double(p.z()));
    }
    std::vector<std::vector<Index> > polygons;
    polygons.reserve(num_faces(tmesh_));
    for(auto f : faces(tmesh_))
    {
      polygons.emplace_back();
      polygons.back().reserve(degree(f, tmesh_));  // one allocation per face
      for(vertex_descriptor v : vertices_around_face(halfedge(f, tmesh_), tmesh_))
        polygons.back().push_back(Index(get(vertex_index_, v)));
    }
    setup_.reset(new gi::Skeletonization_setup(xyz, polygons, settings, verbose, gi::callback_from_parameters(np),
                                               start));
  }

  Graph_contraction_skeletonization(const Graph_contraction_skeletonization&) = delete;
  Graph_contraction_skeletonization& operator=(const Graph_contraction_skeletonization&) = delete;

  /// \name Stepping
  /// @{

  /// Performs one outer iteration (seed selection, graph contraction,
  /// surface clustering, graph rebuild). Returns `false`, doing nothing,
  /// when already converged.
  bool step() { return setup_->core().step(); }

  /// Whether the skeleton graph has no inessential triangle left.
  bool converged() const { return setup_->core().converged(); }

  /// Iterates to convergence, certifies the topology (repairing clusters or
  /// restarting with another seed where the certificate fails), refines the
  /// graph into one node per slice (unless `node_spacing` is 0) and moves any
  /// node found outside the shape inside it.
  Report run()
  {
    Report r;
    setup_->core().run(r);
    return r;
  }

  /// The report on the current state: convergence, topology per component,
  /// insideness of the nodes, and where the time went so far.
  Report report() const
  {
    Report r;
    setup_->core().evaluate(r);
    r.time = setup_->core().time_breakdown();
    return r;
  }

  /// Number of outer iterations made so far.
  unsigned iterations() const { return setup_->core().iterations(); }
  /// @}

  /// \name The current skeleton graph
  /// @{
  std::size_t number_of_nodes() const { return setup_->core().output_number_of_nodes(); }
  std::size_t number_of_edges() const { return setup_->core().output_edges().size(); }

  /// Position of node `i`: between steps, its cluster's area-weighted
  /// centroid; after `run()`, the refined node's position (the centre of its
  /// slice's cross-section, a junction where its arms' axes meet, or an
  /// interior point that replaced a position outside the shape).
  Point node_point(std::size_t i) const
  {
    double p[3];
    setup_->node_point(i, p);
    return Point(p[0], p[1], p[2]);
  }

  /// Edges as pairs of node indices, each once with `first < second`.
  std::vector<std::pair<std::size_t, std::size_t> > edges() const
  {
    std::vector<std::pair<std::size_t, std::size_t> > out;
    for(const auto& e : setup_->core().output_edges()) out.emplace_back(e[0], e[1]);
    return out;
  }

  /// Triangles of the graph whose three clusters surround a handle.
  std::vector<std::array<std::size_t, 3> > essential_triangles() const { return triangles(true); }
  /// Triangles of the graph that a mesh face realises (a sheet still to contract).
  std::vector<std::array<std::size_t, 3> > inessential_triangles() const { return triangles(false); }

  /// The node (cluster) of mesh vertex `v`.
  std::size_t node_of(vertex_descriptor v) const
  {
    return setup_->core().output_node_of(setup_->internal_index(get(vertex_index_, v)));
  }
  /// @}

  /// \name Output
  /// @{

  /*!
  Writes the current skeleton graph into `skeleton`, which is cleared first.
  \tparam Skeleton a `boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, B>`
          whose vertex bundle `B` has a member `point` constructible from three doubles
          and a member `vertices`, a container of `vertex_descriptor` with `push_back()`
          (this class's `Skeleton` and `Mean_curvature_flow_skeletonization<TriangleMesh>::Skeleton` both are).
  Node `i` of the graph is skeleton vertex `i`.
  */
  template <class SkeletonGraph>
  void convert_to_skeleton(SkeletonGraph& skeleton) const
  {
    setup_->convert_to_skeleton(skeleton, vertices_);  // each list in the mesh's vertex order
  }

  /// Writes the node of every mesh vertex into `vertex_to_node`, a writable
  /// property map from `vertex_descriptor` to `std::size_t` (the skeleton
  /// vertex of `convert_to_skeleton()`).
  template <class VertexToNodeMap>
  void fill_vertex_to_node_map(VertexToNodeMap vertex_to_node) const
  {
    for(std::size_t i = 0; i < vertices_.size(); ++i)
      put(vertex_to_node, vertices_[i], std::size_t(setup_->core().output_node_of(setup_->internal_index(i))));
  }
  /// @}

private:
  using Index = Graph_contraction_skeleton::internal::Index;
  using Vertex_index_map =
    typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::const_type;

  std::vector<std::array<std::size_t, 3> > triangles(bool essential) const
  {
    const auto& G = setup_->core().skeleton_graph();
    const auto& src = essential ? G.essential : G.inessential;
    std::vector<std::array<std::size_t, 3> > out;
    for(const auto& t : src) out.push_back({t[0], t[1], t[2]});
    return out;
  }

  const TriangleMesh& tmesh_;
  Vertex_index_map vertex_index_;            // a vertex's place in vertices(tmesh_)
  std::vector<vertex_descriptor> vertices_;  // the vertices in that order
  std::unique_ptr<Graph_contraction_skeleton::internal::Skeletonization_setup> setup_;
};

} // namespace CGAL

#endif
