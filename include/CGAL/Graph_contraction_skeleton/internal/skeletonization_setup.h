// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the entry points share around the core (Algorithm 1 runs in
// Coupled_contraction_and_clustering.h): the settings read from named
// parameters and checked, the surface graph built from the input's points
// and polygons and renumbered for locality, the core with its progress
// callback, and the skeleton written back in the input's own vertices. The
// mesh entry points (Graph_contraction_skeletonization.h) and the polygon
// soup one (extract_graph_contraction_skeleton_from_polygon_soup.h) differ
// only in how they list the input's vertices and polygons.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SKELETONIZATION_SETUP_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SKELETONIZATION_SETUP_H

#include <CGAL/Graph_contraction_skeleton/internal/Coupled_contraction_and_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/surface_graph_from_polygons.h>
#include <CGAL/Graph_contraction_skeleton/internal/vertex_order.h>
#include <CGAL/Graph_contraction_skeleton/parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <boost/graph/adjacency_list.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

using Progress_callback = std::function<bool(const Progress&)>;

/// The settings of `np` (the named parameters of the entry points), checked:
/// Invalid_input names the first one out of range.
template <class NamedParameters>
Settings settings_from_parameters(const NamedParameters& np, bool parallel)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  namespace gnp = Graph_contraction_skeleton::internal_np;
  Settings s;
  s.initial_seed_count = double(choose_parameter(get_parameter(np, gnp::initial_seed_count_t()), 200.));
  s.reduction_ratio = double(choose_parameter(get_parameter(np, gnp::reduction_ratio_t()), 0.7));
  s.eccentricity_weight = double(choose_parameter(get_parameter(np, gnp::eccentricity_weight_t()), 1.));
  s.maximum_number_of_iterations =
    unsigned(choose_parameter(get_parameter(np, gnp::maximum_number_of_iterations_t()), 100u));
  s.node_spacing = double(choose_parameter(get_parameter(np, gnp::node_spacing_t()), 1.));
  s.random_seed = unsigned(choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u));
  s.connected_clusters = bool(choose_parameter(get_parameter(np, gnp::connected_clusters_t()), false));
  s.parallel = parallel;
  if(!(s.initial_seed_count >= 1))
    throw Invalid_input("initial_seed_count must be at least 1");
  if(!(s.reduction_ratio > 0 && s.reduction_ratio <= 1))
    throw Invalid_input("reduction_ratio must be in (0, 1]");
  if(!(s.eccentricity_weight >= 0) || !std::isfinite(s.eccentricity_weight))
    throw Invalid_input("eccentricity_weight must be a finite non-negative number");
  if(!(s.node_spacing >= 0) || !std::isfinite(s.node_spacing))
    throw Invalid_input("node_spacing must be a finite non-negative number");
  if(s.maximum_number_of_iterations == 0)
    throw Invalid_input("maximum_number_of_iterations must be positive");
  return s;
}

template <class F>
Progress_callback callback_of(const F& f)
{
  return f;
}
inline Progress_callback callback_of(CGAL::internal_np::Param_not_found) { return {}; }

/// The `callback` of `np`, or none.
template <class NamedParameters>
Progress_callback callback_from_parameters(const NamedParameters& np)
{
  return callback_of(CGAL::parameters::get_parameter(np, CGAL::internal_np::callback));
}

/// The surface graph of `xyz` (3 coordinates per input vertex) and
/// `polygons` (validated: Invalid_input), renumbered breadth-first for
/// locality (vertex_order.h), and the core on it. `internal_index[i]` is
/// input vertex i's index in the surface graph. The time since `start`
/// (when the entry point began to read its input) is counted as
/// initialisation. `verbose`: each iteration is reported on std::cerr;
/// `callback` (if any) is called after each and may stop the run.
class Skeletonization_setup
{
public:
  using Core = Coupled_contraction_and_clustering;

  template <class PolygonRange>
  Skeletonization_setup(const std::vector<double>& xyz, const PolygonRange& polygons, const Settings& settings,
                        bool verbose, Progress_callback callback, std::chrono::steady_clock::time_point start)
    : verbose_(verbose), callback_(std::move(callback))
  {
    // Validated in the input's numbering (its messages name input
    // vertices), then renumbered.
    surface_graph_from_polygons(xyz, polygons, surface_, topology_);
    internal_index_ = breadth_first_numbering(surface_);
    renumber_vertices(surface_, topology_, internal_index_);
    const double reading = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    core_.reset(new Core(surface_, topology_, settings));
    core_->add_initialisation_time(reading);
    core_->set_callback([this](const Progress& p) {
      if(verbose_)
        std::cerr << "graph contraction: iteration " << p.iteration << ", " << p.nodes << " nodes, "
                  << p.inessential_triangles << " inessential triangles\n";
      return !callback_ || callback_(p);
    });
  }

  Skeletonization_setup(const Skeletonization_setup&) = delete;
  Skeletonization_setup& operator=(const Skeletonization_setup&) = delete;

  Core& core() { return *core_; }
  const Core& core() const { return *core_; }
  const Surface_graph& surface() const { return surface_; }
  /// Input vertex i's index in the surface graph.
  Index internal_index(std::size_t i) const { return internal_index_[i]; }

  /// The output skeleton's node `i`, in the input's coordinates.
  void node_point(std::size_t i, double p[3]) const { surface_.to_input(core_->output_point(Index(i)), p); }

  /// The output skeleton into `skeleton` (cleared first): node i is skeleton
  /// vertex i, at node_point(i), and lists in `vertices` the input vertices
  /// mapped to it, in the order of `input_vertices` (whose i-th entry is
  /// input vertex i's descriptor).
  template <class SkeletonGraph, class Descriptor>
  void convert_to_skeleton(SkeletonGraph& skeleton, const std::vector<Descriptor>& input_vertices) const
  {
    using Bundle = typename boost::vertex_bundle_type<SkeletonGraph>::type;
    using Skeleton_point = typename std::decay<decltype(std::declval<Bundle&>().point)>::type;
    skeleton.clear();
    const std::size_t k = core_->output_number_of_nodes();
    for(std::size_t i = 0; i < k; ++i)
    {
      const auto s = boost::add_vertex(skeleton);
      double p[3];
      node_point(i, p);
      skeleton[s].point = Skeleton_point(p[0], p[1], p[2]);
    }
    for(const auto& e : core_->output_edges()) boost::add_edge(e[0], e[1], skeleton);
    for(std::size_t i = 0; i < input_vertices.size(); ++i)
      skeleton[core_->output_node_of(internal_index_[i])].vertices.push_back(input_vertices[i]);
  }

private:
  bool verbose_;
  Progress_callback callback_;
  Surface_graph surface_;
  Input_topology topology_;
  std::vector<Index> internal_index_;
  std::unique_ptr<Core> core_;
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif // CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SKELETONIZATION_SETUP_H
