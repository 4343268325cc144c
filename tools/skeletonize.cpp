// skeletonize: the package's command-line tool.
//
//   skeletonize INPUT [-o PREFIX] [--seed N] [--json] [--quiet] [parameters]
//
// Reads a mesh (OFF, OBJ, PLY, STL), extracts its curve skeleton by coupled
// graph contraction and surface clustering and writes PREFIX.skeleton.obj,
// PREFIX.map.txt and PREFIX.polylines.txt. Exit codes: 0 success, 2 usage or
// input error, 3 skeleton written but its topology could not be certified.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/split_graph_into_polylines.h>
#include <CGAL/extract_graph_contraction_skeleton.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Skeletonization = CGAL::Graph_contraction_skeletonization<Mesh>;
using Skeleton = Skeletonization::Skeleton;
using Clock = std::chrono::steady_clock;
namespace gcs = CGAL::Graph_contraction_skeleton;

const char* const usage_text =
  "usage: skeletonize INPUT [-o PREFIX] [--seed N] [--json] [--quiet]\n"
  "                   [--initial-seeds N] [--reduction-ratio R] [--eccentricity-weight W]\n"
  "                   [--max-iterations N]\n"
  "\n"
  "Extracts the curve skeleton of the mesh INPUT (.off, .obj, .ply, .stl) by coupled graph\n"
  "contraction and surface clustering, and writes:\n"
  "  PREFIX.skeleton.obj   'v x y z' per node, 'l i j' per edge (1-based)\n"
  "  PREFIX.map.txt        per input vertex, in file order, its 0-based node index\n"
  "  PREFIX.polylines.txt  the skeleton as polylines: 'n x1 y1 z1 ... xn yn zn' per line\n"
  "PREFIX defaults to INPUT's base name, in the current folder.\n"
  "\n"
  "  -o PREFIX                 output prefix\n"
  "  --seed N                  random seed (default 0); same input and seed, same skeleton\n"
  "  --json                    print a JSON summary on stdout\n"
  "  --quiet                   no progress on stderr\n"
  "  --initial-seeds N         cap N_seeds on an iteration's seed target (default 200)\n"
  "  --reduction-ratio R       seed target = R * current nodes, capped; in (0, 1] (default 0.7)\n"
  "  --eccentricity-weight W   weight of the eccentricity term, >= 0 (default 1)\n"
  "  --max-iterations N        outer iterations at most (default 100)\n"
  "  -h, --help                this text\n"
  "\n"
  "Exit status: 0 success; 2 usage error, unreadable file or invalid mesh;\n"
  "3 outputs written but the skeleton's topology could not be certified.\n";

struct Options
{
  std::string input, prefix;
  unsigned seed = 0;
  bool json = false, quiet = false;
  double initial_seeds = 200, reduction_ratio = 0.7, eccentricity_weight = 1;
  unsigned max_iterations = 100;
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
    if(a == "-h" || a == "--help") { std::cout << usage_text; std::exit(0); }
    else if(a == "-o") o.prefix = value();
    else if(a == "--seed") o.seed = parse_count(a, value());
    else if(a == "--json") o.json = true;
    else if(a == "--quiet") o.quiet = true;
    else if(a == "--initial-seeds") o.initial_seeds = parse_number(a, value());
    else if(a == "--reduction-ratio") o.reduction_ratio = parse_number(a, value());
    else if(a == "--eccentricity-weight") o.eccentricity_weight = parse_number(a, value());
    else if(a == "--max-iterations") o.max_iterations = parse_count(a, value());
    else if(!a.empty() && a[0] == '-') fail("unknown option " + a, true);
    else if(o.input.empty()) o.input = a;
    else fail("more than one input file given ('" + o.input + "', '" + a + "')", true);
  }
  if(o.input.empty()) fail("no input file given", true);
  if(!(o.initial_seeds >= 1)) fail("--initial-seeds must be at least 1", true);
  if(!(o.reduction_ratio > 0 && o.reduction_ratio <= 1)) fail("--reduction-ratio must be in (0, 1]", true);
  if(!(o.eccentricity_weight >= 0)) fail("--eccentricity-weight must be non-negative", true);
  if(o.max_iterations == 0) fail("--max-iterations must be positive", true);
  if(o.prefix.empty())
  {
    std::string base = o.input.substr(o.input.find_last_of("/\\") + 1);
    const std::size_t dot = base.find_last_of('.');
    o.prefix = dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
  }
  return o;
}

// Builds the mesh with vertex i = the file's point i, so that the map file
// follows the input's vertex order.
Mesh read_mesh(const std::string& file)
{
  {
    std::ifstream probe(file);
    if(!probe) fail("cannot open '" + file + "'");
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(file, points, polygons, CGAL::parameters::verbose(false)))
    fail("cannot read '" + file + "' as a mesh (supported: .off, .obj, .ply, .stl)");
  Mesh mesh;
  mesh.reserve(Mesh::size_type(points.size()), Mesh::size_type(3 * polygons.size()),
               Mesh::size_type(polygons.size()));
  for(const Point& p : points) mesh.add_vertex(p);
  std::vector<Mesh::Vertex_index> face;
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    face.clear();
    for(std::size_t v : polygons[f])
    {
      if(v >= points.size()) fail("face " + std::to_string(f) + " of '" + file + "' refers to a missing vertex");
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

void write_map(const std::string& path, const Mesh& mesh, const Mesh::Property_map<Mesh::Vertex_index, std::size_t>& node)
{
  std::ofstream out(path);
  if(!out) fail("cannot write '" + path + "'");
  for(Mesh::Vertex_index v : mesh.vertices()) out << node[v] << "\n";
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

} // namespace

int main(int argc, char** argv)
{
  const Options opt = parse(argc, argv);
  Mesh mesh = read_mesh(opt.input);
  auto node = mesh.add_property_map<Mesh::Vertex_index, std::size_t>("v:skeleton_node", 0).first;

  const Clock::time_point start = Clock::now();
  auto progress = [&](const gcs::Progress& p) {
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    if(!opt.quiet && t > 1.0)
    {
      std::ostringstream line;
      line << "skeletonize: iteration " << p.iteration << ", " << p.nodes << " nodes, " << p.inessential_triangles
           << " inessential triangles left, " << std::fixed << std::setprecision(1) << t << " s\n";
      std::cerr << line.str();
    }
    return true;
  };

  Skeleton skeleton;
  gcs::Skeletonization_report report;
  try
  {
    namespace np = gcs::parameters;
    report = CGAL::extract_graph_contraction_skeleton(
      mesh, skeleton, node,
      np::combine(np::initial_seed_count(opt.initial_seeds), np::reduction_ratio(opt.reduction_ratio),
                  np::eccentricity_weight(opt.eccentricity_weight),
                  np::maximum_number_of_iterations(opt.max_iterations),
                  np::random_seed(opt.seed).callback(std::function<bool(const gcs::Progress&)>(progress))));
  }
  catch(const gcs::Invalid_input& e)
  {
    fail("invalid input '" + opt.input + "': " + e.what());
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();

  const std::string obj = opt.prefix + ".skeleton.obj", map = opt.prefix + ".map.txt",
                    polylines = opt.prefix + ".polylines.txt";
  write_obj(obj, skeleton);
  write_map(map, mesh, node);
  write_polylines(polylines, skeleton);

  long genus = 0, cycle_rank = 0;
  bool all_closed = !report.components.empty();
  for(const auto& c : report.components)
  {
    if(!c.closed) all_closed = false;
    genus += c.genus;
    cycle_rank += c.cycle_rank;
  }
  if(!all_closed) genus = -1;

  if(opt.json)
  {
    std::ostringstream j;
    j << std::setprecision(6);
    j << "{\"input\": " << json_string(opt.input) << ", \"vertices\": " << num_vertices(mesh)
      << ", \"faces\": " << num_faces(mesh) << ", \"components\": " << report.components.size()
      << ", \"genus\": " << genus << ", \"nodes\": " << num_vertices(skeleton)
      << ", \"edges\": " << num_edges(skeleton) << ", \"cycle_rank\": " << cycle_rank
      << ", \"iterations\": " << report.iterations << ", \"seconds\": " << seconds
      << ", \"converged\": " << (report.converged ? "true" : "false")
      << ", \"topology_verified\": " << (report.topology_verified ? "true" : "false")
      << ", \"nodes_inside\": " << (report.nodes_inside ? "true" : "false")
      << ", \"repairs\": " << report.repairs << ", \"retries\": " << report.retries
      << ", \"seed\": " << opt.seed << ", \"component_genus\": [";
    for(std::size_t c = 0; c < report.components.size(); ++c)
      j << (c ? ", " : "") << report.components[c].genus;
    j << "], \"component_cycle_rank\": [";
    for(std::size_t c = 0; c < report.components.size(); ++c)
      j << (c ? ", " : "") << report.components[c].cycle_rank;
    j << "], \"message\": " << json_string(report.message) << ", \"outputs\": {\"skeleton\": " << json_string(obj)
      << ", \"map\": " << json_string(map) << ", \"polylines\": " << json_string(polylines) << "}}\n";
    std::cout << j.str();
  }
  if(!opt.quiet)
  {
    std::cerr << "skeletonize: " << num_vertices(skeleton) << " nodes, " << num_edges(skeleton) << " edges, cycle rank "
              << cycle_rank << " (genus " << genus << "), " << report.iterations << " iterations, " << seconds
              << " s\n";
    std::cerr << "skeletonize: wrote " << obj << ", " << map << ", " << polylines << "\n";
  }
  const bool certified = report.topology_verified || !all_closed;
  if(!certified || !report.message.empty())
    std::cerr << "skeletonize: warning: " << (report.message.empty() ? "topology not certified" : report.message) << "\n";
  return certified ? 0 : 3;
}
