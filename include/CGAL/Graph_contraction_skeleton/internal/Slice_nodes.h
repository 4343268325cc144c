// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Step 5 of the level-set slicing (Level_set_slicing.h): where the node of
// every piece goes. First the centroid of the piece's level curve; then a
// tube's node moves to the centroid of its cross-section, and a junction's
// node, after its climb to the medial axis, to where it sees all its
// neighbours, or to where its arms' axes meet; the band round a thin tube's
// base on a thick body, to where the tube's axis meets the body's. (The
// ends' nodes, which need the measures of End_protrusion.h, are placed by
// the slicing itself.)

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SLICE_NODES_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SLICE_NODES_H

#include <CGAL/Graph_contraction_skeleton/internal/Band_pieces.h>
#include <CGAL/Graph_contraction_skeleton/internal/axis_lines.h>
#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Refined_skeleton.h>
#include <CGAL/Graph_contraction_skeleton/internal/Shape_probe.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/parallel_for.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

class Slice_nodes
{
public:
  /// `mean_edge`: the mesh's mean edge length (a length scale).
  /// `parallel`: centre_on_cross_sections() measures the sections on
  /// several threads (the result is the same).
  Slice_nodes(const Surface_graph& g, const Band_pieces& pieces, const Shape_probe& probe, double mean_edge,
              bool parallel)
    : g_(g), p_(pieces), probe_(probe), mean_edge_(mean_edge), parallel_(parallel)
  {}

  /// The nodes of the pieces at the centroids of their level curves of
  /// `value` (the distance the bands cut), and the pieces' adjacency as edges.
  /// A piece's level is the middle of its band; an end's, `cap` local radii
  /// below its tip, if the piece reaches that far.
  Refined_skeleton at_level_curves(const std::vector<double>& value, double cap) const
  {
    const std::size_t n = g_.number_of_vertices();
    Refined_skeleton out;
    out.vertex_node = p_.labels();
    // The value range of each piece's vertices.
    std::vector<double> vmax(p_.size(), 0.), vmin(p_.size(), std::numeric_limits<double>::infinity());
    for(Index v = 0; v < n; ++v)
    {
      const Index c = p_.label(v);
      vmax[c] = std::max(vmax[c], value[v]);
      vmin[c] = std::min(vmin[c], value[v]);
    }
    // The level of each piece's node: the middle of its band; for an end,
    // 1.5 local radii from its tip, if the piece reaches that far.
    std::vector<double> level(p_.size());
    for(Index c = 0; c < p_.size(); ++c)
    {
      level[c] = 0.5 * (vmin[c] + vmax[c]);
      if(p_.degree(c) != 1) continue;
      level[c] = std::max(vmax[c] - cap, vmin[c]);
    }
    // Level curves: a face crossing a piece's level contributes to that
    // piece when one of its vertices belongs to it.
    std::vector<double> s1(3 * p_.size(), 0.), w(p_.size(), 0.), vc(3 * p_.size(), 0.), vw(p_.size(), 0.);
    for(Index v = 0; v < n; ++v)
    {
      for(int j = 0; j < 3; ++j) vc[3 * p_.label(v) + j] += g_.point(v)[j];
      vw[p_.label(v)] += 1;
    }
    auto lerp = [&](Index a, Index b, double x, double o[3]) {
      for(int j = 0; j < 3; ++j) o[j] = g_.point(a)[j] + x * (g_.point(b)[j] - g_.point(a)[j]);
    };
    for(const auto& f : g_.triangles)
    {
      // Most faces cross no level of their pieces: they are passed over
      // before their values are sorted.
      const double lo = std::min({value[f[0]], value[f[1]], value[f[2]]});
      const double hi = std::max({value[f[0]], value[f[1]], value[f[2]]});
      bool crossed = false;
      for(int i = 0; i < 3 && !crossed; ++i)
      {
        const double t = level[p_.label(f[i])];
        crossed = t >= lo && t <= hi && hi > lo;
      }
      if(!crossed) continue;
      std::array<Index, 3> s = f;
      std::sort(s.begin(), s.end(), [&](Index a, Index b) { return value[a] < value[b]; });
      const double f0 = value[s[0]], f1 = value[s[1]], f2 = value[s[2]];
      for(int i = 0; i < 3; ++i)
      {
        const Index c = p_.label(f[i]);
        if((i > 0 && c == p_.label(f[0])) || (i > 1 && c == p_.label(f[1]))) continue;
        const double t = level[c];
        if(!(t >= f0 && t <= f2 && f2 > f0)) continue;
        double p[3], q[3];
        lerp(s[0], s[2], (t - f0) / (f2 - f0), p);
        if(t < f1) lerp(s[0], s[1], (t - f0) / (f1 - f0), q);
        else if(f2 > f1) lerp(s[1], s[2], (t - f1) / (f2 - f1), q);
        else for(int j = 0; j < 3; ++j) q[j] = g_.point(s[1])[j];
        const double len = length_between(p, q);
        for(int j = 0; j < 3; ++j) s1[3 * c + j] += len * 0.5 * (p[j] + q[j]);
        w[c] += len;
      }
    }
    out.xyz.resize(3 * p_.size());
    for(Index c = 0; c < p_.size(); ++c)
      for(int j = 0; j < 3; ++j)
        out.xyz[3 * c + j] = w[c] > 0 ? s1[3 * c + j] / w[c] : vc[3 * c + j] / vw[c];
    set_edges(out);
    return out;
  }

  /// The skeleton's edges: the pieces' adjacency.
  void set_edges(Refined_skeleton& out) const
  {
    out.edges.clear();
    for(Index c = 0; c < p_.size(); ++c)
      for(const Index* pb = p_.adj_begin(c); pb != p_.adj_end(c); ++pb)
        if(*pb > c) out.edges.push_back({c, *pb});
  }

  /// Level curves of a distance lean on a bend (the inner side is shorter),
  /// so their centroids slide off the axis. Each node of a tube (one or two
  /// neighbours) moves to the centroid of the mesh's section by the plane
  /// through it orthogonal to the local axis (towards its neighbours),
  /// taken over the faces of its piece and of its neighbours; `rounds`
  /// times, as the axis moves with the nodes (`piece_radius`: every piece's
  /// mean local radius; sections farther than three of them from the node
  /// are left out). A move that would leave the shape is not made.
  /// With `deepest` (the last centring, once the pieces are final: node
  /// positions steer the joins before it), a node takes the deepest point
  /// of the section climbed to from its centroid
  /// (Shape_probe::climb_in_plane()) where that is deeper than the centroid.
  /// (Requiring 1.25 times the depth, as it did before, left the nodes
  /// round a ladder's corners up to a sixth of a radius off the axis, on a
  /// side that changed from one copy of the mesh to the next: loops_1's
  /// copies were 2-5% of the diagonal from it.)
  void centre_on_cross_sections(Refined_skeleton& out, const std::vector<double>& piece_radius, int rounds,
                                bool deepest = false) const
  {
    // Faces of every piece (a face belongs to the pieces of its vertices),
    // listed once a section is to be measured.
    std::vector<Index> begin, faces;
    bool listed = false;
    auto for_each_piece = [&](const std::array<Index, 3>& f, auto&& fn) {
      const Index a = p_.label(f[0]), b = p_.label(f[1]), c = p_.label(f[2]);
      fn(a);
      if(b != a) fn(b);
      if(c != a && c != b) fn(c);
    };
    auto list_faces = [&]() {
      listed = true;
      begin.assign(p_.size() + 1, 0);
      for(const auto& f : g_.triangles) for_each_piece(f, [&](Index c) { ++begin[c + 1]; });
      for(std::size_t c = 0; c < p_.size(); ++c) begin[c + 1] += begin[c];
      faces.resize(begin[p_.size()]);
      std::vector<Index> fill(begin.begin(), begin.end() - 1);
      for(Index t = 0; t < g_.triangles.size(); ++t)
        for_each_piece(g_.triangles[t], [&](Index c) { faces[fill[c]++] = t; });
    };
    // Per tube node, its section's centroid and the axis: those of the
    // memo where the section's inputs are those of an earlier call, else
    // measured (each node's own, in parallel when asked); then the moves, in
    // order (the probe's memos are not for several threads).
    std::vector<double> centroid(3 * p_.size()), axis(3 * p_.size());
    std::vector<char> has_section(p_.size()), measure(p_.size());
    std::vector<Section_memo> key(p_.size());
    std::vector<Section_memo> used;
    for(int round = 0; round < rounds; ++round)
    {
      bool any = false;
      for(Index c = 0; c < p_.size(); ++c)
      {
        has_section[c] = 0;
        measure[c] = 0;
        if(p_.degree(c) == 0 || p_.degree(c) > 2) continue;
        key[c] = section_inputs(out, piece_radius, c);
        const Section_memo* known = find_section(key[c]);
        if(known == nullptr) { measure[c] = 1; any = true; continue; }
        has_section[c] = known->has_section;
        for(int d = 0; d < 3; ++d)
        {
          centroid[3 * std::size_t(c) + d] = known->centroid[d];
          axis[3 * std::size_t(c) + d] = known->axis[d];
        }
        used.push_back(*known);
      }
      if(any && !listed) list_faces();
      parallel_for(p_.size(), parallel_, 1, [&](std::size_t piece) {
        const Index c = Index(piece);
        if(!measure[c]) return;
        const double* x = out.point(c);
        const double* a = out.point(p_.adj_begin(c)[0]);
        const double* b = p_.degree(c) == 2 ? out.point(p_.adj_begin(c)[1]) : x;
        double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        if(!(len > 0)) return;
        for(double& y : u) y /= len;
        const double limit = 3 * piece_radius[c];
        double acc[3] = {0, 0, 0}, total = 0;
        // The faces of pieces c, then of its neighbours; a face of a piece
        // already gone through (one of its vertices is there) is skipped.
        Index done[3];
        int pieces_done = 0;
        auto section = [&](Index p) {
          for(Index i = begin[p]; i < begin[p + 1]; ++i)
          {
            const auto& f = g_.triangles[faces[i]];
            bool seen = false;
            for(int k = 0; k < pieces_done && !seen; ++k)
              seen = p_.label(f[0]) == done[k] || p_.label(f[1]) == done[k] || p_.label(f[2]) == done[k];
            if(seen) continue;
            double h[3];
            for(int j = 0; j < 3; ++j)
            {
              const double* q = g_.point(f[j]);
              h[j] = (q[0] - x[0]) * u[0] + (q[1] - x[1]) * u[1] + (q[2] - x[2]) * u[2];
            }
            double ends[2][3];
            int m = 0;
            for(int j = 0; j < 3 && m < 2; ++j)
            {
              const int k = (j + 1) % 3;
              if((h[j] < 0) == (h[k] < 0)) continue;
              const double s = h[j] / (h[j] - h[k]);
              for(int d = 0; d < 3; ++d) ends[m][d] = g_.point(f[j])[d] + s * (g_.point(f[k])[d] - g_.point(f[j])[d]);
              ++m;
            }
            if(m < 2) continue;
            const double mid[3] = {0.5 * (ends[0][0] + ends[1][0]), 0.5 * (ends[0][1] + ends[1][1]),
                                   0.5 * (ends[0][2] + ends[1][2])};
            if(!(length_between(mid, x) < limit)) continue;
            const double l = length_between(ends[0], ends[1]);
            for(int d = 0; d < 3; ++d) acc[d] += l * mid[d];
            total += l;
          }
          done[pieces_done++] = p;
        };
        section(c);
        for(const Index* p = p_.adj_begin(c); p != p_.adj_end(c); ++p) section(*p);
        if(!(total > 0)) return;
        for(int d = 0; d < 3; ++d)
        {
          centroid[3 * std::size_t(c) + d] = acc[d] / total;
          axis[3 * std::size_t(c) + d] = u[d];
        }
        has_section[c] = 1;
      });
      for(Index c = 0; c < p_.size(); ++c)
      {
        if(!measure[c]) continue;
        Section_memo& m = key[c];
        m.has_section = has_section[c];
        for(int d = 0; d < 3; ++d)
        {
          m.centroid[d] = centroid[3 * std::size_t(c) + d];
          m.axis[d] = axis[3 * std::size_t(c) + d];
        }
        used.push_back(m);
      }
      std::vector<double> moved(out.xyz);
      for(Index c = 0; c < p_.size(); ++c)
      {
        if(!has_section[c]) continue;
        const double* y = &centroid[3 * std::size_t(c)];
        if(!probe_.inside(y)) continue;
        // Next to a junction the plane also cuts the tube that joins there,
        // and the centroid slides towards it, off the axis and close to the
        // surface, while the section's deepest point near it stays on the
        // axis. On a round section the centroid is that point already.
        double z[3] = {y[0], y[1], y[2]};
        const double* best = y;
        if(deepest && probe_.climb_in_plane(z, &axis[3 * std::size_t(c)]) && probe_.depth(z) > probe_.depth(y))
          best = z;
        for(int d = 0; d < 3; ++d) moved[3 * std::size_t(c) + d] = best[d];
      }
      out.xyz.swap(moved);
    }
    // The memo keeps this call's sections: a piece that a join or a split
    // changed gets a new identity, so older ones would never be asked again.
    std::sort(used.begin(), used.end(), [](const Section_memo& a, const Section_memo& b) { return a.piece < b.piece; });
    section_memo_.swap(used);
  }

  /// A junction's climb can stop anywhere along a flat ridge (one of its
  /// arms' axes), from where some of its edges leave the shape. Such a
  /// junction's node moves to the deepest of these points that is inside
  /// and sees all its neighbours' nodes: its piece's centroid, climbed, and
  /// sight_candidates() of the neighbours' nodes, as they are and climbed;
  /// it stays if none does.
  void place_junctions_in_sight(Refined_skeleton& out) const
  {
    const std::size_t n = g_.number_of_vertices();
    std::vector<double> centroid(3 * p_.size(), 0.), count(p_.size(), 0.);
    for(Index v = 0; v < n; ++v)
    {
      for(int j = 0; j < 3; ++j) centroid[3 * p_.label(v) + j] += g_.point(v)[j];
      count[p_.label(v)] += 1;
    }
    std::vector<double> placed(out.xyz);
    for(Index c = 0; c < p_.size(); ++c)
    {
      if(p_.degree(c) < 3) continue;
      auto seen = [&](const double* x) {
        int k = 0;
        for(const Index* q = p_.adj_begin(c); q != p_.adj_end(c); ++q) k += probe_.segment_inside(x, out.point(*q));
        return k;
      };
      if(seen(out.point(c)) == int(p_.degree(c))) continue;
      std::vector<const double*> neighbours;
      for(const Index* q = p_.adj_begin(c); q != p_.adj_end(c); ++q) neighbours.push_back(out.point(*q));
      const std::size_t deg = neighbours.size();
      // Candidates: the piece's centroid, climbed, and sight_candidates().
      std::vector<std::array<double, 3> > candidates(1);
      for(int j = 0; j < 3; ++j) candidates[0][j] = centroid[3 * c + j] / std::max(1., count[c]);
      probe_.climb_to_medial_point(candidates[0].data());
      sight_candidates(neighbours, out.point(c), candidates);
      // Each also climbed: from a point in sight on an arm's side, the
      // climb can reach the junction's centre and still see them all.
      for(std::size_t i = 1, end = candidates.size(); i < end; ++i)
      {
        std::array<double, 3> x = candidates[i];
        if(probe_.inside(x.data()) && probe_.climb_to_medial_point(x.data())) candidates.push_back(x);
      }
      double best_depth = -1;
      const double* best = nullptr;
      for(const auto& y : candidates)
      {
        if(!probe_.inside(y.data()) || seen(y.data()) < int(deg)) continue;
        const double d = probe_.depth(y.data());
        if(d > best_depth) { best = y.data(); best_depth = d; }
      }
      if(best != nullptr)
        for(int j = 0; j < 3; ++j) placed[3 * std::size_t(c) + j] = best[j];
    }
    out.xyz.swap(placed);
  }

  /// Where the slicing's fronts run along a tube past a junction and meet on
  /// the arm that leaves it (a T whose bar they follow), the junction's piece
  /// lies on that arm and its climb stops on the arm's axis, a ridge, short
  /// of the junction (genus2's T's: 0.9 of a radius down the middle bar;
  /// genus5's rim junctions: 2.2 radii down the spokes). The junction is
  /// where its arms' axes meet. Each arm's axis is the line fitted to the
  /// first four of its ring nodes between 1.2 and 6 of the junction's depths
  /// from the node (before the next junction), if they are at least two and
  /// within 0.15 depths of it (lines of two points, always straight, only
  /// where fewer than two arms give lines of three points or more: the
  /// stem between genus2's T's, with 2% noise, tilts by 8 degrees); with two
  /// arms' lines or more, the node moves
  /// to the point nearest to them in least squares (weighted by points - 1),
  /// with a weak pull to the node that makes it the node's projection where
  /// the lines are parallel (a straight bar); with one line of three points
  /// or more and no other, to the deepest point of that line near the node
  /// (deepest_point_on_line()); if that point is between 0.1
  /// and 4 depths away (within 3, genus5 remeshed at twice its edge length
  /// kept a junction 3.6 depths up a spoke, with a chord across a face's
  /// hole), inside, at least 0.95 times as deep as the node,
  /// within a quarter of its depth of every line and in sight of every
  /// neighbour's node. (Not shallower at all, as first written, kept
  /// uneven_junction_3 remeshed at twice its edge length with its junction
  /// 1.4 radii up the thick tube: the true junction, measured to the coarse
  /// facets that bridge the arms' openings, is 0.97 times as deep as the
  /// thick tube's axis there.) The
  /// scale is the neighbours' deepest node where the junction's is outside
  /// (a level curve's centroid round a bend); half of it must be met then.
  /// The ring nodes within two depths of a moved junction were cut across
  /// its fillet: they go to the nearest point of the segment from the
  /// junction to the arm's first node beyond, unless that is within half a
  /// depth of the junction (a node behind it, on the arm it sat on).
  void place_junctions_where_arms_meet(Refined_skeleton& out) const
  {
    std::vector<double> placed(out.xyz);
    std::vector<Index> moved;
    for(Index c = 0; c < p_.size(); ++c)
    {
      if(p_.degree(c) < 3) continue;
      const double* x0 = out.point(c);
      // The scale: the node's depth, or where it is outside (the centroid
      // of a level curve round a bend), the deepest of its neighbours'.
      const bool was_inside = probe_.inside(x0);
      double d0 = was_inside ? probe_.depth(x0) : 0.;
      if(!was_inside)
        for(const Index* q = p_.adj_begin(c); q != p_.adj_end(c); ++q)
          if(probe_.inside(out.point(*q))) d0 = std::max(d0, probe_.depth(out.point(*q)));
      if(!(d0 > 0)) continue;
      std::vector<Axis_line> lines;
      for(const Index* q = p_.adj_begin(c); q != p_.adj_end(c); ++q)
      {
        Axis_line l;
        if(fit_arm_axis(out, c, *q, x0, d0, l)) lines.push_back(l);
      }
      // Two points always make a straight line: lines of two are used only
      // where fewer than two arms give lines of three points or more.
      if(std::count_if(lines.begin(), lines.end(), [](const Axis_line& l) { return l.weight >= 2; }) >= 2)
        lines.erase(std::remove_if(lines.begin(), lines.end(), [](const Axis_line& l) { return l.weight < 2; }),
                    lines.end());
      double y[3];
      if(lines.size() == 1 && lines[0].weight >= 2)
      {
        if(!deepest_point_on_line(lines[0], x0, d0, y)) continue;
      }
      else if(lines.size() < 2 || !nearest_point_to_lines(lines, x0, y))
        continue;
      const double shift = length_between(y, x0);
      if(!(shift > 0.1 * d0 && shift <= 4 * d0) || !probe_.inside(y)) continue;
      const double dy = probe_.depth(y);
      if(!(dy >= (was_inside ? 0.95 : 0.5) * d0)) continue;
      bool meet = true;
      for(const Axis_line& l : lines) meet = meet && distance_to_line(y, l.m, l.u) <= 0.25 * dy;
      bool sees = true;
      for(const Index* q = p_.adj_begin(c); q != p_.adj_end(c); ++q)
        sees = sees && probe_.segment_inside(y, out.point(*q));
      if(!meet || !sees) continue;
      for(int j = 0; j < 3; ++j) placed[3 * std::size_t(c) + j] = y[j];
      moved.push_back(c);
    }
    for(Index c : moved) straighten_rings_beside(c, placed);
    out.xyz.swap(placed);
  }

  /// A thin tube that enters a thick body with no other arm (a tail on a
  /// blob): the piece between them, a band round the tube's base on the
  /// body's surface, has the tube on one side and the rest of the body on
  /// the other, and its level curves' centroid lies off both axes (on
  /// thin_tube_on_body remeshed at twice its edge length, 0.66 body radii
  /// above the body's axis and 0.38 to the side of the tube's). Its node
  /// goes where the tube's axis, carried on into the body, reaches the
  /// body's medial axis: the climb (Shape_probe::climb_to_medial_point())
  /// from the node's projection on the tube's axis line (fit_arm_axis()).
  /// A piece of degree 2 is such a band when one neighbour's mean local
  /// radius (`radius`, per piece) is over `step` times the other's, and its
  /// own over twice the thinner one's (not the tube's last ring). The node
  /// stays where it is if the point reached is outside, shallower than the
  /// node, more than a quarter of its depth off the line, or out of sight of
  /// a neighbour's node.
  void place_tube_bases_on_bodies(Refined_skeleton& out, const std::vector<double>& radius, double step = 3) const
  {
    std::vector<double> placed(out.xyz);
    for(Index c = 0; c < p_.size(); ++c)
    {
      if(p_.degree(c) != 2) continue;
      Index thin = p_.adj_begin(c)[0], thick = p_.adj_begin(c)[1];
      if(radius[thin] > radius[thick]) std::swap(thin, thick);
      if(!(radius[thick] > step * radius[thin] && radius[c] > 2 * radius[thin])) continue;
      const double* x0 = out.point(c);
      if(!probe_.inside(x0)) continue;
      const double d0 = probe_.depth(x0);
      Axis_line l;
      if(!fit_arm_axis(out, c, thin, x0, d0, l)) continue;
      double y[3], t = 0;
      for(int j = 0; j < 3; ++j) t += (x0[j] - l.m[j]) * l.u[j];
      for(int j = 0; j < 3; ++j) y[j] = l.m[j] + t * l.u[j];
      if(!probe_.climb_to_medial_point(y)) continue;
      const double dy = probe_.depth(y);
      if(!(dy >= d0) || !(distance_to_line(y, l.m, l.u) <= 0.25 * dy) ||
         !probe_.segment_inside(y, out.point(thin)) || !probe_.segment_inside(y, out.point(thick)))
        continue;
      for(int j = 0; j < 3; ++j) placed[3 * std::size_t(c) + j] = y[j];
    }
    out.xyz.swap(placed);
  }

  /// Where a junction's node can go to see the nodes `sights`: their
  /// geometric median (started from `start`) and, where an arm meets a
  /// tube at right angles (a ladder's T, whose median lies in the hollow
  /// of the corner), the point of each segment between two of them nearest
  /// to the others' centroid (to `start`, when there are only two).
  /// Appended to `out`.
  void sight_candidates(const std::vector<const double*>& sights, const double* start,
                        std::vector<std::array<double, 3> >& out) const
  {
    const std::size_t d = sights.size();
    std::array<double, 3> x = {start[0], start[1], start[2]};
    geometric_median(sights, x.data());
    out.push_back(x);
    for(std::size_t a = 0; a < d; ++a)
      for(std::size_t b = a + 1; b < d; ++b)
      {
        double others[3] = {0, 0, 0}, ab[3], t = 0, ab2 = 0;
        for(std::size_t i = 0; i < d; ++i)
          if(i != a && i != b)
            for(int j = 0; j < 3; ++j) others[j] += sights[i][j] / double(d - 2);
        if(d == 2) for(int j = 0; j < 3; ++j) others[j] = start[j];
        for(int j = 0; j < 3; ++j)
        {
          ab[j] = sights[b][j] - sights[a][j];
          t += (others[j] - sights[a][j]) * ab[j];
          ab2 += ab[j] * ab[j];
        }
        t = ab2 > 0 ? std::min(1., std::max(0., t / ab2)) : 0.;
        for(int j = 0; j < 3; ++j) x[j] = sights[a][j] + t * ab[j];
        out.push_back(x);
      }
  }

private:
  /// What a tube node's section in centre_on_cross_sections() is measured
  /// from, and what it gave: the same pieces (their identities, the
  /// neighbours in their order), the same node and neighbours' nodes and
  /// the same limit give the same section, to the last bit.
  struct Section_memo
  {
    std::uint64_t piece = 0, neighbour[2] = {0, 0};
    std::size_t degree = 0;
    double x[3] = {0, 0, 0}, a[3] = {0, 0, 0}, b[3] = {0, 0, 0}, limit = 0;
    bool has_section = false;
    double centroid[3] = {0, 0, 0}, axis[3] = {0, 0, 0};

    bool same_inputs(const Section_memo& o) const
    {
      if(piece != o.piece || degree != o.degree || limit != o.limit) return false;
      for(std::size_t i = 0; i < degree; ++i)
        if(neighbour[i] != o.neighbour[i]) return false;
      for(int d = 0; d < 3; ++d)
        if(x[d] != o.x[d] || a[d] != o.a[d] || b[d] != o.b[d]) return false;
      return true;
    }
  };

  // The inputs of tube node c's section (one or two neighbours).
  Section_memo section_inputs(const Refined_skeleton& out, const std::vector<double>& piece_radius, Index c) const
  {
    Section_memo m;
    m.piece = p_.identity(c);
    m.degree = p_.degree(c);
    for(std::size_t i = 0; i < m.degree; ++i) m.neighbour[i] = p_.identity(p_.adj_begin(c)[i]);
    const double* x = out.point(c);
    const double* a = out.point(p_.adj_begin(c)[0]);
    const double* b = m.degree == 2 ? out.point(p_.adj_begin(c)[1]) : x;
    for(int d = 0; d < 3; ++d) { m.x[d] = x[d]; m.a[d] = a[d]; m.b[d] = b[d]; }
    m.limit = 3 * piece_radius[c];
    return m;
  }

  // The memo's entry with the inputs of `key`, or null.
  const Section_memo* find_section(const Section_memo& key) const
  {
    auto less = [](const Section_memo& m, std::uint64_t piece) { return m.piece < piece; };
    for(auto it = std::lower_bound(section_memo_.begin(), section_memo_.end(), key.piece, less);
        it != section_memo_.end() && it->piece == key.piece; ++it)
      if(it->same_inputs(key)) return &*it;
    return nullptr;
  }

  /// The axis of the arm that leaves junction `c` through its neighbour
  /// `first`: the line fitted (principal direction) to the arm's first four
  /// ring nodes between 1.2 and 6 times `d0` from `x0`, before the next
  /// junction, weighted by their number minus one. False where they are
  /// fewer than two or not all within 0.15 `d0` of the line.
  bool fit_arm_axis(const Refined_skeleton& out, Index c, Index first, const double* x0, double d0,
                    Axis_line& l) const
  {
    std::vector<const double*> pts;
    Index prev = c, cur = first;
    for(int steps = 0; steps < 64 && cur != c; ++steps)
    {
      const double r = length_between(out.point(cur), x0);
      if(r > 6 * d0 || pts.size() == 4 || p_.degree(cur) > 2) break;
      if(r >= 1.2 * d0) pts.push_back(out.point(cur));
      if(p_.degree(cur) != 2) break;
      const Index next = p_.next_on_chain(cur, prev);
      prev = cur;
      cur = next;
    }
    return fit_axis_line(pts, 0.15 * d0, l);
  }

  /// Where only one arm of a junction gives a line (the others are short,
  /// a single node each: tube_junction_3's thick and short arms), the
  /// junction lies where that line, carried on into the junction, is
  /// deepest: `y`, the deepest inside of the points 0.05 `d0` apart within
  /// 4 `d0` of x0's projection on `l`. False unless it is deeper than that
  /// projection by 2% (on the arm's own axis the depth is flat).
  bool deepest_point_on_line(const Axis_line& l, const double* x0, double d0, double y[3]) const
  {
    double t0 = 0;
    for(int j = 0; j < 3; ++j) t0 += (x0[j] - l.m[j]) * l.u[j];
    double p[3], start = -1, best = -1;
    for(int i = -80; i <= 80; ++i)
    {
      const double t = t0 + 0.05 * d0 * double(i);
      for(int j = 0; j < 3; ++j) p[j] = l.m[j] + t * l.u[j];
      if(!probe_.inside(p)) continue;
      const double d = probe_.depth(p);
      if(i == 0) start = d;
      if(d > best)
      {
        best = d;
        for(int j = 0; j < 3; ++j) y[j] = p[j];
      }
    }
    return start >= 0 && best > 1.02 * start;
  }

  /// The ring nodes within two depths of junction `c`, just moved to
  /// `placed`, were cut across its fillet: along each arm, they go to the
  /// nearest point of the segment from the junction to the arm's first node
  /// beyond, unless that is within half a depth of the junction (a node
  /// behind it, on the arm it sat on), if that segment is inside.
  void straighten_rings_beside(Index c, std::vector<double>& placed) const
  {
    const double* y = &placed[3 * std::size_t(c)];
    const double reach = 2 * probe_.depth(y);
    for(const Index* q = p_.adj_begin(c); q != p_.adj_end(c); ++q)
    {
      std::vector<Index> near;
      Index prev = c, cur = *q;
      while(p_.degree(cur) == 2 && cur != c && length_between(&placed[3 * std::size_t(cur)], y) <= reach)
      {
        near.push_back(cur);
        const Index next = p_.next_on_chain(cur, prev);
        prev = cur;
        cur = next;
      }
      if(near.empty() || cur == c) continue;
      const double* z = &placed[3 * std::size_t(cur)];
      double u[3], uu = 0;
      for(int j = 0; j < 3; ++j)
      {
        u[j] = z[j] - y[j];
        uu += u[j] * u[j];
      }
      if(!(uu > 0) || !probe_.segment_inside(y, z)) continue;
      for(Index a : near)
      {
        double* p = &placed[3 * std::size_t(a)];
        double t = 0;
        for(int j = 0; j < 3; ++j) t += (p[j] - y[j]) * u[j];
        t = std::min(1., std::max(0., t / uu));
        if(t * std::sqrt(uu) < 0.25 * reach) continue;
        for(int j = 0; j < 3; ++j) p[j] = y[j] + t * u[j];
      }
    }
  }

  /// The point nearest to `points` in the sum of distances (Weiszfeld's
  /// iteration, 32 steps from `x`), into `x`.
  void geometric_median(const std::vector<const double*>& points, double x[3]) const
  {
    for(int it = 0; it < 32; ++it)
    {
      double sum[3] = {0, 0, 0}, w = 0;
      for(const double* p : points)
      {
        const double d = std::max(length_between(x, p), 1e-3 * mean_edge_);
        for(int j = 0; j < 3; ++j) sum[j] += p[j] / d;
        w += 1 / d;
      }
      for(int j = 0; j < 3; ++j) x[j] = sum[j] / w;
    }
  }

  const Surface_graph& g_;
  const Band_pieces& p_;
  const Shape_probe& probe_;
  double mean_edge_;
  bool parallel_;
  mutable std::vector<Section_memo> section_memo_;  // the last centring's sections, by piece identity
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
