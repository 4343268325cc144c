// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the level-set slicing asks of the shape itself: whether a point is
// inside, how deep it is, whether a segment stays inside, and the climb to
// the medial axis (the centre of a locally largest inscribed ball) from a
// point inside. The answers are remembered per point (Point_memo.h): the
// slicing asks again about the same nodes after every join of pieces.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SHAPE_PROBE_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SHAPE_PROBE_H

#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Point_memo.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>

#include <cmath>
#include <functional>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

class Shape_probe
{
public:
  /// `inside(p)`: whether p is strictly inside the shape; `closest(p, q, h)`:
  /// the surface point q closest to p, searched from triangle h (a nearby
  /// query's, or no_index) and setting h to q's; `crosses(a, b)`: whether
  /// the segment from a to b meets the surface; `sees(x, v, d)`: whether
  /// surface vertex v is visible from x, a point inside at depth d (its
  /// distance to the surface), by Interior_depth::sees().
  Shape_probe(const std::function<bool(const double*)>& inside,
              const std::function<void(const double*, double*, Index&)>& closest,
              const std::function<bool(const double*, const double*)>& crosses,
              const std::function<bool(const double*, Index, double)>& sees)
    : inside_(inside), closest_(closest), crosses_(crosses), sees_(sees)
  {}

  /// Whether p is strictly inside the shape (remembered: Point_memo.h).
  bool inside(const double* p) const
  {
    return inside_memo_.get(p, 0., [&]() { return char(inside_(p) ? 1 : 0); }) == 1;
  }

  /// The distance from p to the surface (remembered).
  double depth(const double* p) const
  {
    return depth_memo_.get(p, 0., [&]() {
      double q[3];
      Index hint = no_index;
      closest_(p, q, hint);
      return length_between(p, q);
    });
  }

  /// The surface point q closest to p (not remembered).
  void closest(const double* p, double* q) const
  {
    Index hint = no_index;
    closest_(p, q, hint);
  }
  /// The same, the search starting from triangle `hint` (a nearby query's,
  /// or no_index) and setting it to q's.
  void closest(const double* p, double* q, Index& hint) const { closest_(p, q, hint); }

  /// Whether the segment from `a` to `b` stays inside the shape.
  bool segment_inside(const double* a, const double* b) const
  {
    return inside(a) && inside(b) && !crosses_(a, b);
  }

  /// Whether surface vertex `v` is visible from `x`, a point known to be
  /// inside at depth `x_depth` (depth(x)), by the test of the visible
  /// mapping (Interior_depth::sees()), so that the mapping can take the
  /// answer over. It asks no memo, so several threads may call it at once.
  bool sees_vertex(const double* x, double x_depth, Index v) const { return sees_(x, v, x_depth); }

  /// Where tubes meet, the centre of the largest ball inside the shape is
  /// the junction: the climb steps away from the closest surface point, as
  /// long as it gets deeper (its steps, shorter than the depth, stay inside).
  /// `tolerance`: the climb stops when its step falls below that fraction
  /// of the depth. False (and x unchanged) if x is not inside the shape.
  /// Remembered per start and tolerance: after a join, the pieces it did
  /// not touch climb from where they did before.
  bool climb_to_medial_point(double* x, double tolerance = 1e-3) const
  {
    const Climb& c = climb_memo_.get(x, tolerance, [&]() {
      Climb r;
      for(int j = 0; j < 3; ++j) r.x[j] = x[j];
      r.reached = climb(r.x, tolerance);
      return r;
    });
    if(c.reached)
      for(int j = 0; j < 3; ++j) x[j] = c.x[j];
    return c.reached;
  }
  /// climb() within the plane through x orthogonal to the unit vector u.
  bool climb_in_plane(double* x, const double* u, double tolerance = 1e-3) const { return climb(x, tolerance, u); }

private:
  struct Climb
  {
    double x[3];   // where the climb ended
    bool reached;  // false: it started outside the shape
  };

  /// The climb itself (climb_to_medial_point() without the memo): steps
  /// away from the closest surface point while the depth grows. With `u`
  /// (a unit vector), within the plane through x orthogonal to it: towards
  /// the centre of the section's largest inscribed disc (climb_in_plane()),
  /// stopping where the closest surface point lies (nearly) along u.
  bool climb(double* x, double tolerance, const double* u = nullptr) const
  {
    if(!inside(x)) return false;
    // The step's direction, unnormalised, and its length.
    const auto away = [u](const double* p, const double* q, double* dir) {
      for(int j = 0; j < 3; ++j) dir[j] = p[j] - q[j];
      if(u != nullptr)
      {
        const double along = dir[0] * u[0] + dir[1] * u[1] + dir[2] * u[2];
        for(int j = 0; j < 3; ++j) dir[j] -= along * u[j];
      }
      return std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    };
    double q[3], dir[3];
    Index hint = no_index;  // each step starts its search from the last closest triangle
    closest_(x, q, hint);
    double d = length_between(x, q);
    double norm = away(x, q, dir);
    double step = 0.25 * d;
    for(int it = 0; it < 60 && step > tolerance * d && norm > 0.1 * d; ++it)
    {
      double y[3];
      for(int j = 0; j < 3; ++j) y[j] = x[j] + step * dir[j] / norm;
      double qy[3];
      Index hint_y = hint;
      closest_(y, qy, hint_y);
      const double dy = length_between(y, qy);
      // Steps are shorter than the depth, so y is inside like x: the ball
      // of radius d around x holds no surface point.
      if(dy > d)
      {
        for(int j = 0; j < 3; ++j) { x[j] = y[j]; q[j] = qy[j]; }
        d = dy;
        hint = hint_y;
        norm = away(x, q, dir);
      }
      else step *= 0.5;
    }
    return true;
  }

  std::function<bool(const double*)> inside_;
  std::function<void(const double*, double*, Index&)> closest_;
  std::function<bool(const double*, const double*)> crosses_;
  std::function<bool(const double*, Index, double)> sees_;
  mutable Point_memo<char> inside_memo_;
  mutable Point_memo<double> depth_memo_;
  mutable Point_memo<Climb> climb_memo_;
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
