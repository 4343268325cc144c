// skeletonize: the package's command-line tool.
//
//   skeletonize INPUT [-o PREFIX] [--method gcs|mcf] [--json] [--evaluate]
//               [--ground-truth FILE] [--quiet] [--seed N] [gcs parameters]
//
// Reads a mesh (OFF, OBJ, PLY, STL), extracts its curve skeleton by coupled
// graph contraction and surface clustering (--method gcs, the default) or by
// CGAL's mean curvature flow (--method mcf), and writes PREFIX.skeleton.obj,
// PREFIX.map.txt and PREFIX.polylines.txt. --evaluate and --ground-truth add
// the metrics of Graph_contraction_skeleton/evaluation.h to the JSON summary.
// Exit codes: 0 success, 2 usage or input error, 3 skeleton written but its
// topology could not be certified (gcs) or differs from the genus (mcf).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/split_graph_into_polylines.h>
#include <CGAL/extract_graph_contraction_skeleton_from_polygon_soup.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>
#include <CGAL/Graph_contraction_skeleton/evaluation.h>

#include "huge_page_heap.h"
#include "plain_off_reader.h"

#include <boost/graph/connected_components.hpp>
#include <boost/property_map/property_map.hpp>

#include <sys/resource.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Mcf_skeletonization = CGAL::Mean_curvature_flow_skeletonization<Mesh>;
// Both methods fill MCF's skeleton type (extract_graph_contraction_skeleton() takes it too).
using Skeleton = Mcf_skeletonization::Skeleton;
using Truth = std::vector<CGAL::Graph_contraction_skeleton::Ground_truth_polyline<Point> >;
using Clock = std::chrono::steady_clock;
namespace gcs = CGAL::Graph_contraction_skeleton;
namespace PMP = CGAL::Polygon_mesh_processing;

const char* const usage_text =
  "usage: skeletonize INPUT [-o PREFIX] [--method gcs|mcf] [--json] [--evaluate]\n"
  "                   [--ground-truth FILE] [--quiet] [--seed N]\n"
  "                   [--initial-seeds N] [--reduction-ratio R] [--eccentricity-weight W]\n"
  "                   [--max-iterations N] [--node-spacing S] [--connected-clusters]\n"
  "                   [--threads N]\n"
  "\n"
  "Extracts the curve skeleton of the mesh INPUT (.off, .obj, .ply, .stl) and writes:\n"
  "  PREFIX.skeleton.obj   'v x y z' per node, 'l i j' per edge (1-based)\n"
  "  PREFIX.map.txt        per input vertex, in file order, its 0-based node index\n"
  "                        (-1: a vertex in no node's list; only mcf can leave one)\n"
  "  PREFIX.polylines.txt  the skeleton as polylines: 'n x1 y1 z1 ... xn yn zn' per line\n"
  "PREFIX defaults to INPUT's base name, in the current folder.\n"
  "\n"
  "  -o PREFIX                 output prefix\n"
  "  --method gcs|mcf          gcs: coupled graph contraction and surface clustering (default);\n"
  "                            mcf: CGAL's Mean_curvature_flow_skeletonization, default settings,\n"
  "                            for a closed, connected, manifold triangle mesh only (else exit 2)\n"
  "  --json                    print a JSON summary on stdout\n"
  "  --evaluate                add the skeleton's quality metrics (\"evaluation\") to the JSON\n"
  "  --ground-truth FILE       compare with the reference skeleton in FILE (\"ground_truth\" in\n"
  "                            the JSON); FILE is read before the skeletonization: text, '#'\n"
  "                            comments and blank lines ignored, every other line one polyline\n"
  "                            'n x1 y1 z1 r1 ... xn yn zn rn' (n points, each with the radius\n"
  "                            of the shape there)\n"
  "  --quiet                   no progress and summary on stderr\n"
  "gcs only (refused with --method mcf):\n"
  "  --seed N                  random seed (default 0); same input and seed, same skeleton\n"
  "  --initial-seeds N         cap N_seeds on an iteration's seed target (default 200)\n"
  "  --reduction-ratio R       seed target = R * current nodes, capped; in (0, 1] (default 0.7)\n"
  "  --eccentricity-weight W   weight of the eccentricity term, >= 0 (default 1)\n"
  "  --max-iterations N        outer iterations at most (default 100)\n"
  "  --node-spacing S          refined nodes every S local radii along tubes, >= 0; 0: the\n"
  "                            converged graph, about one node per part (default 1)\n"
  "  --connected-clusters      every node's vertices stay one connected patch of the surface;\n"
  "                            by default a vertex that sees no node of its patch is mapped to\n"
  "                            the nearest node it sees, apart from that node's patch, and a\n"
  "                            part of the shape that no node sees gets a branch (a leaf);\n"
  "                            a vertex that still sees none, a node on an edge it sees\n"
  "  --threads N               at most N threads (default: all; 1: sequential); the result\n"
  "                            is the same whatever N\n"
  "  -h, --help                this text\n"
  "\n"
  "Without --json, --evaluate and --ground-truth print their main figures on stderr.\n"
  "Exit status: 0 success; 2 usage error, unreadable file, invalid mesh, mesh that --method mcf\n"
  "cannot take, or unreadable ground truth; 3 outputs written but the skeleton's topology could\n"
  "not be certified (gcs) or its cycle rank differs from the genus (mcf).\n";

enum class Method { GCS, MCF };

struct Options
{
  std::string input, prefix, ground_truth;
  Method method = Method::GCS;
  unsigned seed = 0;
  bool json = false, quiet = false, evaluate = false;
  double initial_seeds = 200, reduction_ratio = 0.7, eccentricity_weight = 1;
  unsigned max_iterations = 100;
  double node_spacing = 1;
  bool connected_clusters = false;
  unsigned threads = 0;  // 0: as many as TBB likes
  std::vector<std::string> gcs_only_given;  // the gcs-only options on the command line
};

[[noreturn]] void fail(const std::string& message, bool show_usage = false)
{
  std::cerr << "skeletonize: " << message << "\n";
  if(show_usage) std::cerr << "\n" << usage_text;
  std::exit(2);
}

double parse_number(const std::string& flag, const char* text)
{
  char* end = nullptr;
  const double x = std::strtod(text, &end);
  if(end == text || *end != '\0' || !std::isfinite(x)) fail(flag + " expects a number, not '" + text + "'", true);
  return x;
}

unsigned parse_count(const std::string& flag, const char* text)
{
  const double x = parse_number(flag, text);
  if(x < 0 || x != std::floor(x) || x > double(std::numeric_limits<unsigned>::max()))
    fail(flag + " expects a non-negative integer, not '" + text + "'", true);
  return unsigned(x);
}

Options parse(int argc, char** argv)
{
  Options o;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if(i + 1 >= argc) fail(a + " needs a value", true);
      return argv[++i];
    };
    auto gcs_only = [&]() { o.gcs_only_given.push_back(a); };
    if(a == "-h" || a == "--help") { std::cout << usage_text; std::exit(0); }
    else if(a == "-o") o.prefix = value();
    else if(a == "--method")
    {
      const std::string m = value();
      if(m == "gcs") o.method = Method::GCS;
      else if(m == "mcf") o.method = Method::MCF;
      else fail("--method expects gcs or mcf, not '" + m + "'", true);
    }
    else if(a == "--json") o.json = true;
    else if(a == "--evaluate") o.evaluate = true;
    else if(a == "--ground-truth") o.ground_truth = value();
    else if(a == "--quiet") o.quiet = true;
    else if(a == "--seed") { gcs_only(); o.seed = parse_count(a, value()); }
    else if(a == "--initial-seeds") { gcs_only(); o.initial_seeds = parse_number(a, value()); }
    else if(a == "--reduction-ratio") { gcs_only(); o.reduction_ratio = parse_number(a, value()); }
    else if(a == "--eccentricity-weight") { gcs_only(); o.eccentricity_weight = parse_number(a, value()); }
    else if(a == "--max-iterations") { gcs_only(); o.max_iterations = parse_count(a, value()); }
    else if(a == "--node-spacing") { gcs_only(); o.node_spacing = parse_number(a, value()); }
    else if(a == "--connected-clusters") { gcs_only(); o.connected_clusters = true; }
    else if(a == "--threads")
    {
      gcs_only();
      o.threads = parse_count(a, value());
      if(o.threads == 0) fail("--threads must be at least 1", true);
    }
    else if(!a.empty() && a[0] == '-') fail("unknown option " + a, true);
    else if(o.input.empty()) o.input = a;
    else fail("more than one input file given ('" + o.input + "', '" + a + "')", true);
  }
  if(o.input.empty()) fail("no input file given", true);
  if(o.method == Method::MCF && !o.gcs_only_given.empty())
    fail(o.gcs_only_given.front() + " applies to --method gcs only; CGAL's mean curvature flow (--method mcf) "
         "runs with its default settings",
         true);
  if(!(o.initial_seeds >= 1)) fail("--initial-seeds must be at least 1", true);
  if(!(o.reduction_ratio > 0 && o.reduction_ratio <= 1)) fail("--reduction-ratio must be in (0, 1]", true);
  if(!(o.eccentricity_weight >= 0)) fail("--eccentricity-weight must be non-negative", true);
  if(o.max_iterations == 0) fail("--max-iterations must be positive", true);
  if(!(o.node_spacing >= 0) || !std::isfinite(o.node_spacing)) fail("--node-spacing must be a finite number >= 0", true);
  if(o.prefix.empty())
  {
    std::string base = o.input.substr(o.input.find_last_of("/\\") + 1);
    const std::size_t dot = base.find_last_of('.');
    o.prefix = dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
  }
  return o;
}

const char* const truth_format =
  "expected: text, '#' comments and blank lines ignored, every other line one polyline "
  "'n x1 y1 z1 r1 ... xn yn zn rn', n >= 1, radii r > 0";

// Read before the mesh and the skeletonization, so that a bad file fails at once.
Truth read_truth(const std::string& file)
{
  std::ifstream in(file);
  if(!in) fail("cannot open the ground truth '" + file + "'");
  Truth truth;
  try
  {
    truth = gcs::read_ground_truth<Point>(in);
  }
  catch(const std::exception& e)
  {
    fail("cannot read the ground truth '" + file + "': " + e.what() + " (" + truth_format + ")");
  }
  if(truth.empty()) fail("the ground truth '" + file + "' holds no polyline (" + truth_format + ")");
  return truth;
}

// The input as a polygon soup: points in the file's order, polygons as
// indices into them.
struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
};

Soup read_soup(const std::string& file)
{
  {
    std::ifstream probe(file);
    if(!probe) fail("cannot open '" + file + "'");
  }
  Soup soup;
  // A plain ASCII OFF file is parsed by plain_off_reader.h (0.6 s instead of
  // CGAL's 4.2 s on 1.66M vertices); any other file, and any OFF file it
  // declines, by CGAL.
  const std::size_t dot = file.find_last_of('.');
  std::string extension = dot == std::string::npos ? std::string() : file.substr(dot + 1);
  for(char& ch : extension) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  if(!(extension == "off" && plain_off::read(file, soup.points, soup.polygons)) &&
     !CGAL::IO::read_polygon_soup(file, soup.points, soup.polygons, CGAL::parameters::verbose(false)))
    fail("cannot read '" + file + "' as a mesh (supported: .off, .obj, .ply, .stl)");
  return soup;
}

// The soup as a mesh, vertex i = point i, so that the map file follows the
// input's vertex order: for MCF and for the evaluation (gcs reads the soup
// itself).
Mesh build_mesh(const Soup& soup, const std::string& file)
{
  Mesh mesh;
  mesh.reserve(Mesh::size_type(soup.points.size()), Mesh::size_type(3 * soup.polygons.size()),
               Mesh::size_type(soup.polygons.size()));
  for(const Point& p : soup.points) mesh.add_vertex(p);
  std::vector<Mesh::Vertex_index> face;
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
  {
    face.clear();
    for(std::size_t v : soup.polygons[f])
    {
      if(v >= soup.points.size())
        fail("face " + std::to_string(f) + " of '" + file + "' refers to a missing vertex");
      face.push_back(Mesh::Vertex_index(Mesh::size_type(v)));
    }
    if(mesh.add_face(face) == Mesh::null_face())
      fail("face " + std::to_string(f) + " of '" + file +
           "' cannot be added: the mesh is non-manifold, inconsistently oriented or has a degenerate face "
           "(repair it first, e.g. with CGAL::Polygon_mesh_processing::repair_polygon_soup and "
           "orient_polygon_soup)");
  }
  return mesh;
}

// What a run of either method gives, in the terms of the JSON summary.
struct Run
{
  Skeleton skeleton;
  std::vector<long> node_of;  // per mesh vertex, its node, or -1
  double seconds = 0;         // the skeletonization alone
  unsigned iterations = 0;
  bool converged = false, topology_verified = false, nodes_inside = false;
  bool has_gcs_counts = false;  // the report's counts exist (gcs only)
  unsigned repairs = 0, retries = 0;
  std::size_t vertices_remapped = 0, nodes_added_on_edges = 0, vertices_mapped_apart = 0, branches_added = 0;
  gcs::Time_breakdown time;  // gcs only
  std::vector<gcs::Component_topology> components;
  std::string message;
};

// The progress line, printed once a run takes longer than a second.
struct Progress_printer
{
  bool quiet;
  Clock::time_point start;
  void operator()(const std::string& what) const
  {
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    if(!quiet && t > 1.0)
    {
      std::ostringstream line;
      line << "skeletonize: " << what << ", " << std::fixed << std::setprecision(1) << t << " s\n";
      std::cerr << line.str();
    }
  }
};

Run run_gcs(const Soup& soup, const Options& opt)
{
  Run run;
  std::vector<std::size_t> node(soup.points.size(), 0);
  gcs::Polygon_soup_skeleton<Point> skeleton;
  const Progress_printer print{opt.quiet, Clock::now()};
  auto progress = [&](const gcs::Progress& p) {
    std::ostringstream what;
    what << "iteration " << p.iteration << ", " << p.nodes << " nodes, " << p.inessential_triangles
         << " inessential triangles left";
    print(what.str());
    return true;
  };
  gcs::Skeletonization_report report;
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> thread_limit;
  if(opt.threads > 0)
    thread_limit.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, opt.threads));
#endif
  try
  {
    namespace np = gcs::parameters;
    report = CGAL::extract_graph_contraction_skeleton_from_polygon_soup<CGAL::Parallel_if_available_tag>(
      soup.points, soup.polygons, skeleton, CGAL::make_property_map(node),
      np::combine(np::initial_seed_count(opt.initial_seeds), np::reduction_ratio(opt.reduction_ratio),
                  np::eccentricity_weight(opt.eccentricity_weight),
                  np::maximum_number_of_iterations(opt.max_iterations), np::node_spacing(opt.node_spacing),
                  np::connected_clusters(opt.connected_clusters),
                  np::random_seed(opt.seed).callback(std::function<bool(const gcs::Progress&)>(progress))));
  }
  catch(const gcs::Invalid_input& e)
  {
    fail("invalid input '" + opt.input + "': " + e.what());
  }
  run.seconds = std::chrono::duration<double>(Clock::now() - print.start).count();
  run.node_of.assign(node.begin(), node.end());
  // The tool's skeleton type is MCF's, of mesh vertices: point i is mesh
  // vertex i (build_mesh()).
  for(auto n : CGAL::make_range(vertices(skeleton)))
  {
    const auto s = boost::add_vertex(run.skeleton);
    run.skeleton[s].point = skeleton[n].point;
    for(std::size_t i : skeleton[n].vertices)
      run.skeleton[s].vertices.push_back(Mesh::Vertex_index(Mesh::size_type(i)));
  }
  for(auto e : CGAL::make_range(edges(skeleton)))
    boost::add_edge(source(e, skeleton), target(e, skeleton), run.skeleton);
  run.iterations = report.iterations;
  run.converged = report.converged;
  run.topology_verified = report.topology_verified;
  run.nodes_inside = report.nodes_inside;
  run.has_gcs_counts = true;
  run.repairs = report.repairs;
  run.retries = report.retries;
  run.vertices_remapped = report.vertices_remapped;
  run.nodes_added_on_edges = report.nodes_added_on_edges;
  run.vertices_mapped_apart = report.vertices_mapped_apart;
  run.branches_added = report.branches_added;
  run.time = report.time;
  run.components = report.components;
  run.message = report.message;
  return run;
}

// CGAL's MCF copies the input into a polyhedron and assumes a closed, connected,
// manifold triangle mesh with proper faces; it can crash on anything else.
// Returns what is wrong with `mesh` for it, or an empty string.
std::string mcf_refusal(const Mesh& mesh)
{
  if(num_faces(mesh) == 0) return "it has no faces";
  for(Mesh::Vertex_index v : mesh.vertices())
  {
    const Point& p = mesh.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      return "vertex " + std::to_string(std::size_t(v)) + " has a non-finite coordinate";
  }
  if(!CGAL::is_triangle_mesh(mesh))
    return "it has faces that are not triangles (triangulate it first, e.g. with "
           "CGAL::Polygon_mesh_processing::triangulate_faces)";
  std::size_t isolated = 0, non_manifold = 0, border = 0, degenerate = 0;
  // A vertex is non-manifold when the halfedges pointing to it are not all
  // in the one fan around it: one pass counts them, one circulation per
  // vertex counts the fan (PMP::is_non_manifold_vertex would walk the whole
  // mesh for every vertex).
  std::vector<std::size_t> incoming(mesh.num_vertices(), 0);
  for(Mesh::Halfedge_index h : mesh.halfedges()) ++incoming[std::size_t(mesh.target(h))];
  for(Mesh::Vertex_index v : mesh.vertices())
  {
    if(mesh.is_isolated(v)) { ++isolated; continue; }
    std::size_t fan = 0;
    for(Mesh::Halfedge_index h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
    {
      (void)h;
      ++fan;
    }
    if(fan != incoming[std::size_t(v)]) ++non_manifold;
  }
  for(Mesh::Halfedge_index h : mesh.halfedges())
    if(mesh.is_border(h)) ++border;
  for(Mesh::Face_index f : mesh.faces())
    if(PMP::is_degenerate_triangle_face(f, mesh)) ++degenerate;
  if(isolated > 0) return std::to_string(isolated) + " of its vertices are in no face";
  if(non_manifold > 0) return std::to_string(non_manifold) + " of its vertices are non-manifold";
  if(border > 0)
    return "it is not closed (" + std::to_string(border) + " border edges; close it first, e.g. with "
           "CGAL::Polygon_mesh_processing::triangulate_hole)";
  if(degenerate > 0)
    return std::to_string(degenerate) + " of its faces are degenerate (zero area; remove them first, e.g. with "
           "CGAL::Polygon_mesh_processing::remove_degenerate_faces)";
  auto component = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  const std::size_t components = PMP::connected_components(mesh, component);
  if(components != 1)
    return "it has " + std::to_string(components) + " connected components (MCF takes one; split it first, e.g. "
           "with CGAL::Polygon_mesh_processing::split_connected_components)";
  return {};
}

// The number of connected components of a skeleton graph.
std::size_t skeleton_components(const Skeleton& skeleton)
{
  if(num_vertices(skeleton) == 0) return 0;
  std::vector<std::size_t> component(num_vertices(skeleton));
  return std::size_t(boost::connected_components(
    skeleton, boost::make_iterator_property_map(component.begin(), get(boost::vertex_index, skeleton))));
}

Run run_mcf(const Mesh& mesh, const Options& opt)
{
  const std::string refusal = mcf_refusal(mesh);
  if(!refusal.empty())
    fail("--method mcf needs a closed, connected, manifold triangle mesh, and '" + opt.input + "' is not one: " +
         refusal + ". --method gcs takes it as it is.");

  Run run;
  const Progress_printer print{opt.quiet, Clock::now()};
  try
  {
    // Mean_curvature_flow_skeletonization::contract_until_convergence(), with
    // its default settings, step by step for the progress and the iteration count.
    Mcf_skeletonization mcf(mesh);
    const double original_area = PMP::area(mesh);
    double last_area = 0;
    for(;;)
    {
      mcf.contract();
      ++run.iterations;
      const double area = PMP::area(mcf.meso_skeleton());
      std::ostringstream what;
      what << "MCF iteration " << run.iterations << ", meso-skeleton area " << area;
      print(what.str());
      if(std::fabs(last_area - area) / original_area < mcf.area_variation_factor())
      {
        run.converged = true;
        break;
      }
      last_area = area;
      if(run.iterations >= mcf.max_iterations()) break;
    }
    mcf.convert_to_skeleton(run.skeleton);
  }
  catch(const std::exception& e)
  {
    fail("CGAL's mean curvature flow failed on '" + opt.input + "': " + e.what());
  }
  run.seconds = std::chrono::duration<double>(Clock::now() - print.start).count();

  // The vertex-to-node map, from the nodes' vertex lists.
  run.node_of.assign(num_vertices(mesh), -1);
  std::size_t listed_twice = 0;
  for(auto n : CGAL::make_range(vertices(run.skeleton)))
    for(Mesh::Vertex_index v : run.skeleton[n].vertices)
    {
      long& slot = run.node_of[std::size_t(v)];
      if(slot == -1) slot = long(n);
      else ++listed_twice;
    }
  std::size_t unmapped = 0;
  for(long n : run.node_of) unmapped += n == -1;

  // The topology of the one closed component against the skeleton's cycle rank.
  gcs::Component_topology c;
  c.vertices = num_vertices(mesh);
  c.closed = true;
  const long euler = long(num_vertices(mesh)) - long(num_edges(mesh)) + long(num_faces(mesh));
  c.genus = (2 - euler) / 2;
  c.nodes = num_vertices(run.skeleton);
  const std::size_t parts = skeleton_components(run.skeleton);
  c.cycle_rank = long(num_edges(run.skeleton)) - long(c.nodes) + long(parts);
  c.verified = parts == 1 && c.cycle_rank == c.genus;
  run.components.push_back(c);
  run.topology_verified = c.verified;

  const CGAL::Side_of_triangle_mesh<Mesh, Kernel> inside(mesh);
  std::size_t outside = 0;
  for(auto n : CGAL::make_range(vertices(run.skeleton)))
    if(inside(run.skeleton[n].point) != CGAL::ON_BOUNDED_SIDE) ++outside;
  run.nodes_inside = outside == 0;

  std::ostringstream message;
  if(!c.verified)
    message << "the MCF skeleton has " << parts << " component(s) and cycle rank " << c.cycle_rank
            << " for a surface of genus " << c.genus;
  if(unmapped > 0)
    message << (message.tellp() > 0 ? "; " : "") << unmapped
            << " vertices are in no MCF node's vertex list (mapped to -1)";
  if(listed_twice > 0)
    message << (message.tellp() > 0 ? "; " : "") << listed_twice
            << " vertex entries appear in a second MCF node's list (the first node is kept)";
  run.message = message.str();
  return run;
}

void write_obj(const std::string& path, const Skeleton& skeleton)
{
  std::ofstream out(path);
  if(!out) fail("cannot write '" + path + "'");
  out << std::setprecision(17);
  for(auto v : CGAL::make_range(vertices(skeleton)))
    out << "v " << skeleton[v].point.x() << " " << skeleton[v].point.y() << " " << skeleton[v].point.z() << "\n";
  for(auto e : CGAL::make_range(edges(skeleton)))
    out << "l " << source(e, skeleton) + 1 << " " << target(e, skeleton) + 1 << "\n";
}

void write_map(const std::string& path, const std::vector<long>& node_of)
{
  std::ofstream out(path);
  if(!out) fail("cannot write '" + path + "'");
  for(long n : node_of) out << n << "\n";
}

// Visitor of CGAL::split_graph_into_polylines(): one line per polyline.
struct Polyline_writer
{
  const Skeleton& skeleton;
  std::ostream& out;
  std::vector<Skeleton::vertex_descriptor> current;

  void start_new_polyline() { current.clear(); }
  void add_node(Skeleton::vertex_descriptor v) { current.push_back(v); }
  void end_polyline()
  {
    out << current.size();
    for(auto v : current) out << " " << skeleton[v].point.x() << " " << skeleton[v].point.y() << " " << skeleton[v].point.z();
    out << "\n";
  }
};

void write_polylines(const std::string& path, const Skeleton& skeleton)
{
  std::ofstream out(path);
  if(!out) fail("cannot write '" + path + "'");
  out << std::setprecision(17);
  Polyline_writer writer{skeleton, out, {}};
  CGAL::split_graph_into_polylines(skeleton, writer);
  // Isolated nodes (the skeleton of a sphere-like part) are one-point polylines.
  for(auto v : CGAL::make_range(vertices(skeleton)))
    if(degree(v, skeleton) == 0) { writer.start_new_polyline(); writer.add_node(v); writer.end_polyline(); }
}

std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for(char c : s)
  {
    if(c == '"' || c == '\\') { out += '\\'; out += c; }
    else if(static_cast<unsigned char>(c) < 0x20) { char buf[8]; std::snprintf(buf, sizeof buf, "\\u%04x", c); out += buf; }
    else out += c;
  }
  return out + "\"";
}

// A JSON number; NaN and infinities (metrics that do not apply) are null.
std::string json_number(double x)
{
  if(!std::isfinite(x)) return "null";
  std::ostringstream out;
  out << std::setprecision(6) << x;
  return out.str();
}

const char* json_bool(bool b) { return b ? "true" : "false"; }

std::string time_json(const gcs::Time_breakdown& t)
{
  std::ostringstream j;
  j << std::setprecision(6) << "{\"initialisation\": " << t.initialisation << ", \"seed_selection\": " << t.seed_selection
    << ", \"graph_contraction\": " << t.graph_contraction << ", \"surface_clustering\": " << t.surface_clustering
    << ", \"eccentricity\": " << t.eccentricity << ", \"graph_rebuild\": " << t.graph_rebuild
    << ", \"topology_certificate\": " << t.topology_certificate << ", \"refinement\": " << t.refinement
    << ", \"total\": " << t.total << "}";
  return j.str();
}

// The peak resident memory of this process so far, in MiB.
double peak_memory_mib()
{
  rusage usage;
  if(getrusage(RUSAGE_SELF, &usage) != 0) return std::numeric_limits<double>::quiet_NaN();
  return double(usage.ru_maxrss) / 1024.;  // kilobytes on Linux
}

std::string evaluation_json(const gcs::Skeleton_evaluation& e)
{
  std::ostringstream j;
  j << "{\"nodes\": " << e.nodes << ", \"edges\": " << e.edges << ", \"leaves\": " << e.leaves
    << ", \"skeleton_components\": " << e.skeleton_components << ", \"cycle_rank\": " << e.cycle_rank
    << ", \"mesh_components\": " << e.mesh_components << ", \"closed_mesh_components\": " << e.closed_mesh_components
    << ", \"mesh_genus\": " << e.mesh_genus << ", \"topology_matches\": " << json_bool(e.topology_matches)
    << ", \"fraction_nodes_inside\": " << json_number(e.fraction_nodes_inside)
    << ", \"fraction_edges_inside\": " << json_number(e.fraction_edges_inside)
    << ", \"fraction_vertices_mapped\": " << json_number(e.fraction_vertices_mapped)
    << ", \"reliability_own_node\": " << json_number(e.reliability_own_node)
    << ", \"reliability_any_node\": " << json_number(e.reliability_any_node)
    << ", \"centredness_mean\": " << json_number(e.centredness_mean)
    << ", \"centredness_p95\": " << json_number(e.centredness_p95)
    << ", \"centredness_max\": " << json_number(e.centredness_max) << "}";
  return j.str();
}

std::string ground_truth_json(const std::string& file, std::size_t polylines, const gcs::Ground_truth_evaluation& g)
{
  std::ostringstream j;
  j << "{\"file\": " << json_string(file) << ", \"polylines\": " << polylines << ", \"nodes\": " << g.nodes
    << ", \"node_error_mean\": " << json_number(g.node_error_mean)
    << ", \"node_error_p95\": " << json_number(g.node_error_p95)
    << ", \"node_error_max\": " << json_number(g.node_error_max) << ", \"recall\": " << json_number(g.recall)
    << ", \"precision\": " << json_number(g.precision) << ", \"skeleton_leaves\": " << g.skeleton_leaves
    << ", \"truth_leaves\": " << g.truth_leaves << "}";
  return j.str();
}

} // namespace

int main(int argc, char** argv)
{
  back_heap_with_huge_pages();  // a one-shot process: its page faults are a fifth of a run's time
  const Options opt = parse(argc, argv);
  const Truth truth = opt.ground_truth.empty() ? Truth() : read_truth(opt.ground_truth);
  const Clock::time_point reading = Clock::now();
  const Soup soup = read_soup(opt.input);
  const bool mcf = opt.method == Method::MCF;
  Mesh mesh;
  if(mcf) mesh = build_mesh(soup, opt.input);
  const double read_seconds = std::chrono::duration<double>(Clock::now() - reading).count();
  if(!opt.quiet && read_seconds > 1.0)  // a large file: say so before the run's own progress
    std::cerr << "skeletonize: read " << soup.points.size() << " vertices, " << soup.polygons.size()
              << " faces in " << std::fixed << std::setprecision(1) << read_seconds << std::defaultfloat << " s\n";
  const Run run = mcf ? run_mcf(mesh, opt) : run_gcs(soup, opt);
  if(!mcf && opt.evaluate) mesh = build_mesh(soup, opt.input);
  const Skeleton& skeleton = run.skeleton;

  const std::string obj = opt.prefix + ".skeleton.obj", map = opt.prefix + ".map.txt",
                    polylines = opt.prefix + ".polylines.txt";
  write_obj(obj, skeleton);
  write_map(map, run.node_of);
  write_polylines(polylines, skeleton);

  long genus = 0, cycle_rank = 0;
  bool all_closed = !run.components.empty();
  for(const auto& c : run.components)
  {
    if(!c.closed) all_closed = false;
    genus += c.genus;
    cycle_rank += c.cycle_rank;
  }
  if(!all_closed) genus = -1;
  std::size_t unmapped = 0;
  for(long n : run.node_of) unmapped += n == -1;

  gcs::Skeleton_evaluation evaluation;
  gcs::Ground_truth_evaluation truth_evaluation;
  try
  {
    if(opt.evaluate)
    {
      if(CGAL::is_triangle_mesh(mesh))
        evaluation = gcs::evaluate_skeleton(mesh, skeleton);
      else
      {
        // The evaluation takes triangles: measure on a triangulated copy (same vertices).
        Mesh triangulated = mesh;
        PMP::triangulate_faces(triangulated);
        evaluation = gcs::evaluate_skeleton(triangulated, skeleton);
      }
    }
    if(!truth.empty()) truth_evaluation = gcs::evaluate_against_ground_truth(skeleton, truth);
  }
  catch(const std::exception& e)
  {
    fail(std::string("the evaluation failed (the outputs are written): ") + e.what());
  }

  if(opt.json)
  {
    std::ostringstream j;
    j << std::setprecision(6);
    j << "{\"input\": " << json_string(opt.input) << ", \"method\": \"" << (mcf ? "mcf" : "gcs")
      << "\", \"vertices\": " << soup.points.size() << ", \"faces\": " << soup.polygons.size()
      << ", \"components\": " << run.components.size() << ", \"genus\": " << genus
      << ", \"nodes\": " << num_vertices(skeleton) << ", \"edges\": " << num_edges(skeleton)
      << ", \"cycle_rank\": " << cycle_rank << ", \"iterations\": " << run.iterations
      << ", \"seconds\": " << run.seconds << ", \"converged\": " << json_bool(run.converged)
      << ", \"topology_verified\": " << json_bool(run.topology_verified)
      << ", \"nodes_inside\": " << json_bool(run.nodes_inside) << ", \"unmapped_vertices\": " << unmapped;
    if(run.has_gcs_counts)
      j << ", \"repairs\": " << run.repairs << ", \"retries\": " << run.retries << ", \"seed\": " << opt.seed
        << ", \"vertices_remapped\": " << run.vertices_remapped
        << ", \"nodes_added_on_edges\": " << run.nodes_added_on_edges
        << ", \"vertices_mapped_apart\": " << run.vertices_mapped_apart
        << ", \"branches_added\": " << run.branches_added;
    else
      j << ", \"repairs\": null, \"retries\": null, \"seed\": null, \"vertices_remapped\": null"
        << ", \"nodes_added_on_edges\": null, \"vertices_mapped_apart\": null, \"branches_added\": null";
    j << ", \"component_genus\": [";
    for(std::size_t c = 0; c < run.components.size(); ++c)
      j << (c ? ", " : "") << run.components[c].genus;
    j << "], \"component_cycle_rank\": [";
    for(std::size_t c = 0; c < run.components.size(); ++c)
      j << (c ? ", " : "") << run.components[c].cycle_rank;
    j << "], \"message\": " << json_string(run.message);
    j << ", \"time\": " << (run.has_gcs_counts ? time_json(run.time) : std::string("null"))
      << ", \"peak_memory_mib\": " << json_number(peak_memory_mib());
    if(opt.evaluate) j << ", \"evaluation\": " << evaluation_json(evaluation);
    if(!truth.empty()) j << ", \"ground_truth\": " << ground_truth_json(opt.ground_truth, truth.size(), truth_evaluation);
    j << ", \"outputs\": {\"skeleton\": " << json_string(obj) << ", \"map\": " << json_string(map)
      << ", \"polylines\": " << json_string(polylines) << "}}\n";
    std::cout << j.str();
  }
  if(!opt.quiet)
  {
    std::cerr << "skeletonize: " << (mcf ? "mcf" : "gcs") << ": " << num_vertices(skeleton) << " nodes, "
              << num_edges(skeleton) << " edges, cycle rank " << cycle_rank << " (genus " << genus << "), "
              << run.iterations << " iterations, " << run.seconds << " s\n";
    if(!opt.json && opt.evaluate)
      std::cerr << "skeletonize: evaluation: " << evaluation.leaves << " leaves, nodes inside "
                << json_number(evaluation.fraction_nodes_inside) << ", edges inside "
                << json_number(evaluation.fraction_edges_inside) << ", reliability "
                << json_number(evaluation.reliability_own_node) << ", centredness mean "
                << json_number(evaluation.centredness_mean) << ", topology "
                << (evaluation.topology_matches ? "matches" : "does not match") << "\n";
    if(!opt.json && !truth.empty())
      std::cerr << "skeletonize: ground truth: node error mean " << json_number(truth_evaluation.node_error_mean)
                << ", max " << json_number(truth_evaluation.node_error_max) << ", recall "
                << json_number(truth_evaluation.recall) << ", precision " << json_number(truth_evaluation.precision)
                << "\n";
    std::cerr << "skeletonize: wrote " << obj << ", " << map << ", " << polylines << "\n";
  }
  const bool certified = run.topology_verified || !all_closed;
  if(!certified || !run.message.empty())
    std::cerr << "skeletonize: warning: " << (run.message.empty() ? "topology not certified" : run.message) << "\n";
  return certified ? 0 : 3;
}
