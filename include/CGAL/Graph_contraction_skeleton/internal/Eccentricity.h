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

#include <CGAL/Graph_contraction_skeleton/internal/Closest_triangle_search.h>
#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Stopwatch.h>
#include <CGAL/Graph_contraction_skeleton/internal/parallel_for.h>
#include <CGAL/Graph_contraction_skeleton/internal/Surface_graph.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>


#include <algorithm>
#include <array>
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
  /// Triangles of zero area are left out of the tree.
  Interior_depth(const Surface_graph& g, const std::vector<char>& flip)
  {
    const std::size_t m = g.triangles.size();
    // Per kept triangle: its corners, and g's edge from corner k to k + 1.
    std::vector<std::array<Index, 3> > ids, edges;
    ids.reserve(m);
    edges.reserve(m);
    triangles_.reserve(m);
    normals_.reserve(3 * m);
    for(std::size_t t = 0; t < m; ++t)
    {
      std::array<Index, 3> f = g.triangles[t];
      std::array<Index, 3> e = g.triangle_edges[t];
      if(!flip.empty() && flip[t])
      {
        std::swap(f[1], f[2]);
        e = {e[2], e[1], e[0]};  // f0 -> f2 is edge 2, f2 -> f1 edge 1, f1 -> f0 edge 0
      }
      const double *p = g.point(f[0]), *q = g.point(f[1]), *r = g.point(f[2]);
      double n[3];
      cross(p, q, r, n);
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if(!(len > 0)) continue;
      triangles_.emplace_back(Point(p[0], p[1], p[2]), Point(q[0], q[1], q[2]), Point(r[0], r[1], r[2]));
      ids.push_back(f);
      edges.push_back(e);
      for(int k = 0; k < 3; ++k) normals_.push_back(n[k] / len);
    }
    compute_pseudo_normals(g, ids, edges);
    if(!triangles_.empty())
    {
      tree_ = std::make_unique<Tree>(triangles_.begin(), triangles_.end());
      tree_->build();  // now, not lazily: queries may run in parallel
      const CGAL::Bbox_3 box = tree_->bbox();
      for(int k = 0; k < 3; ++k)
        segment_margin_ = std::max(segment_margin_, 1e-9 * std::max(std::abs(box.min(k)), std::abs(box.max(k))));
      // Queries without a hint start from the nearest of these points: one
      // triangle corner in four is as good a start as all of them, and its
      // kd-tree is four times cheaper to build (0.2 s against 0.9 s for the
      // 3.3 million triangles of armadillo subdivided three times).
      std::vector<Tree::Point_and_primitive_id> hints;
      hints.reserve(triangles_.size() / 4 + 1);
      for(std::size_t t = 0; t < triangles_.size(); t += 4)
        hints.emplace_back(triangles_[t].vertex(0), triangles_.begin() + std::ptrdiff_t(t));
      tree_->accelerate_distance_queries(hints.begin(), hints.end());
    }
  }

  bool empty() const { return triangles_.empty(); }

  /// Signed depth of `c` (positive inside) and its gradient. `hint` is the
  /// index of a nearby triangle or no_index; it is updated. Within `flat` of
  /// the surface the direction to the closest point, and which of the
  /// triangles around a closest vertex is returned, are matters of rounding:
  /// there the depth is measured along the outward unit `normal` given by
  /// the caller instead.
  double depth(const double c[3], double gradient[3], Index& hint, double flat, const double normal[3]) const
  {
    double p[3];
    const std::size_t t = closest(c, p, hint);
    hint = Index(t);
    double edge_normal[3];
    const double* n = pseudo_normal(t, Point(p[0], p[1], p[2]), edge_normal);
    double d[3] = {c[0] - p[0], c[1] - p[1], c[2] - p[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double side = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
    if(len <= flat)
    {
      for(int k = 0; k < 3; ++k) gradient[k] = -normal[k];
      return -(d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2]);
    }
    const double sign = side > 0 ? -1. : 1.;
    for(int k = 0; k < 3; ++k) gradient[k] = sign * d[k] / len;
    return sign * len;
  }

  /// The point of the surface closest to `c`, into `out`.
  void closest_point(const double c[3], double out[3]) const { closest(c, out, no_index); }

  /// The same, started from triangle `hint` (the one found for a nearby
  /// query, or no_index), which is updated: a search that starts close to
  /// the answer skips the kd-tree and visits fewer boxes.
  void closest_point(const double c[3], double out[3], Index& hint) const { hint = Index(closest(c, out, hint)); }

  /// Whether `c` is strictly inside the closed surface: away from it and
  /// inside by the parity of ray crossings, voted over three rays (a ray
  /// that grazes an edge miscounts; two of three do not).
  bool is_strictly_inside(const double c[3]) const
  {
    if(empty()) return false;
    const Point q(c[0], c[1], c[2]);
    const CGAL::Bbox_3 box = tree_->bbox();
    const double diag2 = CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                         CGAL::square(box.zmax() - box.zmin());
    // On the surface: a triangle within 1e-12 of the diagonal. A tiny
    // sphere only meets the few boxes around c; a distance query would
    // search the whole ball out to the closest point.
    if(!(diag2 > 0) || tree_->do_intersect(K::Sphere_3(q, 1e-24 * diag2))) return false;
    static const double dirs[3][3] = {{0.5773, 0.5774, 0.5771}, {-0.8017, 0.2673, 0.5346}, {0.1231, -0.9847, 0.1231}};
    int votes = 0;
    for(int i = 0; i < 3; ++i)
    {
      const K::Ray_3 ray(q, K::Vector_3(dirs[i][0], dirs[i][1], dirs[i][2]));
      votes += int(tree_->number_of_intersected_primitives(ray) % 2);
      if(i == 1 && votes != 1) break;  // two rays that agree decide the vote
    }
    return votes >= 2;
  }

  /// Whether the segment from `a` to `b` meets the surface.
  bool crosses_surface(const double a[3], const double b[3]) const
  {
    if(empty()) return true;
    const K::Segment_3 s(Point(a[0], a[1], a[2]), Point(b[0], b[1], b[2]));
    return first_hit(s, [&s](Iterator it) { return CGAL::do_intersect(s, *it); });
  }

  /// Whether surface vertex `v`, at `pv`, is visible from `x`: the open
  /// segment (x, pv) meets no triangle except those incident to `v` and
  /// those that only touch it at `pv` (the definition of
  /// `evaluate_skeleton()`'s reliability). `x` is assumed inside. `clear`:
  /// the radius of a ball around `x` known to hold no surface point (see
  /// clear_radius()), or 0; the part of the segment inside it is not
  /// searched, which spares the tree's boxes that reach into the shape.
  bool sees(const double x[3], Index v, const double pv[3], double clear = 0) const
  {
    if(empty()) return false;
    const Point a(x[0], x[1], x[2]), b(pv[0], pv[1], pv[2]);
    Point start = a;
    if(clear > 0)
    {
      const double len = std::sqrt(CGAL::squared_distance(a, b));
      if(len > clear) start = a + (clear / len) * (b - a);
    }
    const K::Segment_3 s(start, b);
    return !first_hit(s, [&](Iterator it) {
      const Index* f = &corner_[3 * std::size_t(it - triangles_.begin())];
      if(f[0] == v || f[1] == v || f[2] == v) return false;
      if(!CGAL::do_intersect(s, *it)) return false;
      return !(it->has_on(b) && CGAL::orientation(it->vertex(0), it->vertex(1), it->vertex(2), a) != CGAL::COPLANAR);
    });
  }

  /// A radius around `x` within which there is no surface point, for
  /// sees(): a little less than the distance to the surface, so that
  /// rounding cannot put a triangle inside it; 0 without triangles.
  double clear_radius(const double x[3]) const
  {
    if(empty()) return 0;
    double p[3];
    closest(x, p, no_index);
    return clear_radius_at_depth(
      std::sqrt((x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) + (x[2] - p[2]) * (x[2] - p[2])));
  }
  /// clear_radius() of a point whose distance to the surface is `depth`.
  static double clear_radius_at_depth(double depth) { return 0.999 * depth; }

  /// First surface point hit by the ray from `p` along `dir`, if any, at a
  /// distance above `min_distance`.
  bool first_hit(const double p[3], const double dir[3], double min_distance, double out[3]) const
  {
    if(empty()) return false;
    const Point q(p[0], p[1], p[2]);
    const K::Ray_3 ray(q, K::Vector_3(dir[0], dir[1], dir[2]));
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
  // The closest surface point to c (into p) and its triangle, searched
  // from triangle `hint` or, without one, from the tree's kd-tree hint
  // (Closest_triangle_search.h).
  std::size_t closest(const double c[3], double p[3], Index hint) const
  {
    const Point q(c[0], c[1], c[2]);
    Closest_triangle_search<Tree, Triangle> search(q, triangles_, normals_);
    if(hint != no_index && std::size_t(hint) < triangles_.size())
      search.start_from(hint);
    else
      search.start_from(std::size_t(tree_->best_hint(q).second - triangles_.begin()));
    tree_->traversal_with_priority(q, search);
    for(int k = 0; k < 3; ++k) p[k] = search.point()[k];
    return search.triangle();
  }

  static void cross(const double* p, const double* q, const double* r, double n[3])
  {
    double u[3], w[3];
    for(int k = 0; k < 3; ++k) { u[k] = q[k] - p[k]; w[k] = r[k] - p[k]; }
    n[0] = u[1] * w[2] - u[2] * w[1];
    n[1] = u[2] * w[0] - u[0] * w[2];
    n[2] = u[0] * w[1] - u[1] * w[0];
  }

  static void normalize(double* n)
  {
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if(len > 0) for(int k = 0; k < 3; ++k) n[k] /= len;
  }

  // Angle-weighted pseudo-normals (Baerentzen and Aanaes 2005) of vertices
  // and edges: the sign of (q - p) . N at the closest point p is exact
  // whether p lies inside a triangle, on an edge or at a vertex.
  void compute_pseudo_normals(const Surface_graph& g, const std::vector<std::array<Index, 3> >& ids,
                              const std::vector<std::array<Index, 3> >& edges)
  {
    const std::size_t m = ids.size();
    vertex_normals_.assign(3 * g.number_of_vertices(), 0.);
    corner_.assign(3 * m, 0);
    twin_.assign(3 * m, no_index);
    // The kept triangles on each edge of g: at most two, as the input has
    // no edge used twice in the same direction. Edge k of t is g's edge
    // edges[t][k].
    std::vector<std::array<Index, 2> > on_edge(g.edge_ends.size(), {no_index, no_index});
    for(Index t = 0; t < m; ++t)
      for(int k = 0; k < 3; ++k)
      {
        const Index a = ids[t][k], b = ids[t][(k + 1) % 3], c = ids[t][(k + 2) % 3];
        corner_[3 * t + k] = a;
        double u[3], w[3];
        for(int j = 0; j < 3; ++j) { u[j] = g.point(b)[j] - g.point(a)[j]; w[j] = g.point(c)[j] - g.point(a)[j]; }
        const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        const double nw = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        const double cosine = nu > 0 && nw > 0 ? (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) / (nu * nw) : 1.;
        const double angle = std::acos(std::max(-1., std::min(1., cosine)));
        for(int j = 0; j < 3; ++j) vertex_normals_[3 * a + j] += angle * normals_[3 * t + j];
        auto& s = on_edge[edges[t][k]];
        s[s[0] == no_index ? 0 : 1] = t;
      }
    for(std::size_t v = 0; v < g.number_of_vertices(); ++v) normalize(&vertex_normals_[3 * v]);
    // The twin of edge a -> b of t: the other kept triangle on the edge if
    // it runs b -> a (none on a border, next to a dropped triangle, or where
    // the orientations disagree). The edge's normal is made from the two
    // faces' when a query needs it (pseudo_normal()): stored per triangle
    // edge, 9 doubles a triangle, they were the structure's largest array.
    for(Index t = 0; t < m; ++t)
      for(int k = 0; k < 3; ++k)
      {
        const Index a = ids[t][k], b = ids[t][(k + 1) % 3];
        const auto& s = on_edge[edges[t][k]];
        const Index o = s[0] == t ? s[1] : s[0];
        if(o != no_index && ((ids[o][0] == b && ids[o][1] == a) || (ids[o][1] == b && ids[o][2] == a) ||
                             (ids[o][2] == b && ids[o][0] == a)))
          twin_[3 * t + k] = o;
      }
  }

  // Segment queries (sees(), crosses_surface()) are most of the tree's
  // work on the visibility tests, and most of that is boxes: a slab test
  // with the segment's inverse direction made once, on boxes widened by
  // `margin` (1e-9 of the largest coordinate of the tree's box), rejects
  // only boxes the segment misses by more than rounding could account for.
  // The traversal stops at the first triangle for which `hit` (which does
  // the exact test) returns true. AABB_tree::traversal() and its traits'
  // interface (go_further(), intersection(), do_intersect() on a node) are
  // those of CGAL's own queries (CGAL/AABB_tree/internal/AABB_traversal_traits.h).
  template <class Hit>
  class First_hit_along_segment
  {
  public:
    First_hit_along_segment(const K::Segment_3& s, const Hit& hit, double margin) : hit_(hit), margin_(margin)
    {
      for(int k = 0; k < 3; ++k)
      {
        origin_[k] = s.source()[k];
        const double d = s.target()[k] - s.source()[k];
        flat_[k] = !(std::abs(d) > 1e-300);
        inverse_[k] = flat_[k] ? 0. : 1. / d;
      }
    }
    bool go_further() const { return !found_; }
    void intersection(const K::Segment_3&, const Primitive& p)
    {
      if(!found_ && hit_(p.id())) found_ = true;
    }
    template <class Node>
    bool do_intersect(const K::Segment_3&, const Node& node) const
    {
      const CGAL::Bbox_3& box = node.bbox();
      double t0 = 0, t1 = 1;
      for(int k = 0; k < 3; ++k)
      {
        const double lo = box.min(k) - margin_, hi = box.max(k) + margin_;
        if(flat_[k])
        {
          if(origin_[k] < lo || origin_[k] > hi) return false;
          continue;
        }
        double ta = (lo - origin_[k]) * inverse_[k], tb = (hi - origin_[k]) * inverse_[k];
        if(ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if(t0 > t1) return false;
      }
      return true;
    }
    bool found() const { return found_; }

  private:
    const Hit& hit_;
    double margin_;
    double origin_[3], inverse_[3];
    bool flat_[3];
    bool found_ = false;
  };

  template <class Hit>
  bool first_hit(const K::Segment_3& s, const Hit& hit) const
  {
    First_hit_along_segment<Hit> traversal(s, hit, segment_margin_);
    tree_->traversal(s, traversal);
    return traversal.found();
  }

  // The pseudo-normal at point p of triangle t: the face's, an edge's or a
  // vertex's, by p's barycentric coordinates. An edge's is written into
  // `edge_normal`: the unit sum of the face's normal and its twin's.
  const double* pseudo_normal(std::size_t t, const Point& p, double edge_normal[3]) const
  {
    const Triangle& tr = triangles_[t];
    const K::Vector_3 v0 = tr[1] - tr[0], v1 = tr[2] - tr[0], v2 = p - tr[0];
    const double d00 = v0 * v0, d01 = v0 * v1, d11 = v1 * v1, d20 = v2 * v0, d21 = v2 * v1;
    const double den = d00 * d11 - d01 * d01;
    if(!(den > 0)) return &normals_[3 * t];
    const double l1 = (d11 * d20 - d01 * d21) / den, l2 = (d00 * d21 - d01 * d20) / den;
    const double l[3] = {1 - l1 - l2, l1, l2};
    const double tiny = 1e-7;
    int zeros = 0, nonzero = 0, zero = 0;
    for(int k = 0; k < 3; ++k)
    {
      if(l[k] < tiny) { ++zeros; zero = k; }
      else nonzero = k;
    }
    if(zeros == 0) return &normals_[3 * t];
    if(zeros == 1)  // the edge opposite corner `zero`
    {
      const Index o = twin_[3 * t + (zero + 1) % 3];
      for(int j = 0; j < 3; ++j) edge_normal[j] = normals_[3 * t + j];
      if(o != no_index)
        for(int j = 0; j < 3; ++j) edge_normal[j] += normals_[3 * std::size_t(o) + j];
      normalize(edge_normal);
      return edge_normal;
    }
    return &vertex_normals_[3 * std::size_t(corner_[3 * t + nonzero])];
  }

  std::vector<Triangle> triangles_;
  std::vector<double> normals_;         // per kept triangle, unit, outward
  std::vector<Index> twin_;             // per kept triangle, 3 edges (corner k to k+1): the twin or no_index
  double segment_margin_ = 0;           // widening of the boxes for segment queries (First_hit_along_segment)
  std::vector<double> vertex_normals_;  // per vertex, angle-weighted
  std::vector<Index> corner_;           // per kept triangle, its 3 vertex ids
  std::unique_ptr<Tree> tree_;
};

/// Eq. 2, scale-invariant (see the file comment).
class Eccentric_acvd_energy
{
public:
  /// `vertex_normals`: 3 per vertex, unit, outward. The depth queries run
  /// in parallel when `parallel` is set; their wall time is added to
  /// `*query_time` when it is given.
  Eccentric_acvd_energy(const Interior_depth& depth, const std::vector<double>& vertex_normals, double lambda,
                        double epsilon, double scale, bool parallel = false, double* query_time = nullptr)
    : depth_(depth), vertex_normal_(vertex_normals), lambda_(lambda), eps2_over_pi_(epsilon * epsilon / M_PI),
      scale_(scale), parallel_(parallel), query_time_(query_time)
  {}

  double tolerance() const { return 1e-12 * scale_; }

  void begin_sweep(const Lloyd_clustering& c)
  {
    const std::size_t k = c.number_of_clusters();
    if(lambda_ == 0 || depth_.empty()) return;
    if(cache_.size() != k)
    {
      cache_.assign(k, Cache());
      normal_sum_.assign(3 * k, 0.);
      const auto& g = c.graph();
      for(Index v = 0; v < g.number_of_vertices(); ++v)
        for(int m = 0; m < 3; ++m) normal_sum_[3 * c.label(v) + m] += g.weight[v] * vertex_normal_[3 * v + m];
    }
    // A cluster's depth is queried again when its vertex set has changed
    // since the last query, on sweeps 0, 1, 2, 4, 8, ... (in between, the
    // first-order model serves): a combinatorial rule, so that the decisions
    // do not hinge on rounding, as a threshold on how far the centroid moved
    // would.
    leaving_vertex_ = no_index;
    const unsigned sweep = sweep_++;
    if(sweep > 2 && (sweep & (sweep - 1)) != 0) return;
    double unused = 0;
    Scoped_stopwatch watch(query_time_ != nullptr ? *query_time_ : unused);
    parallel_for(k, parallel_, 512, [&](std::size_t j) {
      Cache& e = cache_[j];
      if(e.valid && !e.changed) return;
      double x[3];
      c.centroid(Index(j), x);
      double nrm[3] = {normal_sum_[3 * j], normal_sum_[3 * j + 1], normal_sum_[3 * j + 2]};
      const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
      for(int m = 0; m < 3; ++m) nrm[m] = len > 0 ? nrm[m] / len : 0.;
      e.D = depth_.depth(x, e.g, e.hint, 0.1 * std::sqrt(eps2_over_pi_ * c.weight(Index(j))), nrm);
      for(int m = 0; m < 3; ++m) e.c[m] = x[m];
      e.valid = true;
      e.changed = false;
      e.term_known = false;
    });
  }

  /// Not const: it keeps the clusters' current terms and, while the
  /// candidates of one vertex are weighed, the change of the cluster it
  /// leaves.
  double delta(const Lloyd_clustering& c, Index v, Index a, Index b)
  {
    double d = c.acvd_delta(v, a, b);
    if(lambda_ == 0 || depth_.empty()) return d;
    const auto& g = c.graph();
    const double w = g.weight[v];
    const double* x = g.point(v);
    if(leaving_vertex_ != v)
    {
      leaving_change_ = term_change(c, a, w, x, -1.);
      leaving_vertex_ = v;
    }
    d += leaving_change_ + term_change(c, b, w, x, +1.);
    return d;
  }

  void moved(const Lloyd_clustering& c, Index v, Index a, Index b)
  {
    leaving_vertex_ = no_index;
    if(cache_.empty()) return;
    const double w = c.graph().weight[v];
    for(int m = 0; m < 3; ++m)
    {
      normal_sum_[3 * a + m] -= w * vertex_normal_[3 * v + m];
      normal_sum_[3 * b + m] += w * vertex_normal_[3 * v + m];
    }
    cache_[a].changed = true;
    cache_[b].changed = true;
    cache_[a].term_known = false;
    cache_[b].term_known = false;
  }

private:
  struct Cache
  {
    double c[3] = {0, 0, 0};
    double g[3] = {0, 0, 0};
    double D = 0;
    Index hint = no_index;
    bool valid = false;
    bool changed = false;
    bool term_known = false;  // whether `term` is the cluster's term as it is
    double term = 0;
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
  double term_change(const Lloyd_clustering& c, Index j, double w, const double* x, double sign)
  {
    const double W = c.weight(j);
    const double Wn = W + sign * w;
    const double* S = c.weighted_sum(j);
    double nxt[3];
    for(int k = 0; k < 3; ++k) nxt[k] = (S[k] + sign * w * x[k]) / Wn;
    return ecc(Wn, current_depth(j, nxt)) - current_term(c, j);
  }

  // Cluster j's term as it is, kept until j or its depth changes.
  double current_term(const Lloyd_clustering& c, Index j)
  {
    Cache& e = cache_[j];
    if(!e.term_known)
    {
      const double W = c.weight(j);
      const double* S = c.weighted_sum(j);
      const double cur[3] = {S[0] / W, S[1] / W, S[2] / W};
      e.term = ecc(W, current_depth(j, cur));
      e.term_known = true;
    }
    return e.term;
  }

  const Interior_depth& depth_;
  const std::vector<double>& vertex_normal_;
  std::vector<double> normal_sum_;  // per cluster: sum of weight * vertex normal
  unsigned sweep_ = 0;
  double lambda_;
  double eps2_over_pi_;
  double scale_;
  bool parallel_;
  double* query_time_;
  std::vector<Cache> cache_;
  Index leaving_vertex_ = no_index;  // delta()'s last vertex, if nothing moved since
  double leaving_change_ = 0;        // the change of that vertex's cluster as it leaves
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
