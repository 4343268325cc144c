// generated_shapes.h -- test / benchmark shapes generated in code, with a known
// topology and a known ground-truth curve skeleton.
//
// Every function returns a gcs_test::Shape that holds
//   * a closed, 2-manifold, single-component, outward-oriented triangle mesh
//     (positive signed volume);
//   * the genus of that surface;
//   * the true curve skeleton as a set of sampled polylines, each sample with
//     the local tube radius;
//   * the number of degree-1 ends ("leaves") of the true skeleton.
//
// Conventions for the ground-truth skeleton:
//   * A polyline with a single sample is a point skeleton (sphere).
//   * A closed loop is stored with its last sample equal to its first one
//     (torus, trefoil_knot).
//   * tube_network() stores one polyline per graph edge, running from the
//     edge's first node to its second node; for a network of paths (curved
//     tubes, made of many short segments) one polyline per path, not per
//     segment. Polylines that meet at a node share that node's exact
//     coordinates as their first/last sample, so a test can rebuild the
//     skeleton graph by merging coincident end samples.
//   * The radius of every sample is its distance to the generated mesh (the
//     largest empty ball centred there): the tube radius along tubes (minus
//     the chordal error of the triangulation, 1-4 %; for tapered tubes the
//     linearly varying radius), the true local thickness at junctions.
//
// The parametric shapes (sphere, capsule, torus) are built vertex by vertex.
// The tube shapes are the zero level set of a smooth union of capsule and
// round-cone (tapered capsule) distance fields, meshed with CGAL's
// Surface_mesher (Delaunay refinement).
// The mesher is seeded with a fixed, computed set of surface points (instead
// of its random default seeding), its triangulation carries time stamps (so
// containers keyed by handles do not depend on memory addresses), and the
// output mesh is assembled in a fixed order: every run, in any program,
// produces the same mesh (checked bit-for-bit across processes and -O1/-O2). Every meshed shape is checked
// (closed, manifold, one component, Euler characteristic == 2 - 2 genus) and
// std::runtime_error is thrown if a check fails.
//
// ground_truth_catalogue() lists every tube shape with a ground-truth
// skeleton (name + generator, nothing meshed up front), and
// write_ground_truth() writes a shape's skeleton as text (format documented
// there).
//
// Header only; all functions are inline; no global state is read or changed.

#ifndef GCS_TEST_GENERATED_SHAPES_H
#define GCS_TEST_GENERATED_SHAPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_with_circumcenter_3.h>
#include <CGAL/Robust_circumcenter_traits_3.h>
#include <CGAL/Surface_mesh_cell_base_3.h>
#include <CGAL/Surface_mesh_default_criteria_3.h>
#include <CGAL/Surface_mesh_vertex_base_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/make_surface_mesh.h>
#include <CGAL/Implicit_surface_3.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#ifdef GCS_TEST_VERBOSE
#include <iostream>
#endif
#include <iomanip>
#include <limits>
#include <locale>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gcs_test {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

/// A sampled curve of the true skeleton, with the local tube radius per sample.
struct Polyline_truth {
  std::vector<K::Point_3> points;
  std::vector<double> radius;
};

struct Shape {
  std::string name;
  Mesh mesh;
  int genus = 0;
  std::vector<Polyline_truth> skeleton;
  int leaves = 0;  ///< number of degree-1 ends of the true skeleton
};

/// Topological summary of a mesh, used by the generators and by tests.
struct Mesh_topology {
  std::size_t vertices = 0, edges = 0, faces = 0;
  bool closed = false;
  bool manifold = false;          ///< no non-manifold vertex
  std::size_t components = 0;
  int euler = 0;                  ///< V - E + F
  int genus = -1;                 ///< (2 - euler) / 2 for a closed single component, else -1
  double volume = 0;              ///< signed volume (closed meshes only, else 0)
  double mean_edge = 0;           ///< mean edge length
};

inline Mesh_topology mesh_topology(const Mesh& m) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  Mesh_topology t;
  t.vertices = m.number_of_vertices();
  t.edges = m.number_of_edges();
  t.faces = m.number_of_faces();
  t.closed = CGAL::is_closed(m);
  // A vertex is manifold iff the fan walked around it from its halfedge
  // visits all halfedges pointing to it (one umbrella).
  {
    std::vector<std::size_t> in_count(m.number_of_vertices() + m.number_of_removed_vertices(), 0);
    for (Mesh::Halfedge_index h : m.halfedges()) ++in_count[std::size_t(m.target(h))];
    t.manifold = true;
    for (Mesh::Vertex_index v : m.vertices()) {
      std::size_t fan = 0;
      for (Mesh::Halfedge_index h : CGAL::halfedges_around_target(m.halfedge(v), m)) { (void)h; ++fan; }
      if (fan != in_count[std::size_t(v)]) { t.manifold = false; break; }
    }
  }
  Mesh copy = m;  // connected_components needs a property map we don't want to leave behind
  auto fcc = copy.add_property_map<Mesh::Face_index, std::size_t>("f:gcs_cc", 0).first;
  t.components = PMP::connected_components(copy, fcc);
  t.euler = int(t.vertices) - int(t.edges) + int(t.faces);
  if (t.closed && t.components == 1 && (2 - t.euler) % 2 == 0) t.genus = (2 - t.euler) / 2;
  if (t.closed) t.volume = PMP::volume(m);
  for (Mesh::Edge_index e : m.edges()) t.mean_edge += std::sqrt(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))));
  if (t.edges > 0) t.mean_edge /= double(t.edges);
  return t;
}

namespace internal {

using Point = K::Point_3;
using Vector = K::Vector_3;

constexpr double pi = 3.14159265358979323846;

/// Throws unless `m` is closed, manifold, connected, outward oriented and of genus `genus`.
inline void require_topology(const Mesh& m, int genus, const std::string& name) {
  Mesh_topology t = mesh_topology(m);
  std::string err;
  if (!CGAL::is_valid_polygon_mesh(m)) err += " invalid halfedge structure;";
  if (!t.closed) err += " not closed;";
  if (!t.manifold) err += " non-manifold vertex;";
  if (t.components != 1) err += " " + std::to_string(t.components) + " components;";
  if (t.euler != 2 - 2 * genus)
    err += " Euler characteristic " + std::to_string(t.euler) + " != " + std::to_string(2 - 2 * genus) + ";";
  if (!(t.volume > 0)) err += " non-positive volume;";
  if (!err.empty()) throw std::runtime_error("gcs_test::" + name + ":" + err);
}

/// Samples the segment [a,b] every ~`step` (both ends included, exactly
/// `a` and `b`). Radii are left at 0; see measure_radii().
inline Polyline_truth sample_segment(const Point& a, const Point& b, double step) {
  Polyline_truth pl;
  const double len = std::sqrt(CGAL::squared_distance(a, b));
  const int n = std::max(1, int(std::ceil(len / step - 1e-9)));
  for (int i = 0; i <= n; ++i) {
    if (i == 0) pl.points.push_back(a);
    else if (i == n) pl.points.push_back(b);
    else pl.points.push_back(a + (b - a) * (double(i) / n));
    pl.radius.push_back(0.0);
  }
  return pl;
}

/// Sets the radius of every skeleton sample to its distance to the mesh,
/// i.e. the radius of the largest empty ball centred at the sample. Along a
/// plain tube this is the tube radius (minus the tiny chordal error of the
/// triangulation, 1-4 % here); at junctions it is the real local thickness.
inline void measure_radii(Shape& sh) {
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  Tree tree(faces(sh.mesh).first, faces(sh.mesh).second, sh.mesh);
  tree.accelerate_distance_queries();
  for (Polyline_truth& pl : sh.skeleton) {
    pl.radius.resize(pl.points.size());
    for (std::size_t i = 0; i < pl.points.size(); ++i) pl.radius[i] = std::sqrt(tree.squared_distance(pl.points[i]));
  }
}

/// Signed distance field of a smooth union of tubes, blended with an
/// exponential smooth minimum:
///   f = m - k log(sum_g exp(-(d_g - m)/k)),  m = min_g d_g,
/// over the groups g of segments, where d_g = min_{i in g} d_i is the exact
/// distance to the (hard) union of the tubes of group g, and d_i the signed
/// distance to the tube of segment i:
///   * a capsule (r_a == r_b): d_i = distance(p, segment_i) - r_i;
///   * a round cone (r_a != r_b, radius varying linearly from r_a at the first
///     end to r_b at the second one): the exact distance to the convex hull of
///     the two end balls; on the axis it is minus the linearly interpolated
///     radius, so the tube radius varies linearly along the segment.
/// Negative inside. add() puts every segment in a group of its own (plain
/// union of capsules, as used by the straight-edge tube networks);
/// begin_group() + add_segment() chain the short segments of one curved path
/// into one group, so that the blend (which would otherwise inflate every
/// joint of the chain by k log 2) only acts between different paths. Away
/// from junctions only one term matters and f is the exact tube distance; near
/// a junction of n tubes the surface is inflated by at most k log n, which
/// produces a smooth fillet of size ~k in the concave creases.
/// Call finish() after the last add: it builds bounding spheres that let an
/// evaluation skip far groups (networks of >= 12 groups) and far blocks of
/// segments (groups of > 16 segments), only where the skipped part cannot
/// change the result: the value of f is the same with or without finish().
struct Capsule_union_field {
  std::vector<Point> a;
  std::vector<Vector> ab;
  std::vector<double> inv_len2, r;
  std::vector<double> r_b;                 ///< radius at the second end (== r for capsules)
  std::vector<double> len, sin_t, cos_t;   ///< round cones: length, (r - r_b) / len, sqrt(1 - sin_t^2)
  std::vector<std::size_t> group;          ///< group of each segment; groups are contiguous ranges
  std::vector<std::size_t> group_begin;    ///< first segment of each group
  double k = 0.05;

  /// Bounding sphere of a range of segments (with their tubes).
  struct Block { std::size_t begin, end; Point center; double radius; };
  std::vector<Block> group_sphere;         ///< per group; empty until finish()
  std::vector<std::vector<Block>> blocks;  ///< per group: blocks of 8 segments (long groups only)

  std::size_t groups() const { return group_begin.size(); }

  /// Adds a capsule of radius `radius` around [p,q], in a new group.
  void add(const Point& p, const Point& q, double radius) {
    begin_group();
    add_segment(p, q, radius, radius);
  }

  /// Starts a new group; the following add_segment() calls go into it.
  void begin_group() { group_begin.push_back(a.size()); }

  /// Adds the tube around [p,q] with radius `ra` at p and `rb` at q to the
  /// current group (|ra - rb| < |pq| unless ra == rb).
  void add_segment(const Point& p, const Point& q, double ra, double rb) {
    if (group_begin.empty()) begin_group();
    a.push_back(p);
    ab.push_back(q - p);
    const double l2 = ab.back().squared_length();
    inv_len2.push_back(l2 > 0 ? 1.0 / l2 : 0.0);
    r.push_back(ra);
    r_b.push_back(rb);
    const double l = std::sqrt(l2);
    const double s = ra == rb ? 0.0 : (ra - rb) / l;
    len.push_back(l);
    sin_t.push_back(s);
    cos_t.push_back(std::sqrt(std::max(0.0, 1 - s * s)));
    group.push_back(group_begin.size() - 1);
  }

  /// A sphere enclosing the tubes of segments [b, e) (slightly enlarged, so
  /// that the lower bound it gives survives rounding).
  Block bounding_sphere(std::size_t b, std::size_t e) const {
    CGAL::Bbox_3 bb = a[b].bbox();
    for (std::size_t i = b; i < e; ++i) bb += a[i].bbox() + (a[i] + ab[i]).bbox();
    const Point c((bb.xmin() + bb.xmax()) / 2, (bb.ymin() + bb.ymax()) / 2, (bb.zmin() + bb.zmax()) / 2);
    double rad = 0;
    for (std::size_t i = b; i < e; ++i)
      rad = std::max(rad, std::max(std::sqrt(CGAL::squared_distance(c, a[i])),
                                   std::sqrt(CGAL::squared_distance(c, a[i] + ab[i]))) +
                              std::max(r[i], r_b[i]));
    return Block{b, e, c, rad * (1 + 1e-9) + 1e-9};
  }

  /// Builds the bounding spheres of the groups and of blocks of 8 segments
  /// of groups with more than 16 segments.
  void finish() {
    constexpr std::size_t block_size = 8;
    group_sphere.clear();
    blocks.assign(groups(), std::vector<Block>());
    for (std::size_t g = 0; g < groups(); ++g) {
      const std::size_t gb = group_begin[g], ge = g + 1 < groups() ? group_begin[g + 1] : a.size();
      group_sphere.push_back(bounding_sphere(gb, ge));
      if (ge - gb <= 2 * block_size) continue;
      for (std::size_t b = gb; b < ge; b += block_size) blocks[g].push_back(bounding_sphere(b, std::min(ge, b + block_size)));
    }
  }

  double segment_distance(std::size_t i, const Point& p) const {
    const Vector ap = p - a[i];
    if (r_b[i] == r[i]) {  // capsule
      double t = (ap * ab[i]) * inv_len2[i];
      t = std::min(1.0, std::max(0.0, t));
      return std::sqrt((ap - t * ab[i]).squared_length()) - r[i];
    }
    // Round cone, in the half plane (x along the axis from a, y >= 0 away
    // from it): the surface is the line tangent to the two end circles, of
    // unit normal n = (y: cos_t, x: sin_t), between the tangency points
    // r n (at x = 0) and (L, 0) + r_b n; beyond them, the end spheres.
    const double ap2 = ap.squared_length();
    const double x = (ap * ab[i]) / len[i];
    const double y = std::sqrt(std::max(0.0, ap2 - x * x));
    const double along = cos_t[i] * x - sin_t[i] * y;  // coordinate along the tangent line
    if (along < 0) return std::sqrt(ap2) - r[i];
    if (along > cos_t[i] * len[i]) return std::sqrt((ap - ab[i]).squared_length()) - r_b[i];
    return cos_t[i] * y + sin_t[i] * x - r[i];
  }

  /// Exact distance to the union of the tubes of group g.
  double group_distance(std::size_t g, const Point& p) const {
    const std::size_t gb = group_begin[g], ge = g + 1 < groups() ? group_begin[g + 1] : a.size();
    double d = std::numeric_limits<double>::infinity();
    if (g >= blocks.size() || blocks[g].empty()) {
      for (std::size_t i = gb; i < ge; ++i) d = std::min(d, segment_distance(i, p));
      return d;
    }
    // Nearest block first, then only the blocks that may hold a closer
    // segment (the min does not depend on the order).
    const std::vector<Block>& bl = blocks[g];
    constexpr std::size_t local_n = 256;
    double lb_local[local_n];
    std::vector<double> lb_heap;
    double* lb = lb_local;
    if (bl.size() > local_n) { lb_heap.resize(bl.size()); lb = lb_heap.data(); }
    std::size_t best = 0;
    for (std::size_t j = 0; j < bl.size(); ++j) {
      lb[j] = std::sqrt(CGAL::squared_distance(p, bl[j].center)) - bl[j].radius;
      if (lb[j] < lb[best]) best = j;
    }
    for (std::size_t i = bl[best].begin; i < bl[best].end; ++i) d = std::min(d, segment_distance(i, p));
    for (std::size_t j = 0; j < bl.size(); ++j) {
      if (j == best || lb[j] >= d) continue;
      for (std::size_t i = bl[j].begin; i < bl[j].end; ++i) d = std::min(d, segment_distance(i, p));
    }
    return d;
  }

  double operator()(const Point& p) const {
    // Small fixed-size buffer avoids an allocation per evaluation for typical networks.
    constexpr std::size_t local_n = 64;
    double local[local_n];
    std::vector<double> heap;
    double* d = local;
    const std::size_t n = groups();
    if (n > local_n) { heap.resize(n); d = heap.data(); }
    // Terms further than 25 k above the minimum weigh < 1.4e-11 and are
    // dropped; the minimum itself contributes exp(0) = 1.
    const double cutoff = 25.0 * k;
    if (n >= 12 && group_sphere.size() == n) {
      // Many groups (after finish()): the group with the nearest bounding
      // sphere first; skip the groups whose bound shows that their term is
      // dropped anyway (d_g >= lower bound >= that distance + cutoff >= m +
      // cutoff). Same value as evaluating every group.
      std::size_t best = 0;
      for (std::size_t g = 0; g < n; ++g) {
        d[g] = std::sqrt(CGAL::squared_distance(p, group_sphere[g].center)) - group_sphere[g].radius;
        if (d[g] < d[best]) best = g;
      }
      const double d_best = group_distance(best, p);
      for (std::size_t g = 0; g < n; ++g)
        d[g] = g == best ? d_best
                         : d[g] >= d_best + cutoff ? std::numeric_limits<double>::infinity() : group_distance(g, p);
    } else {
      for (std::size_t g = 0; g < n; ++g) d[g] = group_distance(g, p);
    }
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < n; ++g) m = std::min(m, d[g]);
    double s = 0;
    bool min_seen = false;
    for (std::size_t g = 0; g < n; ++g) {
      if (d[g] == m && !min_seen) { min_seen = true; continue; }
      if (d[g] - m < cutoff) s += std::exp(-(d[g] - m) / k);
    }
    return s == 0 ? m : m - k * std::log1p(s);
  }
};

/// Finds a point of the zero level set of `f` on the ray from `inside`
/// (f < 0) along unit direction `dir`: march with `step` until f > 0, then
/// bisect. Returns false if no sign change is found within `max_dist`.
template <class F>
bool ray_to_surface(const F& f, const Point& inside, const Vector& dir, double step, double max_dist,
                    Point& out) {
  if (!(f(inside) < 0)) return false;
  double lo = 0, hi = -1;
  for (double t = step; t <= max_dist; t += step) {
    if (f(inside + t * dir) > 0) { hi = t; break; }
    lo = t;
  }
  if (hi < 0) return false;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (f(inside + mid * dir) < 0) lo = mid; else hi = mid;
  }
  out = inside + (0.5 * (lo + hi)) * dir;
  return true;
}

/// Two unit vectors orthogonal to unit vector `n` (and to each other).
inline std::pair<Vector, Vector> orthonormal_frame(const Vector& n) {
  Vector helper = std::abs(n.x()) < 0.6 ? Vector(1, 0, 0) : Vector(0, 1, 0);
  Vector u = CGAL::cross_product(n, helper);
  u = u / std::sqrt(u.squared_length());
  Vector v = CGAL::cross_product(n, u);
  return {u, v};
}

/// Adds a creation time stamp to a triangulation vertex or cell base.
/// Handles of elements with time stamps are ordered by creation time instead
/// of by memory address (CGAL's Compact_container / CC_iterator honour the
/// Has_timestamp tag), so the std::set / std::map containers keyed by handles
/// inside the Surface_mesher iterate in a reproducible order and the mesher
/// output does not depend on where malloc happened to put things.
template <class Base>
class With_time_stamp : public Base {
 public:
  using Has_timestamp = CGAL::Tag_true;
  using Base::Base;
  template <class TDS2>
  struct Rebind_TDS {
    using Other = With_time_stamp<typename Base::template Rebind_TDS<TDS2>::Other>;
  };
  std::size_t time_stamp() const { return time_stamp_; }
  void set_time_stamp(std::size_t ts) { time_stamp_ = ts; }

 private:
  std::size_t time_stamp_ = std::size_t(-1);
};

/// Same as CGAL::Surface_mesh_default_triangulation_3, plus time stamps.
using Surface_mesher_traits = CGAL::Robust_circumcenter_traits_3<K>;
using Deterministic_surface_mesher_triangulation = CGAL::Delaunay_triangulation_3<
    Surface_mesher_traits,
    CGAL::Triangulation_data_structure_3<
        With_time_stamp<CGAL::Surface_mesh_vertex_base_3<Surface_mesher_traits>>,
        With_time_stamp<CGAL::Delaunay_triangulation_cell_base_with_circumcenter_3<
            Surface_mesher_traits, CGAL::Surface_mesh_cell_base_3<Surface_mesher_traits>>>>>;

/// Meshes the zero level set of `field` with CGAL's Surface_mesher.
/// `seeds` are points on the surface, at least one on every part of it; the
/// mesher starts from them (no random initial points), which makes the run
/// deterministic and guarantees that thin parts are not missed.
/// `center`/`radius` describe a sphere enclosing the whole surface.
template <class Field>
Mesh mesh_implicit(const Field& field, const std::vector<Point>& seeds, const Point& center,
                   double radius, double cell) {
  using Tr = Deterministic_surface_mesher_triangulation;
  using C2t3 = CGAL::Complex_2_in_triangulation_3<Tr>;
  using GT = Tr::Geom_traits;
  using Function = std::function<GT::FT(GT::Point_3)>;
  using Surface = CGAL::Implicit_surface_3<GT, Function>;

  Tr tr;
  C2t3 c2t3(tr);
  tr.insert(seeds.begin(), seeds.end());

  Function fn = [&field](GT::Point_3 p) { return GT::FT(field(p)); };
  // error_bound is relative to the bounding radius: precision of the
  // bisection that puts refinement points on the surface.
  Surface surface(fn, GT::Sphere_3(center, radius * radius), 1e-6);

  // Criteria: minimum facet angle 30 deg; radius of the surface Delaunay ball
  // of every facet <= 0.75 cell (measured: mean edge length ~= cell);
  // distance between facet circumcenter and ball center <= 0.06 cell
  // (refines the strongly curved fillets at junctions).
  CGAL::Surface_mesh_default_criteria_3<Tr> criteria(30., 0.75 * cell, 0.06 * cell);
  CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_tag(), 0 /* no random points */);

  // Assemble the mesh in triangulation order (deterministic), then orient.
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  {
    // Vertex numbering: order of first use while scanning facets in
    // triangulation order (the map is only used for look-ups).
    std::map<Tr::Vertex_handle, std::size_t> id;
    for (auto fit = tr.finite_facets_begin(); fit != tr.finite_facets_end(); ++fit) {
      if (!fit->first->is_facet_on_surface(fit->second)) continue;
      std::array<std::size_t, 3> tri;
      for (int j = 0; j < 3; ++j) {
        Tr::Vertex_handle vh = fit->first->vertex(tr.vertex_triple_index(fit->second, j));
        auto ins = id.emplace(vh, points.size());
        if (ins.second) points.push_back(vh->point());
        tri[j] = ins.first->second;
      }
      triangles.push_back(tri);
    }
  }
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (!PMP::orient_polygon_soup(points, triangles))
    throw std::runtime_error("gcs_test: meshed surface is not an orientable manifold");
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, m);
  if (CGAL::is_closed(m) && PMP::volume(m) < 0) PMP::reverse_face_orientations(m);
  return m;
}

}  // namespace internal

// ---------------------------------------------------------------------------
// Sphere: icosahedron subdivided `subdivisions` times (each triangle split in
// 4), vertices projected on the sphere of radius `radius` centred at the
// origin. 10*4^s + 2 vertices. Genus 0. The curve skeleton of a sphere is
// degenerate: a single point (the centre), stored as one polyline with one
// sample (radius ~= `radius`). No leaves.
// ---------------------------------------------------------------------------
inline Shape sphere(double radius = 1, int subdivisions = 3) {
  using namespace internal;
  if (!(radius > 0) || subdivisions < 0) throw std::invalid_argument("gcs_test::sphere: bad parameters");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vector> pts = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                             {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                             {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vector& v : pts) v = v / std::sqrt(v.squared_length());
  std::vector<std::array<int, 3>> tris = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  // Make every base face point outward (normal . centroid > 0).
  for (auto& f : tris) {
    Vector n = CGAL::cross_product(pts[f[1]] - pts[f[0]], pts[f[2]] - pts[f[0]]);
    if (n * (pts[f[0]] + pts[f[1]] + pts[f[2]]) < 0) std::swap(f[1], f[2]);
  }
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int i, int j) {
      std::pair<int, int> key(std::min(i, j), std::max(i, j));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      Vector v = pts[i] + pts[j];
      pts.push_back(v / std::sqrt(v.squared_length()));
      mid.emplace(key, int(pts.size()) - 1);
      return int(pts.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    next.reserve(tris.size() * 4);
    for (const auto& f : tris) {
      int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    tris.swap(next);
  }
  Shape sh;
  sh.name = "sphere";
  std::vector<Mesh::Vertex_index> vs;
  for (const Vector& v : pts) vs.push_back(sh.mesh.add_vertex(CGAL::ORIGIN + radius * v));
  for (const auto& f : tris) sh.mesh.add_face(vs[f[0]], vs[f[1]], vs[f[2]]);
  sh.genus = 0;
  sh.leaves = 0;
  sh.skeleton.push_back(Polyline_truth{{Point(0, 0, 0)}, {0.0}});
  require_topology(sh.mesh, sh.genus, sh.name);
  measure_radii(sh);
  return sh;
}

// ---------------------------------------------------------------------------
// Capsule: cylinder of radius `radius` along the z axis, closed by two
// hemispheres. `length` is the distance between the two hemisphere centres,
// (0,0,-length/2) and (0,0,length/2); the overall extent along z is
// length + 2 radius. `resolution` vertices per ring; each hemisphere has
// resolution/4 latitude steps and the cylinder is split in rings spaced like
// the ring edges (near-square quads). Genus 0. The true skeleton is the
// segment between the hemisphere centres (the medial axis of the capsule),
// sampled about every ring edge, radius ~= `radius`; 2 leaves.
// ---------------------------------------------------------------------------
inline Shape capsule(double length = 4, double radius = 0.5, int resolution = 32) {
  using namespace internal;
  if (!(length > 0) || !(radius > 0) || resolution < 3)
    throw std::invalid_argument("gcs_test::capsule: bad parameters");
  const int nu = resolution;
  const int nlat = std::max(2, resolution / 4);  // steps from pole to equator
  const double ring_edge = 2 * pi * radius / nu;
  const int ncyl = std::max(1, int(std::lround(length / ring_edge)));
  const double h = length / 2;

  // Profile rings from top to bottom: (rho, z).
  std::vector<std::pair<double, double>> rings;
  for (int k = 1; k <= nlat; ++k) {  // top hemisphere, pole excluded, equator included
    const double phi = (pi / 2) * k / nlat;
    rings.emplace_back(radius * std::sin(phi), h + radius * std::cos(phi));
  }
  for (int k = 1; k < ncyl; ++k) rings.emplace_back(radius, h - length * k / ncyl);  // cylinder
  for (int k = nlat; k >= 1; --k) {  // bottom hemisphere, equator included
    const double phi = (pi / 2) * k / nlat;
    rings.emplace_back(radius * std::sin(phi), -h - radius * std::cos(phi));
  }

  Shape sh;
  sh.name = "capsule";
  Mesh& m = sh.mesh;
  const Mesh::Vertex_index top = m.add_vertex(Point(0, 0, h + radius));
  std::vector<std::vector<Mesh::Vertex_index>> ring_v;
  for (const auto& rz : rings) {
    std::vector<Mesh::Vertex_index> ring;
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * pi * i / nu;
      ring.push_back(m.add_vertex(Point(rz.first * std::cos(u), rz.first * std::sin(u), rz.second)));
    }
    ring_v.push_back(ring);
  }
  const Mesh::Vertex_index bottom = m.add_vertex(Point(0, 0, -h - radius));
  // Parameter directions: +i is counter-clockwise around z, +k goes down. The
  // order (k,i) -> (k+1,i) -> (k+1,i+1) is counter-clockwise seen from outside.
  for (int i = 0; i < nu; ++i) {
    const int j = (i + 1) % nu;
    m.add_face(top, ring_v.front()[i], ring_v.front()[j]);
    for (std::size_t k = 0; k + 1 < ring_v.size(); ++k) {
      m.add_face(ring_v[k][i], ring_v[k + 1][i], ring_v[k + 1][j]);
      m.add_face(ring_v[k][i], ring_v[k + 1][j], ring_v[k][j]);
    }
    m.add_face(ring_v.back()[i], bottom, ring_v.back()[j]);
  }
  sh.genus = 0;
  sh.leaves = 2;
  sh.skeleton.push_back(sample_segment(Point(0, 0, -h), Point(0, 0, h), ring_edge));
  require_topology(m, sh.genus, sh.name);
  measure_radii(sh);
  return sh;
}

// ---------------------------------------------------------------------------
// Torus: tube of radius r around the circle of radius R in the z = 0 plane,
// centred at the origin; nu samples around the big circle, nv around the
// tube. Genus 1. The true skeleton is the central circle (closed polyline of
// nu + 1 samples, last == first), radius ~= r; no leaves.
// ---------------------------------------------------------------------------
inline Shape torus(double R = 2, double r = 0.5, int nu = 64, int nv = 24) {
  using namespace internal;
  if (!(r > 0) || !(R > r) || nu < 3 || nv < 3) throw std::invalid_argument("gcs_test::torus: bad parameters");
  Shape sh;
  sh.name = "torus";
  Mesh& m = sh.mesh;
  std::vector<Mesh::Vertex_index> vs(std::size_t(nu) * nv);
  auto id = [nv](int i, int j) { return std::size_t(i) * nv + j; };
  for (int i = 0; i < nu; ++i) {
    const double u = 2 * pi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double v = 2 * pi * j / nv;
      const double rho = R + r * std::cos(v);
      vs[id(i, j)] = m.add_vertex(Point(rho * std::cos(u), rho * std::sin(u), r * std::sin(v)));
    }
  }
  // dP/du x dP/dv is the outward normal, so (i,j) -> (i+1,j) -> (i+1,j+1) is
  // counter-clockwise seen from outside.
  for (int i = 0; i < nu; ++i) {
    const int i1 = (i + 1) % nu;
    for (int j = 0; j < nv; ++j) {
      const int j1 = (j + 1) % nv;
      m.add_face(vs[id(i, j)], vs[id(i1, j)], vs[id(i1, j1)]);
      m.add_face(vs[id(i, j)], vs[id(i1, j1)], vs[id(i, j1)]);
    }
  }
  sh.genus = 1;
  sh.leaves = 0;
  Polyline_truth circle;
  for (int i = 0; i <= nu; ++i) {
    const double u = 2 * pi * (i % nu) / nu;
    circle.points.push_back(Point(R * std::cos(u), R * std::sin(u), 0));
    circle.radius.push_back(0.0);
  }
  sh.skeleton.push_back(circle);
  require_topology(m, sh.genus, sh.name);
  measure_radii(sh);
  return sh;
}

namespace internal {

/// A tube network as the mesher sees it: straight segments (graph edges
/// `edges`, with the tube radius at their first and second node) between
/// points (graph nodes), grouped into paths. paths[p] lists the segments of
/// path p in order, each oriented along the path (the second node of one is
/// the first node of the next). The segments of one path form one group of
/// the field (exact union, no blend between them) and one ground-truth
/// polyline; different paths are blended.
struct Segment_network {
  std::vector<Point> nodes;
  std::vector<std::pair<int, int>> edges;
  std::vector<std::pair<double, double>> radius;
  std::vector<std::vector<int>> paths;
};

/// Meshes a Segment_network; see tube_network() for the conventions.
inline Shape mesh_tube_network(const Segment_network& net, double cell) {
  const std::vector<Point>& nodes = net.nodes;
  const std::vector<std::pair<int, int>>& edges = net.edges;
  if (nodes.empty() || edges.empty() || net.radius.size() != edges.size() || !(cell > 0))
    throw std::invalid_argument("gcs_test::tube_network: bad sizes or cell");
  const int nv = int(nodes.size());
  std::vector<int> degree(nodes.size(), 0);
  std::vector<int> parent(nodes.size());
  for (int i = 0; i < nv; ++i) parent[i] = i;
  auto find = [&parent](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  double rmin = std::numeric_limits<double>::infinity(), rmax = 0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const int a = edges[e].first, b = edges[e].second;
    const double ra = net.radius[e].first, rb = net.radius[e].second;
    if (a < 0 || b < 0 || a >= nv || b >= nv || a == b || !(ra > 0) || !(rb > 0))
      throw std::invalid_argument("gcs_test::tube_network: bad edge " + std::to_string(e));
    const double len = std::sqrt(CGAL::squared_distance(nodes[a], nodes[b]));
    if (!(len > 0) || (ra != rb && !(std::abs(ra - rb) < len)))
      throw std::invalid_argument("gcs_test::tube_network: edge " + std::to_string(e) +
                                  " has zero length or |r_first - r_second| >= its length");
    ++degree[a];
    ++degree[b];
    parent[find(a)] = find(b);
    rmin = std::min(rmin, std::min(ra, rb));
    rmax = std::max(rmax, std::max(ra, rb));
  }
  int components = 0;
  for (int i = 0; i < nv; ++i) {
    if (degree[i] == 0) throw std::invalid_argument("gcs_test::tube_network: isolated node");
    if (find(i) == i) ++components;
  }
  if (components != 1) throw std::invalid_argument("gcs_test::tube_network: graph is not connected");
  {
    std::vector<int> uses(edges.size(), 0);
    for (const std::vector<int>& path : net.paths) {
      if (path.empty()) throw std::invalid_argument("gcs_test::tube_network: empty path");
      for (std::size_t j = 0; j < path.size(); ++j) {
        if (path[j] < 0 || path[j] >= int(edges.size()) || ++uses[path[j]] != 1 ||
            (j > 0 && edges[path[j - 1]].second != edges[path[j]].first))
          throw std::invalid_argument("gcs_test::tube_network: bad path");
      }
    }
    if (std::count(uses.begin(), uses.end(), 1) != std::ptrdiff_t(edges.size()))
      throw std::invalid_argument("gcs_test::tube_network: an edge is on no path");
  }

  Shape sh;
  sh.name = "tube_network";
  sh.genus = int(edges.size()) - nv + 1;
  sh.leaves = int(std::count(degree.begin(), degree.end(), 1));

  Capsule_union_field field;
  field.k = 0.25 * rmin;
  for (const std::vector<int>& path : net.paths) {
    field.begin_group();
    for (int e : path) field.add_segment(nodes[edges[e].first], nodes[edges[e].second], net.radius[e].first, net.radius[e].second);
  }
  field.finish();

  // Enclosing sphere: around the node bounding box, with room for the tubes.
  CGAL::Bbox_3 bb = nodes.front().bbox();
  for (const Point& p : nodes) bb += p.bbox();
  const Point center((bb.xmin() + bb.xmax()) / 2, (bb.ymin() + bb.ymax()) / 2, (bb.zmin() + bb.zmax()) / 2);
  double bound = 0;
  for (const Point& p : nodes) bound = std::max(bound, std::sqrt(CGAL::squared_distance(p, center)));
  bound += 2 * rmax + 2 * field.k + cell;

  // Seeds: on every path, rings of 6 surface points, found by shooting rays
  // from the axis (perpendicular to the local segment), about one ring per
  // smallest tube diameter of the path, spread evenly along its length, plus
  // one point on every free end cap. `twist` rotates the rings (golden-angle
  // steps between rings and paths avoid symmetric, co-spherical seed sets,
  // i.e. Delaunay degeneracies).
  auto make_seeds = [&](double twist) {
    std::vector<Point> seeds;
    for (std::size_t e = 0; e < net.paths.size(); ++e) {
      const std::vector<int>& path = net.paths[e];
      std::vector<double> seg_len(path.size());
      double total = 0, rpath = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < path.size(); ++j) {
        seg_len[j] = std::sqrt(CGAL::squared_distance(nodes[edges[path[j]].first], nodes[edges[path[j]].second]));
        total += seg_len[j];
        rpath = std::min(rpath, std::min(net.radius[path[j]].first, net.radius[path[j]].second));
      }
      const int stations = std::max(1, int(std::ceil(total / (2 * rpath))));
      for (int st = 0; st < stations; ++st) {
        // Segment j of the path and position u in it at the station.
        const double f = (st + 0.5) / stations;
        std::size_t j = 0;
        double u = f;
        if (path.size() > 1) {
          const double target = f * total;
          double before = 0;
          while (j + 1 < path.size() && before + seg_len[j] < target) before += seg_len[j++];
          u = std::min(1.0, std::max(0.0, (target - before) / seg_len[j]));
        }
        const Point& a = nodes[edges[path[j]].first];
        const Point& b = nodes[edges[path[j]].second];
        const double ra = net.radius[path[j]].first, rb = net.radius[path[j]].second;
        const Vector dir = (b - a) / seg_len[j];
        const auto frame = orthonormal_frame(dir);
        const Point c = a + (b - a) * u;
        const double r = ra + (rb - ra) * u;
        for (int k = 0; k < 6; ++k) {
          const double ang = 2 * pi * k / 6 + 2.399963 * st + 0.7 * double(e) + twist;
          const Vector ray = std::cos(ang) * frame.first + std::sin(ang) * frame.second;
          Point q;
          if (ray_to_surface(field, c, ray, 0.25 * r, 2 * bound, q)) seeds.push_back(q);
        }
      }
      for (int end = 0; end < 2; ++end) {
        const int e_end = end == 0 ? path.front() : path.back();
        const std::size_t j_end = end == 0 ? 0 : path.size() - 1;
        const int node = end == 0 ? edges[e_end].first : edges[e_end].second;
        if (degree[node] != 1) continue;
        const Vector dir = (nodes[edges[e_end].second] - nodes[edges[e_end].first]) / seg_len[j_end];
        const double r = end == 0 ? net.radius[e_end].first : net.radius[e_end].second;
        Point q;
        if (ray_to_surface(field, nodes[node], end == 0 ? -dir : dir, 0.25 * r, 2 * bound, q))
          seeds.push_back(q);
      }
    }
    return seeds;
  };

  // Mesh, verify, and on failure retry deterministically: first with rotated
  // seeds (in case of a degenerate configuration inside the mesher), then
  // with a finer cell (in case the sampling was too coarse for the topology).
  const double twists[3] = {0.0, 0.37, 0.0};
  const double cell_scale[3] = {1.0, 1.0, 0.8};
  std::string last_error;
  bool ok = false;
  for (int attempt = 0; attempt < 3 && !ok; ++attempt) {
    try {
      sh.mesh = mesh_implicit(field, make_seeds(twists[attempt]), center, bound, cell * cell_scale[attempt]);
      require_topology(sh.mesh, sh.genus, sh.name);
      ok = true;
    } catch (const std::exception& ex) {  // CGAL::Failure_exception or std::runtime_error
      last_error = ex.what();
#ifdef GCS_TEST_VERBOSE
      std::cerr << "gcs_test::tube_network: attempt " << attempt << " failed: " << last_error << "\n";
#endif
    }
  }
  if (!ok) throw std::runtime_error("gcs_test::tube_network: meshing failed after 3 attempts: " + last_error);

  // Ground truth: one polyline per path, every segment sampled every ~cell.
  for (const std::vector<int>& path : net.paths) {
    Polyline_truth pl;
    for (int e : path) {
      const Polyline_truth part = sample_segment(nodes[edges[e].first], nodes[edges[e].second], cell);
      const std::size_t from = pl.points.empty() ? 0 : 1;  // the shared node only once
      pl.points.insert(pl.points.end(), part.points.begin() + from, part.points.end());
      pl.radius.insert(pl.radius.end(), part.radius.begin() + from, part.radius.end());
    }
    sh.skeleton.push_back(pl);
  }
  measure_radii(sh);
  return sh;
}

}  // namespace internal

// ---------------------------------------------------------------------------
// Tube network: smooth union of capsules of radius edge_radius[e] around the
// segments nodes[edges[e].first] -- nodes[edges[e].second], meshed from the
// implicit function (see internal::Capsule_union_field; blend size
// k = 0.25 * smallest radius). `cell` is the target (mean) edge length of the
// mesh; <= ~0.5 * smallest radius is recommended (coarser, up to ~1 radius,
// worked in tests; the topology is verified anyway). Roughly
// V ~= 1.3 * (tube surface area) / cell^2 vertices; meshing runs at roughly
// 4-8k vertices per second (-O2, one core).
//
// Requirements on the input: the graph is connected, segments only meet at
// shared nodes, and tubes of non-adjacent segments do not touch (keep the
// gaps larger than ~2 radii). Then the surface genus is the cycle rank
// E - V + 1 of the graph, and the leaves are the nodes of degree 1.
// Ground truth: one polyline per edge (first node -> second node), sampled
// every ~cell (radius: see measure_radii; = the edge radius away from
// junctions, the real, larger thickness at junctions).
// Throws std::invalid_argument on bad input and std::runtime_error if the
// meshed surface does not have the expected topology after three
// (deterministic) attempts.
// ---------------------------------------------------------------------------
inline Shape tube_network(const std::vector<K::Point_3>& nodes, const std::vector<std::pair<int, int>>& edges,
                          const std::vector<double>& edge_radius, double cell) {
  if (nodes.empty() || edges.empty() || edge_radius.size() != edges.size() || !(cell > 0))
    throw std::invalid_argument("gcs_test::tube_network: bad sizes or cell");
  internal::Segment_network net;
  net.nodes = nodes;
  net.edges = edges;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    net.radius.push_back({edge_radius[e], edge_radius[e]});
    net.paths.push_back({int(e)});
  }
  return internal::mesh_tube_network(net, cell);
}

// ---------------------------------------------------------------------------
// Tapered tube network: as above, but the tube of edge e is a round cone
// (the convex hull of the ball of radius edge_radii[e].first at the first
// node and the ball of radius edge_radii[e].second at the second node): its
// radius varies linearly along the edge. Requires |r_first - r_second| <
// edge length. An edge with equal radii is the plain capsule (same field and
// mesh as the overload above). Ground truth, topology, throws: as above; the
// measured radius follows the linear profile away from junctions.
// ---------------------------------------------------------------------------
inline Shape tube_network(const std::vector<K::Point_3>& nodes, const std::vector<std::pair<int, int>>& edges,
                          const std::vector<std::pair<double, double>>& edge_radii, double cell) {
  if (nodes.empty() || edges.empty() || edge_radii.size() != edges.size() || !(cell > 0))
    throw std::invalid_argument("gcs_test::tube_network: bad sizes or cell");
  internal::Segment_network net;
  net.nodes = nodes;
  net.edges = edges;
  net.radius = edge_radii;
  for (std::size_t e = 0; e < edges.size(); ++e) net.paths.push_back({int(e)});
  return internal::mesh_tube_network(net, cell);
}

// ---------------------------------------------------------------------------
// Polyline approximation of the smooth parametric curve `curve`(t), t in
// [t0, t1]: n + 1 points curve(t_i), t_0 = t0, t_n = t1, (nearly) equally
// spaced in arc length, with the smallest n for which every chord is
// <= max_chord. The arc length is measured on 8192 uniform parameter steps.
// Deterministic. Throws std::invalid_argument if t1 <= t0, max_chord <= 0
// or the curve has zero length.
// ---------------------------------------------------------------------------
inline std::vector<K::Point_3> sample_curve(const std::function<K::Point_3(double)>& curve, double t0, double t1,
                                            double max_chord) {
  using internal::Point;
  if (!(t1 > t0) || !(max_chord > 0)) throw std::invalid_argument("gcs_test::sample_curve: bad parameters");
  constexpr int fine = 8192;
  std::vector<double> t(fine + 1), s(fine + 1, 0.0);
  Point prev = curve(t0);
  t[0] = t0;
  for (int i = 1; i <= fine; ++i) {
    t[i] = i == fine ? t1 : t0 + (t1 - t0) * (double(i) / fine);
    const Point p = curve(t[i]);
    s[i] = s[i - 1] + std::sqrt(CGAL::squared_distance(prev, p));
    prev = p;
  }
  const double total = s[fine];
  if (!(total > 0)) throw std::invalid_argument("gcs_test::sample_curve: curve of zero length");
  const int n0 = std::max(1, int(std::ceil(total / max_chord)));
  for (int n = n0;; ++n) {
    std::vector<Point> pts;
    pts.reserve(std::size_t(n) + 1);
    pts.push_back(curve(t0));
    std::size_t k = 0;
    for (int i = 1; i < n; ++i) {
      const double target = total * (double(i) / n);
      while (k + 1 < std::size_t(fine) && s[k + 1] < target) ++k;
      const double u = s[k + 1] > s[k] ? std::min(1.0, std::max(0.0, (target - s[k]) / (s[k + 1] - s[k]))) : 0.0;
      pts.push_back(curve(t[k] + (t[k + 1] - t[k]) * u));
    }
    pts.push_back(curve(t1));
    bool ok = true;
    for (std::size_t i = 0; i + 1 < pts.size() && ok; ++i)
      ok = CGAL::squared_distance(pts[i], pts[i + 1]) <= max_chord * max_chord;
    if (ok || n > 2 * n0 + 100) return pts;  // (the second test only guards against a non-smooth curve)
  }
}

/// One path of a Tube_path_network: a tube along the polyline from node
/// `first` through the points `via` to node `second` (first == second: a
/// closed loop through that node; needs >= 2 via points). radius[i] is the
/// tube radius at the i-th polyline point (0: node first, 1..via.size(): via
/// points, via.size() + 1: node second), linear in between.
struct Tube_path {
  int first = 0, second = 0;
  std::vector<K::Point_3> via;
  std::vector<double> radius;
};

/// A curve network for tube_network(const Tube_path_network&, double): nodes
/// (junctions, ends) and paths between them, straight or curved.
struct Tube_path_network {
  std::vector<K::Point_3> nodes;
  std::vector<Tube_path> paths;

  /// Adds a node, returns its index.
  int add_node(const K::Point_3& p) {
    nodes.push_back(p);
    return int(nodes.size()) - 1;
  }

  /// Adds a straight tube from node `first` to node `second`, radius linear
  /// from r_first to r_second.
  void add_straight(int first, int second, double r_first, double r_second) {
    Tube_path p;
    p.first = first;
    p.second = second;
    p.radius = {r_first, r_second};
    paths.push_back(p);
  }

  /// Adds a tube along the smooth curve `curve`(t), t in [t0, t1], from node
  /// `first` (~= curve(t0)) to node `second` (~= curve(t1); equal to `first`
  /// for a closed curve). The curve is cut by sample_curve() into chords of
  /// length <= max_chord (default, when <= 0: half the smaller radius; then
  /// the chain of segments is smooth: consecutive segments turn by <= chord /
  /// curvature radius); the end points are replaced by the exact node
  /// coordinates. The radius varies linearly in arc length from r_first to
  /// r_second. The curvature radius of the curve should be >= ~2 tube radii.
  /// Throws std::invalid_argument if a node index is out of range, a radius
  /// is not positive, or the curve ends farther than 1e-6 (1 + length) from
  /// the nodes.
  void add_curve(int first, int second, const std::function<K::Point_3(double)>& curve, double t0, double t1,
                 double r_first, double r_second, double max_chord = 0) {
    if (first < 0 || second < 0 || first >= int(nodes.size()) || second >= int(nodes.size()) || !(r_first > 0) ||
        !(r_second > 0))
      throw std::invalid_argument("gcs_test::Tube_path_network::add_curve: bad node or radius");
    const std::vector<K::Point_3> pts =
        sample_curve(curve, t0, t1, max_chord > 0 ? max_chord : 0.5 * std::min(r_first, r_second));
    std::vector<double> s(pts.size(), 0.0);  // arc length along the polyline
    for (std::size_t i = 1; i < pts.size(); ++i) s[i] = s[i - 1] + std::sqrt(CGAL::squared_distance(pts[i - 1], pts[i]));
    const double tol = 1e-6 * (1 + s.back());
    if (CGAL::squared_distance(pts.front(), nodes[first]) > tol * tol ||
        CGAL::squared_distance(pts.back(), nodes[second]) > tol * tol)
      throw std::invalid_argument("gcs_test::Tube_path_network::add_curve: the curve does not end at the nodes");
    Tube_path p;
    p.first = first;
    p.second = second;
    p.via.assign(pts.begin() + 1, pts.end() - 1);
    for (std::size_t i = 0; i < pts.size(); ++i)
      p.radius.push_back(i + 1 == pts.size() ? r_second : r_first + (r_second - r_first) * (s[i] / s.back()));
    paths.push_back(p);
  }
};

// ---------------------------------------------------------------------------
// Tube network with straight or curved, constant or tapered paths. Every
// path is expanded into a chain of segments (its via points become nodes of
// degree 2) with round-cone tubes (radius linear along each segment); the
// segments of one path are united exactly (no blend between them: a chain
// of short segments gives a smooth tube), different paths are blended as in
// the straight network (k = 0.25 * smallest radius).
//
// Requirements: as for the straight network, for the path graph (nodes and
// paths): connected, paths only meet at shared nodes, tubes of non-adjacent
// parts (of different paths, or of one path far along it) do not touch.
// Genus = cycle rank (#paths - #nodes + 1), leaves = nodes of degree 1.
// Ground truth: ONE polyline per path (node first -> via points -> node
// second; a closed path ends with its first sample), every segment sampled
// every ~cell; polylines meeting at a node share its exact coordinates.
// Radius: see measure_radii. Throws as the straight network (and
// std::invalid_argument on a malformed path).
// ---------------------------------------------------------------------------
inline Shape tube_network(const Tube_path_network& paths, double cell) {
  if (paths.nodes.empty() || paths.paths.empty() || !(cell > 0))
    throw std::invalid_argument("gcs_test::tube_network: bad sizes or cell");
  internal::Segment_network net;
  net.nodes = paths.nodes;
  const int nn = int(paths.nodes.size());
  for (std::size_t p = 0; p < paths.paths.size(); ++p) {
    const Tube_path& tp = paths.paths[p];
    if (tp.first < 0 || tp.second < 0 || tp.first >= nn || tp.second >= nn ||
        tp.radius.size() != tp.via.size() + 2 || (tp.first == tp.second && tp.via.size() < 2))
      throw std::invalid_argument("gcs_test::tube_network: bad path " + std::to_string(p));
    std::vector<int> chain = {tp.first};
    for (const K::Point_3& q : tp.via) {
      chain.push_back(int(net.nodes.size()));
      net.nodes.push_back(q);
    }
    chain.push_back(tp.second);
    std::vector<int> segs;
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      segs.push_back(int(net.edges.size()));
      net.edges.push_back({chain[i], chain[i + 1]});
      net.radius.push_back({tp.radius[i], tp.radius[i + 1]});
    }
    net.paths.push_back(segs);
  }
  return internal::mesh_tube_network(net, cell);
}

// ---------------------------------------------------------------------------
// Genus 2: a "figure eight" made of tubes: a 4 x 2 rectangle (z = 0 plane)
// split by a middle bar into two square loops of side 2. Tube radius 0.3,
// so each hole is 1.4 wide. 6 nodes, 7 edges -> cycle rank 2; two T
// junctions, four corners, no leaves.
// ---------------------------------------------------------------------------
inline Shape genus2() {
  using P = K::Point_3;
  std::vector<P> nodes = {P(0, 0, 0), P(2, 0, 0), P(4, 0, 0), P(0, 2, 0), P(2, 2, 0), P(4, 2, 0)};
  std::vector<std::pair<int, int>> edges = {{0, 1}, {1, 2}, {3, 4}, {4, 5}, {0, 3}, {1, 4}, {2, 5}};
  std::vector<double> radius(edges.size(), 0.3);
  Shape sh = tube_network(nodes, edges, radius, 0.09);
  sh.name = "genus2";
  return sh;
}

// ---------------------------------------------------------------------------
// Genus 5: a wheel in the z = 0 plane: a regular pentagon rim of circumradius
// 2.5 plus five spokes to the hub at the origin. 6 nodes, 10 edges -> cycle
// rank 5 (five triangular holes, inradius ~0.75 before the tubes). Tube
// radius 0.2 (spokes) and 0.25 (rim). The hub is a degree-5 junction, the rim
// nodes are degree-3 junctions; no leaves.
// ---------------------------------------------------------------------------
inline Shape genus5() {
  using P = K::Point_3;
  const double pi = internal::pi;
  std::vector<P> nodes = {P(0, 0, 0)};
  for (int i = 0; i < 5; ++i)
    nodes.push_back(P(2.5 * std::cos(pi / 2 + 2 * pi * i / 5), 2.5 * std::sin(pi / 2 + 2 * pi * i / 5), 0));
  std::vector<std::pair<int, int>> edges;
  std::vector<double> radius;
  for (int i = 0; i < 5; ++i) { edges.push_back({0, 1 + i}); radius.push_back(0.2); }
  for (int i = 0; i < 5; ++i) { edges.push_back({1 + i, 1 + (i + 1) % 5}); radius.push_back(0.25); }
  Shape sh = tube_network(nodes, edges, radius, 0.085);
  sh.name = "genus5";
  return sh;
}

// ---------------------------------------------------------------------------
// Tube junction: `arms` (3..6) straight tubes leaving one centre node at the
// origin, in well-spread directions (3: planar at 120 deg, 4: tetrahedron,
// 5: triangular bipyramid, 6: octahedron). Arm lengths (centre to the centre
// of the end cap) range over 1.2 .. 3.0 and radii over 0.25 .. 0.5; for
// arms >= 4 the fourth arm is a stub: radius 0.4, length 1.0 (2.5 radii).
// Genus 0, leaves = arms. Ground truth: one polyline per arm, from the
// centre to the arm's end.
// ---------------------------------------------------------------------------
// Arms in well-spread directions around the origin, for 3..6 arms
// (3: planar at 120 deg, 4: tetrahedron, 5: triangular bipyramid,
// 6: octahedron), and the star network of straight tubes along them: arm i
// from the origin to length[i] along its direction, radius radius[i].
namespace internal {
inline std::vector<K::Vector_3> junction_directions(int arms) {
  using V = K::Vector_3;
  const double s3 = std::sqrt(3.0) / 2;
  switch (arms) {
    case 3: return {V(1, 0, 0), V(-0.5, s3, 0), V(-0.5, -s3, 0)};
    case 4: return {V(1, 1, 1), V(1, -1, -1), V(-1, 1, -1), V(-1, -1, 1)};
    case 5: return {V(0, 0, 1), V(1, 0, 0), V(-0.5, s3, 0), V(-0.5, -s3, 0), V(0, 0, -1)};
    default: return {V(1, 0, 0), V(0, 1, 0), V(0, 0, 1), V(-1, 0, 0), V(0, -1, 0), V(0, 0, -1)};
  }
}

inline Shape star_of_tubes(int arms, const double* length, const double* radius, double cell) {
  using P = K::Point_3;
  using V = K::Vector_3;
  const std::vector<V> dirs = junction_directions(arms);
  std::vector<P> nodes = {P(0, 0, 0)};
  std::vector<std::pair<int, int>> edges;
  std::vector<double> radii;
  for (int i = 0; i < arms; ++i) {
    const V d = dirs[i] / std::sqrt(dirs[i].squared_length());
    nodes.push_back(P(0, 0, 0) + length[i] * d);
    edges.push_back({0, i + 1});
    radii.push_back(radius[i]);
  }
  return tube_network(nodes, edges, radii, cell);
}
}  // namespace internal

inline Shape tube_junction(int arms) {
  if (arms < 3 || arms > 6) throw std::invalid_argument("gcs_test::tube_junction: arms must be in 3..6");
  const double length[6] = {3.0, 1.2, 2.1, 1.0, 2.6, 1.6};
  const double radius[6] = {0.3, 0.25, 0.5, 0.4, 0.35, 0.45};
  Shape sh = internal::star_of_tubes(arms, length, radius, 0.075);
  sh.name = "tube_junction_" + std::to_string(arms);
  return sh;
}

// ---------------------------------------------------------------------------
// Ground-truth shapes for benchmarks: tubes of known, varying radius around
// known curve networks (all built with tube_network(); conventions there).
// The vertex counts quoted are those of the generated meshes.
// ---------------------------------------------------------------------------

// ---------------------------------------------------------------------------
// Curved tube: a planar S-curve, y = 0.6 sin(pi x / 2), x in [-2, 2] (one
// full sine period, z = 0; curvature radius >= 0.675), constant radius 0.25,
// cell 0.045 (~5.2k vertices). One path, from (-2,0,0) to (2,0,0): genus 0,
// 2 leaves, one ground-truth polyline along the curve.
// ---------------------------------------------------------------------------
inline Shape curved_tube() {
  using P = K::Point_3;
  const double pi = internal::pi;
  Tube_path_network net;
  const int a = net.add_node(P(-2, 0, 0)), b = net.add_node(P(2, 0, 0));
  net.add_curve(a, b, [pi](double x) { return P(x, 0.6 * std::sin(pi * x / 2), 0); }, -2, 2, 0.25, 0.25);
  Shape sh = tube_network(net, 0.045);
  sh.name = "curved_tube";
  return sh;
}

// ---------------------------------------------------------------------------
// Tapered tube: straight round cone from (0,0,0), radius 0.5, to (3,0,0),
// radius 0.15 (radius linear along the axis), cell 0.043 (~5.4k vertices).
// Genus 0, 2 leaves, one ground-truth polyline (measured radius 0.5 -> 0.15,
// minus the chordal error).
// ---------------------------------------------------------------------------
inline Shape tapered_tube() {
  using P = K::Point_3;
  Shape sh = tube_network(std::vector<P>{P(0, 0, 0), P(3, 0, 0)}, std::vector<std::pair<int, int>>{{0, 1}},
                          std::vector<std::pair<double, double>>{{0.5, 0.15}}, 0.043);
  sh.name = "tapered_tube";
  return sh;
}

// ---------------------------------------------------------------------------
// Tapered curved tube ("horn"): half a turn of the helix
// (1.5 cos t, 1.5 sin t, 0.3 t), t in [0, pi], radius linear in arc length
// from 0.45 at (1.5,0,0) to 0.12 at the other end, cell 0.04 (~7.8k vertices).
// Genus 0, 2 leaves, one ground-truth polyline along the helix.
// ---------------------------------------------------------------------------
inline Shape tapered_curved_tube() {
  using P = K::Point_3;
  const double pi = internal::pi;
  auto helix = [](double t) { return P(1.5 * std::cos(t), 1.5 * std::sin(t), 0.3 * t); };
  Tube_path_network net;
  const int a = net.add_node(helix(0)), b = net.add_node(helix(pi));
  net.add_curve(a, b, helix, 0, pi, 0.45, 0.12);
  Shape sh = tube_network(net, 0.04);
  sh.name = "tapered_curved_tube";
  return sh;
}

// ---------------------------------------------------------------------------
// Uneven junction: `arms` (3..6) straight tubes of very different lengths and
// radii leaving one centre node at the origin, in the directions of
// tube_junction() (3: planar at 120 deg, 4: tetrahedron, 5: triangular
// bipyramid, 6: octahedron). Arm i (in that order) has radius / length
// (centre to the centre of its end cap):
//   0: 0.6 / 2.8 (the thick body)   1: 0.12 / 2.4 (thin)
//   2: 0.2 / 0.8 (the stub)          3: 0.35 / 1.4
//   4: 0.15 / 3.2 (long, thin)       5: 0.45 / 1.1
// The stub is two of its radii long: its length is R + r_stub with R = 0.6
// the radius of the thick arm, so its tip (at R + 2 r_stub = 1.0 from the
// centre) protrudes exactly 2 r_stub = 0.4 beyond the thick arm's end ball
// (radius R, centred at the junction), which is the body's surface around
// the stub's base (ignoring the blend fillet, ~0.03): one stub radius of
// cylinder plus its hemispherical cap. In every arrangement the stub is at
// >= 90 deg from the other arms. cell 0.04 (13k vertices for 3 arms to 19k
// for 6). Genus 0, leaves = arms; ground truth: one polyline per arm,
// centre -> end.
// Throws std::invalid_argument unless 3 <= arms <= 6.
// ---------------------------------------------------------------------------
inline Shape uneven_junction(int arms) {
  if (arms < 3 || arms > 6) throw std::invalid_argument("gcs_test::uneven_junction: arms must be in 3..6");
  const double radius[6] = {0.6, 0.12, 0.2, 0.35, 0.15, 0.45};
  const double length[6] = {2.8, 2.4, radius[0] + radius[2], 1.4, 3.2, 1.1};
  Shape sh = internal::star_of_tubes(arms, length, radius, 0.04);
  sh.name = "uneven_junction_" + std::to_string(arms);
  return sh;
}

// ---------------------------------------------------------------------------
// Loops: a ladder of `g` (1..10) square cells of side 1.2 in the z = 0 plane:
// two rails (radius 0.22) from (0,0,0) and (0,1.2,0) to x = 1.2 g, and g + 1
// rungs (radius 0.18) at x = 0, 1.2, ..., 1.2 g; holes 0.84 x 0.76. Nodes:
// 2 (g + 1); edges: 2 g rail pieces + g + 1 rungs -> cycle rank g. The four
// outer corners are degree-2 (90 deg) nodes, the others T junctions; no
// leaves. cell = 0.035 + 0.002 (g - 1) (6.3k vertices for g = 1, ~20k for
// g = 10). Genus g; ground truth: one polyline per rail piece and rung.
// Throws std::invalid_argument unless 1 <= g <= 10.
// ---------------------------------------------------------------------------
inline Shape loops(int g) {
  using P = K::Point_3;
  if (g < 1 || g > 10) throw std::invalid_argument("gcs_test::loops: g must be in 1..10");
  const double side = 1.2;
  std::vector<P> nodes;
  for (int i = 0; i <= g; ++i) {
    nodes.push_back(P(side * i, 0, 0));     // node 2 i
    nodes.push_back(P(side * i, side, 0));  // node 2 i + 1
  }
  std::vector<std::pair<int, int>> edges;
  std::vector<double> radius;
  for (int i = 0; i < g; ++i) {
    edges.push_back({2 * i, 2 * i + 2});
    radius.push_back(0.22);
    edges.push_back({2 * i + 1, 2 * i + 3});
    radius.push_back(0.22);
  }
  for (int i = 0; i <= g; ++i) {
    edges.push_back({2 * i, 2 * i + 1});
    radius.push_back(0.18);
  }
  Shape sh = tube_network(nodes, edges, radius, 0.035 + 0.002 * (g - 1));
  sh.name = "loops_" + std::to_string(g);
  return sh;
}

// ---------------------------------------------------------------------------
// Trefoil knot: a tube of radius 0.3 around the closed curve
// (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t), t in [0, 2 pi] (length
// ~28.8, curvature radius >= 1.29, strands >= 1.21 apart: gaps >= 0.6),
// cell 0.06 (~20k vertices). One closed path through the node (0,-1,0):
// genus 1, no leaves, one closed ground-truth polyline (last == first).
// ---------------------------------------------------------------------------
inline Shape trefoil_knot() {
  using P = K::Point_3;
  const double pi = internal::pi;
  auto knot = [](double t) {
    return P(std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t), -std::sin(3 * t));
  };
  Tube_path_network net;
  const int a = net.add_node(P(0, -1, 0));  // = knot(0)
  net.add_curve(a, a, knot, 0, 2 * pi, 0.3, 0.3);
  Shape sh = tube_network(net, 0.06);
  sh.name = "trefoil_knot";
  return sh;
}

// ---------------------------------------------------------------------------
// Thin tube on a thick body: a fat capsule of radius 1 around the segment
// (-0.6,0,0) -- (0.6,0,0) (two paths meeting at the origin), and a thin tube
// of radius 0.1 from the origin to (0,3,0), perpendicular to the body: it
// leaves the body's surface at y ~= 1 and sticks out 2 (+ its cap, 0.1).
// cell 0.035 (~22k vertices). Genus 0, 3 leaves ((+-0.6,0,0), (0,3,0));
// ground truth: the body's axis (two polylines) and the thin tube's axis
// from the origin (measured radius ~1 inside the body, 0.1 outside).
// ---------------------------------------------------------------------------
inline Shape thin_tube_on_body() {
  using P = K::Point_3;
  std::vector<P> nodes = {P(-0.6, 0, 0), P(0, 0, 0), P(0.6, 0, 0), P(0, 3, 0)};
  std::vector<std::pair<int, int>> edges = {{0, 1}, {1, 2}, {1, 3}};
  std::vector<double> radius = {1.0, 1.0, 0.1};
  Shape sh = tube_network(nodes, edges, radius, 0.035);
  sh.name = "thin_tube_on_body";
  return sh;
}

// ---------------------------------------------------------------------------
// Theta curve: the circle of radius 1.5 around the origin (z = 0) as two
// curved paths (upper and lower half circles, radius 0.25) between the nodes
// (1.5,0,0) and (-1.5,0,0), plus the straight diameter between them
// (radius 0.18): two T junctions where curved and straight tubes meet.
// cell 0.045 (~11k vertices). Genus 2, no leaves; ground truth: three
// polylines, each from (1.5,0,0) to (-1.5,0,0).
// ---------------------------------------------------------------------------
inline Shape theta_curve() {
  using P = K::Point_3;
  const double pi = internal::pi;
  auto circle = [](double t) { return P(1.5 * std::cos(t), 1.5 * std::sin(t), 0); };
  Tube_path_network net;
  const int a = net.add_node(P(1.5, 0, 0)), b = net.add_node(P(-1.5, 0, 0));
  net.add_curve(a, b, circle, 0, pi, 0.25, 0.25);
  net.add_curve(a, b, [&circle](double t) { return circle(-t); }, 0, pi, 0.25, 0.25);
  net.add_straight(a, b, 0.18, 0.18);
  Shape sh = tube_network(net, 0.045);
  sh.name = "theta_curve";
  return sh;
}

// ---------------------------------------------------------------------------
// Catalogue of every ground-truth tube shape (old and new), for tests and
// benchmarks that iterate over them; nothing is meshed until make() is
// called. Each entry's name is the `name` of the shape make() returns. The
// sphere is not listed: its skeleton is a single point, not a curve.
// ---------------------------------------------------------------------------
struct Named_shape {
  std::string name;
  std::function<Shape()> make;
};

inline std::vector<Named_shape> ground_truth_catalogue() {
  std::vector<Named_shape> c = {
      {"capsule", [] { return capsule(); }},
      {"torus", [] { return torus(); }},
      {"genus2", [] { return genus2(); }},
      {"genus5", [] { return genus5(); }},
  };
  for (int arms = 3; arms <= 6; ++arms)
    c.push_back({"tube_junction_" + std::to_string(arms), [arms] { return tube_junction(arms); }});
  c.push_back({"curved_tube", [] { return curved_tube(); }});
  c.push_back({"tapered_tube", [] { return tapered_tube(); }});
  c.push_back({"tapered_curved_tube", [] { return tapered_curved_tube(); }});
  for (int arms = 3; arms <= 6; ++arms)
    c.push_back({"uneven_junction_" + std::to_string(arms), [arms] { return uneven_junction(arms); }});
  for (int g = 1; g <= 10; ++g) c.push_back({"loops_" + std::to_string(g), [g] { return loops(g); }});
  c.push_back({"trefoil_knot", [] { return trefoil_knot(); }});
  c.push_back({"thin_tube_on_body", [] { return thin_tube_on_body(); }});
  c.push_back({"theta_curve", [] { return theta_curve(); }});
  return c;
}

// ---------------------------------------------------------------------------
// Writes the ground-truth skeleton of `sh` as text: lines starting with '#'
// are comments (name, genus, leaves, format), then one line per polyline:
//   n x1 y1 z1 r1 x2 y2 z2 r2 ... xn yn zn rn
// (n samples, each position then local radius), 17 significant digits, "C"
// locale, so every double reads back exactly (-0 is written as 0). Closed loops repeat their
// first sample at the end; polylines meeting at a junction share its exact
// coordinates. The stream's format flags, precision and locale are
// restored.
// ---------------------------------------------------------------------------
inline void write_ground_truth(const Shape& sh, std::ostream& out) {
  const std::ios_base::fmtflags flags = out.flags();
  const std::streamsize precision = out.precision();
  const std::locale locale = out.imbue(std::locale::classic());
  out.unsetf(std::ios_base::floatfield);
  out << std::setprecision(17);
  out << "# ground-truth curve skeleton of " << sh.name << "\n"
      << "# genus " << sh.genus << ", leaves " << sh.leaves << ", polylines " << sh.skeleton.size() << "\n"
      << "# one polyline per line: n x1 y1 z1 r1 ... xn yn zn rn (sample positions and local radii)\n";
  for (const Polyline_truth& pl : sh.skeleton) {
    out << pl.points.size();
    for (std::size_t i = 0; i < pl.points.size(); ++i)  // (+ 0.0: -0 is written as 0)
      out << ' ' << pl.points[i].x() + 0.0 << ' ' << pl.points[i].y() + 0.0 << ' ' << pl.points[i].z() + 0.0 << ' '
          << (i < pl.radius.size() ? pl.radius[i] : 0.0);
    out << '\n';
  }
  out.flags(flags);
  out.precision(precision);
  out.imbue(locale);
}

}  // namespace gcs_test

#endif  // GCS_TEST_GENERATED_SHAPES_H
