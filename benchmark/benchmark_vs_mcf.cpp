// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Compares CGAL::extract_graph_contraction_skeleton() with CGAL's
// CGAL::extract_mean_curvature_flow_skeleton() on the same meshes, in the
// same process: wall-clock time, skeleton size, cycle rank of the skeleton
// against the genus of the surface, and the fraction of skeleton nodes that
// are strictly inside the shape.
//
// Usage: benchmark_vs_mcf [--repeat N] [--no-mcf] [--extra] [MESH ...]
//
//   --repeat N  run each method N times and report the median time (default 1)
//   --no-mcf    do not run the mean curvature flow skeleton
//   --extra     also run on the closed meshes listed in the meshes.tsv of the
//               folder $GCS_EXTRA_MESHES, or else of ../shared/data/meshes
//   MESH        mesh files to run on instead of CGAL's sample meshes
//
// It prints a Markdown table on stdout (progress goes to stderr), then notes.
// Exit code: 0, also when a mesh is missing or cannot be read (both are noted);
// 1 if a method threw (the error is printed in the mesh's row); 2 on a usage error.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/extract_graph_contraction_skeleton.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>
#include <CGAL/version.h>

#include <boost/graph/connected_components.hpp>
#include <boost/property_map/property_map.hpp>

#include "benchmark_common.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

// The folder of CGAL's sample meshes, set by benchmark/CMakeLists.txt.
#ifndef GCS_CGAL_MESHES
#define GCS_CGAL_MESHES "."
#endif

namespace {

namespace fs = std::filesystem;
namespace gcs = CGAL::Graph_contraction_skeleton;
namespace PMP = CGAL::Polygon_mesh_processing;

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Our_skeleton = CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton;
using Mcf_skeleton = CGAL::Mean_curvature_flow_skeletonization<Mesh>::Skeleton;
using Inside_test = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;

// CGAL's sample meshes run by default, from small to large.
const char* const default_meshes[] = {"eight",  "knot1", "elephant",  "hand",
                                      "dino",   "camel", "armadillo", "refined_elephant"};

// ---------------------------------------------------------------------------
// Command line
// ---------------------------------------------------------------------------

struct Options
{
  unsigned repeat = 1;
  bool run_mcf = true;
  bool extra = false;
  std::vector<std::string> meshes;
};

enum class Parse_result { RUN, HELP, ERROR };

void print_usage(std::ostream& out)
{
  out << "usage: benchmark_vs_mcf [--repeat N] [--no-mcf] [--extra] [MESH ...]\n"
         "  --repeat N  run each method N times and report the median time (default 1)\n"
         "  --no-mcf    do not run CGAL's mean curvature flow skeleton\n"
         "  --extra     also run on the closed meshes of meshes.tsv in $GCS_EXTRA_MESHES,\n"
         "              or else in ../shared/data/meshes\n"
         "  MESH        mesh files to run on instead of CGAL's sample meshes in\n"
         "              " GCS_CGAL_MESHES "\n";
}

Parse_result parse_command_line(int argc, char** argv, Options& options)
{
  for(int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if(arg == "--repeat")
    {
      if(i + 1 == argc)
        return Parse_result::ERROR;
      char* end = nullptr;
      const unsigned long n = std::strtoul(argv[++i], &end, 10);
      if(*end != '\0' || n == 0 || n > 1000)
        return Parse_result::ERROR;
      options.repeat = static_cast<unsigned>(n);
    }
    else if(arg == "--no-mcf")
      options.run_mcf = false;
    else if(arg == "--extra")
      options.extra = true;
    else if(arg == "-h" || arg == "--help")
      return Parse_result::HELP;
    else if(arg.size() > 1 && arg[0] == '-')
      return Parse_result::ERROR;
    else
      options.meshes.push_back(arg);
  }
  return Parse_result::RUN;
}

using gcs_benchmark::shell_quoted;

// ---------------------------------------------------------------------------
// Inputs
// ---------------------------------------------------------------------------

// One mesh to run on: its name in the table and its file.
struct Input
{
  std::string name;
  std::string path;
};

std::vector<std::string> split_tabs(const std::string& line)
{
  std::vector<std::string> fields;
  std::istringstream in(line);
  std::string field;
  while(std::getline(in, field, '\t'))
    fields.push_back(field);
  return fields;
}

// The closed meshes listed in the meshes.tsv of the extra folder
// ($GCS_EXTRA_MESHES if set, else ../shared/data/meshes), named "extra/FILE".
std::vector<Input> extra_meshes(std::vector<std::string>& notes)
{
  const char* env = std::getenv("GCS_EXTRA_MESHES");
  const fs::path folder = (env != nullptr && *env != '\0') ? fs::path(env) : fs::path("../shared/data/meshes");
  std::ifstream table(folder / "meshes.tsv");
  if(!table)
  {
    notes.push_back("--extra: no meshes.tsv in `" + folder.string() + "`; no extra mesh run.");
    return {};
  }

  // Locate the columns "file" and "closed" by the header.
  std::string line;
  std::getline(table, line);
  const std::vector<std::string> header = split_tabs(line);
  const auto file_column = std::find(header.begin(), header.end(), "file") - header.begin();
  const auto closed_column = std::find(header.begin(), header.end(), "closed") - header.begin();
  const auto columns = static_cast<std::ptrdiff_t>(header.size());
  if(file_column == columns || closed_column == columns)
  {
    notes.push_back("--extra: `" + (folder / "meshes.tsv").string() + "` has no columns `file` and `closed`.");
    return {};
  }

  std::vector<Input> inputs;
  while(std::getline(table, line))
  {
    const std::vector<std::string> fields = split_tabs(line);
    if(static_cast<std::ptrdiff_t>(fields.size()) > std::max(file_column, closed_column) &&
       fields[closed_column] == "yes")
      inputs.push_back({"extra/" + fields[file_column], (folder / fields[file_column]).string()});
  }
  return inputs;
}

// ---------------------------------------------------------------------------
// Measurements
// ---------------------------------------------------------------------------

// What the benchmark needs to know about an input mesh.
struct Mesh_facts
{
  std::size_t vertices = 0;
  std::size_t components = 0;  // edge-connected components of faces, and isolated vertices
  long euler_characteristic = 0;
  bool closed = false;
  bool triangle = false;
};

Mesh_facts facts_of(Mesh& mesh)
{
  Mesh_facts facts;
  facts.vertices = num_vertices(mesh);
  facts.euler_characteristic = static_cast<long>(num_vertices(mesh)) - static_cast<long>(num_edges(mesh)) +
                               static_cast<long>(num_faces(mesh));
  facts.closed = num_faces(mesh) > 0 && CGAL::is_closed(mesh);
  facts.triangle = CGAL::is_triangle_mesh(mesh);
  auto component = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:benchmark_component", 0).first;
  facts.components = PMP::connected_components(mesh, component);
  mesh.remove_property_map(component);
  for(Mesh::Vertex_index v : vertices(mesh))
    if(mesh.is_isolated(v))
      ++facts.components;
  return facts;
}

// Genus per Euler characteristic, or why it does not apply.
std::string genus_cell(const Mesh_facts& facts)
{
  return gcs_benchmark::genus_cell(facts.closed, facts.components, facts.euler_characteristic);
}

// The size and shape of a skeleton graph.
struct Skeleton_stats
{
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::size_t components = 0;
  std::size_t inside = 0;  // nodes strictly inside the mesh

  /// The number of independent cycles of the graph.
  long cycle_rank() const
  {
    return static_cast<long>(edges) - static_cast<long>(nodes) + static_cast<long>(components);
  }
};

// Either skeleton type: both are `boost::adjacency_list<vecS, vecS, undirectedS, B>`
// whose bundle `B` has a `point`. `inside` may be null (open mesh).
template <class Skeleton>
Skeleton_stats stats_of(const Skeleton& skeleton, const Inside_test* inside)
{
  Skeleton_stats stats;
  stats.nodes = num_vertices(skeleton);
  stats.edges = num_edges(skeleton);
  if(stats.nodes > 0)
  {
    std::vector<std::size_t> component(stats.nodes);
    stats.components = static_cast<std::size_t>(boost::connected_components(
      skeleton, boost::make_iterator_property_map(component.begin(), get(boost::vertex_index, skeleton))));
  }
  if(inside != nullptr)
    for(auto v : CGAL::make_range(vertices(skeleton)))
      if((*inside)(skeleton[v].point) == CGAL::ON_BOUNDED_SIDE)
        ++stats.inside;
  return stats;
}

// Calls `run` `repeat` times; returns the median wall-clock time in seconds.
template <class Run>
double median_seconds(unsigned repeat, Run run)
{
  std::vector<double> seconds;
  for(unsigned i = 0; i < repeat; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    run();
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  const std::size_t n = seconds.size();
  return n % 2 == 1 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]);
}

// What one method gave on one mesh.
struct Method_result
{
  std::string status;  // empty if it ran; else why not ("n/a (...)", "error: ...")
  double seconds = 0;
  Skeleton_stats stats;

  bool ran() const { return status.empty(); }
};

Method_result run_ours(Mesh& mesh, unsigned repeat, const Inside_test* inside, gcs::Skeletonization_report& report)
{
  Method_result result;
  Our_skeleton skeleton;
  auto node_of = mesh.add_property_map<Mesh::Vertex_index, std::size_t>("v:benchmark_node", 0).first;
  result.seconds = median_seconds(repeat, [&] {
    report = CGAL::extract_graph_contraction_skeleton(mesh, skeleton, node_of, gcs::parameters::random_seed(0u));
  });
  mesh.remove_property_map(node_of);
  result.stats = stats_of(skeleton, inside);
  return result;
}

Method_result run_mcf(const Mesh& mesh, unsigned repeat, const Inside_test* inside)
{
  Method_result result;
  Mcf_skeleton skeleton;
  result.seconds = median_seconds(repeat, [&] { CGAL::extract_mean_curvature_flow_skeleton(mesh, skeleton); });
  result.stats = stats_of(skeleton, inside);
  return result;
}

// ---------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------

enum Column
{
  MESH, VERTICES, OUR_TIME, MCF_TIME, RATIO, OUR_NODES, MCF_NODES, GENUS,
  OUR_RANK, MCF_RANK, OUR_INSIDE, MCF_INSIDE, NUMBER_OF_COLUMNS
};

const char* const column_titles[NUMBER_OF_COLUMNS] = {
  "mesh", "vertices", "ours (s)", "MCF (s)", "MCF/ours", "our nodes", "MCF nodes", "genus",
  "our cycle rank", "MCF cycle rank", "our nodes inside", "MCF nodes inside"};

using Row = std::vector<std::string>;

using gcs_benchmark::cell_text;
using gcs_benchmark::fixed;

void print_row(const Row& row)
{
  std::cout << "|";
  for(const std::string& cell : row)
    std::cout << ' ' << cell_text(cell) << " |";
  std::cout << std::endl;
}

void print_table_header()
{
  print_row(Row(std::begin(column_titles), std::end(column_titles)));
  std::cout << "|---|";
  for(int c = 1; c < NUMBER_OF_COLUMNS; ++c)
    std::cout << (c == GENUS ? "---|" : "---:|");
  std::cout << std::endl;
}

// Fills the cells of one method; `inside_known` says whether the inside test could run.
void fill_method_cells(Row& row, const Method_result& result, bool inside_known, Column time, Column nodes,
                       Column rank, Column inside)
{
  if(!result.ran())
  {
    row[time] = result.status;
    return;
  }
  row[time] = fixed(result.seconds, 3);
  row[nodes] = std::to_string(result.stats.nodes);
  row[rank] = std::to_string(result.stats.cycle_rank());
  if(!inside_known)
    row[inside] = "n/a";
  else if(result.stats.nodes == 0)
    row[inside] = "–";
  else
  {
    // Rounded down, so that 1.000 means all nodes.
    const double fraction = double(result.stats.inside) / double(result.stats.nodes);
    row[inside] = fixed(std::floor(fraction * 1000.) / 1000., 3);
  }
}

using gcs_benchmark::current_date;
using gcs_benchmark::machine_description;

// ---------------------------------------------------------------------------
// One mesh
// ---------------------------------------------------------------------------

// Runs both methods on `input` and prints its row; returns false if a method threw.
bool benchmark(const Input& input, const Options& options, std::vector<std::string>& notes)
{
  Row row(NUMBER_OF_COLUMNS, "–");
  row[MESH] = input.name;
  bool ok = true;
  try
  {
    Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(input.path, mesh) || num_faces(mesh) == 0)
    {
      row[VERTICES] = "cannot read";
      notes.push_back(input.name + ": CGAL::IO::read_polygon_mesh() read no polygon mesh from `" + input.path + "`.");
      print_row(row);
      return true;
    }
    const Mesh_facts facts = facts_of(mesh);
    row[VERTICES] = std::to_string(facts.vertices);
    row[GENUS] = genus_cell(facts);

    // The inside test needs a closed triangle mesh: triangulate a copy if needed.
    Mesh triangulated;
    std::unique_ptr<Inside_test> inside;
    if(facts.closed)
    {
      if(!facts.triangle)
      {
        triangulated = mesh;
        PMP::triangulate_faces(triangulated);
      }
      inside = std::make_unique<Inside_test>(facts.triangle ? mesh : triangulated);
    }

    std::cerr << "[benchmark_vs_mcf] " << input.name << ": ours..." << std::endl;
    Method_result ours;
    gcs::Skeletonization_report report;
    try
    {
      ours = run_ours(mesh, options.repeat, inside.get(), report);
      if(!report.topology_verified)
        notes.push_back(input.name + ": our topology is not verified (cycle rank marked †)" +
                        (report.message.empty() ? std::string(".") : ": " + report.message));
    }
    catch(const std::exception& e)
    {
      ours.status = std::string("error: ") + e.what();
      ok = false;
    }

    Method_result mcf;
    if(!options.run_mcf)
      mcf.status = "skipped";
    else if(!facts.closed)
      mcf.status = "n/a (not closed)";
    else if(!facts.triangle)
      mcf.status = "n/a (not triangulated)";
    else
    {
      std::cerr << "[benchmark_vs_mcf] " << input.name << ": MCF..." << std::endl;
      try
      {
        mcf = run_mcf(mesh, options.repeat, inside.get());
      }
      catch(const std::exception& e)
      {
        mcf.status = std::string("error: ") + e.what();
        ok = false;
      }
    }

    fill_method_cells(row, ours, inside != nullptr, OUR_TIME, OUR_NODES, OUR_RANK, OUR_INSIDE);
    fill_method_cells(row, mcf, inside != nullptr, MCF_TIME, MCF_NODES, MCF_RANK, MCF_INSIDE);
    if(ours.ran() && !report.topology_verified)
      row[OUR_RANK] += " †";
    if(ours.ran() && mcf.ran() && ours.seconds > 0)
      row[RATIO] = fixed(mcf.seconds / ours.seconds, 2);
  }
  catch(const std::exception& e)
  {
    row[VERTICES] = std::string("error: ") + e.what();
    ok = false;
  }
  print_row(row);
  return ok;
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    Options options;
    switch(parse_command_line(argc, argv, options))
    {
    case Parse_result::HELP:
      print_usage(std::cout);
      return 0;
    case Parse_result::ERROR:
      print_usage(std::cerr);
      return 2;
    case Parse_result::RUN:
      break;
    }

    // The meshes to run on: those given, or else CGAL's sample meshes; then the extra ones.
    std::vector<std::string> notes;
    std::vector<Input> inputs;
    if(options.meshes.empty())
      for(const char* name : default_meshes)
        inputs.push_back({name, (fs::path(GCS_CGAL_MESHES) / (std::string(name) + ".off")).string()});
    else
      for(const std::string& path : options.meshes)
        inputs.push_back({path, path});
    if(options.extra)
      for(const Input& input : extra_meshes(notes))
        inputs.push_back(input);

    // The date, the machine and the exact command line, then the table.
    std::string command;
    for(int i = 0; i < argc; ++i)
      command += (i > 0 ? " " : "") + shell_quoted(argv[i]);
    std::cout << current_date() << " · " << machine_description() << " · CGAL " << CGAL_VERSION_STR << " · `"
              << command << "`\n\n";
    print_table_header();

    int failures = 0;
    for(const Input& input : inputs)
    {
      if(!fs::exists(input.path))
      {
        notes.push_back(input.name + ": skipped, `" + input.path + "` not found.");
        continue;
      }
      if(!benchmark(input, options, notes))
        ++failures;
    }

    std::cout << "\nWall-clock times, median of " << options.repeat << " run" << (options.repeat > 1 ? "s" : "")
              << ", both methods in the same process (ours with random_seed 0). "
                 "Cycle rank = edges − nodes + connected components of the skeleton. "
                 "Nodes inside = fraction of the skeleton's nodes strictly inside the mesh "
                 "(CGAL::Side_of_triangle_mesh, rounded down). "
                 "Genus from the Euler characteristic, for a closed connected mesh.\n";
    for(const std::string& note : notes)
      std::cout << "\n- " << note;
    if(!notes.empty())
      std::cout << "\n";
    return failures == 0 ? 0 : 1;
  }
  catch(const std::exception& e)
  {
    std::cerr << "benchmark_vs_mcf: " << e.what() << std::endl;
    return 1;
  }
  catch(...)
  {
    std::cerr << "benchmark_vs_mcf: unknown error" << std::endl;
    return 1;
  }
}
