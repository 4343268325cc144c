// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Eccentricity control of surface clustering (paper 3.2.2, Eq. 2).
//
// Interior_depth answers "how deep inside the shape is this point": the
// distance to the closest surface point, found with a CGAL AABB tree,
// signed by the outward normal of the closest triangle (negative outside).
// This is the paper's "back-facing triangles ignored" made exact for the
// closest triangle.
//
// Eccentric_acvd_energy is Eq. 2 made scale-invariant. Per cluster j with
// area W_j and centroid depth D_j:
//
//   E_j = ACVD_j + lambda * W_j^3 / (pi^2 * d_eff(D_j, e_j)^2),
//   e_j = epsilon * sqrt(W_j / pi),
//   d_eff = sqrt(D^2 + e^2)          inside (D >= 0),
//   d_eff = e^2 / sqrt(D^2 + e^2)    outside,
//
// Both terms have the dimension area * length^2, so the minimiser commutes
// with scaling and rigid motions. For a ring cluster around a tube of
// radius R the second term is about (2 pi w)^2 / R^2 times the first, and
// for a patch of the same area (whose centroid hugs the surface) it is far
// larger: rings win, as in the paper's Fig. 5. Depth is cached per cluster
// with its gradient and updated to first order between exact queries, as
// ALGORITHM.md suggests: one AABB query per cluster per sweep at most.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_ECCENTRICITY_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_ECCENTRICITY_H

#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <limits>
#include <list>
#include <memory>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

class Interior_depth
{
public:
  using K = CGAL::Simple_cartesian<double>;
  using Point = K::Point_3;
  using Triangle = K::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> >;

  /// `flip[t]` is true for triangles whose orientation points inwards.
  Interior_depth(const Surface_graph& g, const std::vector<char>& flip)
  {
    triangles_.reserve(g.triangles.size());
    normals_.reserve(3 * g.triangles.size());
    for(std::size_t t = 0; t < g.triangles.size(); ++t)
    {
      const auto& f = g.triangles[t];
      const double *p = g.point(f[0]), *q = g.point(f[1]), *r = g.point(f[2]);
      triangles_.emplace_back(Point(p[0], p[1], p[2]), Point(q[0], q[1], q[2]), Point(r[0], r[1], r[2]));
      double u[3], w[3], n[3];
      for(int k = 0; k < 3; ++k) { u[k] = q[k] - p[k]; w[k] = r[k] - p[k]; }
      n[0] = u[1] * w[2] - u[2] * w[1];
      n[1] = u[2] * w[0] - u[0] * w[2];
      n[2] = u[0] * w[1] - u[1] * w[0];
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const double s = (len > 0 ? 1. / len : 0.) * (flip.empty() || !flip[t] ? 1. : -1.);
      for(int k = 0; k < 3; ++k) normals_.push_back(n[k] * s);
    }
    if(!triangles_.empty())
    {
      tree_ = std::make_unique<Tree>(triangles_.begin(), triangles_.end());
      tree_->accelerate_distance_queries();
    }
  }

  bool empty() const { return triangles_.empty(); }

  /// Signed depth of `c` (positive inside) and its gradient. `hint` is the
  /// index of a nearby triangle or no_index; it is updated.
  double depth(const double c[3], double gradient[3], Index& hint) const
  {
    const Point q(c[0], c[1], c[2]);
    std::pair<Point, Iterator> hit;
    if(hint != no_index)
    {
      const Triangle& h = triangles_[hint];
      hit = tree_->closest_point_and_primitive(q, std::make_pair(h.vertex(0), triangles_.begin() + hint));
    }
    else
      hit = tree_->closest_point_and_primitive(q);
    const std::size_t t = std::size_t(hit.second - triangles_.begin());
    hint = Index(t);
    const double* n = &normals_[3 * t];
    double d[3] = {c[0] - hit.first.x(), c[1] - hit.first.y(), c[2] - hit.first.z()};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double side = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
    const double sign = side > 0 ? -1. : 1.;
    if(len > 0)
      for(int k = 0; k < 3; ++k) gradient[k] = sign * d[k] / len;
    else
      for(int k = 0; k < 3; ++k) gradient[k] = -n[k];
    return sign * len;
  }

  /// Whether `c` is strictly inside the closed surface: away from it and
  /// inside by the parity of ray crossings, voted over three rays (a ray
  /// that grazes an edge miscounts; two of three do not).
  bool is_strictly_inside(const double c[3]) const
  {
    if(empty()) return false;
    const Point q(c[0], c[1], c[2]);
    const double d2 = tree_->squared_distance(q);
    const CGAL::Bbox_3 box = tree_->bbox();
    const double diag2 = CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                         CGAL::square(box.zmax() - box.zmin());
    if(!(d2 > 1e-24 * diag2)) return false;
    static const double dirs[3][3] = {{0.5773, 0.5774, 0.5771}, {-0.8017, 0.2673, 0.5346}, {0.1231, -0.9847, 0.1231}};
    int votes = 0;
    for(const auto& d : dirs)
    {
      const K::Ray_3 ray(q, K::Vector_3(d[0], d[1], d[2]));
      votes += int(tree_->number_of_intersected_primitives(ray) % 2);
    }
    return votes >= 2;
  }

  /// First surface point hit by the ray from `p` along `dir`, if any, at a
  /// distance above `min_distance`.
  bool first_hit(const double p[3], const double dir[3], double min_distance, double out[3]) const
  {
    if(empty()) return false;
    const Point q(p[0], p[1], p[2]);
    const K::Ray_3 ray(q, K::Vector_3(dir[0], dir[1], dir[2]));
    std::vector<std::pair<K::Point_3, double> > hits;
    std::list<typename Tree::template Intersection_and_primitive_id<K::Ray_3>::Type> all;
    tree_->all_intersections(ray, std::back_inserter(all));
    double best = std::numeric_limits<double>::infinity();
    for(const auto& h : all)
    {
      const Point* pt = boost::get<Point>(&h.first);
      if(pt == nullptr) continue;
      const double d = std::sqrt(CGAL::squared_distance(q, *pt));
      if(d > min_distance && d < best) { best = d; out[0] = pt->x(); out[1] = pt->y(); out[2] = pt->z(); }
    }
    return best < std::numeric_limits<double>::infinity();
  }

private:
  std::vector<Triangle> triangles_;
  std::vector<double> normals_;
  std::unique_ptr<Tree> tree_;
};

/// Eq. 2, scale-invariant (see the file comment).
class Eccentric_acvd_energy
{
public:
  Eccentric_acvd_energy(const Interior_depth& depth, double lambda, double epsilon, double scale)
    : depth_(depth), lambda_(lambda), eps2_over_pi_(epsilon * epsilon / M_PI), scale_(scale)
  {}

  double tolerance() const { return 1e-12 * scale_; }

  void begin_sweep(const Lloyd_clustering& c)
  {
    const std::size_t k = c.number_of_clusters();
    if(cache_.size() != k) cache_.assign(k, Cache());
    if(lambda_ == 0 || depth_.empty()) return;
    for(Index j = 0; j < k; ++j)
    {
      Cache& e = cache_[j];
      double x[3];
      c.centroid(j, x);
      if(e.valid)
      {
        const double dx = x[0] - e.c[0], dy = x[1] - e.c[1], dz = x[2] - e.c[2];
        const double moved2 = dx * dx + dy * dy + dz * dz;
        const double e2 = eps2_over_pi_ * c.weight(j);
        const double reach = 0.2 * std::max(std::abs(e.D), std::sqrt(e2));
        if(moved2 <= reach * reach) continue;
      }
      e.D = depth_.depth(x, e.g, e.hint);
      for(int m = 0; m < 3; ++m) e.c[m] = x[m];
      e.valid = true;
    }
  }

  double delta(const Lloyd_clustering& c, Index v, Index a, Index b) const
  {
    double d = c.acvd_delta(v, a, b);
    if(lambda_ == 0 || depth_.empty()) return d;
    const auto& g = c.graph();
    const double w = g.weight[v];
    const double* x = g.point(v);
    d += term_change(c, a, w, x, -1.) + term_change(c, b, w, x, +1.);
    return d;
  }

  void moved(const Lloyd_clustering&, Index, Index, Index) {}

  /// The eccentricity term of cluster j as it is now.
  double term(const Lloyd_clustering& c, Index j) const
  {
    double x[3];
    c.centroid(j, x);
    return ecc(c.weight(j), current_depth(j, x));
  }

private:
  struct Cache
  {
    double c[3] = {0, 0, 0};
    double g[3] = {0, 0, 0};
    double D = 0;
    Index hint = no_index;
    bool valid = false;
  };

  double current_depth(Index j, const double x[3]) const
  {
    const Cache& e = cache_[j];
    return e.D + e.g[0] * (x[0] - e.c[0]) + e.g[1] * (x[1] - e.c[1]) + e.g[2] * (x[2] - e.c[2]);
  }

  double ecc(double W, double D) const
  {
    const double e2 = eps2_over_pi_ * W;
    const double s = D * D + e2;
    const double deff2 = D >= 0 ? s : e2 * e2 / s;
    return lambda_ * W * W * W / (M_PI * M_PI * deff2);
  }

  // Change of cluster j's term when a vertex of weight w at x leaves (sign
  // -1) or joins (+1) it.
  double term_change(const Lloyd_clustering& c, Index j, double w, const double* x, double sign) const
  {
    const double W = c.weight(j);
    const double Wn = W + sign * w;
    const double* S = c.weighted_sum(j);
    double cur[3], nxt[3];
    for(int k = 0; k < 3; ++k)
    {
      cur[k] = S[k] / W;
      nxt[k] = (S[k] + sign * w * x[k]) / Wn;
    }
    return ecc(Wn, current_depth(j, nxt)) - ecc(W, current_depth(j, cur));
  }

  const Interior_depth& depth_;
  double lambda_;
  double eps2_over_pi_;
  double scale_;
  std::vector<Cache> cache_;
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
