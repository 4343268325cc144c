// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Algorithm 1, line 7, refinement by rings grown from a ring of the shape.
// The paper grows new ring clusters one vertex ring at a time from cluster
// boundaries; the converged clusters' boundaries, though, are wherever the
// Lloyd moves left them (long oblique curves, strips along a tube), and
// rings grown from them inherit that. So the rings are grown from a ring of
// the shape itself, and measured in local radii:
//
//  1. per component, the root is the vertex farthest (on the surface) from
//     an arbitrary one: the end of a longest part (prepare());
//  2. a first distance from the root, cut into thin bands (two edges wide,
//     wider on a fine mesh whose relief tangles them), gives rings and the
//     local radius of every vertex: its ring's RMS radius, at most twice the
//     depth of the ring's centre, carried along tubes into their caps (and
//     on a junction with an end, at most the vertex's inscribed ball where
//     that is under half of it: a short arm's base);
//  3. a second distance, from the middle ring of the longest chain of rings
//     (or from the root: slice(..., from_tip)), with edges weighted by one
//     over the local radius and smoothed, is cut into bands `spacing` wide
//     and at least `edges_per_band` edges wide; every connected piece of a
//     band is a node (a ring, a cap or a junction); pieces meeting at a
//     point are joined; a short arm's tip inside its junction's band (or
//     just above it, in a sliver piece) becomes a piece of its own with its
//     cap;
//  4. bumps, ends shorter than a cap, patches whose base runs along the
//     surface, and tongues where two fronts met join their neighbour; an
//     end on a junction stays when its tip sticks out of the junction's
//     ball by its own radius (a short arm; the radius at least that of the
//     largest ball touching its tip), and so does an end of a band or more
//     next to the ring that holds the source; a ring next to a junction whose
//     node lies near the surface (a band across the junction's ball beyond
//     a thin arm's base) joins the junction, and so do two junctions whose
//     nodes share one ball, of which one lies near the surface, or of which
//     one has an edge leaving the shape that the other sees inside; a
//     junction holding a whole tube between two others (a ladder's rung)
//     splits in two;
//  5. a ring's node is the centroid of the plane section orthogonal to the
//     local axis; an end's node the centroid of the level curve a quarter
//     circle (pi/2 local radii) below its tip, a round cap's centre (a
//     short arm's end, or a tube's end next to a ring: the centre of its
//     cap's inscribed ball; an end holding the source whose node lies near
//     the surface: the medial point above its centroid); a
//     junction's node climbs the distance to the surface to the deepest
//     point it reaches, or, if some of its edges leave the shape from there,
//     moves where it sees all its neighbours; an end on a junction that
//     sticks out of it by less than its radius (the outside of a bend) then
//     joins the junction; a junction whose node stopped on one arm's axis
//     moves to where its arms' axes meet, and the rings within its ball onto
//     the segments from there along the arms; the band round a thin tube's
//     base on a thick body moves to where the tube's axis meets the body's;
//     then an edge that passes close to the surface (it cuts the inside of
//     a corner) gets a node where the climb from its shallowest point ends,
//     with a cluster of its own, and so does an edge beside the axis, where
//     that climb ends away from it, and an edge that leaves the shape, the
//     climb starting just inside the surface below it
//     (medial_edge_subdivision.h); last, a bend's node moves to where its
//     arms' fitted lines cross, and a junction's, where all its arms have
//     long lines, to the point nearest them (corner_nodes.h).
//
// The pieces are a clustering of the surface like the converged one; the
// caller checks the result (per component, cycle rank = genus) and tries
// other sources and band widths, or falls back on the converged graph.
//
// This file holds steps 1 to 4, the ends' nodes of step 5 and the order of
// it all (slice()). Beside it: Band_pieces.h (the pieces and which touch),
// Shape_probe.h (inside, depth, sight and the climb to the medial axis),
// End_protrusion.h (how far an end sticks out of its junction, the centre
// of its cap) and Slice_nodes.h (step 5 for rings and junctions).

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_LEVEL_SET_SLICING_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_LEVEL_SET_SLICING_H

#include <CGAL/Graph_contraction_skeleton/internal/Band_pieces.h>
#include <CGAL/Graph_contraction_skeleton/internal/End_protrusion.h>
#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Refined_skeleton.h>
#include <CGAL/Graph_contraction_skeleton/internal/Shape_probe.h>
#include <CGAL/Graph_contraction_skeleton/internal/Slice_nodes.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/corner_nodes.h>
#include <CGAL/Graph_contraction_skeleton/internal/medial_edge_subdivision.h>
#include <CGAL/Graph_contraction_skeleton/internal/parallel_for.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>
#include <CGAL/Graph_contraction_skeleton/internal/shrinking_ball.h>
#include <CGAL/Graph_contraction_skeleton/internal/surface_graph_from_polygons.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

class Level_set_slicing
{
public:
  /// `inside`, `closest`, `crosses` and `sees`: the shape, as Shape_probe
  /// takes it; `cancelled()`, asked between steps: whether to give up
  /// (slice() then returns an empty skeleton). With `parallel`, the sections
  /// of the tubes' nodes (Slice_nodes::centre_on_cross_sections()) and the
  /// visibility tests of step 5's last part (split_edges_off_the_medial_axis())
  /// are measured on several threads, so `crosses` and `sees` must allow
  /// concurrent calls; the result is the same either way.
  Level_set_slicing(const Surface_graph& g, const Input_topology& topo,
                    const std::function<bool(const double*)>& inside,
                    const std::function<void(const double*, double*, Index&)>& closest,
                    const std::function<bool(const double*, const double*)>& crosses,
                    const std::function<bool(const double*, Index, double)>& sees,
                    const std::function<bool()>& cancelled = std::function<bool()>(), bool parallel = false)
    : g_(g), topo_(topo), probe_(inside, closest, crosses, sees), cancelled_(cancelled), parallel_(parallel),
      mean_edge_(mean_edge_length(g)), pieces_(g), nodes_(g, pieces_, probe_, mean_edge_, parallel)
  {
    // The distances' edge lengths, once (per neighbour, as g_.neighbours).
    edge_length_.resize(g_.neighbours.size());
    for(Index v = 0; v < g_.number_of_vertices(); ++v)
      for(Index i = g_.neighbour_begin[v]; i < g_.neighbour_begin[v + 1]; ++i)
        edge_length_[i] = length(v, g_.neighbours[i]);
  }


  /// Steps 1 and 2: the roots and the local radius (once).
  void prepare()
  {
    const std::size_t n = g_.number_of_vertices();
    find_roots();
    if(cancelled()) return;
    std::vector<double> d(n);
    dijkstra(std::vector<double>(), d);
    // Two edges wide, on a fine mesh, the thin bands resolve the surface's
    // relief (a scan's bumps, a shell's plates) rather than its parts: they
    // tangle into many small pieces with three or more neighbours, whose
    // number collapses when the width doubles (armadillo subdivided three
    // times: 603, then 26; subdivided once: 71, then 14). Where the bands
    // follow the parts it barely changes (their junctions). So the width
    // doubles while that number falls by more than half, and while it stays
    // under a quarter of the median radius: wider, the bands would measure
    // the thin parts' radii too large (a coarse mesh keeps two edges).
    double thin = 2 * mean_edge_, made = thin;  // made: the width of the current pieces
    std::size_t junctions = thin_bands(d, thin);
    const double typical = median_radius(rms_radius());
    for(int doubling = 0; doubling < 4 && junctions > 0 && 2 * thin <= 0.25 * typical; ++doubling)
    {
      const std::size_t wider = thin_bands(d, made = 2 * thin);
      if(2 * wider >= junctions) break;
      thin *= 2;
      junctions = wider;
    }
    if(made != thin) thin_bands(d, thin);
    const std::vector<double> piece_radius = thickness(rms_radius(), thin);
    ring_radius_.resize(n);
    local_edge_.resize(n);
    for(Index v = 0; v < n; ++v)
    {
      ring_radius_[v] = piece_radius[pieces_.label(v)];
      double edge = 0;
      std::size_t count = 0;
      for(Index i = g_.neighbour_begin[v]; i < g_.neighbour_begin[v + 1]; ++i) { edge += edge_length_[i]; ++count; }
      local_edge_[v] = count ? edge / double(count) : mean_edge_;
    }
    narrow_arm_bases(piece_radius);
    point_roots_ = roots_;
    choose_source_rings();
    ring_roots_ = roots_;
  }

  /// Steps 3 to 5 with bands `spacing` local radii wide, and at least
  /// `edges_per_band` edges wide: narrower, a band's vertices fall apart
  /// into scattered pieces (a ring of pieces around a tube, a spurious
  /// cycle), so on a coarse part of the mesh the spacing grows.
  /// `from_tip`: from the extreme vertices instead of the source rings (a
  /// second try where the rings fail).
  Refined_skeleton slice(double spacing, double edges_per_band, bool from_tip = false)
  {
    if(ring_roots_.empty()) prepare();
    if(cancelled()) return Refined_skeleton();
    roots_ = from_tip ? point_roots_ : ring_roots_;
    spacing_ = spacing;
    const std::size_t n = g_.number_of_vertices();
    radius_.resize(n);
    for(Index v = 0; v < n; ++v) radius_[v] = std::max(ring_radius_[v], edges_per_band * local_edge_[v] / spacing_);
    dijkstra(radius_, value_);
    if(cancelled()) return Refined_skeleton();
    smooth(value_, 4);
    std::vector<long> band(n);
    for(Index v = 0; v < n; ++v) band[v] = long(std::floor(value_[v] / spacing_));
    pieces_.cut(band);
    pieces_.join_at_saddles();
    split_tips();
    for(int round = 0; round < 64 && !cancelled() && prune_short_ends(); ++round) {}
    if(cancelled()) return Refined_skeleton();
    Refined_skeleton out = skeleton();
    // An end whose level curve's centre lies near the surface is a tongue
    // where two fronts met (on a loop), not the centre of a cap; so is an
    // end within a local radius of its neighbour's node. Both join the
    // neighbour.
    for(int round = 0; round < 8 && merge_shallow_ends(out); ++round) out = skeleton();
    if(cancelled()) return Refined_skeleton();
    // The nodes of the pieces as they are: the ends of short arms at their
    // caps' centres, tubes' nodes on their cross-sections.
    auto place_nodes = [this](Refined_skeleton& o) {
      place_arm_ends(o);
      nodes_.centre_on_cross_sections(o, mean_radius(), 2);
    };
    place_nodes(out);
    for(int round = 0; round < 4 && merge_shallow_rings_into_junctions(out); ++round)
    {
      out = skeleton();
      place_nodes(out);
    }
    for(int round = 0;; ++round)
    {
      for(Index c = 0; c < pieces_.size(); ++c)
        if(pieces_.degree(c) >= 3) climb_to_medial_point(c, out);
      if(round == 4 || !merge_nested_junctions(out)) break;
      out = skeleton();
      place_nodes(out);
    }
    // A half can still bridge (a piece holding a rung and a stretch of
    // rail on each side): a few rounds.
    for(int round = 0; round < 3 && split_bridging_junctions(out); ++round)
    {
      out = skeleton();
      place_nodes(out);
      for(Index c = 0; c < pieces_.size(); ++c)
        if(pieces_.degree(c) >= 3) climb_to_medial_point(c, out);
    }
    nodes_.place_junctions_in_sight(out);
    nodes_.centre_on_cross_sections(out, mean_radius(), 1, true);
    for(int round = 0; round < 4 && join_bend_ends(out); ++round) {}
    nodes_.place_junctions_where_arms_meet(out);
    nodes_.place_tube_bases_on_bodies(out, mean_radius());
    split_edges_off_the_medial_axis(
      g_, out, [this](const double* p) { return probe_.inside(p); },
      [this](const double* p) { return probe_.depth(p); },
      [this](const double* p, double* q) { probe_.closest(p, q); },
      [this](double* x) { return probe_.climb_to_medial_point(x); },
      [this](const double* a, const double* b) { return probe_.segment_inside(a, b); },
      [this](const double* x, double x_depth, Index v) { return probe_.sees_vertex(x, x_depth, v); }, parallel_);
    place_corners_where_arms_meet(
      out, [this](const double* p) { return probe_.inside(p); }, [this](const double* p) { return probe_.depth(p); },
      [this](const double* a, const double* b) { return probe_.segment_inside(a, b); });
    return out;
  }

private:
  bool cancelled() const { return cancelled_ && cancelled_(); }

  static double mean_edge_length(const Surface_graph& g)
  {
    double sum = 0;
    for(const auto& e : g.edge_ends) sum += length_between(g.point(e[0]), g.point(e[1]));
    return g.edge_ends.empty() ? 1. : sum / double(g.edge_ends.size());
  }

  /// 5. The nodes of the current pieces at their level curves' centroids,
  /// and their edges (Slice_nodes).
  Refined_skeleton skeleton() const { return nodes_.at_level_curves(value_, cap); }

  /// End_protrusion of the current pieces, with their `nodes` if at hand.
  End_protrusion protrusion(const Refined_skeleton* nodes = nullptr) const
  {
    return End_protrusion(g_, pieces_, probe_, value_, radius_, [this]() { return skeleton(); }, nodes);
  }

  double length(Index a, Index b) const
  {
    const double *p = g_.point(a), *q = g_.point(b);
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  }

  /// Cuts `d` into bands `width` wide and their pieces (with their
  /// adjacency); returns the number of pieces with three or more neighbours.
  std::size_t thin_bands(const std::vector<double>& d, double width)
  {
    std::vector<long> band(d.size());
    for(Index v = 0; v < d.size(); ++v) band[v] = long(std::floor(d[v] / width));
    pieces_.cut(band);
    std::size_t junctions = 0;
    for(Index c = 0; c < pieces_.size(); ++c) junctions += pieces_.degree(c) >= 3;
    return junctions;
  }

  /// The median over the vertices of their piece's `radius`.
  double median_radius(const std::vector<double>& radius) const
  {
    std::vector<double> r(g_.number_of_vertices());
    for(Index v = 0; v < r.size(); ++v) r[v] = radius[pieces_.label(v)];
    if(r.empty()) return 0;
    std::nth_element(r.begin(), r.begin() + std::ptrdiff_t(r.size() / 2), r.end());
    return r[r.size() / 2];
  }

  /// Distance from the roots along mesh edges, each edge's length divided by
  /// the mean of its ends' `scale` (none: plain length).
  void dijkstra(const std::vector<double>& scale, std::vector<double>& d) const
  {
    d.assign(g_.number_of_vertices(), std::numeric_limits<double>::infinity());
    for(Index r : roots_) d[r] = 0;
    shortest_distances(
      g_, roots_, d, [](Index, Index) { return true; },
      [&](Index v, Index w, std::size_t i) {
        return scale.empty() ? edge_length_[i] : 2 * edge_length_[i] / (scale[v] + scale[w]);
      },
      [](Index, Index) {});
    for(double& x : d)
      if(!std::isfinite(x)) x = 0;  // isolated vertices
  }

  /// 1. One root per component: the farthest vertex from its first vertex.
  void find_roots()
  {
    const std::size_t n = g_.number_of_vertices();
    std::vector<char> has(topo_.number_of_components, 0);
    roots_.clear();
    for(Index v = 0; v < n; ++v)
      if(!has[topo_.component[v]]) { has[topo_.component[v]] = 1; roots_.push_back(v); }
    std::vector<double> d;
    dijkstra(std::vector<double>(), d);
    std::vector<Index> far(topo_.number_of_components, no_index);
    for(Index v = 0; v < n; ++v)
    {
      Index& f = far[topo_.component[v]];
      if(f == no_index || d[v] > d[f]) f = v;
    }
    roots_.clear();
    for(Index f : far)
      if(f != no_index) roots_.push_back(f);
  }

  /// The distance is measured from a ring rather than a point: a point
  /// source makes a fake end where it sits (on a loop, which has no tip),
  /// a ring around a tube makes cross-sections on both sides. Per
  /// component, the middle ring of the longest chain of thin rings (pieces
  /// with two neighbours): far from junctions, so that the band around it
  /// is a piece of plain tube. A component without rings keeps its point.
  void choose_source_rings()
  {
    const std::size_t nc = topo_.number_of_components;
    std::vector<Index> piece_component(pieces_.size(), 0);
    for(Index v = 0; v < g_.number_of_vertices(); ++v) piece_component[pieces_.label(v)] = topo_.component[v];
    std::vector<char> seen(pieces_.size(), 0);
    std::vector<Index> best(nc, no_index);
    std::vector<std::size_t> best_length(nc, 0);
    for(Index start = 0; start < pieces_.size(); ++start)
    {
      if(seen[start] || pieces_.degree(start) != 2) continue;
      // The chain through `start`, walked both ways.
      std::vector<Index> side[2];
      seen[start] = 1;
      for(int dir = 0; dir < 2; ++dir)
      {
        Index prev = start, cur = pieces_.adj_begin(start)[dir];
        while(pieces_.degree(cur) == 2 && !seen[cur])
        {
          seen[cur] = 1;
          side[dir].push_back(cur);
          const Index next = pieces_.next_on_chain(cur, prev);
          prev = cur;
          cur = next;
        }
      }
      std::vector<Index> chain(side[1].rbegin(), side[1].rend());
      chain.push_back(start);
      chain.insert(chain.end(), side[0].begin(), side[0].end());
      const Index c = piece_component[start];
      if(chain.size() > best_length[c]) { best_length[c] = chain.size(); best[c] = chain[chain.size() / 2]; }
    }
    std::vector<Index> roots;
    std::vector<char> has_ring(nc, 0);
    for(Index v = 0; v < g_.number_of_vertices(); ++v)
      if(best[topo_.component[v]] != no_index && pieces_.label(v) == best[topo_.component[v]])
      {
        roots.push_back(v);
        has_ring[topo_.component[v]] = 1;
      }
    for(Index r : roots_)
      if(!has_ring[topo_.component[r]]) roots.push_back(r);
    roots_.swap(roots);
  }

  /// Edge-path distances are jagged (their level curves zigzag along mesh
  /// edges), which makes islands and pinches where a band boundary runs;
  /// a few rounds of averaging with the neighbours straighten them.
  void smooth(std::vector<double>& f, int rounds) const
  {
    std::vector<double> next(f.size());
    for(int r = 0; r < rounds; ++r)
    {
      for(Index v = 0; v < g_.number_of_vertices(); ++v)
      {
        double sum = 0;
        std::size_t count = 0;
        for(const Index* p = g_.neighbours_begin(v); p != g_.neighbours_end(v); ++p) { sum += f[*p]; ++count; }
        next[v] = count ? 0.5 * f[v] + 0.5 * sum / double(count) : f[v];
      }
      f.swap(next);
    }
  }

  std::vector<double> rms_radius()
  {
    const std::size_t k = pieces_.size();
    std::vector<double> s1(3 * k, 0.), s2(k, 0.), w(k, 0.), out(k, 0.);
    for(Index v = 0; v < g_.number_of_vertices(); ++v)
    {
      const double* p = g_.point(v);
      const Index c = pieces_.label(v);
      for(int j = 0; j < 3; ++j) s1[3 * c + j] += p[j];
      s2[c] += p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
      w[c] += 1;
    }
    round_.assign(pieces_.size(), 0);
    for(std::size_t c = 0; c < pieces_.size(); ++c)
    {
      double c2 = 0, centre[3];
      for(int j = 0; j < 3; ++j) { centre[j] = s1[3 * c + j] / w[c]; c2 += centre[j] * centre[j]; }
      const double rms = std::sqrt(std::max(0., s2[c] / w[c] - c2));
      // A flat or bent band is thinner than its RMS radius: the depth of
      // its centre bounds the thickness too. A round ring has both equal.
      const double deep = probe_.depth(centre);
      out[c] = std::min(rms, 2 * deep);
      round_[c] = rms < 1.5 * deep;
    }
    return out;
  }

  /// The thickness at each thin ring (the pieces of thin_bands()): the
  /// largest radius of the rings within two of their radii of it along a
  /// chain of rings, so that the small rings of a cap near its tip count
  /// with the radius of the tube they end. Only rings (pieces with two
  /// neighbours) pass radii on; a piece where the rings split or merge (a
  /// junction, whose RMS radius spans its arms) takes at most the median
  /// radius of its neighbours (the smallest made the bands at junctions so
  /// narrow that they fell apart).
  std::vector<double> thickness(const std::vector<double>& ring_radius, double thin)
  {
    std::vector<double> out(ring_radius);
    std::vector<Index> hops(pieces_.size(), no_index), frontier, next, touched;
    for(Index q = 0; q < pieces_.size(); ++q)
    {
      if(pieces_.degree(q) != 2 || !round_[q]) continue;
      const Index range = Index(std::min(1e6, std::ceil(2 * ring_radius[q] / thin)));
      frontier.assign(1, q);
      hops[q] = 0;
      touched.assign(1, q);
      for(Index h = 1; h <= range && !frontier.empty(); ++h)
      {
        next.clear();
        for(Index p : frontier)
          for(const Index* b = pieces_.adj_begin(p); b != pieces_.adj_end(p); ++b)
            if(hops[*b] == no_index && pieces_.degree(*b) <= 2)
            {
              hops[*b] = h;
              touched.push_back(*b);
              next.push_back(*b);
              out[*b] = std::max(out[*b], ring_radius[q]);
            }
        frontier.swap(next);
      }
      for(Index p : touched) hops[p] = no_index;
    }
    for(Index q = 0; q < pieces_.size(); ++q)
    {
      if(pieces_.degree(q) <= 2) continue;
      double r = std::numeric_limits<double>::infinity();
      std::vector<double> around;
      for(const Index* b = pieces_.adj_begin(q); b != pieces_.adj_end(q); ++b) around.push_back(out[*b]);
      std::nth_element(around.begin(), around.begin() + around.size() / 2, around.end());
      r = around[around.size() / 2];
      out[q] = std::min(out[q], r);
    }
    return out;
  }

  /// A short arm can end within the thin band that crosses the body it
  /// leaves (uneven_junction_3 remeshed at twice its edge length: a stub of
  /// radius 0.2 on a tube of radius 0.6): its tip is an end piece on a
  /// junction piece, and its vertices in that piece take the junction's
  /// radius, in which the second distance finds the stub a bump. So the
  /// vertices of such a junction piece that are nearer (along the surface,
  /// within the piece) to the end than to its other neighbours, the arm's
  /// base, take the radius of the largest ball inside the shape that
  /// touches them (inscribed_ball_radius()) where that is under half the
  /// piece's radius. (Every vertex of the piece, not only the base's: the
  /// stub of uneven_junction_4's coarse copy was lost instead. Under 0.7 of
  /// the radius, or always: tube_junction_4 remeshed at half its edge length
  /// went from 1.7% to 6.9% of the diagonal from its clean skeleton.)
  void narrow_arm_bases(const std::vector<double>& piece_radius)
  {
    const std::size_t n = g_.number_of_vertices();
    std::vector<char> has_end(pieces_.size(), 0);
    bool any = false;
    for(Index c = 0; c < pieces_.size(); ++c)
      if(pieces_.degree(c) == 1 && pieces_.degree(*pieces_.adj_begin(c)) >= 3)
      {
        has_end[*pieces_.adj_begin(c)] = 1;
        any = true;
      }
    if(!any) return;
    // Per vertex of such a junction, the nearest neighbouring piece along
    // the surface within the junction (the lowest where a vertex touches
    // several).
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<Index> nearest(n, no_index), sources;
    for(Index v = 0; v < n; ++v)
    {
      if(!has_end[pieces_.label(v)]) continue;
      for(const Index* p = g_.neighbours_begin(v); p != g_.neighbours_end(v); ++p)
        if(pieces_.label(*p) != pieces_.label(v)) nearest[v] = std::min(nearest[v], pieces_.label(*p));
      if(nearest[v] != no_index) { dist[v] = 0; sources.push_back(v); }
    }
    shortest_distances(
      g_, sources, dist, [&](Index v, Index w) { return pieces_.label(v) == pieces_.label(w); },
      [&](Index, Index, std::size_t i) { return edge_length_[i]; }, [&](Index v, Index w) { nearest[w] = nearest[v]; });
    for(Index v = 0; v < n; ++v)
    {
      if(nearest[v] == no_index || pieces_.degree(nearest[v]) != 1) continue;
      const double R = piece_radius[pieces_.label(v)];
      const double ball = inscribed_ball_radius(v, R);
      if(ball < 0.5 * R) ring_radius_[v] = std::min(ring_radius_[v], ball);
    }
  }

  /// The radius of the largest ball inside the shape that touches vertex v
  /// (the shrinking ball: from a ball of radius `r` tangent at v, inside,
  /// each round shrinks it to touch the surface point closest to its
  /// centre, until that point is on its boundary).
  double inscribed_ball_radius(Index v, double r) const
  {
    double n[3];
    if(!inward_normal(g_, topo_.triangle_flipped, v, n)) return r;
    return shrinking_ball(g_, v, n, r, [this](const double* c, double* q, Index& hint) { probe_.closest(c, q, hint); },
                          16);
  }

  /// The mean local radius of every piece's vertices.
  std::vector<double> mean_radius() const
  {
    std::vector<double> r(pieces_.size(), 0.), count(pieces_.size(), 0.);
    for(Index v = 0; v < g_.number_of_vertices(); ++v)
    {
      r[pieces_.label(v)] += radius_[v];
      count[pieces_.label(v)] += 1;
    }
    for(std::size_t c = 0; c < pieces_.size(); ++c) r[c] /= std::max(1., count[c]);
    return r;
  }

  /// 4. An end whose tip is less than one local radius beyond the piece it
  /// hangs from is a bump: it joins that piece.
  bool prune_short_ends()
  {
    std::vector<double> vmax(pieces_.size(), 0.), vmin(pieces_.size(), std::numeric_limits<double>::infinity());
    for(Index v = 0; v < g_.number_of_vertices(); ++v)
    {
      const Index c = pieces_.label(v);
      vmax[c] = std::max(vmax[c], value_[v]);
      vmin[c] = std::min(vmin[c], value_[v]);
    }
    // The base of every end: centroid and RMS radius of the midpoints of
    // the edges it shares with its neighbour.
    std::vector<double> s1(3 * pieces_.size(), 0.), s2(pieces_.size(), 0.), w(pieces_.size(), 0.);
    for(const auto& e : g_.edge_ends)
      for(Index c : {pieces_.label(e[0]), pieces_.label(e[1])})
      {
        if(pieces_.degree(c) != 1 || pieces_.label(e[0]) == pieces_.label(e[1])) continue;
        double mid[3];
        for(int j = 0; j < 3; ++j) mid[j] = 0.5 * (g_.point(e[0])[j] + g_.point(e[1])[j]);
        for(int j = 0; j < 3; ++j) s1[3 * c + j] += mid[j];
        s2[c] += mid[0] * mid[0] + mid[1] * mid[1] + mid[2] * mid[2];
        w[c] += 1;
      }
    const End_protrusion protruding = protrusion();
    const std::vector<char> source = holds_source();
    Union_find uf(pieces_.size());
    std::size_t merged = 0;
    for(Index c = 0; c < pieces_.size(); ++c)
    {
      if(pieces_.degree(c) != 1) continue;
      const Index b = *pieces_.adj_begin(c);
      if(pieces_.degree(b) == 1) continue;  // two pieces in all
      // The ring that holds the distance's source has values rising on both
      // of its sides: an end of a band or more beside it is an arm's end
      // measured from there, and stays. Joined to it, the piece would span
      // both sides of the source, the level a cap below its tip would be
      // met on both, and its node would lie between them (tube_junction_3
      // remeshed at three times its edge length: an arm of radius 0.5
      // ended halfway along it, recall 0.91).
      if(pieces_.degree(b) == 2 && source[b] && !source[c] && vmax[c] - vmin[c] >= spacing_) continue;
      // The tip's height above where the end starts, in local radii: on a
      // junction, less than one is a bump; on a tube, an end shorter than a
      // cap joins the previous ring, which then holds the cap's centre.
      // A patch on the flank of a tube or the outside of a corner (where
      // the distance has a local maximum but nothing sticks out) has a base
      // that runs along the surface: its centre is less than half its
      // radius deep. The base of a real end is a cross-section.
      double base[3], c2 = 0;
      for(int j = 0; j < 3; ++j) { base[j] = s1[3 * c + j] / w[c]; c2 += base[j] * base[j]; }
      const double base_radius = std::sqrt(std::max(0., s2[c] / w[c] - c2));
      const bool shallow = vmax[c] - vmin[c] < 3 && probe_.depth(base) < 0.3 * base_radius;
      // Long in local radii, an end next to a junction can still be the
      // outside of a bend, which joins it.
      bool bend = false;
      if(!shallow && vmax[c] - vmin[c] >= (pieces_.degree(b) == 2 ? cap : 1.0))
      {
        if(pieces_.degree(b) < 3) continue;
        double J[3], r_arm;
        Index tip;
        protruding.of(c, J, r_arm, tip, &bend);
        if(!bend) continue;
      }
      if(uf.find(b) != b || uf.find(c) != c) continue;  // one merge per piece and round
      // An end on a junction is an arm when its tip sticks out of the
      // junction's ball by at least its own radius, whatever the tests above
      // say: a short arm's end piece can be a thin oblique patch of its cap.
      if(!bend && sticks_out_as_an_arm(protruding, c)) continue;
      uf.unite(b, c);
      ++merged;
    }
    if(merged == 0) return false;
    pieces_.join(uf);
    return true;
  }

  /// Whether the tip of end `c` sticks out of the balls around the junction
  /// it hangs from by at least the end's radius (End_protrusion), that
  /// radius being at least that of the largest ball inside the shape that
  /// touches the tip (inscribed_ball_radius(), from twice the junction's
  /// depth). Where a thick tube's end cap sticks out past a thinner tube
  /// that leaves it sideways (an elbow of two radii), the climb to the cap's
  /// centre stops on the lip between them, and the cap looked like the end
  /// of an arm a quarter as thick.
  bool sticks_out_as_an_arm(const End_protrusion& protruding, Index c) const
  {
    double J[3], r_arm;
    Index tip;
    const double in_own_radii = protruding.of(c, J, r_arm, tip);  // negative where it does not apply
    if(!(in_own_radii >= 1.0)) return false;
    const double out = in_own_radii * r_arm;
    return !(out < inscribed_ball_radius(tip, 2 * probe_.depth(J)));
  }

  /// Grows the cap of tip `m` in piece `c` (the vertices above `floor_value`
  /// connected to it) into `queue`, marked `id` in `cap_of`; true if it stays
  /// inside `c` (and `also`, if given): no vertex above the floor outside it,
  /// and with `strict` no neighbour of the cap at all. On false the marks are
  /// undone.
  bool flood_cap(Index m, Index c, Index id, double floor_value, bool strict, std::vector<Index>& cap_of,
                 std::vector<Index>& queue, Index also = no_index) const
  {
    const auto own = [c, also](Index l) { return l == c || l == also; };
    queue.assign(1, m);
    cap_of[m] = id;
    bool contained = true;
    for(std::size_t h = 0; h < queue.size() && contained; ++h)
      for(const Index* p = g_.neighbours_begin(queue[h]); p != g_.neighbours_end(queue[h]); ++p)
      {
        if(cap_of[*p] == id) continue;
        const bool below = value_[*p] < floor_value;
        if(below && !(strict && !own(pieces_.label(*p)))) continue;
        if(!own(pieces_.label(*p)) || cap_of[*p] != no_index) { contained = false; break; }
        cap_of[*p] = id;
        queue.push_back(*p);
      }
    if(!contained)
      for(Index v : queue) cap_of[v] = no_index;
    return contained;
  }

  /// Whether the vertices of piece `c` not marked `id` in `marks` are
  /// connected (through such vertices).
  bool connected_without(Index c, Index id, const std::vector<Index>& marks) const
  {
    const std::size_t n = g_.number_of_vertices();
    std::size_t rest = 0;
    Index start = no_index;
    for(Index v = 0; v < n; ++v)
      if(pieces_.label(v) == c && marks[v] != id) { ++rest; if(start == no_index) start = v; }
    if(start == no_index) return false;
    std::vector<char> seen(n, 0);
    std::vector<Index> queue(1, start);
    seen[start] = 1;
    for(std::size_t i = 0; i < queue.size(); ++i)
      for(const Index* p = g_.neighbours_begin(queue[i]); p != g_.neighbours_end(queue[i]); ++p)
        if(!seen[*p] && pieces_.label(*p) == c && marks[*p] != id) { seen[*p] = 1; queue.push_back(*p); }
    return queue.size() == rest;
  }

  /// A short arm can lie wholly inside the band of the junction it leaves,
  /// so its piece has no end of its own. A local maximum of the distance
  /// inside a piece with two or more neighbours whose cap (the vertices
  /// within a quarter circle, `cap` radii, below it, connected to it) stays
  /// inside the piece is such an arm's tip: the cap becomes an end piece.
  /// A tip less than a quarter circle above the band's lower boundary keeps
  /// the part of its cap in the band's upper half, if that touches no other
  /// piece (prune_short_ends() then judges it like any end).
  void split_tips()
  {
    const std::size_t n = g_.number_of_vertices();
    // A tip just above a band's boundary can make an end piece of one or
    // two vertices (under 1% noise, the short arm of uneven_junction_5: two
    // vertices 0.05 radii high), which prune_short_ends() cannot judge as a
    // cap (End_protrusion). On a junction, such a sliver's cap is grown like
    // that of a tip inside the junction's band, over both pieces, and the
    // end takes it.
    std::vector<std::size_t> members(pieces_.size(), 0);
    for(Index v = 0; v < n; ++v) ++members[pieces_.label(v)];
    std::vector<char> sliver(pieces_.size(), 0);
    for(Index c = 0; c < pieces_.size(); ++c)
      sliver[c] = pieces_.degree(c) == 1 && pieces_.degree(*pieces_.adj_begin(c)) >= 3 && members[c] < 3;
    std::vector<long> junction_band(pieces_.size(), std::numeric_limits<long>::max());  // per sliver, the band below it
    for(const auto& e : g_.edge_ends)
      for(int k = 0; k < 2; ++k)
      {
        const Index c = pieces_.label(e[k]);
        if(sliver[c] && pieces_.label(e[1 - k]) == *pieces_.adj_begin(c))
          junction_band[c] = std::min(junction_band[c], pieces_.band(e[1 - k]));
      }
    std::vector<Index> cap_of(n, no_index), queue;
    std::size_t added = 0, grown = 0;
    for(Index m = 0; m < n; ++m)
    {
      if(cap_of[m] != no_index) continue;  // in a cap already (maybe of a new piece)
      const Index c = pieces_.label(m);
      const bool on_sliver = sliver[c] != 0;
      if(pieces_.degree(c) < 2 && !on_sliver) continue;
      bool peak = true;
      for(const Index* p = g_.neighbours_begin(m); p != g_.neighbours_end(m) && peak; ++p)
        peak = value_[*p] < value_[m] || (value_[*p] == value_[m] && *p > m);
      if(!peak || g_.neighbours_begin(m) == g_.neighbours_end(m)) continue;
      // The cap down to a quarter circle below the tip; where that crosses
      // the band's lower boundary (a tip near it), the part of the cap in
      // the band's upper half, which must not touch another piece at all.
      const Index home = on_sliver ? *pieces_.adj_begin(c) : c, also = on_sliver ? c : no_index;
      const Index id = on_sliver ? c : Index(pieces_.size() + added);
      const double band_floor = double(on_sliver ? junction_band[c] : pieces_.band(m)) * spacing_;
      bool contained = flood_cap(m, home, id, value_[m] - cap, false, cap_of, queue, also);
      if(!contained && value_[m] - cap < band_floor)
        contained = flood_cap(m, home, id, 0.5 * (band_floor + value_[m]), true, cap_of, queue, also);
      // What is left of the piece must stay in one piece: a cap across a
      // narrow band would cut it in two (and a cycle through it).
      if(contained && !connected_without(home, id, cap_of))
      {
        for(Index v : queue) cap_of[v] = no_index;
        contained = false;
      }
      if(!contained) continue;
      for(Index v : queue) pieces_.relabel(v, id);
      if(on_sliver) { sliver[c] = 0; ++grown; }
      else ++added;
    }
    if(added == 0 && grown == 0) return;
    pieces_.add_pieces(added);
  }

  /// Per piece, whether it holds a vertex the current distance starts
  /// from (roots_).
  std::vector<char> holds_source() const
  {
    std::vector<char> out(pieces_.size(), 0);
    for(Index v : roots_) out[pieces_.label(v)] = 1;
    return out;
  }

  bool merge_shallow_ends(const Refined_skeleton& out)
  {
    const std::vector<double> r = mean_radius();
    const End_protrusion protruding = protrusion(&out);  // out: skeleton() of the current pieces
    Union_find uf(pieces_.size());
    std::size_t merged = 0;
    for(Index c = 0; c < pieces_.size(); ++c)
    {
      if(pieces_.degree(c) != 1) continue;
      const Index b = *pieces_.adj_begin(c);
      if(pieces_.degree(b) == 1 || uf.find(b) != b || uf.find(c) != c) continue;
      // Also a leftover of that meeting: an end within a local radius of
      // the node it hangs from (a real end reaches a cap's centre beyond).
      const double rc = r[c];
      if(probe_.depth(out.point(c)) >= 0.5 * rc && length_between(out.point(c), out.point(b)) >= rc) continue;
      if(protruding.of(c) >= 1.0) continue;  // an arm, whatever its node: place_arm_ends()
      uf.unite(b, c);
      ++merged;
    }
    if(merged == 0) return false;
    pieces_.join(uf);
    return true;
  }

  /// The outside of a bend (a ladder's corner) can hold a local maximum of
  /// the distance, an end that prune_short_ends() keeps: the rings round the
  /// outer corner are small, so it is long in local radii, while its tip
  /// sticks out of the junction's balls by less than its own radius (the
  /// bend test there runs only for tips a radius or more out). Once the
  /// nodes are placed, such an end joins the junction it hangs from, whose
  /// node stays where it is: the medial point of the bend, climbed to
  /// (joined earlier, the piece would be a ring, its node centred on a
  /// section, which a bend does not have). Whatever its node's depth: on the
  /// ladders that node is often as deep as the bend (loops_7). Only an end
  /// whose cap's centre is found (a bend's is the bend's medial point): without
  /// it, the end's radius is the widest of its local radii, which a short arm
  /// can carry from the junction, and a real arm sticks out by less than that
  /// (tube_junction_5 with 2% noise). One end per junction and round.
  /// Returns whether any joined.
  bool join_bend_ends(Refined_skeleton& out)
  {
    const End_protrusion protruding = protrusion(&out);
    Union_find uf(pieces_.size());
    std::vector<char> taken(pieces_.size(), 0), gone(pieces_.size(), 0);  // gone: an end that joins
    std::size_t joined = 0;
    for(Index c = 0; c < pieces_.size(); ++c)
    {
      if(pieces_.degree(c) != 1) continue;
      const Index b = *pieces_.adj_begin(c);
      if(pieces_.degree(b) < 3 || taken[b]) continue;
      double J[3], r_arm;
      Index tip;
      bool has_cap = false;
      const double sticks_out = protruding.of(c, J, r_arm, tip, nullptr, &has_cap);
      if(!has_cap || !(sticks_out >= 0 && sticks_out < 1.0)) continue;
      uf.unite(b, c);
      taken[b] = gone[c] = 1;
      ++joined;
    }
    if(joined == 0) return false;
    const std::vector<double> old_xyz = out.xyz;
    const std::vector<Index> id = pieces_.join(uf);
    out.xyz.assign(3 * pieces_.size(), 0.);
    for(Index c = 0; c < id.size(); ++c)
      if(!gone[c])
        for(int j = 0; j < 3; ++j) out.xyz[3 * std::size_t(id[c]) + j] = old_xyz[3 * std::size_t(c) + j];
    out.vertex_node = pieces_.labels();
    nodes_.set_edges(out);
    return true;
  }

  /// The end piece of a short arm can be an oblique patch of its cap, whose
  /// level curve's centre lies near the surface: such an end's node moves to
  /// the centre of the cap (End_protrusion::cap_centre()). So does the end
  /// of a tube, next to a ring, where that centre lies within one of the
  /// ring's depths of the end's node, half to one and a half times as deep
  /// as the ring, and in sight of the ring's node: the height of the level
  /// curve a quarter circle below the tip follows the local radius, measured
  /// on the mesh, while the cap's centre is the shape's (the capsule's ends
  /// were 0.25 radii short of it, and 0.6 on its copy remeshed at twice its
  /// edge length). A fat end on a thin ring (a body on a thin tube) is no
  /// cap.
  ///
  /// An end next to a ring that holds the distance's source and whose node
  /// lies less than half its radius deep takes the medial point climbed to
  /// from the centroid of its vertices (from its node where that centroid
  /// is outside). Its level curve is no guide: its values rise from inside
  /// it towards the ring it hangs from as well as towards its tip. On a
  /// thick body below a thin tube (thin_tube_on_body) the source ring lies
  /// in the body; the body's bottom, where its thin bands have small radii,
  /// took it for a tongue where two fronts met (merge_shallow_ends()), the
  /// body joined the tube's base, and the piece that made did so again,
  /// round after round. What was left had its node at its level curve, up
  /// the tube: on the copies remeshed at 1.5, 2.5 and 3 times the edge
  /// length the body had no node (recall 0.13-0.28).
  void place_arm_ends(Refined_skeleton& out) const
  {
    const Refined_skeleton made = out;  // skeleton() of the current pieces, before the moves
    const End_protrusion protruding = protrusion(&made);
    const std::vector<char> source = holds_source();
    std::vector<double> r;  // mean_radius(), made for the first end holding the source
    for(Index c = 0; c < pieces_.size(); ++c)
    {
      if(pieces_.degree(c) != 1) continue;
      const Index b = *pieces_.adj_begin(c);
      if(pieces_.degree(b) == 2)
      {
        double* x = &out.xyz[3 * std::size_t(c)];
        double y[3];
        if(tube_end_cap_centre(c, b, made, protruding, y))
        {
          for(int j = 0; j < 3; ++j) x[j] = y[j];
          continue;
        }
        if(!source[c]) continue;
        if(r.empty()) r = mean_radius();
        if(probe_.depth(x) >= 0.5 * r[c]) continue;
        centroid_of_piece(c, y);
        if(probe_.climb_to_medial_point(y))
          for(int j = 0; j < 3; ++j) x[j] = y[j];
        else
          probe_.climb_to_medial_point(x);
        continue;
      }
      double J[3];
      double r_arm;
      Index tip;
      if(protruding.of(c, J, r_arm, tip) < 1.0) continue;
      double* x = &out.xyz[3 * std::size_t(c)];
      double y[3];
      if(!protruding.cap_centre(c, g_.point(tip), J, r_arm, y)) continue;
      // A node inside, deep enough and no nearer the tip than the cap's
      // centre stays (a level curve's centroid below the cap).
      if(probe_.inside(x) && probe_.depth(x) >= 0.5 * r_arm &&
         length_between(x, g_.point(tip)) >= length_between(y, g_.point(tip)))
      {
        // Unless the arm is a tube whose cap's centre lies within a radius
        // of that node, as a ring's does (tube_end_cap_centre()), and a
        // quarter of a radius beyond it at least: then the end is at the
        // centre, wherever the coarseness of the mesh put the level curve.
        if(tube_end_cap_centre(c, x, x, protruding, y) && length_between(x, y) > 0.25 * probe_.depth(x))
          for(int j = 0; j < 3; ++j) x[j] = y[j];
        continue;
      }
      for(int j = 0; j < 3; ++j) x[j] = y[j];
    }
  }

  /// The centroid of piece `c`'s vertices, into `x`.
  void centroid_of_piece(Index c, double x[3]) const
  {
    double count = 0;
    for(int j = 0; j < 3; ++j) x[j] = 0;
    for(Index v = 0; v < g_.number_of_vertices(); ++v)
      if(pieces_.label(v) == c)
      {
        for(int j = 0; j < 3; ++j) x[j] += g_.point(v)[j];
        count += 1;
      }
    for(int j = 0; j < 3; ++j) x[j] /= std::max(1., count);
  }

  /// The centre of the cap of tube end `c`, next to ring `b`, into `y`, if
  /// it is where place_arm_ends() takes it.
  bool tube_end_cap_centre(Index c, Index b, const Refined_skeleton& made, const End_protrusion& protruding,
                           double y[3]) const
  {
    return tube_end_cap_centre(c, made.point(b), made.point(c), protruding, y);
  }

  /// The centre of end `c`'s cap, into `y`, if the end is a tube's: seen
  /// from `axis`, a point inside on the tube's axis (a ring's node, or the
  /// end's own), the centre is about as deep (half to one and a half
  /// times), within 1.25 times that depth of the end's node `node`, and in
  /// sight. (Within one depth, the thin end of tapered_curved_tube remeshed
  /// at twice its edge length, its centre 1.05 depths from the node, stayed
  /// 1.3 of its radii short of it: 3.5% of the diagonal from the clean
  /// skeleton, whose centre was 0.98 depths away. Within 1.5 depths, ends
  /// of CGAL's armadillo moved too: its centredness mean 0.257 -> 0.281.)
  bool tube_end_cap_centre(Index c, const double* axis, const double* node, const End_protrusion& protruding,
                           double y[3]) const
  {
    if(!probe_.inside(axis)) return false;
    const double d = probe_.depth(axis);
    if(!protruding.cap_centre(c, g_.point(protruding.tip(c)), axis, d, y) || !probe_.inside(y)) return false;
    const double dy = probe_.depth(y);
    return dy >= 0.5 * d && dy <= 1.5 * d && length_between(node, y) <= 1.25 * d && probe_.segment_inside(y, axis);
  }

  /// Where a thin arm leaves a thick junction, the bands that cross the
  /// junction's ball beyond the arm's base are rings whose node (the centre
  /// of a cap of the ball) lies near the surface: such a ring, next to a
  /// junction, joins it, unless the join would close a triangle (its other
  /// neighbour adjacent to the junction too: a cycle would be lost).
  bool merge_shallow_rings_into_junctions(const Refined_skeleton& out)
  {
    const std::vector<double> r = mean_radius();
    Union_find uf(pieces_.size());
    std::vector<char> touched(pieces_.size(), 0);
    std::size_t merged = 0;
    for(Index c = 0; c < pieces_.size(); ++c)
    {
      if(pieces_.degree(c) != 2 || touched[c]) continue;
      const Index n0 = pieces_.adj_begin(c)[0], n1 = pieces_.adj_begin(c)[1];
      Index junction = no_index, other = no_index;
      if(pieces_.degree(n0) >= 3 && !touched[n0]) { junction = n0; other = n1; }
      else if(pieces_.degree(n1) >= 3 && !touched[n1]) { junction = n1; other = n0; }
      if(junction == no_index || pieces_.adjacent(other, junction)) continue;
      const double rc = r[c];
      const double d = probe_.depth(out.point(c));
      if(d >= 0.5 * rc) continue;
      uf.unite(junction, c);
      touched[c] = touched[junction] = touched[other] = 1;
      ++merged;
    }
    if(merged == 0) return false;
    pieces_.join(uf);
    return true;
  }

  /// Where a short arm leaves a thick junction near a band boundary, the
  /// junction's ball is split between two junction pieces, whose nodes
  /// both climb into it; where arms leave a junction side by side, a band
  /// across their bases is a junction piece whose node lies in the fillet
  /// between them, near the surface; a band can run from a ring of one arm
  /// across the junction's surface to the base of another, a junction piece
  /// whose edge to that other arm leaves the shape. Two adjacent junctions
  /// are one when their nodes are closer than the deeper one's depth, when
  /// one's node is less than half its radius deep (it joins its deepest
  /// junction neighbour), or when one has an edge leaving the shape that
  /// the other's node sees inside; never when they have a neighbour in
  /// common (joining them would close a cycle).
  bool merge_nested_junctions(const Refined_skeleton& out)
  {
    const std::vector<double> r = mean_radius();
    std::vector<double> d(pieces_.size(), 0.);
    for(Index c = 0; c < pieces_.size(); ++c)
      if(pieces_.degree(c) >= 3) d[c] = probe_.inside(out.point(c)) ? probe_.depth(out.point(c)) : 0.;
    auto common_neighbour = [&](Index a, Index b) {
      for(const Index* q = pieces_.adj_begin(a); q != pieces_.adj_end(a); ++q)
        if(*q != b && pieces_.adjacent(b, *q)) return true;
      return false;
    };
    // The neighbours of c whose edge from c leaves the shape.
    auto blocked = [&](Index c, std::vector<Index>& out_of_shape) {
      out_of_shape.clear();
      for(const Index* q = pieces_.adj_begin(c); q != pieces_.adj_end(c); ++q)
        if(!probe_.segment_inside(out.point(c), out.point(*q))) out_of_shape.push_back(*q);
    };
    Union_find uf(pieces_.size());
    std::vector<char> touched(pieces_.size(), 0);
    std::vector<Index> out_of_shape;
    std::size_t merged = 0;
    for(Index c = 0; c < pieces_.size(); ++c)
    {
      if(pieces_.degree(c) < 3 || touched[c]) continue;
      const bool shallow = d[c] < 0.5 * r[c];
      blocked(c, out_of_shape);
      Index into = no_index;
      for(const Index* p = pieces_.adj_begin(c); p != pieces_.adj_end(c); ++p)
      {
        const Index b = *p;
        if(pieces_.degree(b) < 3 || touched[b] || common_neighbour(b, c)) continue;
        bool join = length_between(out.point(b), out.point(c)) < std::max(d[b], d[c]) || (shallow && d[b] > d[c]);
        if(!join && !out_of_shape.empty() && std::find(out_of_shape.begin(), out_of_shape.end(), b) == out_of_shape.end())
        {
          join = true;
          for(Index x : out_of_shape) join = join && probe_.segment_inside(out.point(b), out.point(x));
        }
        if(!join) continue;
        if(into == no_index || d[b] > d[into]) into = b;
      }
      if(into == no_index) continue;
      uf.unite(into, c);
      for(Index x : {into, c})
      {
        touched[x] = 1;
        for(const Index* q = pieces_.adj_begin(x); q != pieces_.adj_end(x); ++q) touched[*q] = 1;
      }
      ++merged;
    }
    if(merged == 0) return false;
    pieces_.join(uf);
    return true;
  }

  /// A band can hold a whole tube whose two ends are reached at the same
  /// distance (a ladder's rung, between fronts moving along the rails): one
  /// piece with the two junctions at the tube's ends, a node in the tube's
  /// middle and edges across the holes beside it. Such a piece (four or
  /// more neighbours, an edge leaving the shape) is split in two: its
  /// neighbours in two groups by where they touch it (two-means of those
  /// contacts' centroids, at least two in each), each vertex to the group
  /// whose contacts are nearer along the surface within the piece. Kept if
  /// both halves are connected, every neighbour touches one half only, and
  /// the halves' best nodes leave fewer edges out of the shape than the
  /// piece's node did (the same holds for a band that wraps the last cell
  /// of a ladder: the bottom rail's junction and a strip up the rung to the
  /// top one). Returns the number of pieces split.
  std::size_t split_bridging_junctions(const Refined_skeleton& out)
  {
    const std::size_t n = g_.number_of_vertices();
    std::vector<std::vector<Index> > members(pieces_.size());
    for(Index v = 0; v < n; ++v) members[pieces_.label(v)].push_back(v);
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<char> group(n, 0), reached(n, 0);
    std::size_t added = 0;
    const std::size_t k0 = pieces_.size();
    for(Index c = 0; c < k0; ++c)
    {
      const std::size_t deg = pieces_.degree(c);
      if(deg < 4) continue;
      int leaving = 0;
      for(const Index* q = pieces_.adj_begin(c); q != pieces_.adj_end(c); ++q)
        leaving += !probe_.segment_inside(out.point(c), out.point(*q));
      if(leaving == 0) continue;
      // Where each neighbour touches c: the centroid of c's vertices next to it.
      std::vector<double> contact(3 * deg, 0.), weight(deg, 0.);
      auto slot = [&](Index b) {
        return Index(std::find(pieces_.adj_begin(c), pieces_.adj_end(c), b) - pieces_.adj_begin(c));
      };
      for(Index v : members[c])
        for(const Index* p = g_.neighbours_begin(v); p != g_.neighbours_end(v); ++p)
          if(pieces_.label(*p) != c)
          {
            const Index i = slot(pieces_.label(*p));
            if(i >= deg) continue;
            for(int j = 0; j < 3; ++j) contact[3 * i + j] += g_.point(v)[j];
            weight[i] += 1;
          }
      for(std::size_t i = 0; i < deg; ++i)
        for(int j = 0; j < 3; ++j) contact[3 * i + j] /= std::max(1., weight[i]);
      // Two-means, from the farthest pair.
      std::size_t s0 = 0, s1 = 1;
      double far = -1;
      for(std::size_t i = 0; i < deg; ++i)
        for(std::size_t j = i + 1; j < deg; ++j)
        {
          const double d = length_between(&contact[3 * i], &contact[3 * j]);
          if(d > far) { far = d; s0 = i; s1 = j; }
        }
      double m[2][3];
      for(int j = 0; j < 3; ++j) { m[0][j] = contact[3 * s0 + j]; m[1][j] = contact[3 * s1 + j]; }
      std::vector<int> side(deg, 0);
      for(int round = 0; round < 8; ++round)
      {
        double sum[2][3] = {{0, 0, 0}, {0, 0, 0}}, cnt[2] = {0, 0};
        for(std::size_t i = 0; i < deg; ++i)
        {
          side[i] = length_between(&contact[3 * i], m[1]) < length_between(&contact[3 * i], m[0]) ? 1 : 0;
          for(int j = 0; j < 3; ++j) sum[side[i]][j] += contact[3 * i + j];
          cnt[side[i]] += 1;
        }
        if(cnt[0] == 0 || cnt[1] == 0) break;
        for(int h = 0; h < 2; ++h)
          for(int j = 0; j < 3; ++j) m[h][j] = sum[h][j] / cnt[h];
      }
      const int on_one = int(std::count(side.begin(), side.end(), 1));
      if(on_one < 2 || int(deg) - on_one < 2) continue;
      // Nearest group along the surface, within c. A vertex next to
      // neighbours of both groups would leave a neighbour touching both
      // halves (the split would make a cycle through it): no split.
      std::vector<Index> sources;
      bool touches_both = false;
      for(Index v : members[c])
      {
        dist[v] = std::numeric_limits<double>::infinity();
        for(const Index* p = g_.neighbours_begin(v); p != g_.neighbours_end(v); ++p)
          if(pieces_.label(*p) != c)
          {
            const Index i = slot(pieces_.label(*p));
            if(i >= deg) continue;
            touches_both = touches_both || (dist[v] == 0 && group[v] != char(side[i]));
            dist[v] = 0;
            group[v] = char(side[i]);
          }
        if(dist[v] == 0) sources.push_back(v);
      }
      if(touches_both) continue;
      shortest_distances(
        g_, sources, dist, [&](Index, Index w) { return pieces_.label(w) == c; },
        [&](Index, Index, std::size_t i) { return edge_length_[i]; }, [&](Index v, Index w) { group[w] = group[v]; });
      // Both halves connected.
      bool connected = true;
      for(char h = 0; h < 2 && connected; ++h)
      {
        std::size_t size = 0;
        Index start = no_index;
        for(Index v : members[c])
          if(group[v] == h) { ++size; if(start == no_index) start = v; }
        if(start == no_index) { connected = false; break; }
        std::vector<Index> queue(1, start);
        reached[start] = 1;
        for(std::size_t i = 0; i < queue.size(); ++i)
          for(const Index* p = g_.neighbours_begin(queue[i]); p != g_.neighbours_end(queue[i]); ++p)
            if(pieces_.label(*p) == c && group[*p] == h && !reached[*p]) { reached[*p] = 1; queue.push_back(*p); }
        connected = queue.size() == size;
      }
      if(!connected) continue;
      // Kept only if that leaves fewer edges out of the shape than the piece
      // has. A half's node is its centroid, climbed, or, where that is not
      // in sight (a half holding a junction and a stretch of rail has its
      // centroid on the rail, away from the junction), one of the points
      // place_junctions_in_sight() may give it (Slice_nodes::sight_candidates() of the
      // nodes it must see).
      double centre[2][3] = {{0, 0, 0}, {0, 0, 0}}, size[2] = {0, 0};
      for(Index v : members[c])
      {
        for(int j = 0; j < 3; ++j) centre[int(group[v])][j] += g_.point(v)[j];
        size[int(group[v])] += 1;
      }
      std::vector<std::array<double, 3> > candidates[2];
      for(int h = 0; h < 2; ++h)
      {
        for(int j = 0; j < 3; ++j) centre[h][j] /= size[h];
        std::array<double, 3> x = {centre[h][0], centre[h][1], centre[h][2]};
        if(probe_.climb_to_medial_point(x.data())) { candidates[h].push_back(x); for(int j = 0; j < 3; ++j) centre[h][j] = x[j]; }
      }
      std::vector<const double*> sights;
      for(int h = 0; h < 2; ++h)
      {
        sights.assign(1, centre[1 - h]);
        for(std::size_t i = 0; i < deg; ++i)
          if(side[i] == h) sights.push_back(out.point(pieces_.adj_begin(c)[i]));
        nodes_.sight_candidates(sights, centre[h], candidates[h]);
      }
      // The edges that leave the shape: per candidate, those to the
      // neighbours its half touches; per pair, plus the one between them.
      std::vector<int> unseen[2];
      for(int h = 0; h < 2; ++h)
        for(const auto& x : candidates[h])
        {
          int k = 0;
          for(std::size_t i = 0; i < deg; ++i)
            if(side[i] == h) k += !probe_.segment_inside(x.data(), out.point(pieces_.adj_begin(c)[i]));
          unseen[h].push_back(probe_.inside(x.data()) ? k : -1);
        }
      int best = std::numeric_limits<int>::max();
      for(std::size_t a = 0; a < candidates[0].size(); ++a)
        for(std::size_t b = 0; b < candidates[1].size(); ++b)
          if(unseen[0][a] >= 0 && unseen[1][b] >= 0 && unseen[0][a] + unseen[1][b] < best)
            best = std::min(best, unseen[0][a] + unseen[1][b] +
                                    !probe_.segment_inside(candidates[0][a].data(), candidates[1][b].data()));
      if(best >= leaving) continue;
      const Index id = Index(pieces_.size() + added);
      for(Index v : members[c])
        if(group[v] == 1) pieces_.relabel(v, id);
      ++added;
    }
    if(added == 0) return 0;
    pieces_.add_pieces(added);
    return added;
  }

  /// Where tubes meet, the centre of the largest ball inside the shape is
  /// the junction: a junction's node climbs to it from the centroid of its
  /// level curve (Shape_probe::climb_to_medial_point()).
  void climb_to_medial_point(Index c, Refined_skeleton& out) const
  {
    probe_.climb_to_medial_point(&out.xyz[3 * std::size_t(c)]);
  }

  const Surface_graph& g_;
  const Input_topology& topo_;
  Shape_probe probe_;
  std::function<bool()> cancelled_;
  bool parallel_;
  double spacing_ = 1, mean_edge_;
  static constexpr double cap = 1.5707963267948966;  // geodesic from the tip to the centre of a round cap, in radii
  std::vector<Index> roots_, point_roots_, ring_roots_;
  std::vector<double> radius_, value_, ring_radius_, local_edge_;
  std::vector<double> edge_length_;  // per entry of g_.neighbours: the length of that edge
  std::vector<char> round_;  // per thin band piece: a round ring
  Band_pieces pieces_;
  Slice_nodes nodes_;
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
