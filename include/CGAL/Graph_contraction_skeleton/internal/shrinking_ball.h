// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The largest ball inside the shape that touches a surface vertex: the
// shrinking ball (from a ball tangent at the vertex, each round shrinks it
// to pass through the surface point closest to its centre). The slicing
// measures arms' bases and tips with it (Level_set_slicing.h); a part of the
// shape that no node sees gets its branch's leaf at its centre
// (branches_for_blind_patches.h).

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SHRINKING_BALL_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_SHRINKING_BALL_H

#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// The unit inward normal of vertex v (the sum of its triangles' normals,
/// `triangle_flipped` per triangle as in Input_topology, empty for none);
/// false, and `n` unset, if that sum vanishes.
inline bool inward_normal(const Surface_graph& g, const std::vector<char>& triangle_flipped, Index v, double* n)
{
  n[0] = n[1] = n[2] = 0;
  for(Index i = g.triangle_begin[v]; i < g.triangle_begin[v + 1]; ++i)
  {
    const Index t = g.vertex_triangles[i];
    const auto& f = g.triangles[t];
    const double *p = g.point(f[0]), *q = g.point(f[1]), *s = g.point(f[2]);
    double u[3], w[3];
    for(int m = 0; m < 3; ++m) { u[m] = q[m] - p[m]; w[m] = s[m] - p[m]; }
    const double sign = !triangle_flipped.empty() && triangle_flipped[t] ? 1. : -1.;  // inwards
    n[0] += sign * (u[1] * w[2] - u[2] * w[1]);
    n[1] += sign * (u[2] * w[0] - u[0] * w[2]);
    n[2] += sign * (u[0] * w[1] - u[1] * w[0]);
  }
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if(!(len > 0)) return false;
  for(int m = 0; m < 3; ++m) n[m] /= len;
  return true;
}

/// The radius of the largest ball inside the shape that touches vertex v,
/// from a ball of radius `r` tangent at v along the unit inward normal
/// `inward`: each of at most `rounds` rounds shrinks it to pass through the
/// surface point closest to its centre (`closest(c, q, hint)`: that point q,
/// the search starting from triangle `hint` and setting it to q's), until
/// that point lies on its boundary. A closest point on a triangle of v or of
/// a neighbour is no obstacle: there the triangles are flat where the ball
/// is round (shrinking would halve r forever), or noise tilts v's normal
/// (elephant under 2% noise: a foot's end node moved by 2% of the
/// diagonal). Sets `centre`, if given, to the ball's centre.
template <class Closest>
double shrinking_ball(const Surface_graph& g, Index v, const double* inward, double r, const Closest& closest,
                      int rounds, double* centre = nullptr)
{
  const double* p = g.point(v);
  Index hint = no_index;
  for(int round = 0; round < rounds; ++round)
  {
    double c[3], q[3];
    for(int m = 0; m < 3; ++m) c[m] = p[m] + r * inward[m];
    closest(c, q, hint);
    if(length_between(c, q) >= (1 - 1e-3) * r) break;
    bool near_v = false;
    for(Index u : g.triangles[hint]) near_v = near_v || u == v || g.are_adjacent(u, v);
    if(near_v) break;
    double pq2 = 0, along = 0;
    for(int m = 0; m < 3; ++m)
    {
      pq2 += (q[m] - p[m]) * (q[m] - p[m]);
      along += (q[m] - p[m]) * inward[m];
    }
    if(!(along > 0)) break;
    const double shrunk = pq2 / (2 * along);
    if(!(shrunk < r)) break;
    r = shrunk;
  }
  if(centre != nullptr)
    for(int m = 0; m < 3; ++m) centre[m] = p[m] + r * inward[m];
  return r;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
