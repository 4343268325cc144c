// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Algorithm 1 on a Surface_graph: the outer loop of seed selection, graph
// contraction and surface clustering, then the topology certificate with its
// repairs. It knows nothing of the input's type; the public class template
// adapts a FaceGraph to it.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_COUPLED_CONTRACTION_AND_CLUSTERING_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_COUPLED_CONTRACTION_AND_CLUSTERING_H

#include <CGAL/Graph_contraction_skeleton/internal/Eccentricity.h>
#include <CGAL/Graph_contraction_skeleton/internal/branches_for_blind_patches.h>
#include <CGAL/Graph_contraction_skeleton/internal/Level_set_slicing.h>
#include <CGAL/Graph_contraction_skeleton/internal/edge_nodes_for_blind_vertices.h>
#include <CGAL/Graph_contraction_skeleton/internal/visible_mapping.h>
#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Skeleton_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/Stopwatch.h>
#include <CGAL/Graph_contraction_skeleton/internal/midpoint_subdivision.h>
#include <CGAL/Graph_contraction_skeleton/internal/node_placement.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/Topology_certificate.h>
#include <CGAL/Graph_contraction_skeleton/internal/seed_selection.h>
#include <CGAL/Graph_contraction_skeleton/internal/surface_graph_from_polygons.h>

#include <CGAL/Random.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {

/// \ingroup PkgGraphContractionSkeletonRef
/// The parameters of Algorithm 1, with their defaults.
struct Settings
{
  /// Cap `N_seeds` on the seed target of an iteration, which is otherwise
  /// `reduction_ratio` times the current number of nodes (paper: 200). Seeds
  /// forced by the rules of seed selection are kept even beyond it.
  double initial_seed_count = 200;
  /// `r` of Algorithm 1 (paper: 0.7), in (0, 1]: once the graph is small
  /// enough for the cap not to bind, an iteration keeps at least this
  /// fraction of the nodes as seeds.
  double reduction_ratio = 0.7;
  /// Weight `lambda` of the eccentricity term of Eq. 2 (0 disables it).
  double eccentricity_weight = 1.0;
  /// Outer iterations at most, including those spent after repairs. A run
  /// that reaches it stops there; a retry after a stall (which contracts
  /// more gently) may take (k + 1) times as many in its k-th attempt.
  unsigned maximum_number_of_iterations = 100;
  /// Node spacing along tubes in the refined output, in local radii (0: one
  /// node per cluster, no refinement).
  double node_spacing = 1.0;
  /// Seed of the random choices (ties in greedy seed selection, random fill).
  unsigned random_seed = 0;
  /// Whether every node's cluster must stay a connected patch of the
  /// surface. If not (the default), a vertex that sees no node of a
  /// neighbouring cluster, nor a node placed on an edge for it, is mapped
  /// to the nearest node it sees, apart from that node's patch, and a part
  /// of the shape that no node sees gets a branch of the refined skeleton.
  bool connected_clusters = false;
  /// Run the parallel parts on TBB's threads (set from the concurrency tag).
  /// The result is the same either way, whatever the number of threads.
  bool parallel = false;
};

/// \ingroup PkgGraphContractionSkeletonRef
/// What a progress callback receives after each outer iteration.
struct Progress
{
  unsigned iteration = 0;
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::size_t inessential_triangles = 0;
  std::size_t essential_triangles = 0;
};

/// \ingroup PkgGraphContractionSkeletonRef
/// The topology of one connected component of the input and of its skeleton.
struct Component_topology
{
  std::size_t vertices = 0;
  bool closed = false;
  long genus = -1;           ///< of the surface, -1 for an isolated vertex
  long cycle_rank = 0;       ///< of its skeleton: edges - nodes + 1
  std::size_t nodes = 0;
  bool verified = false;     ///< closed and cycle_rank == genus
};

/// \ingroup PkgGraphContractionSkeletonRef
/// Where the wall time of a skeletonization went, in seconds. The parts are
/// disjoint; `total` is their sum.
struct Time_breakdown
{
  double initialisation = 0;        ///< surface graph, input topology, AABB tree, normals; with
                                    ///< `Parallel_tag` the tree is built beside the first iterations,
                                    ///< and only the wait for it is counted
  double seed_selection = 0;        ///< Algorithm 1, line 5
  double graph_contraction = 0;     ///< line 6: Lloyd relaxation of the graph's nodes (Eq. 1)
  double surface_clustering = 0;    ///< line 7: Lloyd relaxation of the vertices (Eq. 2), without depth queries
  double eccentricity = 0;          ///< line 7: the clusters' depth queries of Eq. 2
  double graph_rebuild = 0;         ///< line 8: the skeleton graph from the clusters
  double topology_certificate = 0;  ///< certificate, repairs and the topology checks of contraction
  double refinement = 0;            ///< slicing into rings, node placement and the visible mapping; with
                                    ///< `Parallel_tag` all three run beside the iterations, and only the
                                    ///< wait for them after the iterations is counted
  double total = 0;
};

/// \ingroup PkgGraphContractionSkeletonRef
/// The outcome of a skeletonization, returned by
/// `extract_graph_contraction_skeleton()`.
struct Skeletonization_report
{
  bool converged = false;            ///< no inessential triangle is left
  bool topology_verified = false;    ///< every component is closed with cycle rank = genus, checked on the
                                     ///< converged graph or, where every attempt stalled, on the slicing output
  bool nodes_inside = false;         ///< every node is strictly inside (closed input)
  bool stopped_by_callback = false;
  unsigned iterations = 0;
  unsigned repairs = 0;              ///< clusters split by the topology certificate
  unsigned retries = 0;              ///< full restarts: with simple moves, then also with other random seeds
  std::size_t nodes_relocated = 0;   ///< centroids outside the shape moved inside
  std::size_t vertices_remapped = 0; ///< vertices moved to a neighbouring cluster whose node they see
  std::size_t nodes_added_on_edges = 0; ///< nodes splitting an edge, for vertices that saw no node but saw the edge
  std::size_t vertices_mapped_apart = 0; ///< vertices mapped to the nearest node they see, apart from its cluster's
                                         ///< patch (none with `connected_clusters(true)`)
  std::size_t branches_added = 0;        ///< branches, each ending in a leaf, added for parts of the shape that saw no node (none with
                                         ///< `connected_clusters(true)`)
  std::vector<Component_topology> components;
  std::string message;               ///< empty, or what went wrong and why
  Time_breakdown time;               ///< of everything since construction
};

namespace internal {

class Coupled_contraction_and_clustering
{
public:
  using Callback = std::function<bool(const Progress&)>;

  /// `surface` and `topology` come from surface_graph_from_polygons().
  Coupled_contraction_and_clustering(const Surface_graph& surface, const Input_topology& topology,
                                     const Settings& settings)
    : surface_(surface), topo_(topology), settings_(settings), construction_(Clock::now()), clustering_(surface_),
      depth_task_(settings.parallel, [this]() { depth(); })
  {
    // Typical energy of a vertex move, for tolerances.
    double edge_sum = 0;
    std::size_t edge_count = 0;
    for(Index v = 0; v < surface_.number_of_vertices(); ++v)
      for(const Index* p = surface_.neighbours_begin(v); p != surface_.neighbours_end(v); ++p)
      {
        const double *a = surface_.point(v), *b = surface_.point(*p);
        edge_sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                              (a[2] - b[2]) * (a[2] - b[2]));
        ++edge_count;
      }
    mean_edge_ = edge_count ? edge_sum / double(edge_count) : 1.;
    double wsum = 0;
    for(double w : surface_.weight) wsum += w;
    mean_weight_ = surface_.number_of_vertices() ? wsum / double(surface_.number_of_vertices()) : 1.;
    compute_vertex_normals();
    time_.initialisation += std::chrono::duration<double>(Clock::now() - construction_).count();
    restart(settings_.random_seed, 0, compact_first());
  }

  void set_callback(Callback cb) { callback_ = std::move(cb); }

  /// Time spent preparing the input before this object existed (the
  /// surface graph), counted as initialisation.
  void add_initialisation_time(double seconds) { time_.initialisation += seconds; }

  /// The time breakdown so far, with its total.
  Time_breakdown time_breakdown() const
  {
    Time_breakdown t = time_;
    t.total = t.initialisation + t.seed_selection + t.graph_contraction + t.surface_clustering + t.eccentricity +
              t.graph_rebuild + t.topology_certificate + t.refinement;
    return t;
  }

  /// Back to Algorithm 1, lines 1-3: one cluster per vertex. Retries
  /// alternate between another seed and a gentler contraction: at level
  /// attempt / 2, the part 1 - r of nodes an iteration may remove shrinks by
  /// 0.6 per level and the seed cap doubles. Retries are also careful: they
  /// cluster the surface at every iteration. `compact`: surface clustering
  /// keeps the clusters compact (Moves::compact), else it makes any simple
  /// move (see compact_first()).
  void restart(unsigned seed, unsigned attempt = 0, bool compact = false)
  {
    compact_ = compact;
    const double level = double(attempt / 2);
    ratio_ = 1. - (1. - settings_.reduction_ratio) * std::pow(0.6, level);
    seed_cap_ = settings_.initial_seed_count * std::pow(2., level);
    iteration_cap_ = settings_.maximum_number_of_iterations * (attempt / 2 + 1);
    careful_ = attempt > 0;  // a stall is worth a relaxation at every iteration
    rng_ = CGAL::Random(seed);
    const std::size_t n = surface_.number_of_vertices();
    std::vector<Index> id(n);
    for(Index v = 0; v < n; ++v) id[v] = v;
    clustering_.set_labels(std::move(id), n);
    rebuild_graph();
    iterations_ = 0;
    stalled_steps_ = 0;
    fewest_nodes_ = G_.number_of_nodes();
    node_points_.clear();
    has_refined_ = false;
    converged_map_.clear();
  }

  bool converged() const { return G_.converged(); }
  unsigned iterations() const { return iterations_; }
  const Skeleton_graph& skeleton_graph() const { return G_; }
  const Lloyd_clustering& clustering() const { return clustering_; }
  const Surface_graph& surface() const { return surface_; }
  const Input_topology& input_topology() const { return topo_; }

  /// One outer iteration (Algorithm 1, lines 5-8). Returns false, doing
  /// nothing, when already converged.
  bool step()
  {
    if(G_.converged()) return false;
    // The seed target: the reduction ratio times the current node count,
    // capped by the initial seed count. On a fine graph the greedy rule
    // gives more seeds than that and contraction is fast; once the graph is
    // down to a few hundred nodes, where clusters reach the size of the
    // shape's parts, every iteration removes at most 1 - r of the nodes.
    const double target = std::max(1., std::min(seed_cap_, ratio_ * double(G_.number_of_nodes())));
    Seed_selection seeds;
    {
      Scoped_stopwatch watch(time_.seed_selection);
      seeds = select_seeds(G_, std::size_t(std::lround(target)), rng_);
    }
    const std::size_t before = G_.number_of_nodes();
    contract_graph(seeds);
    // While clusters of a few vertices each are more numerous than the seed
    // cap (the number of clusters the schedule deems enough for the shape's
    // parts), they are far smaller than any part: graph contraction alone
    // keeps them compact, and the eccentricity term, which tells rings from
    // patches only once clusters span a part, has nothing to decide yet. (On
    // a coarse mesh, clusters of a few vertices can span a part: there the
    // surface is clustered from the start.)
    const bool tiny_clusters = double(clustering_.number_of_clusters()) > seed_cap_ &&
                               vertices_per_cluster() < min_vertices_per_cluster_for_clustering;
    if(careful_ || !tiny_clusters) cluster_surface();
    if(clustering_.number_of_clusters() == before)
    {
      Scoped_stopwatch watch(time_.topology_certificate);
      if(!dissolve_blocked_cluster()) split_multiple_contacts();
    }
    rebuild_graph();
    node_points_.clear();
    has_refined_ = false;
    converged_map_.clear();
    ++iterations_;
    return true;
  }

  /// Steps until convergence, then certifies the topology and repairs or
  /// restarts as needed, then refines. Fills `report`.
  ///
  /// The slicing of the refinement (Level_set_slicing.h) reads nothing but
  /// the surface, so when running in parallel it is made beside the
  /// iterations, on another thread, and used once they have converged or
  /// stalled in every attempt (it is cancelled if they were stopped by the
  /// callback or the iteration limit); run sequentially, it is made after
  /// them, in the same cases. The result is the same either way. So is the
  /// slicing made reliable (Reliable_slicing: nodes inside, the visible
  /// mapping, nodes on edges for blind vertices), which reads nothing the
  /// iterations write either. The time breakdown's `refinement` counts the
  /// wall time after the iterations: waiting for the slicing, adopting it
  /// and the converged graph's own placement (and, without a slicing to
  /// output, its visible mapping).
  void run(Skeletonization_report& report)
  {
    {
      Concurrent_task slicing(settings_.parallel && settings_.node_spacing > 0 && !sliced_,
                              [this]() { slice_surface(); });
      iterate_and_certify(report);
      Scoped_stopwatch watch(time_.refinement);
      // Stopped by the callback, or the iteration limit: the slicing will
      // not be used, so it stops at its next step.
      if(!may_refine()) slicing_cancelled_ = true;
      slicing.wait();
      slicing_cancelled_ = false;
    }
    {
      Scoped_stopwatch watch(time_.refinement);
      report.nodes_relocated = place_nodes_inside();
      if(refine())
      {
        report.nodes_relocated += reliable_.nodes_relocated;
        report.vertices_remapped = reliable_.vertices_remapped;
        report.nodes_added_on_edges = reliable_.nodes_added_on_edges;
        report.vertices_mapped_apart = reliable_.vertices_mapped_apart;
        report.branches_added = reliable_.branches_added;
      }
      else
        map_converged_graph_to_visible_nodes(report);
    }
    {
      Scoped_stopwatch watch(time_.topology_certificate);
      evaluate(report);
    }
    compose_message(report);
    report.time = time_breakdown();
  }

  /// Algorithm 1, line 7 (Level_set_slicing.h): once converged, the surface
  /// is sliced into rings one local radius long, each a node (slice_surface()).
  /// The slicing is kept only if it has the topology the certificate
  /// established (per component, one piece, cycle rank = genus); else the
  /// converged graph is output. Where the iterations stalled in every
  /// attempt, the slicing is kept on the same condition, checked against
  /// the input's genus (it is then the only skeleton with that topology).
  /// What is output is the slicing made reliable (make_reliable()), or,
  /// where the slicing is not kept but the iterations converged, the
  /// converged graph made reliable the same way (nodes on edges for blind
  /// vertices, branches for parts that no node sees: CGAL's anchor_dense,
  /// whose slicings miss a handle, was 95.5% own node visible without them).
  /// Returns whether there is a refined skeleton.
  bool refine()
  {
    has_refined_ = false;
    if(!may_refine()) return false;
    if(!sliced_) slice_surface();
    if(!slicing_has_input_topology_)
    {
      if(!G_.converged()) return false;
      reliable_ = make_reliable(converged_graph_as_refined());
    }
    refined_ = reliable_.skeleton;
    has_refined_ = true;
    return true;
  }

  /// The converged graph in the refinement's terms: its nodes where
  /// place_nodes_inside() put them, its edges, the clusters.
  Refined_skeleton converged_graph_as_refined() const
  {
    Refined_skeleton r;
    for(Index a = 0; a < G_.number_of_nodes(); ++a) r.xyz.insert(r.xyz.end(), node_point(a), node_point(a) + 3);
    r.edges = graph_edges();
    r.vertex_node = clustering_.labels();
    return r;
  }

  /// G's edges (a, b), a < b, sorted: its neighbour lists are sorted and
  /// hold each neighbour once.
  std::vector<std::array<Index, 2> > graph_edges() const
  {
    std::vector<std::array<Index, 2> > out;
    for(Index a = 0; a < G_.number_of_nodes(); ++a)
      for(const Index* b = G_.graph.neighbours_begin(a); b != G_.graph.neighbours_end(a); ++b)
        if(*b > a) out.push_back({a, *b});
    return out;
  }

  /// The slicing, made once: from the source rings, else from the extreme
  /// vertex, then both with bands twice and four times as many edges wide,
  /// until one has the input's topology and no edge that runs far outside
  /// the shape (far_outside); if none has both, the first with the input's
  /// topology. Reads only the surface, its topology and the depth
  /// queries, so it may run beside the iterations. Cancelled (run() sets
  /// slicing_cancelled_), it stops between steps and leaves nothing sliced,
  /// so that a later call starts again.
  void slice_surface()
  {
    if(sliced_) return;
    const Interior_depth& depth = this->depth();
    // A small mesh is sliced on its midpoint subdivision, with depth
    // queries of its own (midpoint_subdivision.h).
    const bool subdivide = surface_.number_of_vertices() < subdivide_below && !surface_.triangles.empty();
    Surface_graph fine;
    Input_topology fine_topology;
    std::unique_ptr<Interior_depth> fine_depth;
    if(subdivide)
    {
      midpoint_subdivision(surface_, fine, fine_topology);
      fine_depth.reset(new Interior_depth(fine, fine_topology.triangle_flipped));
    }
    const Surface_graph& sliced = subdivide ? fine : surface_;
    const Interior_depth& probe = subdivide ? *fine_depth : depth;
    Level_set_slicing slicing(sliced, subdivide ? fine_topology : topo_,
                              [&probe](const double* p) { return probe.is_strictly_inside(p); },
                              [&probe](const double* p, double* q, Index& hint) { probe.closest_point(p, q, hint); },
                              [&probe](const double* a, const double* b) { return probe.crosses_surface(a, b); },
                              [&sliced, &probe](const double* x, Index v, double x_depth) {
                                return probe.sees(x, v, sliced.point(v), Interior_depth::clear_radius_at_depth(x_depth));
                              },
                              [this]() { return slicing_cancelled_.load(); }, settings_.parallel);
    slicing_has_input_topology_ = false;
    Refined_skeleton first_with_topology;
    bool has_first = false;
    for(int attempt = 0; attempt < 6 && !slicing_has_input_topology_; ++attempt)
    {
      const double edges_per_band[3] = {1.5, 3., 6.};
      slicing_ = slicing.slice(settings_.node_spacing, edges_per_band[attempt / 2], attempt % 2 == 1);
      if(slicing_cancelled_)
      {
        slicing_ = Refined_skeleton();
        return;
      }
      if(subdivide) restrict_to_coarse_vertices(surface_, fine, slicing_);
      slicing_has_input_topology_ = has_input_topology(slicing_);
      if(slicing_has_input_topology_ && longest_part_outside(slicing_, depth) > far_outside)
      {
        if(!has_first) first_with_topology = slicing_;
        has_first = true;
        slicing_has_input_topology_ = false;
      }
    }
    if(!slicing_has_input_topology_ && has_first)
    {
      slicing_ = std::move(first_with_topology);
      slicing_has_input_topology_ = true;
    }
    if(slicing_has_input_topology_) reliable_ = make_reliable(slicing_);
    sliced_ = true;
  }

  /// The slicing as it is output (refine()), with the report's counts.
  struct Reliable_slicing
  {
    Refined_skeleton skeleton;
    std::size_t nodes_relocated = 0;       ///< nodes that had to be moved inside
    std::size_t vertices_remapped = 0;     ///< by the visible mapping
    std::size_t nodes_added_on_edges = 0;  ///< for vertices that saw no node
    std::size_t vertices_mapped_apart = 0; ///< to the nearest node they see, unless clusters stay connected
    std::size_t branches_added = 0;        ///< branches for patches that saw no node, unless clusters stay connected
  };

  /// The slicing made reliable, in steps that read only the surface,
  /// the slicing and the depth queries (so slice_surface() takes them
  /// beside the iterations when parallel):
  ///  - on closed components, every node that is not strictly inside moves
  ///    inside (node_placement.h);
  ///  - a vertex that does not see its piece's node goes to a neighbouring
  ///    cluster whose node it sees, clusters staying connected
  ///    (visible_mapping.h);
  ///  - vertices that still see no node get nodes on their node's edges,
  ///    where they see them (edge_nodes_for_blind_vertices.h); then the
  ///    blind vertices next to the new nodes' clusters may join them;
  ///  - unless clusters must stay connected, the vertices still blind go
  ///    to the nearest node they see (visible_mapping.h), then every large
  ///    patch of vertices that still see none gets a branch of its own
  ///    (branches_for_blind_patches.h), and the blind vertices go to the
  ///    nearest node they see again; the last two, up to branch_rounds
  ///    times, while branches are added; last, a vertex that still sees no
  ///    node gets one on an edge that it sees pass
  ///    (edge_nodes_for_blind_vertices.h).
  Reliable_slicing make_reliable(const Refined_skeleton& slicing) const
  {
    Reliable_slicing out;
    Refined_skeleton& r = out.skeleton;
    r = slicing;
    const Interior_depth& depth = this->depth();
    const std::vector<char>& closed_vertex = closed_vertices();
    std::vector<char> closed(r.number_of_nodes(), 1);
    for(Index v = 0; v < surface_.number_of_vertices(); ++v)
      if(!closed_vertex[v]) closed[r.vertex_node[v]] = 0;
    out.nodes_relocated = move_nodes_inside(surface_, r.vertex_node, closed, depth, normal_, 1e-9 * mean_edge_, r.xyz);
    // The visibility tests of the visible mapping: of every node, then
    // again of those just moved inside.
    Node_visibility visibility = node_visibility(surface_, closed_vertex, slicing.xyz, depth, settings_.parallel,
                                                 slicing.vertex_node, &slicing);
    std::vector<Index> moved_nodes;
    for(Index a = 0; a < r.number_of_nodes(); ++a)
      for(int j = 0; j < 3; ++j)
        if(r.xyz[3 * std::size_t(a) + j] != slicing.xyz[3 * std::size_t(a) + j])
        {
          moved_nodes.push_back(a);
          break;
        }
    update_node_visibility(visibility, moved_nodes, surface_, closed_vertex, r.xyz, depth, r.vertex_node);
    std::vector<char> still_blind;  // per vertex, after the visible mapping: sees no node of its own
    out.vertices_remapped = map_vertices_to_visible_nodes(surface_, closed_vertex, r.xyz, depth, settings_.parallel,
                                                          r.vertex_node, &visibility, &still_blind);
    out.nodes_added_on_edges = add_edge_nodes_for_blind_vertices(surface_, still_blind, depth, settings_.parallel, r);
    if(out.nodes_added_on_edges > 0)
    {
      const Node_visibility known =
        node_visibility_of_blind(surface_, r.xyz, depth, settings_.parallel, r.vertex_node, still_blind);
      map_vertices_to_visible_nodes(surface_, closed_vertex, r.xyz, depth, settings_.parallel, r.vertex_node, &known,
                                    &still_blind);
    }
    if(!settings_.connected_clusters)
    {
      out.vertices_mapped_apart = map_blind_vertices_to_nearest_seen_nodes(
        surface_, r.xyz, depth, settings_.parallel, topo_.component, r.vertex_node, still_blind);
      // A leaf may see only part of its patch: what the new nodes leave
      // blind is a patch again, for the next round.
      for(int round = 0; round < branch_rounds; ++round)
      {
        const std::size_t added = add_branches_for_blind_patches(surface_, topo_.triangle_flipped, depth,
                                                                 settings_.parallel, topo_.component, r, still_blind);
        if(added == 0) break;
        out.branches_added += added;
        out.vertices_mapped_apart += map_blind_vertices_to_nearest_seen_nodes(
          surface_, r.xyz, depth, settings_.parallel, topo_.component, r.vertex_node, still_blind);
      }
      const Edge_point_mapping last = map_blind_vertices_to_nearest_seen_edge_points(
        surface_, depth, settings_.parallel, topo_.component, r, still_blind);
      out.nodes_added_on_edges += last.nodes;
      out.vertices_mapped_apart += last.vertices;
    }
    return out;
  }

  /// Per vertex, whether its component is closed: made once, by the first
  /// to ask (the slicing's task or the caller; std::call_once).
  const std::vector<char>& closed_vertices() const
  {
    std::call_once(closed_made_, [this]() {
      closed_vertex_.assign(surface_.number_of_vertices(), 0);
      for(Index v = 0; v < surface_.number_of_vertices(); ++v) closed_vertex_[v] = topo_.is_closed(topo_.component[v]);
    });
    return closed_vertex_;
  }

  /// Without a refined skeleton, the map of the graph that is output (the
  /// clusters) made reliable in a copy, `converged_map_`: a vertex that does
  /// not see its cluster's node goes to a neighbouring cluster whose node it
  /// sees, clusters staying connected (visible_mapping.h); unless they must
  /// stay connected, the vertices still blind then go to the nearest node
  /// they see. Sets the report's counts of both.
  void map_converged_graph_to_visible_nodes(Skeletonization_report& report)
  {
    const std::vector<char>& closed = closed_vertices();
    std::vector<double> points(3 * G_.number_of_nodes());
    for(Index a = 0; a < G_.number_of_nodes(); ++a)
      for(int j = 0; j < 3; ++j) points[3 * std::size_t(a) + j] = node_point(a)[j];
    converged_map_ = clustering_.labels();
    std::vector<char> still_blind;
    report.vertices_remapped = map_vertices_to_visible_nodes(surface_, closed, points, depth(), settings_.parallel,
                                                             converged_map_, nullptr, &still_blind);
    if(!settings_.connected_clusters)
      report.vertices_mapped_apart = map_blind_vertices_to_nearest_seen_nodes(
        surface_, points, depth(), settings_.parallel, topo_.component, converged_map_, still_blind);
  }

  /// Whether the slicing may be output: with a positive node spacing, once
  /// the iterations have converged or stalled (not when the callback or the
  /// iteration limit stopped them).
  bool may_refine() const
  {
    return settings_.node_spacing > 0 && (G_.converged() || stalled());
  }

  /// Whether a refined skeleton has, per component, one connected piece with
  /// as many independent cycles as the component has handles (borders
  /// capped).
  bool has_input_topology(const Refined_skeleton& r) const
  {
    const std::size_t nc = topo_.number_of_components;
    std::vector<long> nodes(nc, 0), edges(nc, 0), pieces(nc, 0);
    std::vector<Index> node_component(r.number_of_nodes(), no_index);
    for(Index v = 0; v < surface_.number_of_vertices(); ++v) node_component[r.vertex_node[v]] = topo_.component[v];
    for(Index a = 0; a < r.number_of_nodes(); ++a)
    {
      if(node_component[a] == no_index) return false;  // a node without vertices
      ++nodes[node_component[a]];
    }
    Union_find uf(r.number_of_nodes());
    for(const auto& e : r.edges)
    {
      if(node_component[e[0]] != node_component[e[1]]) return false;
      ++edges[node_component[e[0]]];
      uf.unite(e[0], e[1]);
    }
    for(Index a = 0; a < r.number_of_nodes(); ++a)
      if(uf.find(a) == a) ++pieces[node_component[a]];
    for(Index c = 0; c < nc; ++c)
    {
      const long genus = topo_.component_vertices[c] > 1 ? topo_.genus(c) : 0;
      if(pieces[c] != 1 || edges[c] - nodes[c] + 1 != genus) return false;
    }
    return true;
  }

  /// The longest part outside the shape of an edge of `r` between nodes of
  /// a closed component, over the shape's diameter (measured as twice the
  /// largest distance of a vertex from the vertices' centroid, which does
  /// not change under rotation); 0 if every edge stays inside. The part
  /// outside is measured at 32 points along the edges that cross the
  /// surface.
  double longest_part_outside(const Refined_skeleton& r, const Interior_depth& depth) const
  {
    const std::size_t n = surface_.number_of_vertices();
    if(n == 0 || depth.empty()) return 0;
    double centroid[3] = {0, 0, 0};
    for(Index v = 0; v < n; ++v)
      for(int j = 0; j < 3; ++j) centroid[j] += surface_.point(v)[j] / double(n);
    double radius = 0;
    for(Index v = 0; v < n; ++v) radius = std::max(radius, length_between(surface_.point(v), centroid));
    if(!(radius > 0)) return 0;
    const std::vector<char>& closed_vertex = closed_vertices();
    std::vector<char> closed_node(r.number_of_nodes(), 1);
    for(Index v = 0; v < n; ++v)
      if(!closed_vertex[v]) closed_node[r.vertex_node[v]] = 0;
    constexpr int samples = 32;
    double longest = 0;
    for(const auto& e : r.edges)
    {
      if(!closed_node[e[0]] || !closed_node[e[1]]) continue;
      const double *a = r.point(e[0]), *b = r.point(e[1]);
      const double length = length_between(a, b);
      if(length <= longest * 2 * radius || !depth.crosses_surface(a, b)) continue;
      int outside = 0;
      for(int k = 0; k < samples; ++k)
      {
        const double t = (k + 0.5) / samples;
        double p[3];
        along_segment(a, b, t, p);
        outside += !depth.is_strictly_inside(p);
      }
      longest = std::max(longest, length * outside / samples / (2 * radius));
    }
    return longest;
  }

  /// The skeleton that is output: the refined one after run(), else K.
  std::size_t output_number_of_nodes() const
  {
    return has_refined_ ? refined_.number_of_nodes() : G_.number_of_nodes();
  }
  const double* output_point(Index a) const { return has_refined_ ? refined_.point(a) : node_point(a); }
  Index output_node_of(Index v) const
  {
    if(has_refined_) return refined_.vertex_node[v];
    return converged_map_.empty() ? clustering_.label(v) : converged_map_[v];
  }
  /// Edges (a, b), a < b, sorted.
  std::vector<std::array<Index, 2> > output_edges() const
  {
    return has_refined_ ? refined_.edges : graph_edges();
  }

  /// Node positions: the cluster centroids, except where run() moved one
  /// that was outside the shape.
  const double* node_point(Index a) const
  {
    return node_points_.size() == 3 * G_.number_of_nodes() ? &node_points_[3 * std::size_t(a)] : G_.graph.point(a);
  }

  /// On closed components, moves inside the shape every node whose centroid
  /// is not strictly inside (node_placement.h). Returns the number moved.
  std::size_t place_nodes_inside()
  {
    node_points_.assign(G_.graph.xyz.begin(), G_.graph.xyz.end());
    std::vector<char> closed(G_.number_of_nodes(), 1);
    for(Index v = 0; v < surface_.number_of_vertices(); ++v)
      if(!topo_.is_closed(topo_.component[v])) closed[clustering_.label(v)] = 0;
    return move_nodes_inside(surface_, clustering_.labels(), closed, depth(), normal_, 1e-9 * mean_edge_,
                             node_points_);
  }

  /// Topology, insideness and convergence of the current output.
  void evaluate(Skeletonization_report& report) const
  {
    report.converged = G_.converged();
    report.iterations = iterations_;
    const std::size_t nc = topo_.number_of_components;
    const std::size_t k = output_number_of_nodes();
    report.components.assign(nc, Component_topology());
    std::vector<Index> node_component(k, 0);
    for(Index v = 0; v < surface_.number_of_vertices(); ++v) node_component[output_node_of(v)] = topo_.component[v];
    for(Index c = 0; c < nc; ++c)
    {
      Component_topology& t = report.components[c];
      t.vertices = topo_.component_vertices[c];
      t.closed = topo_.is_closed(c);
      t.genus = topo_.genus(c);
    }
    for(Index a = 0; a < k; ++a) ++report.components[node_component[a]].nodes;
    for(const auto& e : output_edges()) ++report.components[node_component[e[0]]].cycle_rank;  // edges first
    // A refined skeleton was checked against the input's genus (refine()),
    // converged or not.
    const bool checked = report.converged || has_refined_;
    bool all = true;
    for(auto& t : report.components)
    {
      t.cycle_rank = t.cycle_rank - long(t.nodes) + 1;
      const bool isolated_vertex = t.vertices == 1;
      t.verified = checked && (isolated_vertex ? t.nodes == 1 : t.closed && t.cycle_rank == t.genus);
      all = all && t.verified;
    }
    report.topology_verified = all && checked;
    // Insideness is a claim about closed components: every node of one lies
    // strictly inside the shape.
    report.nodes_inside = true;
    for(Index a = 0; a < k; ++a)
    {
      const Component_topology& t = report.components[node_component[a]];
      if(t.vertices == 1) continue;
      if(!t.closed || !depth().is_strictly_inside(output_point(a))) { report.nodes_inside = false; break; }
    }
  }

private:
  // Algorithm 1, line 6: Lloyd relaxation of G's nodes around the seeds
  // (Eq. 1), seeds pinned; nodes grouped together merge their clusters.
  //
  // A merge must not change the topology the skeleton will have: a group
  // whose region would have positive genus (it swallows a handle), or that
  // would touch another cluster along several separate stretches (a simple
  // graph would lose the cycle between them), is undone. Lloyd moves on the
  // surface keep every cluster's topology, so this is the one place where
  // it could change.
  void contract_graph(const Seed_selection& seeds)
  {
    std::unique_ptr<Scoped_stopwatch> watch(new Scoped_stopwatch(time_.graph_contraction));
    Lloyd_clustering groups(G_.graph);
    groups.grow_from_seeds(seeds.seeds);
    std::vector<char> pinned(G_.number_of_nodes(), 0);
    for(Index s : seeds.seeds) pinned[s] = 1;
    Acvd_energy energy;
    energy.scale = mean_edge_ * mean_edge_;
    groups.relax(energy, &pinned, Moves::connected, 50);

    // group[c]: the new cluster of old cluster c.
    const std::size_t old_k = clustering_.number_of_clusters();
    std::vector<Index> group(old_k);
    for(Index c = 0; c < old_k; ++c) group[c] = groups.label(c);
    std::size_t k = groups.number_of_clusters();
    watch.reset();  // stop one before starting the other: the parts stay disjoint
    watch.reset(new Scoped_stopwatch(time_.topology_certificate));
    undo_topology_changes(group, k);
    merge_blocked_triangles(pinned, group, k);

    std::vector<Index> label = clustering_.labels();
    for(Index& l : label) l = group[l];
    clustering_.set_labels(std::move(label), k);
  }

  // Labels of the vertices if old cluster c becomes cluster group[c].
  std::vector<Index> merged_labels(const std::vector<Index>& group) const
  {
    std::vector<Index> label = clustering_.labels();
    for(Index& l : label) l = group[l];
    return label;
  }

  // Splits back into their old clusters the groups that fail the topology
  // test; renumbers the groups compactly.
  void undo_topology_changes(std::vector<Index>& group, std::size_t& k) const
  {
    const std::size_t old_k = group.size();
    std::vector<std::size_t> group_size(k, 0);
    for(Index c = 0; c < old_k; ++c) ++group_size[group[c]];
    const Region_topology after = region_topology(surface_, merged_labels(group), k);
    std::vector<char> undo(k, 0);
    for(Index c = 0; c < k; ++c)
      if(after.genus[c] > 0) undo[c] = 1;
    for(const auto& p : after.multi_contact)
      for(Index c : p)
        if(group_size[c] > 1) undo[c] = 1;
    std::vector<Index> renumber(k, no_index);
    Index next = 0;
    for(Index c = 0; c < old_k; ++c)
    {
      const Index gc = group[c];
      if(undo[gc]) group[c] = next++;
      else
      {
        if(renumber[gc] == no_index) renumber[gc] = next++;
        group[c] = renumber[gc];
      }
    }
    k = next;
  }

  // An inessential triangle whose three nodes are all seeds can never be
  // contracted by Lloyd moves (seeds do not move). Two of its nodes are
  // merged instead: the pair of smallest area whose merge passes the
  // topology test, which looks at the merged region only. A few merges per
  // iteration: the surface clustering in between keeps them well shaped.
  void merge_blocked_triangles(const std::vector<char>& seed, std::vector<Index>& group, std::size_t& k) const
  {
    // Made at the first blocked triangle: the labels after the merge of the
    // groups, every group's vertices (order[start[c]] to order[start[c + 1]],
    // in increasing order) and the summaries of the groups asked about. A
    // group that absorbs another is summarised before, so the vertices of a
    // group yet unsummarised are its own.
    std::vector<Index> label, order, start;
    std::unique_ptr<Cluster_summaries> summaries;
    std::vector<std::array<Index, 2> > absorbed;  // (group, absorbed group)
    std::vector<std::array<Index, 2> > refused;   // pairs whose union failed the test since the last merge
    std::vector<Index> scratch;
    std::size_t merges = 0;
    const auto summarise = [&](Index c) {
      if(!summaries->known[c]) summaries->summarise(surface_, label, c, &order[start[c]], &order[start[c + 1]]);
    };
    // Gives group y's vertices, its own and those it absorbed, to x.
    const auto relabel = [&](Index y, Index x, const auto& self) -> void {
      for(Index i = start[y]; i < start[y + 1]; ++i) label[order[i]] = x;
      for(const auto& a : absorbed)
        if(a[0] == y) self(a[1], x, self);
    };
    for(const auto& t : G_.inessential)
    {
      if(merges == max_blocked_merges) break;
      if(!seed[t[0]] || !seed[t[1]] || !seed[t[2]]) continue;
      if(label.empty())
      {
        label = merged_labels(group);
        start.assign(k + 1, 0);
        for(Index l : label) ++start[l + 1];
        for(std::size_t c = 0; c < k; ++c) start[c + 1] += start[c];
        order.resize(label.size());
        std::vector<Index> next(start.begin(), start.end() - 1);
        for(Index v = 0; v < label.size(); ++v) order[next[label[v]]++] = v;
        summaries.reset(new Cluster_summaries(k));
        scratch.assign(surface_.edge_ends.size(), no_index);
      }
      std::array<std::array<Index, 2>, 3> pairs = {{{t[0], t[1]}, {t[1], t[2]}, {t[0], t[2]}}};
      std::sort(pairs.begin(), pairs.end(), [&](const std::array<Index, 2>& a, const std::array<Index, 2>& b) {
        return G_.cluster_area[a[0]] + G_.cluster_area[a[1]] < G_.cluster_area[b[0]] + G_.cluster_area[b[1]];
      });
      for(const auto& pr : pairs)
      {
        const Index x = group[pr[0]], y = group[pr[1]];
        if(x == y) break;
        const std::array<Index, 2> key = {std::min(x, y), std::max(x, y)};
        if(std::find(refused.begin(), refused.end(), key) != refused.end()) continue;
        summarise(x);
        summarise(y);
        long merged_chi = 0;
        if(!union_is_simple(surface_, label, x, y, *summaries, scratch, merged_chi))
        {
          refused.push_back(key);
          continue;
        }
        refused.clear();  // a merge changes the contacts the test looks at
        relabel(y, x, relabel);
        absorbed.push_back({x, y});
        summaries->merge(surface_, label, x, y, merged_chi);
        for(Index& gc : group) if(gc == y) gc = x;
        ++merges;
        break;
      }
    }
    if(merges == 0) return;
    std::vector<Index> renumber(k, no_index);
    Index next = 0;
    for(Index& gc : group)
    {
      if(renumber[gc] == no_index) renumber[gc] = next++;
      gc = renumber[gc];
    }
    k = next;
  }

  // When an iteration could not contract anything, an inessential triangle
  // none of whose pairs may merge is undone by dissolving one of its
  // clusters into its neighbours (each vertex joins the neighbouring cluster
  // that reaches it first, breadth-first), provided the topology test
  // passes. Returns whether a cluster was dissolved.
  bool dissolve_blocked_cluster()
  {
    const std::size_t k = clustering_.number_of_clusters();
    std::size_t tests = 0;
    for(const auto& t : G_.inessential)
      for(Index x : t)
      {
        if(++tests > 6) return false;
        std::vector<Index> label = clustering_.labels();
        if(!dissolve(label, x)) continue;
        // Renumber: the last cluster takes x's place.
        const Index last = Index(k - 1);
        for(Index& l : label) if(l == last) l = x;
        const Region_topology after = region_topology(surface_, label, k - 1);
        bool ok = after.multi_contact.empty();
        for(Index c = 0; c + 1 < k; ++c) ok = ok && after.genus[c] == 0;
        if(!ok) continue;
        clustering_.set_labels(std::move(label), k - 1);
        return true;
      }
    return false;
  }

  // Gives the vertices of cluster x to the clusters around it.
  bool dissolve(std::vector<Index>& label, Index x) const
  {
    std::vector<Index> queue;
    for(Index v = 0; v < surface_.number_of_vertices(); ++v)
      if(label[v] != x)
        for(const Index* p = surface_.neighbours_begin(v); p != surface_.neighbours_end(v); ++p)
          if(label[*p] == x) { queue.push_back(v); break; }
    if(queue.empty()) return false;
    for(std::size_t h = 0; h < queue.size(); ++h)
    {
      const Index v = queue[h];
      for(const Index* p = surface_.neighbours_begin(v); p != surface_.neighbours_end(v); ++p)
        if(label[*p] == x) { label[*p] = label[v]; queue.push_back(*p); }
    }
    return true;
  }

  // Two clusters that touch along several separate stretches enclose a
  // cycle that the simple graph G would lose (one edge for both contacts).
  // The larger of the two is split, one piece per stretch (each piece grows
  // from its stretch, breadth-first inside the cluster), so that the cycle
  // runs through three or more clusters. Surface clustering can create such
  // pairs; contraction never does (it is undone). Done only when an
  // iteration could not contract anything: such a pair then blocks the
  // triangles around it.
  std::size_t split_multiple_contacts()
  {
    std::size_t k = clustering_.number_of_clusters();
    const Region_topology topo = region_topology(surface_, clustering_.labels(), k);
    if(topo.multi_contact.empty()) return 0;
    // Components with borders are left alone: their contacts may run from
    // border to border.
    std::vector<char> closed(k, 1);
    for(Index v = 0; v < surface_.number_of_vertices(); ++v)
      if(!topo_.is_closed(topo_.component[v])) closed[clustering_.label(v)] = 0;
    std::vector<Index> label = clustering_.labels();
    std::vector<char> split(k, 0);
    std::vector<std::vector<std::vector<Index> > > sources(topo.multi_contact.size());
    std::vector<char> first_side(topo.multi_contact.size(), 0);
    for(std::size_t p = 0; p < topo.multi_contact.size(); ++p)
    {
      const Index a = topo.multi_contact[p][0], b = topo.multi_contact[p][1];
      first_side[p] = clustering_.size(a) >= clustering_.size(b);
    }
    for(const auto& e : topo.stretch_edges)
    {
      auto& src = sources[e[0]];
      if(src.size() <= e[1]) src.resize(e[1] + 1);
      src[e[1]].push_back(first_side[e[0]] ? e[2] : e[3]);
    }
    Index next = Index(k);
    std::size_t splits = 0;
    for(std::size_t p = 0; p < topo.multi_contact.size(); ++p)
    {
      const Index c = first_side[p] ? topo.multi_contact[p][0] : topo.multi_contact[p][1];
      if(split[c] || !closed[c]) continue;  // one split per cluster per step
      split[c] = 1;
      split_cluster(surface_, label, c, sources[p], next);
      ++splits;
    }
    if(splits > 0) clustering_.set_labels(std::move(label), next);
    return splits;
  }

  // Algorithm 1, line 7: Lloyd relaxation of the mesh vertices (Eq. 2),
  // by simple moves only, so no cluster changes its topology; in the first
  // attempt on closed genus-0 inputs, only by moves that lengthen the
  // boundaries by one edge at most, so that clusters stay compact
  // (Moves::compact in Lloyd_clustering.h, compact_first()).
  void cluster_surface()
  {
    wait_for_depth();
    double clustering_time = 0, depth_time = 0;
    {
      Scoped_stopwatch watch(clustering_time);
      Eccentric_acvd_energy energy(depth(), normal_, settings_.eccentricity_weight, 0.1,
                                   mean_weight_ * mean_edge_ * mean_edge_, settings_.parallel, &depth_time);
      clustering_.relax(energy, nullptr, compact_ ? Moves::compact : Moves::simple, surface_clustering_sweeps());
    }
    time_.eccentricity += depth_time;
    time_.surface_clustering += clustering_time - depth_time;
  }

  double vertices_per_cluster() const
  {
    return double(surface_.number_of_vertices()) / double(std::max<std::size_t>(1, clustering_.number_of_clusters()));
  }

  // A sweep moves a cluster boundary by one vertex at most, so clusters of
  // s vertices, about sqrt(s) across, need a few times sqrt(s) sweeps to
  // settle. They need not settle at every iteration: the next contraction
  // regroups them, and the last iterations, with few large clusters, run
  // the same number again. 2 sqrt(s) sweeps, at least 4 and at most 8; a
  // careful attempt always allows 8. Measured on the quality benchmark, a cap of 8
  // instead of 30 changed no refined skeleton, certified one more closed
  // shape (CGAL's femur), and took a fifth off the time, a quarter on
  // armadillo subdivided three times; 6 lost two certificates, and 30 on
  // careful attempts lost femur's again (doc/quality_history.md).
  int surface_clustering_sweeps() const
  {
    const double most = 8;
    if(careful_) return int(most);
    return int(std::min(most, std::max(4., std::ceil(2 * std::sqrt(vertices_per_cluster())))));
  }

  void rebuild_graph()
  {
    Scoped_stopwatch watch(time_.graph_rebuild);
    G_.build(surface_, clustering_, settings_.parallel);
  }

  void compute_vertex_normals()
  {
    normal_.assign(3 * surface_.number_of_vertices(), 0.);
    for(std::size_t t = 0; t < surface_.triangles.size(); ++t)
    {
      const auto& f = surface_.triangles[t];
      const double *p = surface_.point(f[0]), *q = surface_.point(f[1]), *r = surface_.point(f[2]);
      double u[3], w[3];
      for(int m = 0; m < 3; ++m) { u[m] = q[m] - p[m]; w[m] = r[m] - p[m]; }
      const double sgn = topo_.triangle_flipped[t] ? -1. : 1.;
      const double n[3] = {sgn * (u[1] * w[2] - u[2] * w[1]), sgn * (u[2] * w[0] - u[0] * w[2]),
                           sgn * (u[0] * w[1] - u[1] * w[0])};
      for(Index v : f) for(int m = 0; m < 3; ++m) normal_[3 * v + m] += n[m];
    }
    for(std::size_t v = 0; v < surface_.number_of_vertices(); ++v)
    {
      double* n = &normal_[3 * v];
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if(len > 0) for(int m = 0; m < 3; ++m) n[m] /= len;
    }
  }

  // The outer iterations to convergence, the certificate and its repairs,
  // with restarts from other seeds while a closed component fails it.
  //
  // On closed surfaces of genus 0 the first attempt keeps the clusters
  // compact (compact_first()); where it stalls or fails the certificate,
  // the attempts after it are those of any simple move, the same seed
  // first, then the ladder of restart(). Elsewhere only the latter run.
  void iterate_and_certify(Skeletonization_report& report)
  {
    const unsigned first = compact_first() ? 0 : 1, last = 7;
    for(unsigned attempt = first;; ++attempt)
    {
      report = Skeletonization_report();
      report.retries = attempt - first;
      const unsigned rung = attempt == 0 ? 0 : attempt - 1;  // of the ladder of simple moves
      if(attempt > first) restart(settings_.random_seed + 7919u * rung, rung, false);
      if(!iterate(report)) break;              // stopped by the callback
      if(!G_.converged() && !stalled() && rung == 0) break;  // the caller's iteration limit
      certify_and_repair(report);
      {
        Scoped_stopwatch watch(time_.topology_certificate);
        evaluate(report);
      }
      bool failure = compact_ && !G_.converged();
      for(const auto& c : report.components) failure = failure || (c.closed && !c.verified);
      if(!failure || attempt == last) break;
    }
  }

  // Whether the first attempt keeps the clusters compact (Moves::compact):
  // when every component is closed and of genus 0. Compact clusters make
  // every sweep and topology test cheaper, but they cannot always reshape
  // enough for the contraction to finish around a handle or a border: made
  // on every input, that attempt stalled or failed the certificate on 9 of
  // CGAL's sample meshes (femur, joint, anchor_dense, boeing, ...), on the
  // kittens and the aeroplane with open windows of ../shared and on elephant
  // subdivided three times, all with handles or borders, on none of genus
  // 0; and the failed attempt doubled the time.
  bool compact_first() const
  {
    for(Index c = 0; c < topo_.number_of_components; ++c)
      if(topo_.component_vertices[c] > 1 && (!topo_.is_closed(c) || topo_.genus(c) != 0)) return false;
    return true;
  }

  // Returns false when the callback asked to stop.
  bool iterate(Skeletonization_report& report)
  {
    while(!G_.converged() && iterations_ < iteration_cap_ && !stalled())
    {
      step();
      if(G_.number_of_nodes() < fewest_nodes_) { fewest_nodes_ = G_.number_of_nodes(); stalled_steps_ = 0; }
      else ++stalled_steps_;
      if(callback_)
      {
        Progress p;
        p.iteration = iterations_;
        p.nodes = G_.number_of_nodes();
        p.edges = G_.number_of_edges();
        p.inessential_triangles = G_.inessential.size();
        p.essential_triangles = G_.essential.size();
        if(!callback_(p)) { report.stopped_by_callback = true; return false; }
      }
    }
    return true;
  }

  // Six iterations without a new smallest graph: the heuristic is stuck.
  bool stalled() const { return stalled_steps_ >= 6; }

  // The certificate (Topology_certificate.h): once no face has three
  // clusters, the skeleton of a closed component of genus g has g cycles
  // iff every cluster has genus 0 and every adjacent pair shares one circle.
  // A violation is repaired by splitting the cluster it names, and the
  // iterations go on from there.
  void certify_and_repair(Skeletonization_report& report)
  {
    for(int round = 0; round < 8 && G_.converged(); ++round)
    {
      std::size_t splits = 0;
      {
        Scoped_stopwatch watch(time_.topology_certificate);
        splits = split_multiple_contacts() + split_positive_genus();
      }
      if(splits == 0) return;
      report.repairs += unsigned(splits);
      cluster_surface();
      rebuild_graph();
      if(!iterate(report)) return;
    }
  }

  // Splits every cluster of a closed component whose region has positive
  // genus in two (two far-apart vertices grow the halves). Returns the
  // number of clusters split.
  std::size_t split_positive_genus()
  {
    const std::size_t k = clustering_.number_of_clusters();
    const Region_topology topo = region_topology(surface_, clustering_.labels(), k);
    std::vector<Index> label = clustering_.labels();
    Index next = Index(k);
    std::size_t splits = 0;
    for(Index c = 0; c < k; ++c)
      if(topo.genus[c] > 0)
      {
        split_cluster(surface_, label, c, far_pair(surface_, label, c), next);
        ++splits;
      }
    if(splits > 0) clustering_.set_labels(std::move(label), next);
    return splits;
  }

  void compose_message(Skeletonization_report& report) const
  {
    std::ostringstream s;
    if(report.stopped_by_callback) s << "stopped by the callback after " << report.iterations << " iterations; ";
    else if(!report.converged && stalled() && has_refined_)
      s << "the iterations stalled after " << report.retries + 1 << " attempts (" << G_.inessential.size()
        << " inessential triangles could not be contracted without changing the topology): the skeleton is the "
           "level-set slicing, whose topology matches the input's; ";
    else if(!report.converged && stalled())
      s << "stalled after " << report.retries + 1 << " attempts: " << G_.inessential.size()
        << " inessential triangles could not be contracted without changing the topology; ";
    else if(!report.converged)
      s << "did not converge within " << iteration_cap_
        << " iterations (" << G_.inessential.size() << " inessential triangles left); ";
    for(std::size_t c = 0; c < report.components.size(); ++c)
    {
      const auto& t = report.components[c];
      if(t.closed && !t.verified)
        s << "component " << c << ": skeleton cycle rank " << t.cycle_rank << " but genus " << t.genus << "; ";
    }
    if(!report.nodes_inside && topo_.all_closed())
      s << "some nodes could not be placed strictly inside the shape (the mesh may be too coarse or too thin); ";
    for(Index c = 0; c < topo_.number_of_components; ++c)
      if(!topo_.is_closed(c) && topo_.component_vertices[c] > 1)
      {
        s << "the input has borders: their components' topology and insideness are not certified; ";
        break;
      }
    report.message = s.str();
    if(report.message.size() >= 2) report.message.resize(report.message.size() - 2);
  }

  using Clock = std::chrono::steady_clock;

  // The depth structure (AABB tree, pseudo-normals), built once, by the
  // first to ask: in parallel, a task started by the constructor builds it
  // beside the first iterations, which only contract the graph; a caller
  // that needs it earlier waits for that task, or builds it itself if the
  // task has not started.
  const Interior_depth& depth() const
  {
    std::call_once(depth_built_, [this]() { depth_.reset(new Interior_depth(surface_, topo_.triangle_flipped)); });
    return *depth_;
  }

  // Waits for depth() where the iterations first need it, counted as
  // initialisation.
  void wait_for_depth()
  {
    Scoped_stopwatch watch(time_.initialisation);
    depth();
  }

  const Surface_graph& surface_;
  const Input_topology& topo_;
  Settings settings_;
  Clock::time_point construction_;
  Time_breakdown time_;
  mutable std::once_flag depth_built_;
  mutable std::unique_ptr<Interior_depth> depth_;  // see depth()
  Lloyd_clustering clustering_;
  Skeleton_graph G_;
  CGAL::Random rng_;
  double ratio_ = 0.7, seed_cap_ = 200;  // of the current attempt
  unsigned iteration_cap_ = 100;          // of the current attempt
  bool careful_ = false;                  // of the current attempt: a retry clusters at every iteration
  bool compact_ = false;                  // of the current attempt: see restart()
  static constexpr double min_vertices_per_cluster_for_clustering = 30;
  unsigned iterations_ = 0;
  unsigned stalled_steps_ = 0;
  static constexpr std::size_t max_blocked_merges = 4;
  // A slicing with an edge whose part outside the shape exceeds this
  // fraction of its diameter (longest_part_outside()) is kept only if no
  // other attempt has the input's topology without one: its pieces went
  // wrong, one of them spanning a side of a handle's hole with its node at
  // the far corner and its edge across the hole (loops_1 remeshed at half
  // its edge length: 0.45, recall 0.68; the slicing from the extreme vertex
  // has none, recall 1). An edge that cuts a corner or a bend leaves the
  // shape by less: on the closed meshes of CGAL's data and of ../shared at
  // most 0.18 (elk), on the generated shapes and their noisy and remeshed
  // copies at most 0.034, and 0.20 and 0.27 on two of them remeshed at four
  // times their edge length.
  static constexpr double far_outside = 0.25;
  // Meshes of fewer vertices are sliced on their midpoint subdivision
  // (slice_surface()). On the generated shapes' copies remeshed at three
  // and four times their edge length: 24 targets gained on 11 copies, 5 lost
  // on 3 (385 -> 404 of 476); on the 168 clean, noisy and remeshed ones,
  // two copies under this size change and keep every target. Larger meshes
  // gain less and lose more: on the 72 under 2500 vertices, the subdivided
  // slicing lost targets on loops_1 remeshed at twice its edge length and
  // genus5's copy too (doc/quality_history.md).
  static constexpr std::size_t subdivide_below = 1000;
  // Rounds of branches for the parts that no node sees (make_reliable()):
  // a leaf that sees a third of its patch (dino's 35 vertices: 13) leaves
  // the rest to the next round. Of CGAL's meshes and those of ../shared,
  // dino and lucy still add a branch in the third round, and a CAD part
  // (rotor_small) keeps adding two a round until the fifth; the bound
  // keeps such a case from growing a tuft of leaves.
  static constexpr int branch_rounds = 3;
  std::size_t fewest_nodes_ = 0;
  double mean_edge_ = 1, mean_weight_ = 1;
  std::vector<double> normal_;       // unit outward vertex normals
  std::vector<double> node_points_;  // set by place_nodes_inside()
  Refined_skeleton refined_;         // set by refine(): reliable_'s skeleton
  bool has_refined_ = false;
  Refined_skeleton slicing_;              // slice_surface()'s result, once sliced_
  bool sliced_ = false;
  std::atomic<bool> slicing_cancelled_{false};  // see run() and slice_surface()
  bool slicing_has_input_topology_ = false;
  Reliable_slicing reliable_;  // made reliable, if slicing_ has the input topology
  mutable std::once_flag closed_made_;
  mutable std::vector<char> closed_vertex_;  // see closed_vertices()
  std::vector<Index> converged_map_;  // set by run() when nothing is refined: the clusters, made reliable
  Callback callback_;
  Concurrent_task depth_task_;  // last: it reads the members above, and is waited for first
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
