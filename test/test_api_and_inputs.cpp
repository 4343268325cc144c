// The public interface: mesh types, kernels, drop-in compatibility with
// CGAL's MCF skeleton, named parameters, the step-by-step class, and the
// defined behaviour on every kind of bad or unusual input.
#define BOOST_TEST_MODULE api_and_inputs
#include <boost/test/unit_test.hpp>

#include "generated_shapes.h"
#include "skeleton_checks.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/extract_graph_contraction_skeleton.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <boost/property_map/property_map.hpp>

#include <fstream>
#include <map>
#include <string>

namespace gcs = CGAL::Graph_contraction_skeleton;
namespace np = gcs::parameters;
using EPICK = CGAL::Exact_predicates_inexact_constructions_kernel;
using SC = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<EPICK::Point_3>;

namespace {

using gcs_test::read_cgal_mesh;

// Runs the free function with a std::map as vertex-to-node map and checks
// the mapping guarantees; returns the report.
template <class M, class Skeleton, class NP = CGAL::parameters::Default_named_parameters>
gcs::Skeletonization_report run_and_check_mapping(const M& mesh, Skeleton& skeleton,
                                                  const NP& nps = CGAL::parameters::default_values())
{
  using vd = typename boost::graph_traits<M>::vertex_descriptor;
  std::map<vd, std::size_t> store;
  boost::associative_property_map<std::map<vd, std::size_t> > node(store);
  gcs::Skeletonization_report r = CGAL::extract_graph_contraction_skeleton(mesh, skeleton, node, nps);
  BOOST_TEST(gcs_test::mapping_violation(mesh, skeleton, node) == "");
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

BOOST_AUTO_TEST_CASE(out_of_range_parameters_throw)
{
  Mesh m = read_cgal_mesh<Mesh>("eight.off");
  using S = CGAL::Graph_contraction_skeletonization<Mesh>;
  BOOST_CHECK_THROW(S(m, np::reduction_ratio(0.)), gcs::Invalid_input);
  BOOST_CHECK_THROW(S(m, np::reduction_ratio(1.5)), gcs::Invalid_input);
  BOOST_CHECK_THROW(S(m, np::initial_seed_count(0.)), gcs::Invalid_input);
  BOOST_CHECK_THROW(S(m, np::eccentricity_weight(-1.)), gcs::Invalid_input);
  BOOST_CHECK_THROW(S(m, np::maximum_number_of_iterations(0u)), gcs::Invalid_input);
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
  BOOST_TEST(gcs_test::mapping_violation(m, s, node) == "");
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

BOOST_AUTO_TEST_SUITE_END()
