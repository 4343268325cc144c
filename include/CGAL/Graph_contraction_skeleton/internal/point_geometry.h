// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Distances between points, segments and lines given as three doubles.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_POINT_GEOMETRY_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_POINT_GEOMETRY_H

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// The distance from p to q.
inline double length_between(const double* p, const double* q)
{
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

/// The point at parameter t of the segment from a to b: a + t (b - a).
inline void along_segment(const double* a, const double* b, double t, double* p)
{
  for(int j = 0; j < 3; ++j) p[j] = a[j] + t * (b[j] - a[j]);
}

/// The distance from x to the segment from a to b.
inline double distance_to_segment(const double* x, const double* a, const double* b)
{
  double ab[3], ax[3], l2 = 0, t = 0;
  for(int j = 0; j < 3; ++j) { ab[j] = b[j] - a[j]; ax[j] = x[j] - a[j]; l2 += ab[j] * ab[j]; t += ab[j] * ax[j]; }
  t = l2 > 0 ? std::min(1., std::max(0., t / l2)) : 0.;
  double p[3];
  for(int j = 0; j < 3; ++j) p[j] = a[j] + t * ab[j];
  return length_between(x, p);
}

/// The distance from p to the line through m along the unit vector u.
inline double distance_to_line(const double* p, const double* m, const double* u)
{
  const double w[3] = {p[0] - m[0], p[1] - m[1], p[2] - m[2]};
  const double t = w[0] * u[0] + w[1] * u[1] + w[2] * u[2];
  double s = 0;
  for(int j = 0; j < 3; ++j) s += (w[j] - t * u[j]) * (w[j] - t * u[j]);
  return std::sqrt(s);
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
