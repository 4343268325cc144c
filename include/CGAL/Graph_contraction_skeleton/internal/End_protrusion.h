// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Step 4 of the level-set slicing (Level_set_slicing.h) judges the ends of
// the skeleton of pieces: a bump, the outside of a bend, a tongue where two
// fronts met, or an arm. This is the measure it uses: how far an end's tip
// sticks out of the junction it hangs from, and the centre of its cap.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_END_PROTRUSION_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_END_PROTRUSION_H

#include <CGAL/Graph_contraction_skeleton/internal/Band_pieces.h>
#include <CGAL/Graph_contraction_skeleton/internal/Refined_skeleton.h>
#include <CGAL/Graph_contraction_skeleton/internal/Shape_probe.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>

#include <algorithm>
#include <functional>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// How far the tip of an end hanging from a junction sticks out of the
/// junction's largest ball and of the balls of the junction's other
/// neighbours' nodes, in the end's radius: the least over these balls of
/// the tip's distance to the centre minus the radius. The junction's ball
/// is centred at the deepest point climbed to from the junction's node
/// (or its centroid, or else its neighbours' nodes, where that is outside).
/// The end's radius is the radius of its cap's inscribed ball, or where
/// that is not found the largest of its local radii and its node's depth.
/// An end whose cap's centre lies within the largest of those three radii
/// of the skeleton's segments from the junction to its other neighbours
/// is a tongue along a tube: 0. Negative where it
/// does not apply (the neighbour is not a junction, no start point is
/// inside the shape, or the end has fewer than three vertices).
class End_protrusion
{
public:
  /// `value`: per vertex, the distance the bands cut; `radius`: its local
  /// radius; `make_nodes()`: the current pieces' nodes (Slice_nodes::
  /// at_level_curves()), called on first use unless `nodes` gives them (they
  /// must then outlive this object).
  End_protrusion(const Surface_graph& g, const Band_pieces& pieces, const Shape_probe& probe,
                 const std::vector<double>& value, const std::vector<double>& radius,
                 const std::function<Refined_skeleton()>& make_nodes, const Refined_skeleton* nodes = nullptr)
    : g_(g), pieces_(pieces), probe_(probe), make_nodes_(make_nodes), given_nodes_(nodes),
      tip_(pieces.size(), no_index), r_max_(pieces.size(), 0.), centroid_(3 * pieces.size(), 0.),
      centre_(3 * pieces.size(), 0.), centre_state_(pieces.size(), 0), node_inside_(pieces.size(), 0),
      members_(pieces.size(), 0.)
  {
    for(Index v = 0; v < g.number_of_vertices(); ++v)
    {
      const Index c = pieces.label(v);
      if(tip_[c] == no_index || value[v] > value[tip_[c]]) tip_[c] = v;
      r_max_[c] = std::max(r_max_[c], radius[v]);
      for(int j = 0; j < 3; ++j) centroid_[3 * c + j] += g.point(v)[j];
      members_[c] += 1;
    }
    for(Index c = 0; c < pieces.size(); ++c)
      for(int j = 0; j < 3; ++j) centroid_[3 * c + j] /= std::max(1., members_[c]);
  }

  /// The tip of piece `c`: its vertex farthest from the source.
  Index tip(Index c) const { return tip_[c]; }

  /// End `c` (one neighbour).
  double of(Index c) const
  {
    double J[3], r_arm;
    Index tip;
    return of(c, J, r_arm, tip);
  }
  /// Also gives the junction's centre, the end's radius and its tip.
  /// With `bend`, also whether the end is the outside of a bend rather
  /// than an arm (see below); with `has_cap`, whether the centre of the
  /// end's cap was found (else its radius is the wider one).
  double of(Index c, double J[3], double& r_arm, Index& tip, bool* bend = nullptr, bool* has_cap_out = nullptr) const
  {
    if(bend) *bend = false;
    if(has_cap_out) *has_cap_out = false;
    const Index b = *pieces_.adj_begin(c);
    // One or two vertices (a spike, the corner of a sliver) are no cap,
    // whatever their radius says.
    if(members_[c] < 3 || pieces_.degree(b) < 3 || !junction_centre(b, J)) return -1;
    const Refined_skeleton& nodes_ = nodes();
    double r_wide = r_max_[c];
    if(node_inside(c)) r_wide = std::max(r_wide, probe_.depth(nodes_.point(c)));
    r_arm = r_wide;
    tip = tip_[c];
    const double* t = g_.point(tip);
    double out = length_between(J, t) - probe_.depth(J);
    // Where two fronts met on a tube, a tongue's tip is on the surface
    // that the balls of the rings around already touch.
    for(const Index* p = pieces_.adj_begin(b); p != pieces_.adj_end(b); ++p)
      if(*p != c && node_inside(*p))
        out = std::min(out, length_between(nodes_.point(*p), t) - probe_.depth(nodes_.point(*p)));
    // The end's radius: that of its cap's inscribed ball where the cap's
    // centre is found. Its local radii can be those of the junction
    // (carried into a short arm from the body it leaves) or a fraction of
    // the arm's (an oblique patch of its cap); its node can lie in the
    // junction. They only bound the radius of a tongue, below.
    double X[3];
    const bool has_cap = cap_centre(c, t, J, r_arm, X);
    if(has_cap_out) *has_cap_out = has_cap;
    if(has_cap) r_wide = std::max(r_wide, probe_.depth(X));
    r_arm = has_cap ? probe_.depth(X) : r_wide;
    if(out < r_arm) return out / r_arm;
    // A tongue can also lie along a tube, away from the rings: the
    // centre of its cap is then on the tube's axis, which the skeleton
    // already follows (segments from the junction to its other neighbours).
    if(has_cap)
      for(const Index* p = pieces_.adj_begin(b); p != pieces_.adj_end(b); ++p)
        if(*p != c && distance_to_segment(X, J, nodes_.point(*p)) < r_wide) return 0;
    // The outside of a bend (a rail's corner) can stick out of the balls
    // of the junction next to it by a radius too, but its cap's centre is
    // the bend's, on their boundary; an arm's cap's centre lies beyond
    // them by about its radius (a stub two radii long: by one).
    if(has_cap && bend)
    {
      double beyond = length_between(X, J) - probe_.depth(J);
      for(const Index* p = pieces_.adj_begin(b); p != pieces_.adj_end(b); ++p)
        if(*p != c && node_inside(*p))
          beyond = std::min(beyond, length_between(nodes_.point(*p), X) - probe_.depth(nodes_.point(*p)));
      *bend = beyond < 0.5 * r_arm;
    }
    return out / r_arm;
  }

  /// The centre of the cap of end `c` at tip `t`: climbed to
  /// (Shape_probe::climb_to_medial_point()) from half the end's radius inside the tip,
  /// towards `J`, or where that start is outside (on a coarse mesh, the
  /// tip vertex can lie on the side of the cap, the junction's centre off
  /// the arm's axis), towards the end's node if that is inside. False if
  /// both starts are outside, or if the climb slid along an axis (it ends
  /// more than twice its depth from the tip).
  bool cap_centre(Index c, const double* t, const double* J, double r_arm, double X[3]) const
  {
    const auto start = [&](const double* towards_point) {
      const double towards = length_between(towards_point, t);
      if(!(towards > 0)) return false;
      for(int j = 0; j < 3; ++j)
        X[j] = t[j] + std::min(0.5 * r_arm, 0.5 * towards) * (towards_point[j] - t[j]) / towards;
      return probe_.inside(X);
    };
    if(!start(J) && !(node_inside(c) && start(nodes().point(c)))) return false;
    if(!probe_.climb_to_medial_point(X)) return false;
    return length_between(X, t) <= 2 * probe_.depth(X);
  }

private:
  /// The nodes of the current pieces, made on first use.
  const Refined_skeleton& nodes() const
  {
    if(given_nodes_) return *given_nodes_;
    if(!has_nodes_) { nodes_ = make_nodes_(); has_nodes_ = true; }
    return nodes_;
  }

  /// Whether piece `c`'s node is inside the shape, cached.
  bool node_inside(Index c) const
  {
    if(node_inside_[c] == 0) node_inside_[c] = probe_.inside(nodes().point(c)) ? 1 : 2;
    return node_inside_[c] == 1;
  }

  /// Cached per junction: 0 not yet computed, 1 found, 2 none.
  bool junction_centre(Index b, double J[3]) const
  {
    if(centre_state_[b] == 0) centre_state_[b] = find_junction_centre(b, &centre_[3 * std::size_t(b)]) ? 1 : 2;
    for(int j = 0; j < 3; ++j) J[j] = centre_[3 * std::size_t(b) + j];
    return centre_state_[b] == 1;
  }

  bool find_junction_centre(Index b, double J[3]) const
  {
    const Refined_skeleton& nodes_ = nodes();
    double best = -1;
    auto try_from = [&](const double* p) {
      double x[3] = {p[0], p[1], p[2]};
      if(!probe_.climb_to_medial_point(x, 2e-2)) return;
      const double d = probe_.depth(x);
      if(d > best) { best = d; for(int j = 0; j < 3; ++j) J[j] = x[j]; }
    };
    try_from(nodes_.point(b));
    if(best < 0) try_from(&centroid_[3 * std::size_t(b)]);
    if(best < 0)
      for(const Index* p = pieces_.adj_begin(b); p != pieces_.adj_end(b); ++p) try_from(nodes_.point(*p));
    return best >= 0;
  }

  const Surface_graph& g_;
  const Band_pieces& pieces_;
  const Shape_probe& probe_;
  std::function<Refined_skeleton()> make_nodes_;
  const Refined_skeleton* given_nodes_;
  mutable Refined_skeleton nodes_;
  mutable bool has_nodes_ = false;
  std::vector<Index> tip_;
  std::vector<double> r_max_, centroid_;
  mutable std::vector<double> centre_;
  mutable std::vector<char> centre_state_, node_inside_;
  std::vector<double> members_;  // vertices per piece
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
