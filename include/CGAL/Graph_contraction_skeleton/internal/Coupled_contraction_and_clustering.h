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
#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Skeleton_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/Topology_certificate.h>
#include <CGAL/Graph_contraction_skeleton/internal/seed_selection.h>
#include <CGAL/Graph_contraction_skeleton/internal/surface_graph_from_polygons.h>

#include <CGAL/Random.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {

/// \ingroup PkgGraphContractionSkeletonRef
/// The parameters of Algorithm 1, with their defaults.
struct Settings
{
  /// Initial target seed count `N_seeds` (paper: 200); multiplied by
  /// `reduction_ratio` before each iteration. Seeds forced by the rules of
  /// seed selection are kept even beyond it.
  double initial_seed_count = 200;
  /// `r` of Algorithm 1 (paper: 0.7), in (0, 1].
  double reduction_ratio = 0.7;
  /// Weight `lambda` of the eccentricity term of Eq. 2 (0 disables it).
  double eccentricity_weight = 1.0;
  /// Outer iterations at most, including those spent after repairs.
  unsigned maximum_number_of_iterations = 100;
  /// Seed of the random choices (ties in greedy seed selection, random fill).
  unsigned random_seed = 0;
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
/// The outcome of a skeletonization, returned by
/// `extract_graph_contraction_skeleton()`.
struct Skeletonization_report
{
  bool converged = false;            ///< no inessential triangle is left
  bool topology_verified = false;    ///< every closed component has cycle rank = genus
  bool nodes_inside = false;         ///< every node is strictly inside (closed input)
  bool stopped_by_callback = false;
  unsigned iterations = 0;
  unsigned repairs = 0;              ///< clusters split by the topology certificate
  unsigned retries = 0;              ///< full restarts with another random seed
  std::size_t nodes_relocated = 0;   ///< centroids outside the shape moved inside
  std::vector<Component_topology> components;
  std::string message;               ///< empty, or what went wrong and why
};

namespace internal {

class Coupled_contraction_and_clustering
{
public:
  using Callback = std::function<bool(const Progress&)>;

  /// `surface` and `topology` come from surface_graph_from_polygons().
  Coupled_contraction_and_clustering(const Surface_graph& surface, const Input_topology& topology,
                                     const Settings& settings)
    : surface_(surface), topo_(topology), settings_(settings), depth_(surface_, topology.triangle_flipped),
      clustering_(surface_)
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
    restart(settings_.random_seed);
  }

  void set_callback(Callback cb) { callback_ = std::move(cb); }

  /// Back to Algorithm 1, lines 1-3: one cluster per vertex.
  void restart(unsigned seed)
  {
    rng_ = CGAL::Random(seed);
    const std::size_t n = surface_.number_of_vertices();
    std::vector<Index> id(n);
    for(Index v = 0; v < n; ++v) id[v] = v;
    clustering_.set_labels(std::move(id), n);
    G_.build(surface_, clustering_);
    target_ = settings_.initial_seed_count;
    iterations_ = 0;
    node_points_.clear();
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
    target_ = std::max(1., target_ * settings_.reduction_ratio);
    const Seed_selection seeds = select_seeds(G_, std::size_t(std::lround(target_)), rng_);
    contract_graph(seeds);
    cluster_surface();
    G_.build(surface_, clustering_);
    node_points_.clear();
    ++iterations_;
    return true;
  }

  /// Steps until convergence, then certifies the topology and repairs or
  /// restarts as needed. Fills `report`.
  void run(Skeletonization_report& report)
  {
    const unsigned max_retries = 2;
    for(unsigned attempt = 0;; ++attempt)
    {
      report = Skeletonization_report();
      report.retries = attempt;
      if(attempt > 0) restart(settings_.random_seed + 7919u * attempt);
      if(!iterate(report)) break;  // stopped by the callback
      certify_and_repair(report);
      evaluate(report);
      if(report.topology_verified || attempt == max_retries || !report.converged) break;
    }
    report.nodes_relocated = place_nodes_inside();
    evaluate(report);
    compose_message(report);
  }

  /// Node positions: the cluster centroids, except where run() moved one
  /// that was outside the shape.
  const double* node_point(Index a) const
  {
    return node_points_.size() == 3 * G_.number_of_nodes() ? &node_points_[3 * std::size_t(a)] : G_.graph.point(a);
  }

  /// On closed components, a node whose centroid is not strictly inside is
  /// moved to the inside point nearest to it among the midpoints of inward
  /// chords from its cluster's vertices (along the inward vertex normal to
  /// the first surface hit). Returns the number of nodes moved.
  std::size_t place_nodes_inside()
  {
    const std::size_t k = G_.number_of_nodes();
    node_points_.assign(G_.graph.xyz.begin(), G_.graph.xyz.end());
    if(depth_.empty()) return 0;
    const std::vector<Index>& label = clustering_.labels();
    std::vector<std::vector<Index> > members(k);
    for(Index v = 0; v < surface_.number_of_vertices(); ++v) members[label[v]].push_back(v);
    std::size_t moved = 0;
    for(Index a = 0; a < k; ++a)
    {
      if(members[a].empty() || !topo_.is_closed(topo_.component[members[a][0]])) continue;
      double* c = &node_points_[3 * std::size_t(a)];
      if(depth_.is_strictly_inside(c)) continue;
      const std::size_t stride = std::max<std::size_t>(1, members[a].size() / 64);
      double best[3], best_d2 = std::numeric_limits<double>::infinity();
      for(std::size_t i = 0; i < members[a].size(); i += stride)
      {
        const Index v = members[a][i];
        const double* x = surface_.point(v);
        const double dir[3] = {-normal_[3 * v], -normal_[3 * v + 1], -normal_[3 * v + 2]};
        double y[3];
        if(!depth_.first_hit(x, dir, 1e-9 * mean_edge_, y)) continue;
        const double m[3] = {0.5 * (x[0] + y[0]), 0.5 * (x[1] + y[1]), 0.5 * (x[2] + y[2])};
        const double d2 = (m[0] - c[0]) * (m[0] - c[0]) + (m[1] - c[1]) * (m[1] - c[1]) + (m[2] - c[2]) * (m[2] - c[2]);
        if(d2 < best_d2 && depth_.is_strictly_inside(m)) { best_d2 = d2; for(int j = 0; j < 3; ++j) best[j] = m[j]; }
      }
      if(best_d2 < std::numeric_limits<double>::infinity())
      {
        for(int j = 0; j < 3; ++j) c[j] = best[j];
        ++moved;
      }
    }
    return moved;
  }

  /// Topology, insideness and convergence of the current state.
  void evaluate(Skeletonization_report& report) const
  {
    report.converged = G_.converged();
    report.iterations = iterations_;
    const std::size_t nc = topo_.number_of_components;
    report.components.assign(nc, Component_topology());
    const std::vector<Index>& label = clustering_.labels();
    std::vector<Index> node_component(G_.number_of_nodes(), 0);
    for(Index v = 0; v < surface_.number_of_vertices(); ++v) node_component[label[v]] = topo_.component[v];
    for(Index c = 0; c < nc; ++c)
    {
      Component_topology& t = report.components[c];
      t.vertices = topo_.component_vertices[c];
      t.closed = topo_.is_closed(c);
      t.genus = topo_.genus(c);
    }
    for(Index a = 0; a < G_.number_of_nodes(); ++a)
    {
      Component_topology& t = report.components[node_component[a]];
      ++t.nodes;
      for(const Index* b = G_.graph.neighbours_begin(a); b != G_.graph.neighbours_end(a); ++b)
        if(*b > a) ++t.cycle_rank;  // counts edges first
    }
    bool all = true;
    for(auto& t : report.components)
    {
      t.cycle_rank = t.cycle_rank - long(t.nodes) + 1;
      t.verified = t.closed && report.converged && t.cycle_rank == t.genus;
      if(t.closed && !t.verified) all = false;
    }
    report.topology_verified = all && report.converged;
    report.nodes_inside = true;
    if(topo_.all_closed())
      for(Index a = 0; a < G_.number_of_nodes(); ++a)
        if(!depth_.is_strictly_inside(node_point(a))) { report.nodes_inside = false; break; }
    if(!topo_.all_closed()) report.nodes_inside = false;
  }

private:
  // Algorithm 1, line 6: Lloyd relaxation of G's nodes around the seeds
  // (Eq. 1), seeds pinned; nodes grouped together merge their clusters.
  void contract_graph(const Seed_selection& seeds)
  {
    Lloyd_clustering groups(G_.graph);
    groups.grow_from_seeds(seeds.seeds);
    std::vector<char> pinned(G_.number_of_nodes(), 0);
    for(Index s : seeds.seeds) pinned[s] = 1;
    Acvd_energy energy;
    energy.scale = mean_edge_ * mean_edge_;
    groups.relax(energy, &pinned, false, 50);

    // Group ids after merging the pairs that unblock fully seeded triangles.
    const std::size_t ng = groups.number_of_clusters();
    Union_find merged(ng);
    for(const auto& m : blocked_triangle_merges(pinned))
      merged.unite(groups.label(m[0]), groups.label(m[1]));
    std::vector<Index> compact(ng, no_index);
    Index k = 0;
    for(Index c = 0; c < ng; ++c)
    {
      const Index r = merged.find(c);
      if(compact[r] == no_index) compact[r] = k++;
      compact[c] = compact[r];
    }
    std::vector<Index> label = clustering_.labels();
    for(Index& l : label) l = compact[groups.label(l)];
    clustering_.set_labels(std::move(label), k);
  }

  // An inessential triangle whose three nodes are all seeds can never be
  // contracted by Lloyd moves (seeds do not move). Such a triangle is undone
  // by merging two of its nodes that share no essential triangle, so that
  // every essential triangle survives (as a triangle on the merged node).
  // Each node takes part in one merge per iteration at most.
  std::vector<std::array<Index, 2> > blocked_triangle_merges(const std::vector<char>& seed) const
  {
    std::vector<std::array<Index, 2> > merges;
    std::vector<char> used(G_.number_of_nodes(), 0);
    auto share_essential = [&](Index x, Index y) {
      for(const auto& t : G_.essential)
        if((t[0] == x || t[1] == x || t[2] == x) && (t[0] == y || t[1] == y || t[2] == y)) return true;
      return false;
    };
    for(const auto& t : G_.inessential)
    {
      if(!seed[t[0]] || !seed[t[1]] || !seed[t[2]]) continue;
      if(used[t[0]] || used[t[1]] || used[t[2]]) continue;
      std::array<Index, 2> best = {no_index, no_index};
      double best_area = 0;
      for(int i = 0; i < 3; ++i)
      {
        const Index x = t[i], y = t[(i + 1) % 3];
        if(share_essential(x, y)) continue;
        const double area = G_.cluster_area[x] + G_.cluster_area[y];
        if(best[0] == no_index || area < best_area) { best = {x, y}; best_area = area; }
      }
      if(best[0] == no_index) continue;
      used[best[0]] = used[best[1]] = 1;
      merges.push_back(best);
    }
    return merges;
  }

  // Algorithm 1, line 7: Lloyd relaxation of the mesh vertices (Eq. 2),
  // by simple moves only, so no cluster changes its topology.
  void cluster_surface()
  {
    Eccentric_acvd_energy energy(depth_, settings_.eccentricity_weight, 0.1, mean_weight_ * mean_edge_ * mean_edge_);
    clustering_.relax(energy, nullptr, true, 30);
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

  // Returns false when the callback asked to stop.
  bool iterate(Skeletonization_report& report)
  {
    while(!G_.converged() && iterations_ < settings_.maximum_number_of_iterations)
    {
      step();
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

  void certify_and_repair(Skeletonization_report& report)
  {
    for(int round = 0; round < 8 && G_.converged(); ++round)
    {
      std::size_t k = clustering_.number_of_clusters();
      Topology_certificate cert = certify(surface_, clustering_.labels(), k);
      restrict_to_closed_components(cert);
      if(cert.holds() || !cert.applicable) return;
      std::vector<Index> label = clustering_.labels();
      const std::size_t splits = repair(surface_, label, k, cert);
      if(splits == 0) return;
      report.repairs += unsigned(splits);
      clustering_.set_labels(std::move(label), k);
      cluster_surface();
      G_.build(surface_, clustering_);
      if(!iterate(report)) return;
    }
  }

  // The certificate speaks of closed surfaces; clusters of components with
  // borders are left out of it.
  void restrict_to_closed_components(Topology_certificate& cert) const
  {
    if(!cert.applicable || topo_.all_closed()) return;
    const std::vector<Index>& label = clustering_.labels();
    std::vector<char> open(clustering_.number_of_clusters(), 0);
    for(Index v = 0; v < surface_.number_of_vertices(); ++v)
      if(!topo_.is_closed(topo_.component[v])) open[label[v]] = 1;
    for(Index c = 0; c < open.size(); ++c) if(open[c]) cert.cluster_genus[c] = 0;
    for(auto& p : cert.pairs) if(open[p[0]]) p[2] = 1;
    cert.multi_circle_vertices.erase(
      std::remove_if(cert.multi_circle_vertices.begin(), cert.multi_circle_vertices.end(),
                     [&](const std::array<Index, 3>& m) { return open[cert.pairs[m[0]][0]] != 0; }),
      cert.multi_circle_vertices.end());
  }

  void compose_message(Skeletonization_report& report) const
  {
    std::ostringstream s;
    if(report.stopped_by_callback) s << "stopped by the callback after " << report.iterations << " iterations; ";
    else if(!report.converged)
      s << "did not converge within " << settings_.maximum_number_of_iterations
        << " iterations (" << G_.inessential.size() << " inessential triangles left); ";
    for(std::size_t c = 0; c < report.components.size(); ++c)
    {
      const auto& t = report.components[c];
      if(t.closed && !t.verified)
        s << "component " << c << ": skeleton cycle rank " << t.cycle_rank << " but genus " << t.genus << "; ";
    }
    if(!topo_.all_closed()) s << "the input has borders or isolated vertices: topology is not certified there; ";
    report.message = s.str();
    if(report.message.size() >= 2) report.message.resize(report.message.size() - 2);
  }

  const Surface_graph& surface_;
  const Input_topology& topo_;
  Settings settings_;
  Interior_depth depth_;
  Lloyd_clustering clustering_;
  Skeleton_graph G_;
  CGAL::Random rng_;
  double target_ = 200;
  unsigned iterations_ = 0;
  double mean_edge_ = 1, mean_weight_ = 1;
  std::vector<double> normal_;       // unit outward vertex normals
  std::vector<double> node_points_;  // set by place_nodes_inside()
  Callback callback_;
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
