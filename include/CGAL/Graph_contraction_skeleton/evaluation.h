// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Measures of a curve skeleton against its mesh and against a ground-truth
// skeleton: topology, insideness, mapping, visibility (reliability),
// centredness, error to a true curve, recall and precision, and the
// Hausdorff distance between two skeletons. Works on any CGAL-style
// skeleton, this package's or `Mean_curvature_flow_skeletonization`'s.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_EVALUATION_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_EVALUATION_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <istream>
#include <iterator>
#include <limits>
#include <locale>
#include <map>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {

/*!
\ingroup PkgGraphContractionSkeletonRef

One polyline of a ground-truth curve skeleton: sample positions and the local radius of the
shape at each sample (the radius of the largest empty ball centred there, or a good estimate).

Conventions (those of `read_ground_truth()`):
- a polyline of one sample is a point skeleton (a sphere's);
- a closed loop repeats its first sample at the end;
- polylines meeting at a junction share the junction's coordinates exactly, as their first or
  last sample.

\tparam Point_3 a point type of a CGAL kernel
*/
template <class Point_3>
struct Ground_truth_polyline
{
  std::vector<Point_3> points;  ///< the samples, in order
  std::vector<double> radius;   ///< the local radius at each sample, `radius.size() == points.size()`, all > 0
};

/*!
\ingroup PkgGraphContractionSkeletonRef

The measures of a skeleton against its mesh, computed by `evaluate_skeleton()`. See that function
for the exact definitions. Statistics and fractions over an empty set are 0; the measures that
need an inside are NaN when the mesh is not closed.
*/
struct Skeleton_evaluation
{
  /// \name The skeleton graph
  /// @{
  std::size_t nodes = 0;                ///< number of skeleton nodes
  std::size_t edges = 0;                ///< number of skeleton edges
  std::size_t leaves = 0;               ///< nodes of degree 1
  std::size_t skeleton_components = 0;  ///< connected components of the skeleton graph
  long cycle_rank = 0;                  ///< `edges - nodes + skeleton_components`
  /// @}

  /// \name The mesh
  /// @{
  std::size_t mesh_components = 0;         ///< connected components (an isolated vertex is one)
  std::size_t closed_mesh_components = 0;  ///< components with at least one face and no border
  long mesh_genus = 0;  ///< sum over the components of their genus, border loops capped: `(2 - chi - loops) / 2`
  /// @}

  /// \name Measures
  /// @{
  /// Every mesh component's vertices map to exactly one skeleton component, used by no other
  /// mesh component, whose cycle rank equals that mesh component's genus; and no skeleton node is
  /// unused (lies in a skeleton component that no mesh component maps to).
  bool topology_matches = false;
  double fraction_nodes_inside = 0;     ///< nodes strictly inside the mesh; NaN when the mesh is not closed
  double fraction_edges_inside = 0;     ///< edges with both nodes inside, meeting no face; NaN when not closed
  double fraction_vertices_mapped = 0;  ///< mesh vertices listed in exactly one node's `vertices`
  double reliability_own_node = 0;      ///< mesh vertices visible from their own node; NaN when not closed
  double reliability_any_node = 0;      ///< mesh vertices visible from some near node; NaN when not closed
  double centredness_mean = 0;          ///< mean centredness error over the nodes with a non-empty cluster
  double centredness_p95 = 0;           ///< its 95th percentile (nearest rank)
  double centredness_max = 0;           ///< its maximum
  /// @}
};

/*!
\ingroup PkgGraphContractionSkeletonRef

The measures of a skeleton against a ground-truth skeleton, computed by
`evaluate_against_ground_truth()`. See that function for the exact definitions. Statistics over an
empty set are 0.
*/
struct Ground_truth_evaluation
{
  std::size_t nodes = 0;       ///< number of skeleton nodes
  double node_error_mean = 0;  ///< mean over nodes of (distance to the true curve) / (local radius)
  double node_error_p95 = 0;   ///< its 95th percentile (nearest rank)
  double node_error_max = 0;   ///< its maximum
  double recall = 0;     ///< fraction of the true curve's length within one local radius of the skeleton
  double precision = 0;  ///< fraction of the skeleton's length within one local radius of the true curve
  std::size_t skeleton_leaves = 0;  ///< skeleton nodes of degree 1
  std::size_t truth_leaves = 0;     ///< polyline ends shared with no other polyline end, on open polylines
};

namespace internal {
namespace evaluation {

// Converts between point types through their Cartesian coordinates (a copy for the same type).
template <class P, class Q>
P convert_point(const Q& q)
{
  if constexpr(std::is_same<P, Q>::value)
    return q;
  else
    return P(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
}

template <class P>
double squared_distance(const P& a, const P& b)
{
  return CGAL::to_double(CGAL::squared_distance(a, b));
}

// Mean, nearest-rank 95th percentile and maximum; all 0 for an empty set.
inline void statistics(std::vector<double> values, double& mean, double& p95, double& max)
{
  mean = p95 = max = 0;
  if(values.empty()) return;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for(double v : values) sum += v;
  mean = sum / double(values.size());
  const std::size_t rank = std::size_t(std::ceil(0.95 * double(values.size())));
  p95 = values[std::max<std::size_t>(rank, 1) - 1];
  max = values.back();
}

// Indices 0..n-1 over a vector of points, for CGAL's kd-tree.
template <class K>
struct Point_index_search
{
  using Point = typename K::Point_3;
  using Point_map = typename CGAL::Pointer_property_map<Point>::const_type;
  using Base_traits = CGAL::Search_traits_3<K>;
  using Traits = CGAL::Search_traits_adapter<std::size_t, Point_map, Base_traits>;
  using Distance = CGAL::Distance_adapter<std::size_t, Point_map, CGAL::Euclidean_distance<Base_traits> >;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits, Distance>;
  using Tree = typename Search::Tree;

  // `points` must be non-empty and outlive this object.
  explicit Point_index_search(const std::vector<Point>& points)
    : map(CGAL::make_property_map(points)),
      tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(points.size()),
           typename Tree::Splitter(), Traits(map))
  {
    tree.build();
  }

  Point_map map;
  Tree tree;
};

// The closest point of a set of segments and isolated points: an AABB tree of
// the segments, a kd-tree of the points. Fill, then build(), then query. Not
// copyable (the tree refers to the segments).
template <class K>
class Segments_and_points
{
public:
  using Point = typename K::Point_3;
  using Segment = typename K::Segment_3;

  struct Closest
  {
    double squared_distance = std::numeric_limits<double>::infinity();
    bool on_segment = false;
    std::size_t index = 0;  // of the segment or the point
    Point point;
  };

  Segments_and_points() = default;
  Segments_and_points(const Segments_and_points&) = delete;
  Segments_and_points& operator=(const Segments_and_points&) = delete;

  void add_segment(const Point& a, const Point& b) { segments_.push_back(Segment(a, b)); }
  void add_point(const Point& p) { points_.push_back(p); }

  void build()
  {
    if(!segments_.empty())
    {
      tree_.reset(new Tree(segments_.begin(), segments_.end()));
      tree_->accelerate_distance_queries();
    }
    if(!points_.empty()) kd_.reset(new Point_index_search<K>(points_));
  }

  bool empty() const { return segments_.empty() && points_.empty(); }
  const std::vector<Segment>& segments() const { return segments_; }
  const std::vector<Point>& points() const { return points_; }

  Closest closest(const Point& q) const
  {
    Closest c;
    if(tree_)
    {
      const auto pp = tree_->closest_point_and_primitive(q);
      c.squared_distance = evaluation::squared_distance(q, pp.first);
      c.on_segment = true;
      c.index = std::size_t(pp.second - segments_.begin());
      c.point = pp.first;
    }
    if(kd_)
    {
      typename Point_index_search<K>::Search search(kd_->tree, q, 1, 0, true,
                                                     typename Point_index_search<K>::Distance(kd_->map));
      const std::size_t i = search.begin()->first;
      const double d = evaluation::squared_distance(q, points_[i]);
      if(d < c.squared_distance)
      {
        c.squared_distance = d;
        c.on_segment = false;
        c.index = i;
        c.point = points_[i];
      }
    }
    return c;
  }

private:
  using Iterator = typename std::vector<Segment>::const_iterator;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, Iterator> > >;

  std::vector<Segment> segments_;
  std::vector<Point> points_;
  std::unique_ptr<Tree> tree_;
  std::unique_ptr<Point_index_search<K> > kd_;
};

// A skeleton's geometry: its edges of positive length as segments, and its
// nodes without such an edge as points.
template <class K, class Skeleton>
void skeleton_geometry(const Skeleton& skeleton, Segments_and_points<K>& out, std::vector<char>* isolated = nullptr)
{
  using Point = typename K::Point_3;
  const std::size_t n = boost::num_vertices(skeleton);
  std::vector<char> has_edge(n, 0);
  for(auto e : CGAL::make_range(boost::edges(skeleton)))
  {
    const std::size_t s = std::size_t(boost::source(e, skeleton)), t = std::size_t(boost::target(e, skeleton));
    const Point a = convert_point<Point>(skeleton[s].point), b = convert_point<Point>(skeleton[t].point);
    if(a == b) continue;
    out.add_segment(a, b);
    has_edge[s] = has_edge[t] = 1;
  }
  for(std::size_t i = 0; i < n; ++i)
    if(!has_edge[i]) out.add_point(convert_point<Point>(skeleton[i].point));
  if(isolated)
  {
    isolated->assign(n, 0);
    for(std::size_t i = 0; i < n; ++i) (*isolated)[i] = !has_edge[i];
  }
  out.build();
}

template <class Skeleton>
std::size_t skeleton_leaves(const Skeleton& skeleton)
{
  std::size_t leaves = 0;
  for(auto n : CGAL::make_range(boost::vertices(skeleton))) leaves += boost::out_degree(n, skeleton) == 1;
  return leaves;
}

template <class Point_3>
void check_ground_truth(const std::vector<Ground_truth_polyline<Point_3> >& truth, const char* function)
{
  for(std::size_t i = 0; i < truth.size(); ++i)
  {
    const auto& pl = truth[i];
    const std::string where = std::string(function) + ": ground-truth polyline " + std::to_string(i);
    if(pl.points.empty()) throw std::invalid_argument(where + " has no sample (it needs at least one)");
    if(pl.points.size() != pl.radius.size())
      throw std::invalid_argument(where + " has " + std::to_string(pl.points.size()) + " points but " +
                                  std::to_string(pl.radius.size()) + " radii (one radius per sample)");
    for(std::size_t k = 0; k < pl.radius.size(); ++k)
      if(!(pl.radius[k] > 0) || !std::isfinite(pl.radius[k]))
        throw std::invalid_argument(where + ", sample " + std::to_string(k) + ": radius " +
                                    std::to_string(pl.radius[k]) + " (radii must be finite and positive)");
  }
}

// The ground truth as segments (with the radii of their ends) and isolated points.
template <class K>
struct Truth_geometry
{
  using Point = typename K::Point_3;

  template <class Point_3>
  explicit Truth_geometry(const std::vector<Ground_truth_polyline<Point_3> >& truth)
  {
    for(const auto& pl : truth)
    {
      bool any = false;
      for(std::size_t k = 0; k + 1 < pl.points.size(); ++k)
      {
        const Point a = convert_point<Point>(pl.points[k]), b = convert_point<Point>(pl.points[k + 1]);
        if(a == b) continue;
        geometry.add_segment(a, b);
        segment_radius.push_back({pl.radius[k], pl.radius[k + 1]});
        any = true;
      }
      if(!any)
      {
        geometry.add_point(convert_point<Point>(pl.points.front()));
        point_radius.push_back(pl.radius.front());
      }
      for(double r : pl.radius) min_radius = std::min(min_radius, r);
    }
    geometry.build();
  }

  // The radius interpolated at the closest point `c`.
  double radius(const typename Segments_and_points<K>::Closest& c) const
  {
    if(!c.on_segment) return point_radius[c.index];
    const auto& s = geometry.segments()[c.index];
    const double l2 = squared_distance(s.source(), s.target());
    const double t = std::min(1., std::max(0., std::sqrt(squared_distance(s.source(), c.point) / l2)));
    return segment_radius[c.index][0] + t * (segment_radius[c.index][1] - segment_radius[c.index][0]);
  }

  Segments_and_points<K> geometry;
  std::vector<std::array<double, 2> > segment_radius;
  std::vector<double> point_radius;
  double min_radius = std::numeric_limits<double>::infinity();
};

// Length-weighted samples of segment [a, b]: `m` midpoints of equal pieces,
// with `m = ceil(length / step)`; calls f(point, t, weight).
template <class Point, class F>
void sample_segment(const Point& a, const Point& b, double step, const F& f)
{
  const double length = std::sqrt(squared_distance(a, b));
  if(!(length > 0)) return;
  const std::size_t m = std::max<std::size_t>(1, std::size_t(std::ceil(length / step)));
  const auto ab = b - a;
  for(std::size_t k = 0; k < m; ++k)
  {
    const double t = (double(k) + 0.5) / double(m);
    f(a + ab * t, t, length / double(m));
  }
}

} // namespace evaluation
} // namespace internal

/*!
\ingroup PkgGraphContractionSkeletonRef

Measures `skeleton` against the mesh it was computed from: graph and mesh topology, insideness,
the vertex mapping, visibility and centredness.

The skeleton is any CGAL-style skeleton: this package's, or
`Mean_curvature_flow_skeletonization<TriangleMesh>::Skeleton`. Node `n`'s position is
`skeleton[n].point` and its cluster is `skeleton[n].vertices`, a list of the mesh's vertex
descriptors.

<b>Definitions.</b>
- *Mesh components*: the connected components of the faces
  (`Polygon_mesh_processing::connected_components()`); an isolated vertex is a component of
  its own, of genus 0, not closed. The genus of a component with `V` vertices, `E` edges, `F`
  faces and `L` border loops is `(2 - (V - E + F) - L) / 2`, the genus of the surface with its
  holes capped. A component is closed when it has a face and no border. The *mesh is closed* when
  it has at least one face and all its components are closed.
- `topology_matches`: for every mesh component, the nodes listing its vertices all lie in one
  skeleton component, every one of its vertices is listed by a node, no other mesh component maps
  to that skeleton component, and its cycle rank equals the mesh component's genus; and every
  skeleton component is the image of a mesh component (no node is unused).
- `fraction_nodes_inside`: the fraction of nodes strictly inside the mesh (`Side_of_triangle_mesh`
  gives `ON_BOUNDED_SIDE`). NaN when the mesh is not closed.
- `fraction_edges_inside`: the fraction of edges whose two nodes are strictly inside and whose
  segment meets no face (`AABB_tree::do_intersect()`): an edge that leaves the shape (across a
  bend's outer side, a loop's hole, the gap between two fingers) counts as not inside. NaN when the
  mesh is not closed.
- `fraction_vertices_mapped`: the fraction of mesh vertices listed in the `vertices` of exactly
  one node.
- *Visibility*, a strict version of the reliability of Jiang et al.: a vertex `v` at `p_v` is
  visible from node `x` when `x` is strictly inside and the open segment `(x, p_v)` meets no face
  except those incident to `v` (an `AABB_tree` query; a face not incident to `v` that only touches
  the segment's end `p_v` is ignored too). `reliability_own_node` is the fraction of mesh
  vertices visible from their own node (the one node listing them); `reliability_any_node` the
  fraction visible from their own node or from at least one of their `k = 16` nearest nodes
  (a kd-tree query; tried nearest first). Vertices listed by no node, or by several, count as not
  visible. Both are NaN when the mesh is not closed.
- *Centredness error* of a node `n` at `x` with a non-empty cluster `V_n`: let `d` be the distance
  from `x` to the surface (the `AABB_tree`'s closest point) and `rho_i` the distance from `x` to
  `p_i`, `i` in `V_n`, orthogonally to the node's local skeleton direction `t`: with two
  neighbours, `t` runs from one neighbour to the other; with one, from `x` to it; with any other
  number of neighbours, or when `t` has zero length, `rho_i = |p_i - x|`. Then
  `c_n = 1 - d / mean_i(rho_i)`, clamped to [0, 1] (0 when the mean is 0). On a round tube a node on
  the axis has `c` close to 0 and a node off the axis by `delta` has `c` close to `delta / r`.
  `centredness_mean`, `centredness_p95` and `centredness_max` are the mean, nearest-rank 95th
  percentile and maximum of `c_n` over the nodes with a non-empty cluster (0 when there is none,
  or when the mesh has no face). This needs no inside: it is computed on any mesh.

Fractions and statistics over an empty set are 0.

\tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph` whose faces are triangles;
        its `vertex_descriptor` must be comparable with `<` (as for every CGAL mesh)
\tparam Skeleton a `boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, B>` whose
        vertex bundle `B` has a member `point` (a point with `x()`, `y()`, `z()`) and a member
        `vertices`, a range of `boost::graph_traits<TriangleMesh>::vertex_descriptor`
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the mesh the skeleton stands for; it may have borders and several components
\param skeleton the skeleton to measure
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
       listed below (CGAL 5.5's defaults: `CGAL::parameters::default_values()`, of type
       `CGAL::parameters::Default_named_parameters`)

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `tm`}
    \cgalParamType{a class model of `ReadablePropertyMap` with
                   `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and
                   `%Point_3` as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class}
    \cgalParamType{a class model of `Kernel`}
    \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the measures, see `Skeleton_evaluation`.
\throws std::invalid_argument when a face of `tm` is not a triangle, or a node lists a vertex
        descriptor that is not a vertex of `tm` (descriptors are compared by value, so a
        descriptor of another mesh that equals one of `tm`'s cannot be told apart).
*/
template <class TriangleMesh, class Skeleton, class NamedParameters = CGAL::parameters::Default_named_parameters>
Skeleton_evaluation evaluate_skeleton(const TriangleMesh& tm, const Skeleton& skeleton,
                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using VPM = typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Point = typename GT::Point_3;
  using Vector = typename GT::Vector_3;
  using Segment = typename GT::Segment_3;
  using Triangle = typename GT::Triangle_3;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  namespace ev = internal::evaluation;
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  constexpr std::size_t several = none - 1;

  const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, tm));
  const GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  Skeleton_evaluation ev_result;

  // ---- The mesh: vertex and face indices, triangle check.
  std::vector<vertex_descriptor> mesh_vertices;
  std::vector<Point> vertex_point;
  for(vertex_descriptor v : vertices(tm))
  {
    mesh_vertices.push_back(v);
    vertex_point.push_back(get(vpm, v));
  }
  const std::size_t nv = mesh_vertices.size();
  auto vindex = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  for(std::size_t i = 0; i < nv; ++i) put(vindex, mesh_vertices[i], i);
  std::vector<std::pair<vertex_descriptor, std::size_t> > sorted_vertices(nv);
  for(std::size_t i = 0; i < nv; ++i) sorted_vertices[i] = {mesh_vertices[i], i};
  std::sort(sorted_vertices.begin(), sorted_vertices.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });

  std::vector<face_descriptor> mesh_faces;
  std::vector<std::array<std::size_t, 3> > face_vertex;
  auto findex = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  for(face_descriptor f : faces(tm))
  {
    if(!CGAL::is_triangle(halfedge(f, tm), tm))
      throw std::invalid_argument("evaluate_skeleton(): face " + std::to_string(mesh_faces.size()) +
                                  " of the mesh is not a triangle (triangulate the mesh first, with "
                                  "CGAL::Polygon_mesh_processing::triangulate_faces())");
    put(findex, f, mesh_faces.size());
    const halfedge_descriptor h = halfedge(f, tm);
    face_vertex.push_back({get(vindex, target(h, tm)), get(vindex, target(next(h, tm), tm)),
                           get(vindex, source(h, tm))});
    mesh_faces.push_back(f);
  }
  const std::size_t nf = mesh_faces.size();

  // ---- Mesh components, their genus and closedness.
  std::vector<std::size_t> face_component(nf, 0);
  const std::size_t face_components =
    nf == 0 ? 0
            : std::size_t(Polygon_mesh_processing::connected_components(
                tm, boost::make_iterator_property_map(face_component.begin(), findex),
                CGAL::parameters::face_index_map(findex)));
  std::vector<std::size_t> vertex_component(nv, none);
  std::size_t ncomp = face_components;
  for(std::size_t i = 0; i < nv; ++i)
  {
    const halfedge_descriptor h = halfedge(mesh_vertices[i], tm);
    if(h != boost::graph_traits<TriangleMesh>::null_halfedge())
      for(halfedge_descriptor g : CGAL::halfedges_around_target(h, tm))
        if(!is_border(g, tm))
        {
          vertex_component[i] = face_component[get(findex, face(g, tm))];
          break;
        }
    if(vertex_component[i] == none) vertex_component[i] = ncomp++;  // isolated vertex
  }
  std::vector<long> comp_v(ncomp, 0), comp_f(ncomp, 0), comp_face_halfedges(ncomp, 0), comp_border(ncomp, 0),
    comp_loops(ncomp, 0);
  for(std::size_t i = 0; i < nv; ++i) ++comp_v[vertex_component[i]];
  {
    auto visited = get(CGAL::dynamic_halfedge_property_t<bool>(), tm);
    std::vector<halfedge_descriptor> border;
    for(std::size_t fi = 0; fi < nf; ++fi)
    {
      const std::size_t c = face_component[fi];
      ++comp_f[c];
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(mesh_faces[fi], tm), tm))
      {
        ++comp_face_halfedges[c];
        const halfedge_descriptor o = opposite(h, tm);
        if(is_border(o, tm))
        {
          ++comp_border[c];
          put(visited, o, false);
          border.push_back(o);
        }
      }
    }
    for(halfedge_descriptor h : border)
    {
      if(get(visited, h)) continue;
      ++comp_loops[face_component[get(findex, face(opposite(h, tm), tm))]];
      halfedge_descriptor g = h;
      do
      {
        put(visited, g, true);
        g = next(g, tm);
      } while(g != h);
    }
  }
  std::vector<long> comp_genus(ncomp, 0);
  std::vector<char> comp_closed(ncomp, 0);
  for(std::size_t c = 0; c < ncomp; ++c)
  {
    if(comp_f[c] == 0) continue;  // an isolated vertex: genus 0, not closed
    const long e = (comp_face_halfedges[c] + comp_border[c]) / 2;
    const long chi = comp_v[c] - e + comp_f[c];
    comp_genus[c] = (2 - chi - comp_loops[c]) / 2;
    comp_closed[c] = comp_loops[c] == 0;
  }
  ev_result.mesh_components = ncomp;
  for(std::size_t c = 0; c < ncomp; ++c)
  {
    ev_result.closed_mesh_components += comp_closed[c] ? 1 : 0;
    ev_result.mesh_genus += comp_genus[c];
  }
  const bool closed = nf > 0 && ev_result.closed_mesh_components == ncomp;

  // ---- The skeleton graph.
  const std::size_t nn = boost::num_vertices(skeleton);
  ev_result.nodes = nn;
  ev_result.edges = boost::num_edges(skeleton);
  std::vector<Point> node_point(nn);
  std::vector<std::vector<std::size_t> > neighbours(nn);
  for(std::size_t n = 0; n < nn; ++n) node_point[n] = ev::convert_point<Point>(skeleton[n].point);
  for(auto e : CGAL::make_range(boost::edges(skeleton)))
  {
    const std::size_t s = std::size_t(boost::source(e, skeleton)), t = std::size_t(boost::target(e, skeleton));
    neighbours[s].push_back(t);
    neighbours[t].push_back(s);
  }
  for(std::size_t n = 0; n < nn; ++n) ev_result.leaves += neighbours[n].size() == 1;
  std::vector<std::size_t> node_component(nn, 0);
  if(nn > 0) ev_result.skeleton_components = std::size_t(boost::connected_components(skeleton, node_component.data()));
  ev_result.cycle_rank = long(ev_result.edges) - long(nn) + long(ev_result.skeleton_components);

  // ---- The mapping: the owner node of every mesh vertex, and the clusters as indices.
  std::vector<std::size_t> owner(nv, none);
  std::vector<std::vector<std::size_t> > cluster(nn);
  for(std::size_t n = 0; n < nn; ++n)
    for(const vertex_descriptor& v : skeleton[n].vertices)
    {
      const auto it = std::lower_bound(sorted_vertices.begin(), sorted_vertices.end(), v,
                                       [](const auto& a, const vertex_descriptor& b) { return a.first < b; });
      if(it == sorted_vertices.end() || v < it->first)
        throw std::invalid_argument("evaluate_skeleton(): skeleton node " + std::to_string(n) +
                                    " lists a vertex descriptor that is not a vertex of the mesh "
                                    "(was the skeleton computed from another mesh?)");
      const std::size_t i = it->second;
      cluster[n].push_back(i);
      owner[i] = owner[i] == none || owner[i] == n ? n : several;
    }
  std::size_t mapped = 0;
  for(std::size_t i = 0; i < nv; ++i) mapped += owner[i] < several;
  ev_result.fraction_vertices_mapped = nv ? double(mapped) / double(nv) : 0.;

  // ---- Topology.
  {
    // Cycle rank E - V + 1 of every skeleton component (each edge counted at both ends).
    std::vector<long> skeleton_cycle_rank(ev_result.skeleton_components, 0),
      comp_half_edges(ev_result.skeleton_components, 0), comp_nodes(ev_result.skeleton_components, 0);
    for(std::size_t n = 0; n < nn; ++n)
    {
      comp_half_edges[node_component[n]] += long(neighbours[n].size());
      comp_nodes[node_component[n]] += 1;
    }
    for(std::size_t c = 0; c < ev_result.skeleton_components; ++c)
      skeleton_cycle_rank[c] = comp_half_edges[c] / 2 - comp_nodes[c] + 1;

    std::vector<std::size_t> image(ncomp, none);  // the skeleton component of a mesh component
    bool ok = true;
    for(std::size_t n = 0; n < nn && ok; ++n)
      for(std::size_t i : cluster[n])
      {
        std::size_t& im = image[vertex_component[i]];
        if(im == none) im = node_component[n];
        else if(im != node_component[n]) { ok = false; break; }
      }
    for(std::size_t i = 0; i < nv && ok; ++i) ok = owner[i] != none;
    std::vector<std::size_t> preimage(ev_result.skeleton_components, none);
    for(std::size_t c = 0; c < ncomp && ok; ++c)
    {
      const std::size_t s = image[c];
      if(s == none || preimage[s] != none || skeleton_cycle_rank[s] != comp_genus[c]) ok = false;
      else preimage[s] = c;
    }
    for(std::size_t s = 0; s < ev_result.skeleton_components && ok; ++s) ok = preimage[s] != none;
    ev_result.topology_matches = ok;
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  ev_result.fraction_nodes_inside = ev_result.fraction_edges_inside = ev_result.reliability_own_node =
    ev_result.reliability_any_node = nan;
  if(nf == 0) return ev_result;

  using Primitive = CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VPM>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<GT, Primitive> >;
  Tree tree(faces(tm).first, faces(tm).second, tm, vpm);
  tree.accelerate_distance_queries();

  // ---- Insideness and visibility (closed meshes).
  if(closed)
  {
    CGAL::Side_of_triangle_mesh<TriangleMesh, GT, VPM, Tree> side(tree, gt);
    std::vector<char> inside(nn, 0);
    std::size_t inside_count = 0;
    for(std::size_t n = 0; n < nn; ++n)
    {
      inside[n] = side(node_point[n]) == CGAL::ON_BOUNDED_SIDE;
      inside_count += inside[n];
    }
    ev_result.fraction_nodes_inside = nn ? double(inside_count) / double(nn) : 0.;
    std::size_t edges_inside = 0;
    for(auto e : CGAL::make_range(boost::edges(skeleton)))
    {
      const std::size_t a = std::size_t(boost::source(e, skeleton)), b = std::size_t(boost::target(e, skeleton));
      edges_inside += inside[a] && inside[b] &&
                      (node_point[a] == node_point[b] || !tree.do_intersect(Segment(node_point[a], node_point[b])));
    }
    ev_result.fraction_edges_inside = ev_result.edges ? double(edges_inside) / double(ev_result.edges) : 0.;

    const auto orientation = gt.orientation_3_object();
    std::vector<face_descriptor> hits;
    auto visible = [&](std::size_t n, std::size_t vi) {
      if(!inside[n]) return false;
      const Point& p = vertex_point[vi];
      hits.clear();
      tree.all_intersected_primitives(Segment(node_point[n], p), std::back_inserter(hits));
      for(face_descriptor f : hits)
      {
        const auto& fv = face_vertex[get(findex, f)];
        if(fv[0] == vi || fv[1] == vi || fv[2] == vi) continue;
        const Point &a = vertex_point[fv[0]], &b = vertex_point[fv[1]], &c = vertex_point[fv[2]];
        // A face touching the segment only at its end p_v does not block it.
        if(Triangle(a, b, c).has_on(p) && orientation(a, b, c, node_point[n]) != CGAL::COPLANAR) continue;
        return false;
      }
      return true;
    };

    constexpr unsigned k = 16;
    using Search = ev::Point_index_search<GT>;
    std::unique_ptr<Search> kd;
    if(nn > 0) kd.reset(new Search(node_point));
    std::size_t own = 0, any = 0;
    for(std::size_t vi = 0; vi < nv; ++vi)
    {
      if(owner[vi] >= several) continue;
      bool seen = visible(owner[vi], vi);
      own += seen;
      if(!seen)
      {
        typename Search::Search search(kd->tree, vertex_point[vi], unsigned((std::min<std::size_t>)(k, nn)), 0, true,
                                       typename Search::Distance(kd->map));
        for(auto it = search.begin(); it != search.end() && !seen; ++it)
          if(it->first != owner[vi]) seen = visible(it->first, vi);
      }
      any += seen;
    }
    ev_result.reliability_own_node = double(own) / double(nv);
    ev_result.reliability_any_node = double(any) / double(nv);
  }

  // ---- Centredness (any mesh with a face).
  std::vector<double> centredness;
  for(std::size_t n = 0; n < nn; ++n)
  {
    if(cluster[n].empty()) continue;
    const Point& x = node_point[n];
    Vector t = NULL_VECTOR;
    if(neighbours[n].size() == 2) t = node_point[neighbours[n][1]] - node_point[neighbours[n][0]];
    else if(neighbours[n].size() == 1) t = node_point[neighbours[n][0]] - x;
    const double t2 = CGAL::to_double(t.squared_length());
    double sum = 0;
    for(std::size_t i : cluster[n])
    {
      const Vector w = vertex_point[i] - x;
      double r2 = CGAL::to_double(w.squared_length());
      if(t2 > 0)
      {
        const double along = CGAL::to_double(w * t);
        r2 -= along * along / t2;
      }
      sum += std::sqrt(std::max(0., r2));
    }
    const double mean = sum / double(cluster[n].size());
    const double d = std::sqrt(CGAL::to_double(tree.squared_distance(x)));
    const double c = mean > 0 ? 1 - d / mean : 0.;
    centredness.push_back(std::min(1., std::max(0., c)));
  }
  ev::statistics(centredness, ev_result.centredness_mean, ev_result.centredness_p95, ev_result.centredness_max);
  return ev_result;
}

/*!
\ingroup PkgGraphContractionSkeletonRef

Measures `skeleton` against a ground-truth curve skeleton `truth` (see `Ground_truth_polyline`).

<b>Definitions.</b> The true curve is the union of the segments between consecutive samples of the
polylines, plus the single samples of one-sample polylines (as points); the radius along a segment
is interpolated linearly between its samples. The skeleton is the union of its edges (as segments),
plus its *isolated nodes*, the nodes with no edge of positive length (as points). Closest points are
found with `AABB_tree`s of `AABB_segment_primitive`s and kd-trees.
- `node_error_mean`, `node_error_p95`, `node_error_max`: over all nodes, the distance from the
  node to the true curve divided by the radius interpolated at the closest point; mean,
  nearest-rank 95th percentile and maximum (0 for an empty skeleton).
- `recall`: the true curve is sampled with step `h` (below): every segment is split into
  `ceil(length / h)` equal pieces, each represented by its midpoint with the piece's length as
  weight; one-sample polylines weigh the smallest truth radius. `recall` is the weighted fraction
  of these samples whose distance to the skeleton is at most their radius (0 for an empty
  skeleton).
- `precision`: the skeleton's edges are sampled the same way, and isolated nodes weigh the
  smallest truth radius; `precision` is the weighted fraction of these samples whose distance to
  the true curve is at most the radius at their closest point of the true curve (0 when the
  skeleton has no sample).
- `h` is one eighth of the smallest truth radius, but at least a millionth of the total length of
  the truth and the skeleton (which bounds the work).
- `skeleton_leaves`: nodes of degree 1. `truth_leaves`: the first and last samples of the
  polylines that have at least two samples and are not closed (first sample != last sample) and
  that are equal to no end (first or last sample) of any other polyline; a one-sample polyline
  has no leaf.

\tparam Skeleton as in `evaluate_skeleton()` (only `point` is used)
\tparam Point_3 a point type of a CGAL kernel; distances are computed in that kernel

\throws std::invalid_argument when `truth` is empty, or a polyline has no sample, not one radius
        per sample, or a radius that is not finite and positive.
*/
template <class Skeleton, class Point_3>
Ground_truth_evaluation evaluate_against_ground_truth(const Skeleton& skeleton,
                                                      const std::vector<Ground_truth_polyline<Point_3> >& truth)
{
  namespace ev = internal::evaluation;
  using K = typename CGAL::Kernel_traits<Point_3>::Kernel;
  using Point = typename K::Point_3;
  const char* const function = "evaluate_against_ground_truth()";
  if(truth.empty()) throw std::invalid_argument(std::string(function) + ": the ground truth has no polyline");
  ev::check_ground_truth(truth, function);

  Ground_truth_evaluation result;
  const ev::Truth_geometry<K> true_curve(truth);
  ev::Segments_and_points<K> skeleton_curve;
  std::vector<char> isolated;
  ev::skeleton_geometry(skeleton, skeleton_curve, &isolated);
  const std::size_t nn = boost::num_vertices(skeleton);
  result.nodes = nn;

  // Node errors.
  std::vector<double> errors;
  errors.reserve(nn);
  for(std::size_t n = 0; n < nn; ++n)
  {
    const auto c = true_curve.geometry.closest(ev::convert_point<Point>(skeleton[n].point));
    errors.push_back(std::sqrt(c.squared_distance) / true_curve.radius(c));
  }
  ev::statistics(errors, result.node_error_mean, result.node_error_p95, result.node_error_max);

  // The sampling step.
  double length = 0;
  for(const auto& s : true_curve.geometry.segments()) length += std::sqrt(ev::squared_distance(s.source(), s.target()));
  for(const auto& s : skeleton_curve.segments()) length += std::sqrt(ev::squared_distance(s.source(), s.target()));
  const double step = std::max(true_curve.min_radius / 8, length * 1e-6);

  // Recall.
  if(!skeleton_curve.empty())
  {
    double total = 0, covered = 0;
    const auto& segments = true_curve.geometry.segments();
    for(std::size_t j = 0; j < segments.size(); ++j)
    {
      const auto& r = true_curve.segment_radius[j];
      ev::sample_segment(segments[j].source(), segments[j].target(), step, [&](const Point& q, double t, double w) {
        const double radius = r[0] + t * (r[1] - r[0]);
        total += w;
        if(skeleton_curve.closest(q).squared_distance <= radius * radius) covered += w;
      });
    }
    const auto& points = true_curve.geometry.points();
    for(std::size_t j = 0; j < points.size(); ++j)
    {
      total += true_curve.min_radius;
      const double radius = true_curve.point_radius[j];
      if(skeleton_curve.closest(points[j]).squared_distance <= radius * radius) covered += true_curve.min_radius;
    }
    result.recall = total > 0 ? covered / total : 0.;
  }

  // Precision.
  {
    double total = 0, covered = 0;
    auto add = [&](const Point& q, double w) {
      const auto c = true_curve.geometry.closest(q);
      const double radius = true_curve.radius(c);
      total += w;
      if(c.squared_distance <= radius * radius) covered += w;
    };
    for(const auto& s : skeleton_curve.segments())
      ev::sample_segment(s.source(), s.target(), step, [&](const Point& q, double, double w) { add(q, w); });
    for(std::size_t n = 0; n < nn; ++n)
      if(isolated[n]) add(ev::convert_point<Point>(skeleton[n].point), true_curve.min_radius);
    result.precision = total > 0 ? covered / total : 0.;
  }

  // Leaves.
  result.skeleton_leaves = ev::skeleton_leaves(skeleton);
  std::multimap<std::array<double, 3>, std::size_t> ends;
  auto key = [](const Point_3& p) {
    return std::array<double, 3>{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  };
  for(std::size_t i = 0; i < truth.size(); ++i)
  {
    ends.emplace(key(truth[i].points.front()), i);
    if(truth[i].points.size() > 1) ends.emplace(key(truth[i].points.back()), i);
  }
  for(std::size_t i = 0; i < truth.size(); ++i)
  {
    const auto& pts = truth[i].points;
    if(pts.size() < 2 || pts.front() == pts.back()) continue;
    for(const Point_3* end : {&pts.front(), &pts.back()})
    {
      bool shared = false;
      const auto range = ends.equal_range(key(*end));
      for(auto it = range.first; it != range.second && !shared; ++it)
        shared = it->second != i && (truth[it->second].points.front() == *end || truth[it->second].points.back() == *end);
      result.truth_leaves += !shared;
    }
  }
  return result;
}

/*!
\ingroup PkgGraphContractionSkeletonRef

The symmetric Hausdorff distance between two skeletons, as geometric sets: their edges (segments)
and their nodes, in the input's units.

Each skeleton is sampled at its nodes and along its edges, with a step of 1/1000 of the diagonal
of the bounding box of both skeletons' nodes (but at least a millionth of their total edge length);
the distance from every sample to the other skeleton (its edges and isolated nodes, exactly, with an
`AABB_tree`) is taken, and the largest in either direction is returned. The result is exact up to
half a step. Two empty skeletons are at distance 0; an empty and a non-empty one at infinity.

\tparam Skeleton, OtherSkeleton as in `evaluate_skeleton()` (only `point` is used); distances are
        computed in the kernel of `Skeleton`'s points
*/
template <class Skeleton, class OtherSkeleton>
double skeleton_hausdorff_distance(const Skeleton& a, const OtherSkeleton& b)
{
  namespace ev = internal::evaluation;
  using Bundle = typename boost::vertex_bundle_type<Skeleton>::type;
  using Point = typename std::decay<decltype(std::declval<Bundle&>().point)>::type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  const std::size_t na = boost::num_vertices(a), nb = boost::num_vertices(b);
  if(na == 0 && nb == 0) return 0.;
  if(na == 0 || nb == 0) return std::numeric_limits<double>::infinity();

  ev::Segments_and_points<K> ga, gb;
  ev::skeleton_geometry(a, ga);
  ev::skeleton_geometry(b, gb);
  CGAL::Bbox_3 box;
  for(std::size_t n = 0; n < na; ++n) box += ev::convert_point<Point>(a[n].point).bbox();
  for(std::size_t n = 0; n < nb; ++n) box += ev::convert_point<Point>(b[n].point).bbox();
  double length = 0;
  for(const auto* g : {&ga, &gb})
    for(const auto& s : g->segments()) length += std::sqrt(ev::squared_distance(s.source(), s.target()));
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  const double step = std::max(diagonal * 1e-3, length * 1e-6);

  auto one_sided = [step](const auto& from_skeleton, std::size_t n, const ev::Segments_and_points<K>& from,
                          const ev::Segments_and_points<K>& to) {
    double worst = 0;
    for(std::size_t i = 0; i < n; ++i)
      worst = std::max(worst, to.closest(ev::convert_point<Point>(from_skeleton[i].point)).squared_distance);
    if(step > 0)
      for(const auto& s : from.segments())
        ev::sample_segment(s.source(), s.target(), step, [&](const Point& q, double, double) {
          worst = std::max(worst, to.closest(q).squared_distance);
        });
    return std::sqrt(worst);
  };
  return std::max(one_sided(a, na, ga, gb), one_sided(b, nb, gb, ga));
}

/*!
\ingroup PkgGraphContractionSkeletonRef

Reads a ground-truth curve skeleton.

<b>File format.</b> Text. Lines starting with `#` (after optional blanks) are comments; blank
lines are ignored. Every other line is one polyline:
\code
n x1 y1 z1 r1 x2 y2 z2 r2 ... xn yn zn rn
\endcode
with `n >= 1` samples, each a position followed by the local radius `r > 0` (finite). A polyline
of one sample is a point skeleton; a closed loop repeats its first sample at the end; polylines
meeting at a junction share the junction's coordinates exactly. Numbers are read in the classic
("C") locale. An input without polylines gives an empty vector.

\tparam Point_3 a point type constructible from three `double`s

\throws std::runtime_error naming the line (1-based) and what is wrong on malformed input: a
        count that is not a positive integer, too few or too many numbers, a token that is not a
        finite number, a radius that is not positive; also when the stream fails while reading.
*/
template <class Point_3>
std::vector<Ground_truth_polyline<Point_3> > read_ground_truth(std::istream& in)
{
  std::vector<Ground_truth_polyline<Point_3> > result;
  std::string line;
  std::size_t line_number = 0;
  while(std::getline(in, line))
  {
    ++line_number;
    const std::size_t first = line.find_first_not_of(" \t\r\f\v");
    if(first == std::string::npos || line[first] == '#') continue;
    auto fail = [&](const std::string& what) {
      throw std::runtime_error("read_ground_truth(): line " + std::to_string(line_number) + ": " + what);
    };
    std::istringstream tokens_in(line);
    tokens_in.imbue(std::locale::classic());
    std::vector<std::string> tokens;
    for(std::string token; tokens_in >> token;) tokens.push_back(token);

    const std::string& count = tokens.front();
    if(count.find_first_not_of("0123456789") != std::string::npos || count.size() > 12)
      fail("the first number, the sample count, must be a positive integer, not '" + count + "'");
    const std::size_t n = std::size_t(std::stoull(count));
    if(n == 0) fail("the sample count must be at least 1");
    if(tokens.size() != 1 + 4 * n)
      fail("a polyline of " + std::to_string(n) + (n == 1 ? " sample" : " samples") + " needs " + std::to_string(4 * n) +
           " numbers after the count (x y z r per sample), found " + std::to_string(tokens.size() - 1));
    std::vector<double> values(4 * n);
    for(std::size_t k = 0; k < 4 * n; ++k)
    {
      std::istringstream number(tokens[k + 1]);
      number.imbue(std::locale::classic());
      double x = 0;
      number >> x;
      if(number.fail() || !number.eof() || !std::isfinite(x))
        fail("'" + tokens[k + 1] + "' (number " + std::to_string(k + 2) + " of the line) is not a finite number");
      values[k] = x;
    }
    Ground_truth_polyline<Point_3> polyline;
    for(std::size_t s = 0; s < n; ++s)
    {
      if(!(values[4 * s + 3] > 0))
        fail("the radius of sample " + std::to_string(s + 1) + " is " + tokens[4 * s + 4] + "; radii must be positive");
      polyline.points.push_back(Point_3(values[4 * s], values[4 * s + 1], values[4 * s + 2]));
      polyline.radius.push_back(values[4 * s + 3]);
    }
    result.push_back(std::move(polyline));
  }
  if(in.bad()) throw std::runtime_error("read_ground_truth(): the stream failed after line " + std::to_string(line_number));
  return result;
}

/*!
\ingroup PkgGraphContractionSkeletonRef

Writes a ground-truth curve skeleton in the format `read_ground_truth()` reads: a comment line,
then one line per polyline, with 17 significant digits (`double`s read back exactly), in the
classic ("C") locale whatever the stream's.

\throws std::invalid_argument when a polyline has no sample, not one radius per sample, or a radius
        that is not finite and positive (the file could not be read back).
*/
template <class Point_3>
void write_ground_truth(std::ostream& out, const std::vector<Ground_truth_polyline<Point_3> >& truth)
{
  internal::evaluation::check_ground_truth(truth, "write_ground_truth()");
  out << "# ground-truth curve skeleton: one polyline per line, n x1 y1 z1 r1 ... xn yn zn rn\n";
  for(const auto& pl : truth)
  {
    std::ostringstream line;
    line.imbue(std::locale::classic());
    line.precision(17);
    line << pl.points.size();
    for(std::size_t k = 0; k < pl.points.size(); ++k)
      line << ' ' << CGAL::to_double(pl.points[k].x()) << ' ' << CGAL::to_double(pl.points[k].y()) << ' '
           << CGAL::to_double(pl.points[k].z()) << ' ' << pl.radius[k];
    line << '\n';
    out << line.str();
  }
}

} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
