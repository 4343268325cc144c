// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Straight stretches of a skeleton's axis: the line fitted to a few nodes
// along an arm, and the point where several such lines meet (a junction's
// centre, a bend's corner).

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_AXIS_LINES_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_AXIS_LINES_H

#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// A line through point `m` along the unit `u`, of weight `weight`.
struct Axis_line
{
  double m[3], u[3], weight;
};

/// The line fitted (principal direction, by power iteration from the chord
/// from the first point to the last) to `pts`, of weight their number minus
/// one. False where they are fewer than two, coincide, or are not all within
/// `tolerance` of the line.
inline bool fit_axis_line(const std::vector<const double*>& pts, double tolerance, Axis_line& l)
{
  if(pts.size() < 2) return false;
  l = {{0, 0, 0}, {0, 0, 0}, double(pts.size() - 1)};
  for(const double* p : pts)
    for(int j = 0; j < 3; ++j) l.m[j] += p[j] / double(pts.size());
  double cov[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for(const double* p : pts)
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) cov[i][j] += (p[i] - l.m[i]) * (p[j] - l.m[j]);
  for(int j = 0; j < 3; ++j) l.u[j] = pts.back()[j] - pts.front()[j];
  for(int it = 0; it < 32; ++it)
  {
    double w[3] = {0, 0, 0}, len = 0;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) w[i] += cov[i][j] * l.u[j];
    for(double y : w) len += y * y;
    len = std::sqrt(len);
    if(!(len > 0)) break;
    for(int j = 0; j < 3; ++j) l.u[j] = w[j] / len;
  }
  const double len = std::sqrt(l.u[0] * l.u[0] + l.u[1] * l.u[1] + l.u[2] * l.u[2]);
  if(!(len > 0)) return false;
  for(double& y : l.u) y /= len;
  for(const double* p : pts)
    if(!(distance_to_line(p, l.m, l.u) <= tolerance)) return false;
  return true;
}

/// The point `y` nearest to `lines` in weighted least squares, with a
/// weak pull to `x0` (which makes it x0's projection on parallel lines).
/// False if the system is not definite (not finite input).
inline bool nearest_point_to_lines(const std::vector<Axis_line>& lines, const double* x0, double y[3])
{
  const double pull = 0.01;
  double A[3][3] = {{pull, 0, 0}, {0, pull, 0}, {0, 0, pull}}, b[3] = {pull * x0[0], pull * x0[1], pull * x0[2]};
  for(const Axis_line& l : lines)
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
      {
        const double P = l.weight * ((i == j ? 1. : 0.) - l.u[i] * l.u[j]);
        A[i][j] += P;
        b[i] += P * l.m[j];
      }
  const auto det3 = [](const double M[3][3]) {
    return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
           M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  };
  const double det = det3(A);
  if(!(det > 0)) return false;
  for(int k = 0; k < 3; ++k)  // Cramer's rule
  {
    double M[3][3];
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) M[i][j] = j == k ? b[i] : A[i][j];
    y[k] = det3(M) / det;
  }
  return true;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
