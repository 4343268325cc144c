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
//     (torus).
//   * tube_network() stores one polyline per graph edge, running from the
//     edge's first node to its second node. Polylines that meet at a node
//     share that node's exact coordinates as their first/last sample, so a
//     test can rebuild the skeleton graph by merging coincident end samples.
//   * The radius of every sample is its distance to the generated mesh (the
//     largest empty ball centred there): the tube radius along tubes (minus
//     the chordal error of the triangulation, 1-4 %), the true local
//     thickness at junctions.
//
// The parametric shapes (sphere, capsule, torus) are built vertex by vertex.
// The tube shapes are the zero level set of a smooth union of capsule
// distance fields, meshed with CGAL's Surface_mesher (Delaunay refinement).
// The mesher is seeded with a fixed, computed set of surface points (instead
// of its random default seeding), its triangulation carries time stamps (so
// containers keyed by handles do not depend on memory addresses), and the
// output mesh is assembled in a fixed order: every run, in any program,
// produces the same mesh (checked bit-for-bit across processes and -O1/-O2). Every meshed shape is checked
// (closed, manifold, one component, Euler characteristic == 2 - 2 genus) and
// std::runtime_error is thrown if a check fails.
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
#include <limits>
#include <map>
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

/// Signed distance field of a union of capsules, blended with an exponential
/// smooth minimum:  f = m - k log(sum_i exp(-(d_i - m)/k)),  m = min_i d_i,
/// where d_i = distance(p, segment_i) - r_i. Negative inside. Away from
/// junctions only one term matters and f is the exact capsule distance; near a
/// junction of n tubes the surface is inflated by at most k log n, which
/// produces a smooth fillet of size ~k in the concave creases.
struct Capsule_union_field {
  std::vector<Point> a;
  std::vector<Vector> ab;
  std::vector<double> inv_len2, r;
  double k = 0.05;

  void add(const Point& p, const Point& q, double radius) {
    a.push_back(p);
    ab.push_back(q - p);
    const double l2 = ab.back().squared_length();
    inv_len2.push_back(l2 > 0 ? 1.0 / l2 : 0.0);
    r.push_back(radius);
  }

  double segment_distance(std::size_t i, const Point& p) const {
    const Vector ap = p - a[i];
    double t = (ap * ab[i]) * inv_len2[i];
    t = std::min(1.0, std::max(0.0, t));
    return std::sqrt((ap - t * ab[i]).squared_length()) - r[i];
  }

  double operator()(const Point& p) const {
    // Small fixed-size buffer avoids an allocation per evaluation for typical networks.
    constexpr std::size_t local_n = 64;
    double local[local_n];
    std::vector<double> heap;
    double* d = local;
    if (a.size() > local_n) { heap.resize(a.size()); d = heap.data(); }
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < a.size(); ++i) {
      d[i] = segment_distance(i, p);
      m = std::min(m, d[i]);
    }
    // Terms further than 25 k above the minimum weigh < 1.4e-11 and are
    // dropped; the minimum itself contributes exp(0) = 1.
    const double cutoff = 25.0 * k;
    double s = 0;
    bool min_seen = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (d[i] == m && !min_seen) { min_seen = true; continue; }
      if (d[i] - m < cutoff) s += std::exp(-(d[i] - m) / k);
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
  using namespace internal;
  if (nodes.empty() || edges.empty() || edge_radius.size() != edges.size() || !(cell > 0))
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
    if (a < 0 || b < 0 || a >= nv || b >= nv || a == b || !(edge_radius[e] > 0))
      throw std::invalid_argument("gcs_test::tube_network: bad edge " + std::to_string(e));
    ++degree[a];
    ++degree[b];
    parent[find(a)] = find(b);
    rmin = std::min(rmin, edge_radius[e]);
    rmax = std::max(rmax, edge_radius[e]);
  }
  int components = 0;
  for (int i = 0; i < nv; ++i) {
    if (degree[i] == 0) throw std::invalid_argument("gcs_test::tube_network: isolated node");
    if (find(i) == i) ++components;
  }
  if (components != 1) throw std::invalid_argument("gcs_test::tube_network: graph is not connected");

  Shape sh;
  sh.name = "tube_network";
  sh.genus = int(edges.size()) - nv + 1;
  sh.leaves = int(std::count(degree.begin(), degree.end(), 1));

  Capsule_union_field field;
  field.k = 0.25 * rmin;
  for (std::size_t e = 0; e < edges.size(); ++e)
    field.add(nodes[edges[e].first], nodes[edges[e].second], edge_radius[e]);

  // Enclosing sphere: around the node bounding box, with room for the tubes.
  CGAL::Bbox_3 bb = nodes.front().bbox();
  for (const Point& p : nodes) bb += p.bbox();
  const Point center((bb.xmin() + bb.xmax()) / 2, (bb.ymin() + bb.ymax()) / 2, (bb.zmin() + bb.zmax()) / 2);
  double bound = 0;
  for (const Point& p : nodes) bound = std::max(bound, std::sqrt(CGAL::squared_distance(p, center)));
  bound += 2 * rmax + 2 * field.k + cell;

  // Seeds: on every tube, rings of 6 surface points, found by shooting rays
  // from the axis, about one ring per tube diameter, plus one point on every
  // free end cap. `twist` rotates the rings (golden-angle steps between rings
  // and edges avoid symmetric, co-spherical seed sets, i.e. Delaunay
  // degeneracies).
  auto make_seeds = [&](double twist) {
    std::vector<Point> seeds;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const Point& a = nodes[edges[e].first];
      const Point& b = nodes[edges[e].second];
      const double r = edge_radius[e];
      const double len = std::sqrt(CGAL::squared_distance(a, b));
      const Vector dir = (b - a) / len;
      const auto frame = orthonormal_frame(dir);
      const int stations = std::max(1, int(std::ceil(len / (2 * r))));
      for (int st = 0; st < stations; ++st) {
        const Point c = a + (b - a) * ((st + 0.5) / stations);
        for (int j = 0; j < 6; ++j) {
          const double ang = 2 * pi * j / 6 + 2.399963 * st + 0.7 * double(e) + twist;
          const Vector ray = std::cos(ang) * frame.first + std::sin(ang) * frame.second;
          Point q;
          if (ray_to_surface(field, c, ray, 0.25 * r, 2 * bound, q)) seeds.push_back(q);
        }
      }
      for (int end = 0; end < 2; ++end) {
        const int node = end == 0 ? edges[e].first : edges[e].second;
        if (degree[node] != 1) continue;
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

  for (std::size_t e = 0; e < edges.size(); ++e)
    sh.skeleton.push_back(sample_segment(nodes[edges[e].first], nodes[edges[e].second], cell));
  measure_radii(sh);
  return sh;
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
inline Shape tube_junction(int arms) {
  using P = K::Point_3;
  using V = K::Vector_3;
  if (arms < 3 || arms > 6) throw std::invalid_argument("gcs_test::tube_junction: arms must be in 3..6");
  const double s3 = std::sqrt(3.0) / 2;
  std::vector<V> dirs;
  switch (arms) {
    case 3: dirs = {V(1, 0, 0), V(-0.5, s3, 0), V(-0.5, -s3, 0)}; break;
    case 4: dirs = {V(1, 1, 1), V(1, -1, -1), V(-1, 1, -1), V(-1, -1, 1)}; break;
    case 5: dirs = {V(0, 0, 1), V(1, 0, 0), V(-0.5, s3, 0), V(-0.5, -s3, 0), V(0, 0, -1)}; break;
    default: dirs = {V(1, 0, 0), V(0, 1, 0), V(0, 0, 1), V(-1, 0, 0), V(0, -1, 0), V(0, 0, -1)}; break;
  }
  const double length[6] = {3.0, 1.2, 2.1, 1.0, 2.6, 1.6};
  const double radius[6] = {0.3, 0.25, 0.5, 0.4, 0.35, 0.45};
  std::vector<P> nodes = {P(0, 0, 0)};
  std::vector<std::pair<int, int>> edges;
  std::vector<double> radii;
  for (int i = 0; i < arms; ++i) {
    const V d = dirs[i] / std::sqrt(dirs[i].squared_length());
    nodes.push_back(P(0, 0, 0) + length[i] * d);
    edges.push_back({0, i + 1});
    radii.push_back(radius[i]);
  }
  Shape sh = tube_network(nodes, edges, radii, 0.075);
  sh.name = "tube_junction_" + std::to_string(arms);
  return sh;
}

}  // namespace gcs_test

#endif  // GCS_TEST_GENERATED_SHAPES_H
