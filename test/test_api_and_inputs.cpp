// The public interface: mesh types, kernels, drop-in compatibility with
// CGAL's MCF skeleton, named parameters, the step-by-step class, the
// defined behaviour on every kind of bad or unusual input, and the
// evaluation module (measures with known answers on hand-made skeletons).
#define BOOST_TEST_MODULE api_and_inputs
#include <boost/test/unit_test.hpp>

#include "generated_shapes.h"
#include "skeleton_checks.h"
#include "../tools/plain_off_reader.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Graph_contraction_skeleton/evaluation.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/extract_graph_contraction_skeleton.h>
#include <CGAL/extract_graph_contraction_skeleton_from_polygon_soup.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gcs = CGAL::Graph_contraction_skeleton;
namespace np = gcs::parameters;
using EPICK = CGAL::Exact_predicates_inexact_constructions_kernel;
using SC = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<EPICK::Point_3>;

namespace {

using gcs_test::read_cgal_mesh;

// Runs the free function with a std::map as vertex-to-node map and checks
// the mapping guarantees (clusters connected unless the report says that
// vertices were mapped apart from their node's patch); returns the report.
template <class M, class Skeleton, class NP = CGAL::parameters::Default_named_parameters>
gcs::Skeletonization_report run_and_check_mapping(const M& mesh, Skeleton& skeleton,
                                                  const NP& nps = CGAL::parameters::default_values())
{
  using vd = typename boost::graph_traits<M>::vertex_descriptor;
  std::map<vd, std::size_t> store;
  boost::associative_property_map<std::map<vd, std::size_t> > node(store);
  gcs::Skeletonization_report r = CGAL::extract_graph_contraction_skeleton(mesh, skeleton, node, nps);
  BOOST_TEST(gcs_test::mapping_violation(mesh, skeleton, node, r.vertices_mapped_apart == 0) == "");
  return r;
}

// Code written for MCF's skeleton: uses only `point` and `vertices`.
template <class Skeleton>
std::pair<double, std::size_t> summarize(const Skeleton& skeleton)
{
  double x = 0;
  std::size_t carried = 0;
  for(auto v : CGAL::make_range(vertices(skeleton)))
  {
    x += CGAL::to_double(skeleton[v].point.x());
    carried += skeleton[v].vertices.size();
  }
  return {x, carried};
}

// A torus made of quads (and one pentagon-free ring of quads): polygon faces.
Mesh quad_torus(int nu = 40, int nv = 12, double R = 2, double r = 0.6)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v(nu * nv);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
      v[i * nv + j] = m.add_vertex(EPICK::Point_3((R + r * std::cos(b)) * std::cos(a),
                                                  (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)));
    }
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      const int i1 = (i + 1) % nu, j1 = (j + 1) % nv;
      m.add_face(v[i * nv + j], v[i1 * nv + j], v[i1 * nv + j1], v[i * nv + j1]);
    }
  return m;
}

} // namespace

BOOST_AUTO_TEST_SUITE(mesh_types_and_kernels)

BOOST_AUTO_TEST_CASE(surface_mesh_and_polyhedron_with_two_kernels)
{
  {
    auto m = read_cgal_mesh<CGAL::Surface_mesh<SC::Point_3> >("eight.off");
    CGAL::Graph_contraction_skeletonization<CGAL::Surface_mesh<SC::Point_3> >::Skeleton s;
    BOOST_TEST(run_and_check_mapping(m, s).topology_verified);
    BOOST_TEST(gcs_test::cycle_rank(s) == 2);
  }
  {
    auto m = read_cgal_mesh<CGAL::Polyhedron_3<EPICK> >("eight.off");
    CGAL::Graph_contraction_skeletonization<CGAL::Polyhedron_3<EPICK> >::Skeleton s;
    BOOST_TEST(run_and_check_mapping(m, s).topology_verified);
    BOOST_TEST(gcs_test::cycle_rank(s) == 2);
  }
  {
    auto m = read_cgal_mesh<CGAL::Polyhedron_3<SC> >("knot1.off");
    CGAL::Graph_contraction_skeletonization<CGAL::Polyhedron_3<SC> >::Skeleton s;
    BOOST_TEST(run_and_check_mapping(m, s).topology_verified);
    BOOST_TEST(gcs_test::cycle_rank(s) == 1);
  }
}

// A custom vertex point map: the skeleton follows the map, not the mesh's points.
BOOST_AUTO_TEST_CASE(vertex_point_map_parameter)
{
  Mesh m = read_cgal_mesh<Mesh>("eight.off");
  auto shifted = m.add_property_map<Mesh::Vertex_index, EPICK::Point_3>("v:shifted").first;
  for(auto v : m.vertices()) shifted[v] = m.point(v) + EPICK::Vector_3(10, 0, 0);
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton plain, moved;
  CGAL::extract_graph_contraction_skeleton(m, plain);
  CGAL::extract_graph_contraction_skeleton(m, moved, np::vertex_point_map(shifted));
  BOOST_TEST_REQUIRE(boost::num_vertices(plain) == boost::num_vertices(moved));
  for(auto n : CGAL::make_range(vertices(plain)))
    BOOST_TEST(std::abs(moved[n].point.x() - plain[n].point.x() - 10) < 1e-9);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(mcf_compatibility)

// One function template accepts MCF's skeleton and ours; our function also
// fills MCF's Skeleton type itself.
BOOST_AUTO_TEST_CASE(same_skeleton_type_as_mcf)
{
  Mesh m = read_cgal_mesh<Mesh>("eight.off");
  using MCF_skeleton = CGAL::Mean_curvature_flow_skeletonization<Mesh>::Skeleton;
  using Our_skeleton = CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton;
  MCF_skeleton mcf;
  CGAL::extract_mean_curvature_flow_skeleton(m, mcf);
  Our_skeleton ours;
  CGAL::extract_graph_contraction_skeleton(m, ours);
  MCF_skeleton ours_in_mcf_type;
  CGAL::extract_graph_contraction_skeleton(m, ours_in_mcf_type);
  BOOST_TEST(summarize(mcf).second == num_vertices(m));  // MCF maps every vertex too
  BOOST_TEST(summarize(ours).second == num_vertices(m));
  BOOST_TEST(summarize(ours).first == summarize(ours_in_mcf_type).first);
  static_assert(std::is_same<decltype(ours[0].point), decltype(mcf[0].point)>::value, "same point type");
  static_assert(std::is_same<decltype(ours[0].vertices), decltype(mcf[0].vertices)>::value, "same vertex list");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(parameters_and_steps)

BOOST_AUTO_TEST_CASE(combine_reads_every_pack)
{
  auto p = np::combine(np::initial_seed_count(77.), np::reduction_ratio(0.5), CGAL::parameters::random_seed(9u),
                       np::eccentricity_weight(0.25));
  using CGAL::parameters::get_parameter;
  BOOST_TEST(get_parameter(p, gcs::internal_np::initial_seed_count_t()) == 77.);
  BOOST_TEST(get_parameter(p, gcs::internal_np::reduction_ratio_t()) == 0.5);
  BOOST_TEST(get_parameter(p, CGAL::internal_np::random_seed) == 9u);
  BOOST_TEST(get_parameter(p, gcs::internal_np::eccentricity_weight_t()) == 0.25);
}

BOOST_AUTO_TEST_CASE(callback_stops_cleanly)
{
  Mesh m = read_cgal_mesh<Mesh>("elephant.off");
  unsigned calls = 0;
  auto cb = [&](const gcs::Progress& p) {
    ++calls;
    BOOST_TEST(p.iteration == calls);
    return p.iteration < 2;
  };
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton s;
  auto r = run_and_check_mapping(m, s, np::callback(std::function<bool(const gcs::Progress&)>(cb)));
  BOOST_TEST(calls == 2u);
  BOOST_TEST(r.stopped_by_callback);
  BOOST_TEST(!r.converged);
  BOOST_TEST(!r.topology_verified);
  BOOST_TEST(r.message.find("callback") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(iteration_limit_is_reported)
{
  Mesh m = read_cgal_mesh<Mesh>("elephant.off");
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton s;
  auto r = run_and_check_mapping(m, s, np::maximum_number_of_iterations(2u));
  BOOST_TEST(r.iterations == 2u);
  BOOST_TEST(!r.converged);
  BOOST_TEST(!r.topology_verified);
  BOOST_TEST(r.message.find("did not converge") != std::string::npos);
}

// Where the iterations stall in every attempt, the skeleton output is the
// level-set slicing if it has the input's topology, checked against the
// genus: CGAL's boeing.off (122 components with borders, holes capped) stalls;
// its converged graph had 59 cycles, the slicing has none.
BOOST_AUTO_TEST_CASE(stalled_iterations_fall_back_on_a_slicing_with_the_input_topology)
{
  Mesh m = read_cgal_mesh<Mesh>("boeing.off");
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton s;
  auto r = run_and_check_mapping(m, s);
  BOOST_TEST(!r.converged);
  BOOST_TEST(r.message.find("level-set slicing") != std::string::npos, r.message);
  BOOST_TEST_REQUIRE(r.components.size() == 122u);
  for(const auto& c : r.components)
  {
    BOOST_TEST(c.cycle_rank == c.genus);
    BOOST_TEST(c.nodes >= 1u);
  }
  BOOST_TEST(!r.topology_verified);  // borders: not certified
}

BOOST_AUTO_TEST_CASE(out_of_range_parameters_throw)
{
  Mesh m = read_cgal_mesh<Mesh>("eight.off");
  using S = CGAL::Graph_contraction_skeletonization<Mesh>;
  BOOST_CHECK_THROW(S(m, np::reduction_ratio(0.)), gcs::Invalid_input);
  BOOST_CHECK_THROW(S(m, np::reduction_ratio(1.5)), gcs::Invalid_input);
  BOOST_CHECK_THROW(S(m, np::initial_seed_count(0.)), gcs::Invalid_input);
  BOOST_CHECK_THROW(S(m, np::eccentricity_weight(-1.)), gcs::Invalid_input);
  BOOST_CHECK_THROW(S(m, np::maximum_number_of_iterations(0u)), gcs::Invalid_input);
  BOOST_CHECK_THROW(S(m, np::node_spacing(-1.)), gcs::Invalid_input);
  BOOST_CHECK_THROW(S(m, np::node_spacing(std::numeric_limits<double>::infinity())), gcs::Invalid_input);
}

// node_spacing(0) outputs the converged graph, whose nodes are the clusters
// the step API shows; the default refines it into more nodes with the same
// topology, and a finer spacing gives more nodes still.
BOOST_AUTO_TEST_CASE(node_spacing_refines_the_converged_graph)
{
  Mesh m = read_cgal_mesh<Mesh>("knot1.off");
  using S = CGAL::Graph_contraction_skeletonization<Mesh>;
  std::size_t nodes[3] = {0, 0, 0};
  const double spacing[3] = {0., 1., 0.5};
  for(int i = 0; i < 3; ++i)
  {
    S::Skeleton s;
    auto r = run_and_check_mapping(m, s, np::node_spacing(spacing[i]));
    BOOST_TEST(r.topology_verified);
    BOOST_TEST(gcs_test::cycle_rank(s) == 1);
    nodes[i] = boost::num_vertices(s);
  }
  BOOST_TEST(nodes[0] < nodes[1]);
  BOOST_TEST(nodes[1] < nodes[2]);
}

// The step-by-step API: the graph shrinks, clusters and nodes agree, and
// run() after manual steps certifies the result.
BOOST_AUTO_TEST_CASE(step_by_step)
{
  Mesh m = read_cgal_mesh<Mesh>("knot1.off");
  CGAL::Graph_contraction_skeletonization<Mesh> sk(m);
  BOOST_TEST(sk.number_of_nodes() == num_vertices(m));  // G starts as a copy of the mesh
  BOOST_TEST(sk.number_of_edges() == num_edges(m));
  BOOST_TEST(sk.inessential_triangles().size() == num_faces(m));
  std::size_t previous = sk.number_of_nodes();
  while(sk.step())
  {
    BOOST_TEST(sk.number_of_nodes() <= previous);
    previous = sk.number_of_nodes();
    for(auto v : m.vertices()) BOOST_TEST_REQUIRE(sk.node_of(v) < sk.number_of_nodes());
  }
  BOOST_TEST(sk.converged());
  BOOST_TEST(sk.inessential_triangles().empty());
  BOOST_TEST(!sk.step());
  const auto r = sk.run();
  BOOST_TEST(r.topology_verified);
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton s;
  sk.convert_to_skeleton(s);
  BOOST_TEST(gcs_test::cycle_rank(s) == 1);
  BOOST_TEST(sk.edges().size() == boost::num_edges(s));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(unusual_input)

BOOST_AUTO_TEST_CASE(empty_mesh_gives_empty_skeleton)
{
  Mesh m;
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton s;
  auto r = CGAL::extract_graph_contraction_skeleton(m, s);
  BOOST_TEST(boost::num_vertices(s) == 0u);
  BOOST_TEST(r.components.empty());
  BOOST_TEST(r.converged);
}

// Quads are fan-triangulated internally: a quad torus has a one-cycle skeleton.
BOOST_AUTO_TEST_CASE(polygon_faces_are_handled)
{
  Mesh m = quad_torus();
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton s;
  auto r = run_and_check_mapping(m, s);
  BOOST_TEST(r.topology_verified);
  BOOST_TEST(gcs_test::cycle_rank(s) == 1);
}

// Isolated vertices become isolated nodes of their own.
BOOST_AUTO_TEST_CASE(isolated_vertices_are_their_own_nodes)
{
  Mesh m = gcs_test::torus().mesh;
  const auto a = m.add_vertex(EPICK::Point_3(0, 0, 0)), b = m.add_vertex(EPICK::Point_3(10, 0, 0));
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton s;
  std::map<Mesh::Vertex_index, std::size_t> store;
  boost::associative_property_map<std::map<Mesh::Vertex_index, std::size_t> > node(store);
  auto r = CGAL::extract_graph_contraction_skeleton(m, s, node);
  BOOST_TEST(gcs_test::mapping_violation(m, s, node, r.vertices_mapped_apart == 0) == "");
  BOOST_TEST(boost::degree(node[a], s) == 0u);
  BOOST_TEST(s[node[a]].vertices.size() == 1u);
  BOOST_TEST(CGAL::squared_distance(s[node[b]].point, m.point(b)) < 1e-20);
  BOOST_TEST(gcs_test::skeleton_components(s) == 3u);
  BOOST_TEST(gcs_test::cycle_rank(s) == 1);
  BOOST_TEST(r.components.size() == 3u);
  BOOST_TEST(r.topology_verified);
  BOOST_TEST(r.nodes_inside);  // the torus' nodes; isolated vertices have no inside
}

// A vertex moved onto its neighbour: zero-area faces and a duplicated point.
BOOST_AUTO_TEST_CASE(zero_area_faces_and_duplicated_points)
{
  Mesh m = gcs_test::torus().mesh;
  const auto v = *m.vertices().begin();
  const auto w = source(halfedge(v, m), m);
  m.point(v) = m.point(w);
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton s;
  auto r = run_and_check_mapping(m, s);
  BOOST_TEST(r.topology_verified);
  BOOST_TEST(gcs_test::cycle_rank(s) == 1);
}

// Several components: one skeleton component each, each certified.
BOOST_AUTO_TEST_CASE(several_components)
{
  Mesh m = gcs_test::torus().mesh;
  Mesh other = gcs_test::capsule().mesh;
  for(auto v : other.vertices()) other.point(v) = other.point(v) + EPICK::Vector_3(0, 0, 5);
  CGAL::copy_face_graph(other, m);
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton s;
  auto r = run_and_check_mapping(m, s);
  BOOST_TEST(gcs_test::skeleton_components(s) == 2u);
  BOOST_TEST(gcs_test::cycle_rank(s) == 1);
  BOOST_TEST_REQUIRE(r.components.size() == 2u);
  BOOST_TEST(r.topology_verified);
}

// Borders: no crash, a full mapping, and the report says it is not certified.
BOOST_AUTO_TEST_CASE(mesh_with_a_hole_is_flagged)
{
  Mesh m = gcs_test::torus().mesh;
  std::vector<Mesh::Face_index> doomed(m.faces().begin(), m.faces().begin() + 5);
  for(auto f : doomed) CGAL::Euler::remove_face(halfedge(f, m), m);
  m.collect_garbage();
  BOOST_TEST_REQUIRE(!CGAL::is_closed(m));
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton s;
  auto r = run_and_check_mapping(m, s);
  BOOST_TEST(!r.topology_verified);
  BOOST_TEST(r.message.find("borders") != std::string::npos);
}

// Non-manifold and inconsistent input reaches the package as polygon lists
// (a halfedge mesh cannot hold it); the builder names the problem.
BOOST_AUTO_TEST_CASE(non_manifold_polygons_are_rejected)
{
  using gcs::internal::Index;
  gcs::internal::Surface_graph g;
  gcs::internal::Input_topology t;
  // Two tetrahedra sharing one vertex (0): a non-manifold vertex.
  const std::vector<double> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1};
  const std::vector<std::vector<Index> > bowtie = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                                                   {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
  try { gcs::internal::surface_graph_from_polygons(p, bowtie, g, t); BOOST_FAIL("accepted a non-manifold vertex"); }
  catch(const gcs::Invalid_input& e) { BOOST_TEST(std::string(e.what()).find("non-manifold vertices") != std::string::npos); }
  // Three triangles on one edge.
  const std::vector<std::vector<Index> > fin = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  BOOST_CHECK_THROW(gcs::internal::surface_graph_from_polygons(p, fin, g, t), gcs::Invalid_input);
  // A face with a repeated vertex, an index out of range, a NaN.
  BOOST_CHECK_THROW(gcs::internal::surface_graph_from_polygons(p, {{0, 1, 1}}, g, t), gcs::Invalid_input);
  BOOST_CHECK_THROW(gcs::internal::surface_graph_from_polygons(p, {{0, 1, 9}}, g, t), gcs::Invalid_input);
  std::vector<double> nan = p;
  nan[4] = std::nan("");
  BOOST_CHECK_THROW(gcs::internal::surface_graph_from_polygons(nan, {{0, 1, 2}}, g, t), gcs::Invalid_input);
  // The same tetrahedron twice, once reversed: consistent orientation fails.
  const std::vector<std::vector<Index> > flipped = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 3, 2}};
  BOOST_CHECK_THROW(gcs::internal::surface_graph_from_polygons(p, flipped, g, t), gcs::Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()

// The polygon soup entry point gives what the mesh one gives on the mesh of
// the same points and faces, whatever the soup's types; and it checks its
// input as the mesh one does.
BOOST_AUTO_TEST_SUITE(polygon_soup)

template <class Soup_skeleton, class Mesh_skeleton>
void check_same_skeleton(const Soup_skeleton& a, const std::vector<std::size_t>& node_a, const Mesh_skeleton& b,
                         const Mesh& m, const std::map<Mesh::Vertex_index, std::size_t>& node_b)
{
  BOOST_TEST_REQUIRE(boost::num_vertices(a) == boost::num_vertices(b));
  BOOST_TEST_REQUIRE(boost::num_edges(a) == boost::num_edges(b));
  for(std::size_t i = 0; i < boost::num_vertices(a); ++i)
  {
    BOOST_TEST(a[i].point.x() == b[i].point.x());
    BOOST_TEST(a[i].point.y() == b[i].point.y());
    BOOST_TEST(a[i].point.z() == b[i].point.z());
    BOOST_TEST_REQUIRE(a[i].vertices.size() == b[i].vertices.size());
    for(std::size_t k = 0; k < a[i].vertices.size(); ++k)
      BOOST_TEST(a[i].vertices[k] == std::size_t(b[i].vertices[k]));
  }
  std::set<std::pair<std::size_t, std::size_t> > ea, eb;
  for(auto e : CGAL::make_range(edges(a))) ea.insert(std::minmax(source(e, a), target(e, a)));
  for(auto e : CGAL::make_range(edges(b))) eb.insert(std::minmax(source(e, b), target(e, b)));
  BOOST_TEST((ea == eb));
  BOOST_TEST_REQUIRE(node_a.size() == m.number_of_vertices());
  for(Mesh::Vertex_index v : m.vertices()) BOOST_TEST(node_a[std::size_t(v)] == node_b.at(v));
}

// Triangles as std::array<int, 3>, points through a point_map; and quads as
// std::vector<std::size_t> (fan-triangulated as the mesh's are).
BOOST_AUTO_TEST_CASE(soup_gives_the_meshs_skeleton)
{
  for(int quads = 0; quads < 2; ++quads)
  {
    const Mesh m = quads ? quad_torus() : gcs_test::genus2().mesh;
    std::vector<std::pair<EPICK::Point_3, int> > points;
    for(Mesh::Vertex_index v : m.vertices()) points.emplace_back(m.point(v), int(v));
    std::vector<std::array<int, 3> > triangles;
    std::vector<std::vector<std::size_t> > polygons;
    for(Mesh::Face_index f : m.faces())
    {
      std::vector<std::size_t> face;
      for(Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) face.push_back(std::size_t(v));
      if(face.size() == 3) triangles.push_back({int(face[0]), int(face[1]), int(face[2])});
      polygons.push_back(face);
    }
    BOOST_TEST_REQUIRE((quads ? triangles.empty() : triangles.size() == m.number_of_faces()));

    CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton from_mesh;
    std::map<Mesh::Vertex_index, std::size_t> store;
    boost::associative_property_map<std::map<Mesh::Vertex_index, std::size_t> > mesh_node(store);
    const auto r_mesh = CGAL::extract_graph_contraction_skeleton(m, from_mesh, mesh_node, np::random_seed(3u));

    gcs::Polygon_soup_skeleton<EPICK::Point_3> from_soup;
    std::vector<std::size_t> soup_node(points.size(), std::size_t(-1));
    const auto point_map = CGAL::First_of_pair_property_map<std::pair<EPICK::Point_3, int> >();
    const auto r_soup =
      quads ? CGAL::extract_graph_contraction_skeleton_from_polygon_soup(
                points, polygons, from_soup, CGAL::make_property_map(soup_node),
                CGAL::parameters::point_map(point_map).random_seed(3u))
            : CGAL::extract_graph_contraction_skeleton_from_polygon_soup(
                points, triangles, from_soup, CGAL::make_property_map(soup_node),
                CGAL::parameters::point_map(point_map).random_seed(3u));
    BOOST_TEST(r_soup.topology_verified == r_mesh.topology_verified);
    BOOST_TEST(r_soup.iterations == r_mesh.iterations);
    BOOST_TEST(r_soup.topology_verified);
    check_same_skeleton(from_soup, soup_node, from_mesh, m, store);
  }
}

BOOST_AUTO_TEST_CASE(bad_soups_throw)
{
  const std::vector<EPICK::Point_3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  gcs::Polygon_soup_skeleton<EPICK::Point_3> s;
  std::vector<std::size_t> node(p.size());
  auto run = [&](const auto& polygons) {
    return CGAL::extract_graph_contraction_skeleton_from_polygon_soup(p, polygons, s, CGAL::make_property_map(node));
  };
  auto message = [&](const auto& polygons) {
    try { run(polygons); }
    catch(const gcs::Invalid_input& e) { return std::string(e.what()); }
    return std::string("no exception");
  };
  // A negative index, an index out of range, a repeated vertex.
  BOOST_TEST(message(std::vector<std::array<int, 3> >{{0, 1, -1}}).find("refers to vertex -1") != std::string::npos);
  BOOST_TEST(message(std::vector<std::array<int, 3> >{{0, 1, 7}}).find("refers to vertex 7") != std::string::npos);
  BOOST_TEST(message(std::vector<std::array<int, 3> >{{0, 1, 1}}).find("not all distinct") != std::string::npos);
  // Two tetrahedra sharing vertex 0.
  const std::vector<std::array<std::size_t, 3> > bowtie = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                                                           {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
  BOOST_TEST(message(bowtie).find("non-manifold vertices") != std::string::npos);
  // A parameter out of range is named before the soup is read.
  BOOST_CHECK_THROW(CGAL::extract_graph_contraction_skeleton_from_polygon_soup(
                      p, bowtie, s, CGAL::make_property_map(node), np::reduction_ratio(0.)),
                    gcs::Invalid_input);
  // No points, no polygons: an empty skeleton.
  const std::vector<EPICK::Point_3> none;
  const std::vector<std::vector<std::size_t> > no_faces;
  std::vector<std::size_t> no_nodes;
  const auto r = CGAL::extract_graph_contraction_skeleton_from_polygon_soup(none, no_faces, s,
                                                                           CGAL::make_property_map(no_nodes));
  BOOST_TEST(boost::num_vertices(s) == 0u);
  BOOST_TEST(r.components.empty());
}

BOOST_AUTO_TEST_SUITE_END()

// Inputs for the command-line tool's tests: elephant in every format it reads,
// and a non-manifold file it must refuse.
BOOST_AUTO_TEST_SUITE(tool_inputs)

BOOST_AUTO_TEST_CASE(write_tool_inputs)
{
  Mesh m = read_cgal_mesh<Mesh>("elephant.off");
  for(const char* ext : {"off", "obj", "ply", "stl"})
  {
    const std::string path = std::string(GCS_TOOL_INPUTS) + "/elephant." + ext;
    BOOST_TEST_REQUIRE(CGAL::IO::write_polygon_mesh(path, m, CGAL::parameters::stream_precision(17)));
  }
  std::ofstream bad(std::string(GCS_TOOL_INPUTS) + "/bowtie.off");
  bad << "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
         "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 5 4\n3 0 4 6\n3 0 6 5\n3 4 5 6\n";
}

// The tool's fast OFF reader (tools/plain_off_reader.h) gives what CGAL's
// reader gives on the files it takes, and declines every other form, which
// the tool then hands to CGAL.
BOOST_AUTO_TEST_CASE(plain_off_reader_agrees_with_cgal_or_declines)
{
  using Point = EPICK::Point_3;
  using Polygons = std::vector<std::vector<std::size_t> >;
  const std::string dir = std::string(GCS_TOOL_INPUTS) + "/";
  auto compare = [&](const std::string& name, const std::string& text, bool taken) {
    const std::string path = dir + name;
    std::ofstream(path, std::ios::binary) << text;
    std::vector<Point> fast, cgal;
    Polygons fast_polygons, cgal_polygons;
    BOOST_TEST_CONTEXT(name)
    {
      BOOST_TEST(plain_off::read(path, fast, fast_polygons) == taken);
      if(!taken)
      {
        BOOST_TEST(fast.empty());
        BOOST_TEST(fast_polygons.empty());
        return;
      }
      BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_soup(path, cgal, cgal_polygons, CGAL::parameters::verbose(false)));
      BOOST_TEST((fast == cgal));
      BOOST_TEST((fast_polygons == cgal_polygons));
    }
  };
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  compare("plain.off", "OFF\n4 4 6\n" + body, true);
  compare("comments.off", "# made by hand\nOFF # header\n\n4 4 0 # edges unused\n"
                          "0.5 -1e-3 .25 # a vertex\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n4 1 2 3 0\n",
          true);
  compare("crlf.off", "OFF\r\n4 4 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\n3 0 2 1\r\n3 0 1 3\r\n"
                      "3 0 3 2\r\n3 1 2 3\r\n",
          true);
  compare("precise.off", "OFF\n4 4 0\n0.10000000000000001 4.9406564584124654e-300 -2.2250738585072014e-308\n"
                         "123456789.123456789 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
          true);
  compare("two_counts.off", "OFF\n4 4\n" + body, false);
  compare("plus_sign.off", "OFF\n4 4 0\n+1 0 0\n" + body.substr(6), false);
  compare("counts_on_header.off", "OFF 4 4 0\n" + body, false);
  compare("colours.off", "COFF\n4 4 0\n" + body, false);
  compare("vertex_colour.off", "OFF\n4 4 0\n0 0 0 255 0 0\n" + body.substr(6), false);
  compare("trailing_blank_line.off", "OFF\n4 4 0\n" + body + "\n", true);
  compare("face_colour.off", "OFF\n1 1 0\n0 0 0\n3 0 0 0 1 0 0\n", false);
  compare("not_finite.off", "OFF\n4 4 0\nnan 0 0\n" + body.substr(6), false);
  compare("two_vertex_face.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n2 0 1\n", false);
  compare("negative_index.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 -1 2\n", false);
  compare("truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n", false);
  compare("binary.off", std::string("OFF BINARY\n") + std::string(12, '\0'), false);
  compare("empty.off", "", false);
}

BOOST_AUTO_TEST_SUITE_END()

// The evaluation module, on hand-made skeletons of generated shapes whose
// measures are known in closed form (an axis, the same axis off centre,
// truncated, with a spurious branch, a node moved outside; a ring and a
// broken ring), then on CGAL's MCF skeleton and ours.
namespace {

using Point = EPICK::Point_3;
using Skeleton = CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton;
using Truth = std::vector<gcs::Ground_truth_polyline<Point> >;

Truth to_truth(const std::vector<gcs_test::Polyline_truth>& polylines)
{
  Truth t;
  for(const auto& pl : polylines) t.push_back({pl.points, pl.radius});
  return t;
}

// A skeleton with nodes at `points` and edges `edges`; every mesh vertex
// goes to the node of the nearest of `sites` (default: `points`).
Skeleton hand_made(const Mesh& m, const std::vector<Point>& points, const std::vector<std::pair<int, int> >& edges,
                   std::vector<Point> sites = {})
{
  if(sites.empty()) sites = points;
  Skeleton s;
  for(const Point& p : points) s[boost::add_vertex(s)].point = p;
  for(const auto& e : edges) boost::add_edge(std::size_t(e.first), std::size_t(e.second), s);
  for(auto v : m.vertices())
  {
    std::size_t best = 0;
    for(std::size_t i = 1; i < sites.size(); ++i)
      if(CGAL::squared_distance(m.point(v), sites[i]) < CGAL::squared_distance(m.point(v), sites[best])) best = i;
    s[best].vertices.push_back(v);
  }
  return s;
}

// `k` + 1 points evenly spaced from a to b, and the chain joining them.
std::vector<Point> chain_points(const Point& a, const Point& b, int k)
{
  std::vector<Point> p;
  for(int i = 0; i <= k; ++i) p.push_back(a + (b - a) * (double(i) / k));
  return p;
}
std::vector<std::pair<int, int> > chain_edges(int k, int first = 0)
{
  std::vector<std::pair<int, int> > e;
  for(int i = 0; i < k; ++i) e.emplace_back(first + i, first + i + 1);
  return e;
}

std::vector<Point> translated(std::vector<Point> p, const EPICK::Vector_3& t)
{
  for(Point& q : p) q = q + t;
  return p;
}

// The median truth radius: the tube radius away from the ends.
double median_radius(const Truth& t)
{
  std::vector<double> r = t.front().radius;
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return r[r.size() / 2];
}

// The capsule of gcs_test (axis from z = -2 to 2, radius 0.5, 32 vertices per
// ring) and the 17 nodes every 0.25 along its axis.
struct Capsule_case
{
  gcs_test::Shape shape = gcs_test::capsule(4, 0.5, 32);
  Truth truth = to_truth(shape.skeleton);
  std::vector<Point> axis = chain_points(Point(0, 0, -2), Point(0, 0, 2), 16);
  double r = 0.5;
};

} // namespace

BOOST_AUTO_TEST_SUITE(evaluation)

// Nodes on the axis: the known answers of a perfect skeleton.
BOOST_AUTO_TEST_CASE(axis_of_a_capsule)
{
  Capsule_case c;
  const Skeleton s = hand_made(c.shape.mesh, c.axis, chain_edges(16));
  const gcs::Skeleton_evaluation e = gcs::evaluate_skeleton(c.shape.mesh, s);
  BOOST_TEST(e.nodes == 17u);
  BOOST_TEST(e.edges == 16u);
  BOOST_TEST(e.leaves == 2u);
  BOOST_TEST(e.skeleton_components == 1u);
  BOOST_TEST(e.cycle_rank == 0);
  BOOST_TEST(e.mesh_components == 1u);
  BOOST_TEST(e.closed_mesh_components == 1u);
  BOOST_TEST(e.mesh_genus == 0);
  BOOST_TEST(e.topology_matches);
  BOOST_TEST(e.fraction_nodes_inside == 1.);
  BOOST_TEST(e.fraction_vertices_mapped == 1.);
  // The mesh is convex (its quads are planar trapezoids): every vertex sees its node.
  BOOST_TEST(e.reliability_own_node == 1.);
  BOOST_TEST(e.reliability_any_node == 1.);
  // A ring node at distance r cos(pi/32) from the flat faces, its vertices at radius r:
  // c = 1 - cos(pi/32); the end nodes' hemisphere vertices are closer to the axis, c = 0.
  BOOST_TEST(std::abs(e.centredness_max - (1 - std::cos(M_PI / 32))) < 1e-9);
  BOOST_TEST(e.centredness_mean <= e.centredness_p95);
  BOOST_TEST(e.centredness_p95 <= e.centredness_max);

  const gcs::Ground_truth_evaluation g = gcs::evaluate_against_ground_truth(s, c.truth);
  BOOST_TEST(g.nodes == 17u);
  BOOST_TEST(g.node_error_max < 1e-12);
  BOOST_TEST(g.recall == 1.);
  BOOST_TEST(g.precision == 1.);
  BOOST_TEST(g.skeleton_leaves == 2u);
  BOOST_TEST(g.truth_leaves == 2u);
}

// The same skeleton moved off the axis by delta = r / 2 (clusters unchanged).
BOOST_AUTO_TEST_CASE(axis_off_centre)
{
  Capsule_case c;
  const double delta = c.r / 2;
  const Skeleton s =
    hand_made(c.shape.mesh, translated(c.axis, EPICK::Vector_3(delta, 0, 0)), chain_edges(16), c.axis);
  const gcs::Ground_truth_evaluation g = gcs::evaluate_against_ground_truth(s, c.truth);
  // Every node at delta from the axis, where the radius is ~r: error delta / r = 0.5.
  BOOST_TEST(std::abs(g.node_error_mean - delta / median_radius(c.truth)) < 0.005);
  BOOST_TEST(std::abs(g.node_error_max - 0.5) < 0.01);
  BOOST_TEST(g.recall == 1.);  // still within one radius
  BOOST_TEST(g.precision == 1.);

  // A ring node at x = (delta, 0): d = (r - delta) cos(pi/32) to the nearest flat face, rho_i
  // the distances to the 32 ring vertices; c = 1 - d / mean(rho), about delta / r.
  double mean_rho = 0;
  for(int i = 0; i < 32; ++i)
  {
    const double u = 2 * M_PI * i / 32;
    mean_rho += std::hypot(c.r * std::cos(u) - delta, c.r * std::sin(u)) / 32;
  }
  const double ring = 1 - (c.r - delta) * std::cos(M_PI / 32) / mean_rho;
  const gcs::Skeleton_evaluation e = gcs::evaluate_skeleton(c.shape.mesh, s);
  BOOST_TEST_MESSAGE("off-centre ring node: expected " << ring << ", max " << e.centredness_max << ", mean "
                                                       << e.centredness_mean);
  BOOST_TEST(std::abs(e.centredness_max - ring) < 1e-6);
  BOOST_TEST(std::abs(e.centredness_mean - 0.5) < 0.1);  // the two end nodes are a little lower
  BOOST_TEST(e.fraction_nodes_inside == 1.);
  BOOST_TEST(e.topology_matches);
}

// The last third of the axis missing: the truth is covered up to one radius past the end.
BOOST_AUTO_TEST_CASE(truncated_axis)
{
  Capsule_case c;
  const Point end(0, 0, 2. / 3);
  const Skeleton s = hand_made(c.shape.mesh, chain_points(Point(0, 0, -2), end, 10), chain_edges(10));
  const gcs::Ground_truth_evaluation g = gcs::evaluate_against_ground_truth(s, c.truth);
  const double expected = (2 + 2. / 3 + median_radius(c.truth)) / 4;
  BOOST_TEST_MESSAGE("recall " << g.recall << ", expected " << expected);
  BOOST_TEST(std::abs(g.recall - expected) < 0.015);  // sampling: pieces of ~r/8 over a length of 8r
  BOOST_TEST(g.precision == 1.);
  // The full axis' far end is 4/3 away from the truncated one, which lies on the full one.
  const Skeleton full = hand_made(c.shape.mesh, c.axis, chain_edges(16));
  BOOST_TEST(std::abs(gcs::skeleton_hausdorff_distance(s, full) - 4. / 3) < 1e-12);
  BOOST_TEST(std::abs(gcs::skeleton_hausdorff_distance(full, s) - 4. / 3) < 1e-12);
}

// A spurious branch of length 1.5 out of the middle node, through the surface.
BOOST_AUTO_TEST_CASE(spurious_branch)
{
  Capsule_case c;
  std::vector<Point> points = c.axis;
  points.push_back(Point(1.5, 0, 0));
  auto edges = chain_edges(16);
  edges.emplace_back(8, 17);  // node 8 is at the origin
  const Skeleton s = hand_made(c.shape.mesh, points, edges, c.axis);  // the branch's tip has no vertex
  const gcs::Ground_truth_evaluation g = gcs::evaluate_against_ground_truth(s, c.truth);
  // Covered: the axis (4) and the branch's first radius; total 4 + 1.5.
  const double expected = (4 + median_radius(c.truth)) / 5.5;
  BOOST_TEST_MESSAGE("precision " << g.precision << ", expected " << expected);
  BOOST_TEST(std::abs(g.precision - expected) < 0.012);  // one sample piece over the total
  BOOST_TEST(g.recall == 1.);
  BOOST_TEST(g.skeleton_leaves == 3u);
  BOOST_TEST(g.truth_leaves == 2u);
  BOOST_TEST(std::abs(g.node_error_max - 1.5 / median_radius(c.truth)) < 0.01);
  const gcs::Skeleton_evaluation e = gcs::evaluate_skeleton(c.shape.mesh, s);
  BOOST_TEST(e.fraction_nodes_inside == 17. / 18);
  BOOST_TEST(e.fraction_edges_inside == 16. / 17);  // the branch's edge ends outside
  BOOST_TEST(e.topology_matches);  // the tip is in the component the capsule maps to
  BOOST_TEST(e.leaves == 3u);
}

// One node moved outside, its cluster kept: its vertices cannot see it, but they
// see its neighbours.
BOOST_AUTO_TEST_CASE(node_outside)
{
  Capsule_case c;
  std::vector<Point> points = c.axis;
  points[8] = Point(1, 0, 0);
  const Skeleton s = hand_made(c.shape.mesh, points, chain_edges(16), c.axis);
  const gcs::Skeleton_evaluation e = gcs::evaluate_skeleton(c.shape.mesh, s);
  const double nv = double(num_vertices(c.shape.mesh));
  BOOST_TEST(e.fraction_nodes_inside == 16. / 17);
  BOOST_TEST(e.fraction_edges_inside == 14. / 16);  // the two edges of the node outside
  BOOST_TEST(e.reliability_own_node == 1 - double(s[8].vertices.size()) / nv);
  BOOST_TEST(e.reliability_any_node == 1.);
  BOOST_TEST(e.fraction_vertices_mapped == 1.);
  // A vertex left out of every cluster is not mapped and not visible.
  Skeleton missing = hand_made(c.shape.mesh, c.axis, chain_edges(16));
  missing[3].vertices.pop_back();
  const gcs::Skeleton_evaluation m = gcs::evaluate_skeleton(c.shape.mesh, missing);
  BOOST_TEST(m.fraction_vertices_mapped == 1 - 1 / nv);
  BOOST_TEST(m.reliability_own_node == 1 - 1 / nv);
  BOOST_TEST(m.reliability_any_node == 1 - 1 / nv);
  BOOST_TEST(!m.topology_matches);
}

// A sphere and its point skeleton: an isolated node.
BOOST_AUTO_TEST_CASE(point_skeleton_of_a_sphere)
{
  const gcs_test::Shape sphere = gcs_test::sphere(1, 3);
  const Skeleton s = hand_made(sphere.mesh, {Point(0, 0, 0)}, {});
  const gcs::Skeleton_evaluation e = gcs::evaluate_skeleton(sphere.mesh, s);
  BOOST_TEST(e.topology_matches);
  BOOST_TEST(e.leaves == 0u);
  BOOST_TEST(e.reliability_own_node == 1.);
  // No direction: rho = |p_i| = 1, d = the inscribed radius of the polyhedron.
  BOOST_TEST(std::abs(e.centredness_max - (1 - sphere.skeleton[0].radius[0])) < 1e-9);
  const gcs::Ground_truth_evaluation g = gcs::evaluate_against_ground_truth(s, to_truth(sphere.skeleton));
  BOOST_TEST(g.node_error_max == 0.);
  BOOST_TEST(g.recall == 1.);
  BOOST_TEST(g.precision == 1.);
  BOOST_TEST(g.truth_leaves == 0u);
  BOOST_TEST(g.skeleton_leaves == 0u);
}

// A torus: its ring has the mesh's genus; a broken ring does not.
BOOST_AUTO_TEST_CASE(ring_and_broken_ring_of_a_torus)
{
  const gcs_test::Shape torus = gcs_test::torus(2, 0.5, 64, 24);  // 64 truth samples on the circle
  const Truth truth = to_truth(torus.skeleton);
  std::vector<Point> ring;
  for(std::size_t i = 0; i + 1 < truth[0].points.size(); i += 2) ring.push_back(truth[0].points[i]);
  auto edges = chain_edges(31);
  edges.emplace_back(31, 0);
  const Skeleton s = hand_made(torus.mesh, ring, edges);
  const gcs::Skeleton_evaluation e = gcs::evaluate_skeleton(torus.mesh, s);
  BOOST_TEST(e.mesh_genus == 1);
  BOOST_TEST(e.cycle_rank == 1);
  BOOST_TEST(e.leaves == 0u);
  BOOST_TEST(e.topology_matches);
  BOOST_TEST(e.fraction_nodes_inside == 1.);
  const gcs::Ground_truth_evaluation g = gcs::evaluate_against_ground_truth(s, truth);
  BOOST_TEST(g.node_error_max == 0.);  // the nodes are truth samples
  BOOST_TEST(g.recall == 1.);
  BOOST_TEST(g.precision == 1.);
  BOOST_TEST(g.truth_leaves == 0u);  // a closed loop

  edges.pop_back();
  const gcs::Skeleton_evaluation broken = gcs::evaluate_skeleton(torus.mesh, hand_made(torus.mesh, ring, edges));
  BOOST_TEST(broken.cycle_rank == 0);
  BOOST_TEST(broken.leaves == 2u);
  BOOST_TEST(!broken.topology_matches);
  edges.erase(edges.begin() + 10);  // two pieces: the torus maps to two skeleton components
  const gcs::Skeleton_evaluation split = gcs::evaluate_skeleton(torus.mesh, hand_made(torus.mesh, ring, edges));
  BOOST_TEST(split.skeleton_components == 2u);
  BOOST_TEST(!split.topology_matches);
}

// Borders: the genus counts capped holes; the inside-dependent measures are NaN.
BOOST_AUTO_TEST_CASE(mesh_with_a_hole)
{
  const gcs_test::Shape torus = gcs_test::torus(2, 0.5, 64, 24);
  Mesh m = torus.mesh;
  std::vector<Mesh::Face_index> doomed(m.faces().begin(), m.faces().begin() + 5);
  for(auto f : doomed) CGAL::Euler::remove_face(halfedge(f, m), m);
  m.collect_garbage();
  std::vector<Point> ring;
  for(std::size_t i = 0; i + 1 < torus.skeleton[0].points.size(); i += 2) ring.push_back(torus.skeleton[0].points[i]);
  auto edges = chain_edges(31);
  edges.emplace_back(31, 0);
  const gcs::Skeleton_evaluation e = gcs::evaluate_skeleton(m, hand_made(m, ring, edges));
  BOOST_TEST(e.mesh_components == 1u);
  BOOST_TEST(e.closed_mesh_components == 0u);
  BOOST_TEST(e.mesh_genus == 1);
  BOOST_TEST(e.topology_matches);
  BOOST_TEST(std::isnan(e.fraction_nodes_inside));
  BOOST_TEST(std::isnan(e.fraction_edges_inside));
  BOOST_TEST(std::isnan(e.reliability_own_node));
  BOOST_TEST(std::isnan(e.reliability_any_node));
  BOOST_TEST(e.centredness_max < 0.05);  // still measured: the ring nodes are on the tube's axis
}

// Two components, each with its own skeleton component; joined skeletons fail.
BOOST_AUTO_TEST_CASE(two_components)
{
  const gcs_test::Shape torus = gcs_test::torus(2, 0.5, 64, 24);
  Mesh m = torus.mesh;
  Mesh other = gcs_test::capsule(4, 0.5, 32).mesh;
  for(auto v : other.vertices()) other.point(v) = other.point(v) + EPICK::Vector_3(0, 0, 5);
  CGAL::copy_face_graph(other, m);
  std::vector<Point> points;
  for(std::size_t i = 0; i + 1 < torus.skeleton[0].points.size(); i += 2) points.push_back(torus.skeleton[0].points[i]);
  auto edges = chain_edges(31);
  edges.emplace_back(31, 0);
  for(const Point& p : chain_points(Point(0, 0, 3), Point(0, 0, 7), 16)) points.push_back(p);
  for(const auto& e : chain_edges(16, 32)) edges.push_back(e);
  const gcs::Skeleton_evaluation e = gcs::evaluate_skeleton(m, hand_made(m, points, edges));
  BOOST_TEST(e.mesh_components == 2u);
  BOOST_TEST(e.closed_mesh_components == 2u);
  BOOST_TEST(e.mesh_genus == 1);
  BOOST_TEST(e.skeleton_components == 2u);
  BOOST_TEST(e.topology_matches);
  edges.emplace_back(0, 32);
  const gcs::Skeleton_evaluation joined = gcs::evaluate_skeleton(m, hand_made(m, points, edges));
  BOOST_TEST(joined.skeleton_components == 1u);
  BOOST_TEST(!joined.topology_matches);
}

BOOST_AUTO_TEST_CASE(hausdorff_distance)
{
  Capsule_case c;
  const Skeleton axis = hand_made(c.shape.mesh, c.axis, chain_edges(16));
  BOOST_TEST(gcs::skeleton_hausdorff_distance(axis, axis) == 0.);
  const Skeleton moved = hand_made(c.shape.mesh, translated(c.axis, EPICK::Vector_3(0.3, 0, 0)), chain_edges(16));
  BOOST_TEST(std::abs(gcs::skeleton_hausdorff_distance(axis, moved) - 0.3) < 1e-12);
  // A ring lifted by 0.2 along its normal: every point is 0.2 from the other ring.
  const gcs_test::Shape torus = gcs_test::torus(2, 0.5, 64, 24);
  std::vector<Point> ring;
  for(std::size_t i = 0; i + 1 < torus.skeleton[0].points.size(); ++i) ring.push_back(torus.skeleton[0].points[i]);
  auto edges = chain_edges(63);
  edges.emplace_back(63, 0);
  const Skeleton a = hand_made(torus.mesh, ring, edges);
  const Skeleton b = hand_made(torus.mesh, translated(ring, EPICK::Vector_3(0, 0, 0.2)), edges);
  BOOST_TEST(std::abs(gcs::skeleton_hausdorff_distance(a, b) - 0.2) < 1e-12);
  const Skeleton empty;
  BOOST_TEST(gcs::skeleton_hausdorff_distance(empty, empty) == 0.);
  BOOST_TEST(gcs::skeleton_hausdorff_distance(empty, a) == std::numeric_limits<double>::infinity());
}

BOOST_AUTO_TEST_CASE(ground_truth_files)
{
  // A Y junction (three polylines sharing their first sample), a closed loop, a point.
  std::istringstream in("# a Y, a loop, a point\r\n"
                        "\n"
                        "2 0 0 0 1  1 0 0 0.5\n"
                        "   # indented comment\n"
                        "2 0 0 0 1  0 1 0 0.5\r\n"
                        "3 0 0 0 1  0 0 1 0.75  0 0 2 0.5\n"
                        "4 5 0 0 1  6 0 0 1  5 1 0 1  5 0 0 1\n"
                        "1 -3 0 0 2.5e-1\n");
  const Truth t = gcs::read_ground_truth<Point>(in);
  BOOST_TEST_REQUIRE(t.size() == 5u);
  BOOST_TEST(t[2].points.size() == 3u);
  BOOST_TEST(t[2].points[1] == Point(0, 0, 1));
  BOOST_TEST(t[2].radius[1] == 0.75);
  BOOST_TEST(t[4].radius[0] == 0.25);
  const gcs::Ground_truth_evaluation g = gcs::evaluate_against_ground_truth(Skeleton(), t);
  BOOST_TEST(g.truth_leaves == 3u);  // the Y's three tips; the loop and the point have none
  BOOST_TEST(g.nodes == 0u);
  BOOST_TEST(g.recall == 0.);
  BOOST_TEST(g.precision == 0.);

  // Round trip, exact to the last bit.
  Truth capsule = to_truth(gcs_test::capsule(4, 0.5, 32).skeleton);
  capsule.insert(capsule.end(), t.begin(), t.end());
  capsule.back().points[0] = Point(0.1, 1. / 3, -1e-300);
  std::stringstream io;
  gcs::write_ground_truth(io, capsule);
  const Truth back = gcs::read_ground_truth<Point>(io);
  BOOST_TEST_REQUIRE(back.size() == capsule.size());
  for(std::size_t i = 0; i < back.size(); ++i)
  {
    BOOST_TEST(back[i].points == capsule[i].points);
    BOOST_TEST(back[i].radius == capsule[i].radius);
  }

  // Malformed lines: the error names the line.
  for(const std::string bad : {"2 0 0 0 1 1 0 0", "0", "x 0 0 0 1", "1 0 0 0 -1", "1 0 0 0 0", "1 0 0 a 1",
                               "1 0 0 0 1 5", "1.5 0 0 0 1", "1 0 0 0 nan", "1 0 0 0 1e999", "-1 0 0 0 1"})
  {
    std::istringstream file("# header\n\n" + bad + "\n1 0 0 0 1\n");
    try
    {
      gcs::read_ground_truth<Point>(file);
      BOOST_ERROR("accepted '" << bad << "'");
    }
    catch(const std::runtime_error& e)
    {
      BOOST_TEST_MESSAGE(e.what());
      BOOST_TEST(std::string(e.what()).find("line 3") != std::string::npos, "'" << bad << "': " << e.what());
    }
  }
  std::istringstream empty("# nothing\n\n");
  BOOST_TEST(gcs::read_ground_truth<Point>(empty).empty());
}

BOOST_AUTO_TEST_CASE(preconditions_throw)
{
  Mesh quads = quad_torus();
  Skeleton s;
  BOOST_CHECK_THROW(gcs::evaluate_skeleton(quads, s), std::invalid_argument);

  Capsule_case c;
  Skeleton foreign = hand_made(c.shape.mesh, c.axis, chain_edges(16));
  foreign[0].vertices.push_back(Mesh::Vertex_index(10 * num_vertices(c.shape.mesh)));
  BOOST_CHECK_THROW(gcs::evaluate_skeleton(c.shape.mesh, foreign), std::invalid_argument);

  const Skeleton axis = hand_made(c.shape.mesh, c.axis, chain_edges(16));
  Truth t = c.truth;
  t[0].radius[3] = 0;
  BOOST_CHECK_THROW(gcs::evaluate_against_ground_truth(axis, t), std::invalid_argument);
  std::ostringstream out;
  BOOST_CHECK_THROW(gcs::write_ground_truth(out, t), std::invalid_argument);
  t = c.truth;
  t[0].radius.pop_back();
  BOOST_CHECK_THROW(gcs::evaluate_against_ground_truth(axis, t), std::invalid_argument);
  BOOST_CHECK_THROW(gcs::evaluate_against_ground_truth(axis, Truth()), std::invalid_argument);
  BOOST_CHECK_THROW(gcs::evaluate_against_ground_truth(axis, Truth(1)), std::invalid_argument);
}

// Nearest-rank percentiles; empty sets give 0.
BOOST_AUTO_TEST_CASE(statistics)
{
  std::vector<double> v;
  for(int i = 20; i >= 1; --i) v.push_back(i);
  double mean, p95, max;
  gcs::internal::evaluation::statistics(v, mean, p95, max);
  BOOST_TEST(mean == 10.5);
  BOOST_TEST(p95 == 19.);  // rank ceil(0.95 * 20) = 19
  BOOST_TEST(max == 20.);
  gcs::internal::evaluation::statistics({}, mean, p95, max);
  BOOST_TEST((mean == 0. && p95 == 0. && max == 0.));
}

// Named parameters: a vertex point map moves the mesh, and the measures follow.
BOOST_AUTO_TEST_CASE(vertex_point_map_and_geom_traits)
{
  Capsule_case c;
  Mesh& m = c.shape.mesh;
  const EPICK::Vector_3 t(10, -3, 7);
  auto shifted = m.add_property_map<Mesh::Vertex_index, Point>("v:shifted").first;
  for(auto v : m.vertices()) shifted[v] = m.point(v) + t;
  const Skeleton plain = hand_made(m, translated(c.axis, EPICK::Vector_3(0.1, 0, 0)), chain_edges(16), c.axis);
  Skeleton moved = plain;
  for(auto n : CGAL::make_range(vertices(moved))) moved[n].point = moved[n].point + t;
  const auto a = gcs::evaluate_skeleton(m, plain);
  const auto b = gcs::evaluate_skeleton(m, moved, CGAL::parameters::vertex_point_map(shifted).geom_traits(EPICK()));
  BOOST_TEST(a.topology_matches == b.topology_matches);
  BOOST_TEST(a.fraction_nodes_inside == b.fraction_nodes_inside);
  BOOST_TEST(a.reliability_own_node == b.reliability_own_node);
  BOOST_TEST(std::abs(a.centredness_mean - b.centredness_mean) < 1e-9);
  BOOST_TEST(std::abs(a.centredness_max - b.centredness_max) < 1e-9);
  BOOST_TEST(a.centredness_max > 0.1);  // off centre, so the comparison means something
}

// Edges between nodes inside can still leave the shape: on a torus (ring
// radius 2, tube radius 0.5), the chords of a regular octagon on the ring
// stay inside (their middles 2 cos(pi/8) = 1.85 from the axis), a diameter
// crosses the hole, and the sides of a square on the ring (middles 1.41 from
// the axis) run through the hole too.
BOOST_AUTO_TEST_CASE(edges_through_the_surface)
{
  const gcs_test::Shape torus = gcs_test::torus(2, 0.5, 64, 24);
  auto on_ring = [](int i, int n) {
    const double u = 2 * M_PI * i / n;
    return Point(2 * std::cos(u), 2 * std::sin(u), 0);
  };
  std::vector<Point> octagon, square;
  for(int i = 0; i < 8; ++i) octagon.push_back(on_ring(i, 8));
  for(int i = 0; i < 4; ++i) square.push_back(on_ring(i, 4));
  std::vector<std::pair<int, int> > octagon_edges, square_edges;
  for(int i = 0; i < 8; ++i) octagon_edges.emplace_back(i, (i + 1) % 8);
  for(int i = 0; i < 4; ++i) square_edges.emplace_back(i, (i + 1) % 4);
  const gcs::Skeleton_evaluation ring = gcs::evaluate_skeleton(torus.mesh, hand_made(torus.mesh, octagon, octagon_edges));
  BOOST_TEST(ring.fraction_nodes_inside == 1.);
  BOOST_TEST(ring.fraction_edges_inside == 1.);
  BOOST_TEST(ring.topology_matches);
  octagon_edges.emplace_back(0, 4);
  const gcs::Skeleton_evaluation diameter =
    gcs::evaluate_skeleton(torus.mesh, hand_made(torus.mesh, octagon, octagon_edges));
  BOOST_TEST(diameter.fraction_nodes_inside == 1.);
  BOOST_TEST(diameter.fraction_edges_inside == 8. / 9);
  const gcs::Skeleton_evaluation sq = gcs::evaluate_skeleton(torus.mesh, hand_made(torus.mesh, square, square_edges));
  BOOST_TEST(sq.fraction_nodes_inside == 1.);
  BOOST_TEST(sq.fraction_edges_inside == 0.);
}

// The module takes MCF's Skeleton type and ours, on Surface_mesh and Polyhedron_3.
BOOST_AUTO_TEST_CASE(mcf_and_our_skeletons)
{
  const gcs_test::Shape torus = gcs_test::torus(2, 0.5, 64, 24);
  const Truth truth = to_truth(torus.skeleton);
  CGAL::Mean_curvature_flow_skeletonization<Mesh>::Skeleton mcf;
  CGAL::extract_mean_curvature_flow_skeleton(torus.mesh, mcf);
  const gcs::Skeleton_evaluation em = gcs::evaluate_skeleton(torus.mesh, mcf);
  BOOST_TEST(em.nodes == boost::num_vertices(mcf));
  BOOST_TEST(em.edges == boost::num_edges(mcf));
  BOOST_TEST(em.cycle_rank == gcs_test::cycle_rank(mcf));
  BOOST_TEST(em.fraction_vertices_mapped == 1.);  // MCF maps every vertex once
  BOOST_TEST(em.mesh_genus == 1);
  BOOST_TEST(em.fraction_nodes_inside == gcs_test::fraction_inside(torus.mesh, mcf));
  const gcs::Ground_truth_evaluation gm = gcs::evaluate_against_ground_truth(mcf, truth);
  BOOST_TEST(gm.nodes == boost::num_vertices(mcf));
  BOOST_TEST_MESSAGE("MCF on the torus: topology " << em.topology_matches << ", inside " << em.fraction_nodes_inside
                     << ", reliability " << em.reliability_own_node << "/" << em.reliability_any_node
                     << ", centredness " << em.centredness_mean << ", node error " << gm.node_error_mean
                     << ", recall " << gm.recall << ", precision " << gm.precision);

  Skeleton ours;
  const auto report = CGAL::extract_graph_contraction_skeleton(torus.mesh, ours);
  const gcs::Skeleton_evaluation eo = gcs::evaluate_skeleton(torus.mesh, ours);
  BOOST_TEST(report.topology_verified);
  BOOST_TEST(eo.topology_matches);  // what the certificate claims, checked independently
  BOOST_TEST(eo.fraction_nodes_inside == 1.);
  BOOST_TEST(eo.fraction_vertices_mapped == 1.);
  const double h = gcs::skeleton_hausdorff_distance(mcf, ours);
  BOOST_TEST(h == gcs::skeleton_hausdorff_distance(ours, mcf));
  BOOST_TEST((h >= 0 && h < std::numeric_limits<double>::infinity()));

  // Polyhedron_3 with another kernel, and isolated vertices (components of their own).
  using Poly = CGAL::Polyhedron_3<SC>;
  Poly p;
  CGAL::copy_face_graph(torus.mesh, p);
  const auto iso = CGAL::add_vertex(p);
  put(CGAL::vertex_point, p, iso, SC::Point_3(9, 0, 0));
  CGAL::Graph_contraction_skeletonization<Poly>::Skeleton sp;
  CGAL::extract_graph_contraction_skeleton(p, sp);
  const gcs::Skeleton_evaluation ep = gcs::evaluate_skeleton(p, sp);
  BOOST_TEST(ep.mesh_components == 2u);
  BOOST_TEST(ep.closed_mesh_components == 1u);
  BOOST_TEST(ep.mesh_genus == 1);
  BOOST_TEST(ep.topology_matches);
  BOOST_TEST(ep.fraction_vertices_mapped == 1.);
  BOOST_TEST(std::isnan(ep.fraction_nodes_inside));  // not every component is closed
}

BOOST_AUTO_TEST_SUITE_END()

// The package's surface graph of a mesh, in the mesh's vertex order.
void surface_graph_of(const Mesh& m, gcs::internal::Surface_graph& g, gcs::internal::Input_topology& topo)
{
  std::vector<double> xyz;
  for(auto v : m.vertices())
    for(int k = 0; k < 3; ++k) xyz.push_back(m.point(v)[k]);
  std::vector<std::vector<gcs::internal::Index> > polygons;
  for(auto f : m.faces())
  {
    polygons.emplace_back();
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) polygons.back().push_back(gcs::internal::Index(v));
  }
  gcs::internal::surface_graph_from_polygons(xyz, polygons, g, topo);
}

// The fast topology test of a union of two clusters (union_is_simple(), from
// the clusters' summaries, used by graph contraction's merges of blocked
// triangles) against the test that walks the whole region
// (region_is_simple()), on random clusterings of a torus, of a genus-2 shape
// and of a torus with holes; and the summaries kept up to date by merges
// against summaries made afresh.
BOOST_AUTO_TEST_SUITE(topology_certificate)

BOOST_AUTO_TEST_CASE(union_test_agrees_with_region_test)
{
  using gcs::internal::Index;
  using gcs::internal::no_index;
  Mesh holed = gcs_test::torus().mesh;
  std::vector<Mesh::Face_index> doomed;
  for(auto f : holed.faces())
    if(std::size_t(f) % 97 == 0) doomed.push_back(f);
  for(auto f : doomed) CGAL::Euler::remove_face(halfedge(f, holed), holed);
  holed.collect_garbage();
  const std::vector<Mesh> meshes = {gcs_test::torus().mesh, gcs_test::loops(2).mesh, holed};
  std::size_t passed = 0, failed = 0, on_border = 0;
  for(const Mesh& m : meshes)
  {
    gcs::internal::Surface_graph g;
    gcs::internal::Input_topology topo;
    surface_graph_of(m, g, topo);
    gcs::internal::renumber_vertices(g, topo, gcs::internal::breadth_first_numbering(g));
    for(unsigned seed = 0; seed < 6; ++seed)
    {
      CGAL::Random rng(seed);
      std::vector<Index> seeds;
      const std::size_t count = std::size_t(8) << (seed % 3);  // 8, 16 or 32 clusters
      while(seeds.size() < count)
      {
        const Index v = Index(rng.get_int(0, int(g.number_of_vertices())));
        if(std::find(seeds.begin(), seeds.end(), v) == seeds.end()) seeds.push_back(v);
      }
      gcs::internal::Lloyd_clustering clustering(g);
      clustering.grow_from_seeds(seeds);
      std::vector<Index> label = clustering.labels();
      const std::size_t k = clustering.number_of_clusters();
      std::vector<std::vector<Index> > members(k);
      for(Index v = 0; v < label.size(); ++v) members[label[v]].push_back(v);
      gcs::internal::Cluster_summaries summaries(g, label, k);
      std::vector<Index> scratch(g.edge_ends.size(), no_index);
      std::set<std::pair<Index, Index> > pairs;
      for(const auto& e : g.edge_ends)
        if(label[e[0]] != label[e[1]])
          pairs.insert({std::min(label[e[0]], label[e[1]]), std::max(label[e[0]], label[e[1]])});
      for(const auto& p : pairs)
      {
        const Index x = p.first, y = p.second;
        if(members[x].empty() || members[y].empty()) continue;  // merged away below
        std::vector<Index> region = members[x];
        region.insert(region.end(), members[y].begin(), members[y].end());
        long merged_chi = 0;
        const bool fast = gcs::internal::union_is_simple(g, label, x, y, summaries, scratch, merged_chi);
        const bool slow = gcs::internal::region_is_simple(g, label, x, y, region, scratch);
        BOOST_TEST(fast == slow);
        // The union's Euler characteristic, counted afresh.
        long chi = long(region.size());
        for(Index v : region)
          for(const Index* q = g.neighbours_begin(v); q != g.neighbours_end(v); ++q)
            if((label[*q] == x || label[*q] == y) && v < *q) --chi;
        for(const auto& f : g.triangles)
          if(std::all_of(f.begin(), f.end(), [&](Index u) { return label[u] == x || label[u] == y; })) ++chi;
        BOOST_TEST(merged_chi == chi);
        if(summaries.on_border[x] || summaries.on_border[y]) ++on_border;
        else if(fast) ++passed;
        else ++failed;
        // Merge one pair in three that passes, as contraction does, and
        // keep the summaries up to date.
        if(fast && (x + y) % 3 == 0)
        {
          for(Index v : members[y]) label[v] = x;
          members[x].insert(members[x].end(), members[y].begin(), members[y].end());
          members[y].clear();
          summaries.merge(g, label, x, y, merged_chi);
        }
      }
      const gcs::internal::Cluster_summaries fresh(g, label, k);
      gcs::internal::Cluster_summaries one_by_one(k);  // as merge_blocked_triangles() makes them
      for(Index c = 0; c < k; ++c)
      {
        if(members[c].empty()) continue;
        BOOST_TEST(summaries.chi[c] == fresh.chi[c]);
        BOOST_TEST(summaries.on_border[c] == fresh.on_border[c]);
        std::vector<Index> kept = summaries.boundary[c];
        std::sort(kept.begin(), kept.end());
        BOOST_TEST(kept == fresh.boundary[c]);
        std::vector<Index> sorted_members = members[c];
        std::sort(sorted_members.begin(), sorted_members.end());
        BOOST_TEST(!one_by_one.known[c]);
        one_by_one.summarise(g, label, c, sorted_members.data(), sorted_members.data() + sorted_members.size());
        BOOST_TEST(one_by_one.known[c]);
        BOOST_TEST(one_by_one.chi[c] == fresh.chi[c]);
        BOOST_TEST(one_by_one.on_border[c] == fresh.on_border[c]);
        BOOST_TEST(one_by_one.boundary[c] == fresh.boundary[c]);
      }
    }
  }
  // Both outcomes were met away from borders, and the border rule too.
  BOOST_TEST(passed > 0);
  BOOST_TEST(failed > 0);
  BOOST_TEST(on_border > 0);
  BOOST_TEST_MESSAGE("union tests: " << passed << " simple, " << failed << " not, " << on_border << " on a border");
}

BOOST_AUTO_TEST_SUITE_END()

// Moves::compact (surface clustering's first attempt on genus-0 inputs)
// lengthens the boundary between clusters by one edge at most per move (the
// mover has at most one neighbour more in the cluster it leaves than in the
// one it joins); Moves::simple does not. An energy that welcomes every move
// lets the rule alone decide which moves are made, from random clusterings
// of a torus and of a genus-2 shape; it measures each move's growth of the
// boundary as the move is made.
BOOST_AUTO_TEST_SUITE(lloyd_clustering)

struct Any_move_energy
{
  using Index = gcs::internal::Index;
  int largest_growth = -100;  // cut edges added by one move, at most
  std::size_t moves = 0;
  void begin_sweep(const gcs::internal::Lloyd_clustering&) {}
  double delta(const gcs::internal::Lloyd_clustering&, Index, Index, Index) const { return -1; }
  void moved(const gcs::internal::Lloyd_clustering& c, Index v, Index a, Index b)
  {
    const auto& g = c.graph();
    int in_a = 0, in_b = 0;
    for(const Index* p = g.neighbours_begin(v); p != g.neighbours_end(v); ++p)
    {
      in_a += c.label(*p) == a;
      in_b += c.label(*p) == b;
    }
    largest_growth = std::max(largest_growth, in_a - in_b);
    ++moves;
  }
  double tolerance() const { return 0; }
};

BOOST_AUTO_TEST_CASE(compact_moves_lengthen_the_boundary_by_one_edge_at_most)
{
  using gcs::internal::Index;
  using gcs::internal::Moves;
  for(const Mesh& m : {gcs_test::torus().mesh, gcs_test::loops(2).mesh})
  {
    gcs::internal::Surface_graph g;
    gcs::internal::Input_topology topo;
    surface_graph_of(m, g, topo);
    for(unsigned seed = 0; seed < 4; ++seed)
    {
      CGAL::Random rng(seed);
      std::vector<Index> seeds;
      while(seeds.size() < 24)
      {
        const Index v = Index(rng.get_int(0, int(g.number_of_vertices())));
        if(std::find(seeds.begin(), seeds.end(), v) == seeds.end()) seeds.push_back(v);
      }
      Any_move_energy compact, simple;
      for(Moves rule : {Moves::compact, Moves::simple})
      {
        gcs::internal::Lloyd_clustering clustering(g);
        clustering.grow_from_seeds(seeds);
        Any_move_energy& energy = rule == Moves::compact ? compact : simple;
        clustering.relax(energy, nullptr, rule, 3);
      }
      BOOST_TEST(compact.moves > 100u);         // the rule leaves moves to make
      BOOST_TEST(compact.largest_growth <= 1);  // and bounds each one's growth
      BOOST_TEST(simple.largest_growth > 1);    // which simple moves do not
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

// The slicing reuses what it measured on a piece while the piece's identity
// is unchanged (Slice_nodes.h): an identity must never stand for two
// different vertex sets, and every change of a piece must renew it.
BOOST_AUTO_TEST_SUITE(slicing_pieces)

BOOST_AUTO_TEST_CASE(a_piece_keeps_its_identity_exactly_while_its_vertices_stay)
{
  using gcs::internal::Index;
  gcs::internal::Surface_graph g;
  gcs::internal::Input_topology topo;
  surface_graph_of(gcs_test::torus().mesh, g, topo);
  g.index_edges();  // the pieces' adjacency reads the edges
  const std::size_t n = g.number_of_vertices();
  gcs::internal::Band_pieces pieces(g);
  std::vector<long> band(n);
  for(Index v = 0; v < n; ++v) band[v] = long(std::floor(4 * g.point(v)[0]));
  // Every identity seen so far, with its vertex set; returns how many of
  // the current pieces' identities are new.
  std::map<std::uint64_t, std::vector<Index> > seen;
  auto new_identities = [&]() {
    std::map<std::uint64_t, std::vector<Index> > now;
    for(Index v = 0; v < n; ++v) now[pieces.identity(pieces.label(v))].push_back(v);
    BOOST_TEST(now.size() == pieces.size());  // one identity per piece
    std::size_t fresh = 0;
    for(const auto& entry : now)
    {
      const auto known = seen.find(entry.first);
      if(known == seen.end()) { seen.insert(entry); ++fresh; }
      else BOOST_TEST((known->second == entry.second));  // same identity, same vertices
    }
    return fresh;
  };
  pieces.cut(band);
  BOOST_TEST_REQUIRE(pieces.size() >= 4u);
  BOOST_TEST(new_identities() == pieces.size());
  // Two neighbours joined: one new piece, the others as they were.
  Index a = 0;
  while(a < pieces.size() && pieces.degree(a) == 0) ++a;
  BOOST_TEST_REQUIRE(a < pieces.size());
  gcs::internal::Union_find uf(pieces.size());
  uf.unite(a, pieces.adj_begin(a)[0]);
  pieces.join(uf);
  BOOST_TEST(new_identities() == 1u);
  // Half of a piece's vertices moved to a new piece: both are new.
  std::vector<Index> members;
  for(Index v = 0; v < n; ++v)
    if(pieces.label(v) == pieces.label(0)) members.push_back(v);
  BOOST_TEST_REQUIRE(members.size() >= 2u);
  const Index added = Index(pieces.size());
  for(std::size_t i = 0; i < members.size() / 2; ++i) pieces.relabel(members[i], added);
  pieces.add_pieces(1);
  BOOST_TEST(new_identities() == 2u);
  // A new cut, even into the same bands: all new.
  pieces.cut(band);
  BOOST_TEST(new_identities() == pieces.size());
}

// The split onto the medial axis records, per vertex of the patches it
// tests, whether the vertex sees the node it ends with (Refined_skeleton::
// sight_node), and the visible mapping takes those answers instead of
// measuring again: each must be what the mapping's own test,
// Interior_depth::sees() from the node with its clear_radius(), gives.
BOOST_AUTO_TEST_CASE(the_split_records_what_the_visible_mapping_would_measure)
{
  using gcs::internal::Index;
  std::size_t recorded = 0, seeing = 0;
  for(const std::string name : {"loops_7", "elephant.off"})
  {
    gcs::internal::Surface_graph g;
    gcs::internal::Input_topology topo;
    surface_graph_of(name == "loops_7" ? gcs_test::loops(7).mesh : read_cgal_mesh<Mesh>(name), g, topo);
    g.index_edges();
    const gcs::internal::Interior_depth depth(g, topo.triangle_flipped);
    gcs::internal::Level_set_slicing slicing(
      g, topo, [&depth](const double* p) { return depth.is_strictly_inside(p); },
      [&depth](const double* p, double* q, Index& hint) { depth.closest_point(p, q, hint); },
      [&depth](const double* a, const double* b) { return depth.crosses_surface(a, b); },
      [&](const double* x, Index v, double x_depth) {
        return depth.sees(x, v, g.point(v), gcs::internal::Interior_depth::clear_radius_at_depth(x_depth));
      });
    const gcs::internal::Refined_skeleton r = slicing.slice(1., 1.5);
    BOOST_TEST_CONTEXT(name)
    {
      BOOST_TEST_REQUIRE(r.sight_node.size() == g.number_of_vertices());
      BOOST_TEST_REQUIRE(r.sees_sight_node.size() == g.number_of_vertices());
      std::size_t here = 0, seen_here = 0;
      for(Index v = 0; v < g.number_of_vertices(); ++v)
      {
        const Index a = r.sight_node[v];
        if(a == gcs::internal::no_index) continue;
        ++here;
        BOOST_TEST_REQUIRE(a < r.number_of_nodes());
        BOOST_TEST(a == r.vertex_node[v]);  // the last test of a vertex is of the node it keeps
        const bool sees = depth.sees(r.point(a), v, g.point(v), depth.clear_radius(r.point(a)));
        seen_here += sees;
        BOOST_TEST(bool(r.sees_sight_node[v]) == sees, "vertex " << v << ", node " << a);
      }
      BOOST_TEST_MESSAGE(name << ": " << here << " sights recorded, " << seen_here << " seeing");
      BOOST_TEST(here > 0u);
      recorded += here;
      seeing += seen_here;
    }
  }
  BOOST_TEST(seeing < recorded);  // blind vertices too: both answers are checked
}

BOOST_AUTO_TEST_SUITE_END()
