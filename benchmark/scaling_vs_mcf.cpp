// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Scaling benchmark: CGAL::extract_graph_contraction_skeleton() against CGAL's
// CGAL::extract_mean_curvature_flow_skeleton() on meshes made larger and
// larger by Loop subdivision (CGAL::Subdivision_method_3): by default CGAL's
// armadillo.off (26k vertices, then 104k, 416k and 1.66M) and elephant.off
// (2.8k to 177k). The subdivided meshes are made in memory, none is written.
//
// Every run of a method on a mesh happens in a child process of its own
// (fork()), so that its peak memory (ru_maxrss from wait4()) is its own, a
// crash is reported instead of ending the benchmark, and a run that exceeds
// its time limit is stopped (SIGKILL). The child sends its results back
// through a pipe as one line of text.
//
// Usage: scaling_vs_mcf [--max-subdivisions K] [--only NAME] [--no-mcf]
//                       [--mcf-time-limit S] [--our-time-limit S] [--output FILE] [MESH ...]
//
//   --max-subdivisions K  run on 0, 1, ..., K Loop subdivisions of each mesh (default 3)
//   --only NAME           only the mesh NAME: armadillo, elephant, or the file name
//                         of a MESH without its folder and extension
//   --no-mcf              do not run the mean curvature flow skeleton
//   --mcf-time-limit S    stop MCF after S seconds (default 120)
//   --our-time-limit S    stop ours after S seconds (default 600)
//   --output FILE         also write the Markdown document to FILE (e.g. doc/scaling.md)
//   MESH                  mesh files to run on instead of armadillo.off and elephant.off
//
// It prints Markdown on stdout: per mesh, a table with one row per size and a
// table of the growth between consecutive sizes; then notes. Progress goes to
// stderr. Exit code: 0, also when a mesh is missing or cannot be read or a run
// is stopped (all are noted); 1 if a run failed (an exception or a crash: in
// its row); 2 on a usage error.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/extract_graph_contraction_skeleton.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/version.h>

#include <boost/graph/connected_components.hpp>
#include <boost/property_map/property_map.hpp>

#include "benchmark_common.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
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
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Our_skeleton = CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton;
using Mcf_skeleton = CGAL::Mean_curvature_flow_skeletonization<Mesh>::Skeleton;
using Clock = std::chrono::steady_clock;

// CGAL's sample meshes run by default.
const char* const default_meshes[] = {"armadillo", "elephant"};

double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// ---------------------------------------------------------------------------
// Command line
// ---------------------------------------------------------------------------

struct Options
{
  unsigned max_subdivisions = 3;
  std::string only;
  bool run_mcf = true;
  double mcf_time_limit = 120;
  double our_time_limit = 600;
  std::string output;
  std::vector<std::string> meshes;
};

enum class Parse_result { RUN, HELP, ERROR };

void print_usage(std::ostream& out)
{
  out << "usage: scaling_vs_mcf [--max-subdivisions K] [--only NAME] [--no-mcf]\n"
         "                      [--mcf-time-limit S] [--our-time-limit S] [--output FILE] [MESH ...]\n"
         "  --max-subdivisions K  run on 0, 1, ..., K Loop subdivisions of each mesh (default 3, at most 6)\n"
         "  --only NAME           only the mesh NAME: armadillo, elephant, or the file name\n"
         "                        of a MESH without its folder and extension\n"
         "  --no-mcf              do not run CGAL's mean curvature flow skeleton\n"
         "  --mcf-time-limit S    stop MCF after S seconds (default 120)\n"
         "  --our-time-limit S    stop ours after S seconds (default 600)\n"
         "  --output FILE         also write the Markdown document to FILE\n"
         "  MESH                  mesh files to run on instead of armadillo.off and elephant.off in\n"
         "                        " GCS_CGAL_MESHES "\n";
}

// A time limit in seconds: a positive finite number.
bool parse_seconds(const char* text, double& seconds)
{
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if(end == text || *end != '\0' || !std::isfinite(value) || value <= 0)
    return false;
  seconds = value;
  return true;
}

Parse_result parse_command_line(int argc, char** argv, Options& options)
{
  for(int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if(arg == "--max-subdivisions")
    {
      if(!has_value)
        return Parse_result::ERROR;
      char* end = nullptr;
      const char* text = argv[++i];
      const unsigned long k = std::strtoul(text, &end, 10);
      if(end == text || *end != '\0' || k > 6)
        return Parse_result::ERROR;
      options.max_subdivisions = static_cast<unsigned>(k);
    }
    else if(arg == "--only")
    {
      if(!has_value)
        return Parse_result::ERROR;
      options.only = argv[++i];
    }
    else if(arg == "--no-mcf")
      options.run_mcf = false;
    else if(arg == "--mcf-time-limit")
    {
      if(!has_value || !parse_seconds(argv[++i], options.mcf_time_limit))
        return Parse_result::ERROR;
    }
    else if(arg == "--our-time-limit")
    {
      if(!has_value || !parse_seconds(argv[++i], options.our_time_limit))
        return Parse_result::ERROR;
    }
    else if(arg == "--output")
    {
      if(!has_value || *argv[i + 1] == '\0')
        return Parse_result::ERROR;
      options.output = argv[++i];
    }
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
// Measurements in the child process
// ---------------------------------------------------------------------------

enum Method { OURS, MCF, NUMBER_OF_METHODS };
const char* const method_names[NUMBER_OF_METHODS] = {"ours", "MCF"};

// The parts of our Time_breakdown, in the order they are sent and printed.
struct Phase
{
  const char* label;
  double gcs::Time_breakdown::*seconds;
};
const Phase phases[] = {{"init", &gcs::Time_breakdown::initialisation},
                        {"seeds", &gcs::Time_breakdown::seed_selection},
                        {"contraction", &gcs::Time_breakdown::graph_contraction},
                        {"clustering", &gcs::Time_breakdown::surface_clustering},
                        {"eccentricity", &gcs::Time_breakdown::eccentricity},
                        {"rebuild", &gcs::Time_breakdown::graph_rebuild},
                        {"topology", &gcs::Time_breakdown::topology_certificate},
                        {"refinement", &gcs::Time_breakdown::refinement},
                        {"total", &gcs::Time_breakdown::total}};

// The size and shape of a skeleton graph.
struct Skeleton_stats
{
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::size_t components = 0;
  std::size_t leaves = 0;  // nodes of degree 1

  /// The number of independent cycles of the graph.
  long cycle_rank() const
  {
    return static_cast<long>(edges) - static_cast<long>(nodes) + static_cast<long>(components);
  }
};

// Either skeleton type: both are `boost::adjacency_list<vecS, vecS, undirectedS, B>`.
template <class Skeleton>
Skeleton_stats stats_of(const Skeleton& skeleton)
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
  for(auto v : CGAL::make_range(vertices(skeleton)))
    if(degree(v, skeleton) == 1)
      ++stats.leaves;
  return stats;
}

// Text on one line, for the pipe and for a table cell.
std::string one_line(std::string text)
{
  std::replace_if(text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r' || c == '\t'; }, ' ');
  return text;
}

// Runs `method` on `mesh` and describes the outcome as one line of text:
//   "ok SECONDS NODES EDGES COMPONENTS LEAVES"
//   followed, for ours, by " TOPOLOGY_VERIFIED" and the seconds of every phase;
// or "error MESSAGE". SECONDS is the wall time of the skeletonization call alone.
// Runs in the child process: `mesh` is the child's copy of the parent's.
std::string run_method(Method method, Mesh& mesh)
{
  std::ostringstream line;
  line << std::setprecision(17);
  try
  {
    if(method == OURS)
    {
      Our_skeleton skeleton;
      auto node_of = mesh.add_property_map<Mesh::Vertex_index, std::size_t>("v:scaling_node", 0).first;
      const auto start = Clock::now();
      const gcs::Skeletonization_report report =
        CGAL::extract_graph_contraction_skeleton(mesh, skeleton, node_of, gcs::parameters::random_seed(0u));
      const double seconds = seconds_since(start);
      const Skeleton_stats stats = stats_of(skeleton);
      line << "ok " << seconds << ' ' << stats.nodes << ' ' << stats.edges << ' ' << stats.components << ' '
           << stats.leaves << ' ' << report.topology_verified;
      for(const Phase& phase : phases)
        line << ' ' << report.time.*phase.seconds;
    }
    else
    {
      Mcf_skeleton skeleton;
      const auto start = Clock::now();
      CGAL::extract_mean_curvature_flow_skeleton(mesh, skeleton);
      const double seconds = seconds_since(start);
      const Skeleton_stats stats = stats_of(skeleton);
      line << "ok " << seconds << ' ' << stats.nodes << ' ' << stats.edges << ' ' << stats.components << ' '
           << stats.leaves;
    }
  }
  catch(const std::exception& e)
  {
    return "error " + one_line(e.what());
  }
  catch(...)
  {
    return "error unknown exception";
  }
  return line.str();
}

// ---------------------------------------------------------------------------
// Running a child process
// ---------------------------------------------------------------------------

enum class Outcome { NOT_RUN, FINISHED, STOPPED, FAILED };

// What one method gave on one mesh.
struct Run_result
{
  Outcome outcome = Outcome::NOT_RUN;
  std::string status;     // NOT_RUN: why; FAILED: what happened
  double seconds = 0;     // FINISHED: wall time of the skeletonization call
  double peak_mib = 0;    // FINISHED, STOPPED, FAILED: the child's ru_maxrss
  Skeleton_stats stats;   // FINISHED
  bool topology_verified = false;  // FINISHED, ours
  gcs::Time_breakdown time;        // FINISHED, ours
};

// The resident memory of this process now, in MiB (VmRSS of /proc/self/status),
// or -1 if unknown: what a child starts with.
double resident_mib()
{
  std::ifstream status("/proc/self/status");
  for(std::string line; std::getline(status, line);)
    if(line.rfind("VmRSS:", 0) == 0)
      return std::strtod(line.c_str() + 6, nullptr) / 1024.;  // in kB
  return -1;
}

// The peak resident memory of this process so far, in MiB.
double own_peak_mib()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.;  // KiB on Linux
}

// Reads the child's line `message` into `result`.
void parse_message(const std::string& message, Method method, Run_result& result)
{
  std::istringstream in(message);
  std::string word;
  in >> word;
  if(word == "error")
  {
    std::getline(in >> std::ws, result.status);
    result.status = "error: " + result.status;
    result.outcome = Outcome::FAILED;
    return;
  }
  Skeleton_stats& stats = result.stats;
  in >> result.seconds >> stats.nodes >> stats.edges >> stats.components >> stats.leaves;
  if(method == OURS)
  {
    in >> result.topology_verified;
    for(const Phase& phase : phases)
      in >> result.time.*phase.seconds;
  }
  if(word == "ok" && in)
    result.outcome = Outcome::FINISHED;
  else
  {
    result.outcome = Outcome::FAILED;
    result.status = "error: unreadable result `" + one_line(message) + "`";
  }
}

// Runs `method` on `mesh` in a child process, stopped after `limit` seconds.
Run_result run_in_child(Method method, Mesh& mesh, double limit)
{
  Run_result result;
  int pipe_ends[2];
  if(pipe(pipe_ends) != 0)
    throw std::runtime_error(std::string("pipe(): ") + std::strerror(errno));
  std::cout.flush();
  std::cerr.flush();
  const pid_t child = fork();
  if(child < 0)
  {
    close(pipe_ends[0]);
    close(pipe_ends[1]);
    throw std::runtime_error(std::string("fork(): ") + std::strerror(errno));
  }
  if(child == 0)
  {
    // The child: run, send the line, and leave without running the parent's
    // destructors or flushing its buffers.
    close(pipe_ends[0]);
    const std::string line = run_method(method, mesh) + "\n";
    for(std::size_t sent = 0; sent < line.size();)
    {
      const ssize_t n = write(pipe_ends[1], line.data() + sent, line.size() - sent);
      if(n < 0 && errno != EINTR)
        _exit(3);
      sent += n > 0 ? std::size_t(n) : 0;
    }
    _exit(0);
  }

  // The parent: read the line until the child closes the pipe by exiting, or
  // until the time limit.
  close(pipe_ends[1]);
  const auto start = Clock::now();
  std::string message;
  bool stopped = false;
  for(;;)
  {
    const double left = limit - seconds_since(start);
    if(left <= 0)
    {
      kill(child, SIGKILL);
      stopped = true;
      break;
    }
    pollfd readable{pipe_ends[0], POLLIN, 0};
    const int ready = poll(&readable, 1, static_cast<int>(std::min(left, 60.) * 1000.) + 1);
    if(ready == 0 || (ready < 0 && errno == EINTR))
      continue;
    char buffer[4096];
    const ssize_t n = ready < 0 ? -1 : read(pipe_ends[0], buffer, sizeof buffer);
    if(n > 0)
      message.append(buffer, std::size_t(n));
    else if(n == 0)
      break;
    else if(errno != EINTR)
    {
      result.outcome = Outcome::FAILED;
      result.status = std::string("error: reading from the child: ") + std::strerror(errno);
      kill(child, SIGKILL);
      break;
    }
  }
  close(pipe_ends[0]);

  int status = 0;
  rusage usage{};
  while(wait4(child, &status, 0, &usage) < 0)
    if(errno != EINTR)
      throw std::runtime_error(std::string("wait4(): ") + std::strerror(errno));
  result.peak_mib = double(usage.ru_maxrss) / 1024.;  // KiB on Linux

  if(result.outcome == Outcome::FAILED)
    return result;
  if(stopped)
    result.outcome = Outcome::STOPPED;
  else if(WIFSIGNALED(status))
  {
    const int signal_number = WTERMSIG(status);
    result.outcome = Outcome::FAILED;
    result.status = "crashed: signal " + std::to_string(signal_number) + " (" + strsignal(signal_number) + ")" +
                    (signal_number == SIGKILL ? ", not sent by the benchmark: out of memory?" : "");
  }
  else if(!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    result.outcome = Outcome::FAILED;
    result.status = "error: the child exited with status " + std::to_string(WEXITSTATUS(status));
  }
  else
    parse_message(message, method, result);
  return result;
}

// ---------------------------------------------------------------------------
// Inputs
// ---------------------------------------------------------------------------

// One mesh family: its name and its file.
struct Input
{
  std::string name;
  std::string path;
};

// The genus by the Euler characteristic, V - E + F = 2 - 2g, if `mesh` (without
// isolated vertices) is a closed connected surface; else why it does not apply.
std::string genus_of(Mesh& mesh)
{
  auto component = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:scaling_component", 0).first;
  const std::size_t components = PMP::connected_components(mesh, component);
  mesh.remove_property_map(component);
  const long euler = static_cast<long>(num_vertices(mesh)) - static_cast<long>(num_edges(mesh)) +
                     static_cast<long>(num_faces(mesh));
  return gcs_benchmark::genus_cell(CGAL::is_closed(mesh), components, euler);
}

// ---------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------

// What goes to stdout, and is kept for --output.
class Document
{
public:
  void add(const std::string& text)
  {
    std::cout << text << std::flush;
    text_ += text;
  }
  const std::string& text() const { return text_; }

private:
  std::string text_;
};

using gcs_benchmark::fixed;

// A time limit as given: 120, 0.5.
std::string plain(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

using gcs_benchmark::cell_text;

using Row = std::vector<std::string>;

std::string row_text(const Row& row)
{
  std::string text = "|";
  for(const std::string& cell : row)
    text += " " + cell_text(cell) + " |";
  return text + "\n";
}

// The header of a table whose first `left` columns are left-aligned.
std::string table_header(const Row& titles, std::size_t left)
{
  std::string text = row_text(titles) + "|";
  for(std::size_t c = 0; c < titles.size(); ++c)
    text += c < left ? "---|" : "---:|";
  return text + "\n";
}

enum Column
{
  MESH, SUBDIVISIONS, VERTICES, OUR_TIME, MCF_TIME, RATIO, OUR_PEAK, MCF_PEAK, OUR_NODES, MCF_NODES, GENUS,
  OUR_RANK, MCF_RANK, OUR_LEAVES, MCF_LEAVES, BREAKDOWN, NUMBER_OF_COLUMNS
};

const Row size_titles = {"mesh", "subdivisions", "vertices", "ours (s)", "MCF (s)", "MCF/ours",
                         "our peak (MiB)", "MCF peak (MiB)", "our nodes", "MCF nodes", "genus",
                         "our cycle rank", "MCF cycle rank", "our leaves", "MCF leaves",
                         "our time breakdown (s)"};

const Row growth_titles = {"sizes", "vertex ratio", "ours: time ratio", "ours: time ratio / vertex ratio",
                           "MCF: time ratio", "MCF: time ratio / vertex ratio"};

// One size of a mesh family and what both methods gave on it.
struct Size_result
{
  unsigned subdivisions = 0;
  std::size_t vertices = 0;
  double resident_mib = 0;  // of the parent, before the runs
  double parent_peak_mib = 0;
  Run_result run[NUMBER_OF_METHODS];
};

const Column time_column[NUMBER_OF_METHODS] = {OUR_TIME, MCF_TIME};
const Column peak_column[NUMBER_OF_METHODS] = {OUR_PEAK, MCF_PEAK};
const Column nodes_column[NUMBER_OF_METHODS] = {OUR_NODES, MCF_NODES};
const Column rank_column[NUMBER_OF_METHODS] = {OUR_RANK, MCF_RANK};
const Column leaves_column[NUMBER_OF_METHODS] = {OUR_LEAVES, MCF_LEAVES};

// The time cell of a run: seconds, or why there are none.
std::string time_cell(const Run_result& run, double limit)
{
  switch(run.outcome)
  {
  case Outcome::FINISHED:
    return fixed(run.seconds, 3);
  case Outcome::STOPPED:
    return "> " + plain(limit) + " s (stopped)";
  case Outcome::NOT_RUN:
  case Outcome::FAILED:
    break;
  }
  return run.status;
}

std::string breakdown_cell(const Run_result& ours)
{
  std::string cell;
  for(const Phase& phase : phases)
    if(phase.seconds != &gcs::Time_breakdown::total)
      cell += std::string(cell.empty() ? "" : " · ") + phase.label + " " + fixed(ours.time.*phase.seconds, 2);
  return cell + " · rest " + fixed(ours.seconds - ours.time.total, 2);
}

// `closed`: whether the input is closed, and our topology can be verified.
Row size_row(const std::string& name, const std::string& genus, bool closed, const Size_result& size,
             const double limit[])
{
  Row row(NUMBER_OF_COLUMNS, "–");
  row[MESH] = name;
  row[SUBDIVISIONS] = std::to_string(size.subdivisions);
  row[VERTICES] = std::to_string(size.vertices);
  row[GENUS] = genus;
  for(int m = 0; m < NUMBER_OF_METHODS; ++m)
  {
    const Run_result& run = size.run[m];
    row[time_column[m]] = time_cell(run, limit[m]);
    if(run.outcome != Outcome::NOT_RUN)
      row[peak_column[m]] = fixed(run.peak_mib, 0) + (run.outcome == Outcome::STOPPED ? " (at stop)" : "");
    if(run.outcome != Outcome::FINISHED)
      continue;
    row[nodes_column[m]] = std::to_string(run.stats.nodes);
    row[rank_column[m]] = std::to_string(run.stats.cycle_rank());
    row[leaves_column[m]] = std::to_string(run.stats.leaves);
  }

  const Run_result& ours = size.run[OURS];
  const Run_result& mcf = size.run[MCF];
  if(ours.outcome == Outcome::FINISHED)
  {
    if(closed)
      row[OUR_RANK] += ours.topology_verified ? " ✓" : " ✗";
    row[BREAKDOWN] = breakdown_cell(ours);
  }
  // A stopped run gives a bound on the ratio.
  if(ours.outcome == Outcome::FINISHED && ours.seconds > 0)
  {
    if(mcf.outcome == Outcome::FINISHED)
      row[RATIO] = fixed(mcf.seconds / ours.seconds, 2);
    else if(mcf.outcome == Outcome::STOPPED)
      row[RATIO] = "> " + fixed(limit[MCF] / ours.seconds, 2);
  }
  else if(ours.outcome == Outcome::STOPPED && mcf.outcome == Outcome::FINISHED)
    row[RATIO] = "< " + fixed(mcf.seconds / limit[OURS], 2);
  return row;
}

// The time ratio of one method from `small` to `large`, and that over the
// vertex ratio; a lower bound if it was stopped on `large` only.
void growth_cells(Method m, const Size_result& small, const Size_result& large, double limit, std::string& time,
                  std::string& per_vertex)
{
  const Run_result& a = small.run[m];
  const Run_result& b = large.run[m];
  if(a.outcome != Outcome::FINISHED || a.seconds <= 0 ||
     (b.outcome != Outcome::FINISHED && b.outcome != Outcome::STOPPED))
    return;
  const std::string bound = b.outcome == Outcome::STOPPED ? "> " : "";
  const double ratio = (b.outcome == Outcome::STOPPED ? limit : b.seconds) / a.seconds;
  time = bound + fixed(ratio, 2);
  per_vertex = bound + fixed(ratio / (double(large.vertices) / double(small.vertices)), 2);
}

Row growth_row(const Size_result& small, const Size_result& large, const double limit[])
{
  Row row(growth_titles.size(), "–");
  row[0] = std::to_string(small.subdivisions) + " → " + std::to_string(large.subdivisions);
  row[1] = fixed(double(large.vertices) / double(small.vertices), 2);
  growth_cells(OURS, small, large, limit[OURS], row[2], row[3]);
  growth_cells(MCF, small, large, limit[MCF], row[4], row[5]);
  return row;
}

using gcs_benchmark::current_date;
using gcs_benchmark::machine_description;

// ---------------------------------------------------------------------------
// One mesh family
// ---------------------------------------------------------------------------

// Runs both methods on 0 to max_subdivisions Loop subdivisions of `input` and
// adds its section; returns the number of failed runs.
int benchmark(const Input& input, const Options& options, Document& document, std::vector<std::string>& notes)
{
  const double limit[NUMBER_OF_METHODS] = {options.our_time_limit, options.mcf_time_limit};
  document.add("## " + input.name + "\n\n");

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input.path, mesh) || num_faces(mesh) == 0)
  {
    document.add("CGAL::IO::read_polygon_mesh() read no polygon mesh from `" + input.path + "`.\n\n");
    return 0;
  }
  if(!CGAL::is_triangle_mesh(mesh))
  {
    PMP::triangulate_faces(mesh);
    notes.push_back(input.name + ": not a triangle mesh; triangulated (PMP::triangulate_faces) before subdividing.");
  }
  // CGAL's Loop subdivision crashes on isolated vertices.
  if(const std::size_t isolated = PMP::remove_isolated_vertices(mesh))
  {
    mesh.collect_garbage();
    notes.push_back(input.name + ": " + std::to_string(isolated) +
                    " isolated vertices removed (PMP::remove_isolated_vertices) before subdividing.");
  }
  // Loop subdivision keeps the topology: the genus and closedness of every size are those of the input.
  const std::string genus = genus_of(mesh);
  const bool closed = CGAL::is_closed(mesh);

  document.add(table_header(size_titles, 1));
  std::vector<Size_result> sizes;
  int failures = 0;
  bool stopped[NUMBER_OF_METHODS] = {false, false};
  for(unsigned k = 0; k <= options.max_subdivisions; ++k)
  {
    // Each size is one more Loop subdivision of the previous one.
    if(k > 0)
    {
      try
      {
        CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(1));
      }
      catch(const std::exception& e)
      {
        notes.push_back(input.name + ": Loop subdivision " + std::to_string(k) + " failed: " + one_line(e.what()));
        ++failures;
        break;
      }
    }
    sizes.emplace_back();
    Size_result& size = sizes.back();
    size.subdivisions = k;
    size.vertices = num_vertices(mesh);
    size.resident_mib = resident_mib();
    size.parent_peak_mib = own_peak_mib();
    const std::string label = input.name + " x" + std::to_string(k) + " (" + std::to_string(size.vertices) + " vertices)";

    for(Method m : {OURS, MCF})
    {
      Run_result& run = size.run[m];
      if(m == MCF && !options.run_mcf)
        run.status = "skipped";
      else if(m == MCF && !closed)
        run.status = "n/a (not closed)";
      else if(stopped[m])
        run.status = "not run (stopped on a smaller size)";
      else
      {
        std::cerr << "[scaling_vs_mcf] " << label << ": " << method_names[m] << " ... " << std::flush;
        run = run_in_child(m, mesh, limit[m]);
        std::cerr << time_cell(run, limit[m]) << (run.outcome == Outcome::FINISHED ? " s" : "") << ", "
                  << fixed(run.peak_mib, 0) << " MiB peak" << std::endl;
        stopped[m] = run.outcome == Outcome::STOPPED;
        if(run.outcome == Outcome::FAILED)
          ++failures;
      }
    }
    document.add(row_text(size_row(input.name, genus, closed, size, limit)));
  }

  document.add("\nGrowth between consecutive sizes:\n\n" + table_header(growth_titles, 1));
  for(std::size_t i = 1; i < sizes.size(); ++i)
    document.add(row_text(growth_row(sizes[i - 1], sizes[i], limit)));

  std::string memory = input.name + ": resident memory of the parent before the runs of each size (the baseline " +
                       "in both children's peaks), and the parent's own peak so far:";
  for(const Size_result& size : sizes)
    memory += " x" + std::to_string(size.subdivisions) + " " + fixed(size.resident_mib, 0) + " MiB (peak " +
              fixed(size.parent_peak_mib, 0) + ")" + (&size == &sizes.back() ? "." : ",");
  notes.push_back(memory);
  document.add("\n");
  return failures;
}

// What the columns mean.
std::string measurement_notes(const Options& options)
{
  std::ostringstream notes;
  notes << "## Notes\n\n"
           "- Each size is one more Loop subdivision (`CGAL::Subdivision_method_3::Loop_subdivision`, one iteration) "
           "of the previous size, made in memory by the parent process; size k is the input after k iterations.\n"
           "- Every run is a child process of its own (`fork()`), started with the mesh already in memory, and "
           "runs alone: one run at a time. Ours: `CGAL::extract_graph_contraction_skeleton(mesh, skeleton, "
           "vertex_to_node, random_seed(0))`, otherwise default parameters; MCF: "
           "`CGAL::extract_mean_curvature_flow_skeleton(mesh, skeleton)`, default parameters. Ours runs with its "
           "default concurrency tag, `CGAL::Parallel_if_available_tag` (with TBB: the clusters' depth queries and "
           "the graph rebuild's sorts on all hardware threads; the result is the same on any number); MCF is "
           "sequential.\n"
           "- *ours (s)*, *MCF (s)*: wall clock (std::chrono::steady_clock) around the skeletonization call alone, "
           "measured in the child. A run not finished after its time limit (ours "
        << plain(options.our_time_limit) << " s, MCF " << plain(options.mcf_time_limit)
        << " s, counted from the fork) is stopped with SIGKILL; a method stopped on one size is not run on the "
           "larger ones. *MCF/ours* is the ratio of the times; with a stopped run it is a bound, from the limit.\n"
           "- *peak (MiB)*: the child's peak resident memory, `ru_maxrss` from `wait4()`. It includes what the child "
           "inherited from the parent (the mesh, above all): the parent's resident memory at the fork, listed "
           "below, counted in full although shared copy-on-write. For a stopped run, the peak until it was "
           "stopped.\n"
           "- *cycle rank*: edges − nodes + connected components of the skeleton; for a closed input, ✓ when our "
           "report says `topology_verified` (converged, and the skeleton of every component has cycle rank = its "
           "genus), ✗ otherwise. "
           "*genus*: from the Euler characteristic of the input, for a closed connected mesh. *leaves*: nodes of "
           "degree 1.\n"
           "- *our time breakdown*: the fields of the report's `Time_breakdown` (init = initialisation, seeds = "
           "seed_selection, contraction = graph_contraction, clustering = surface_clustering, eccentricity, "
           "rebuild = graph_rebuild, topology = topology_certificate, refinement); rest = wall time − their "
           "total: making the output skeleton and the vertex-to-node map.\n"
           "- Growth tables: the ratios from one size to the next; *time ratio / vertex ratio* is 1 for a time "
           "linear in the vertices (at 4× the vertices, at most 4.5× the time is at most 1.125 here, for a vertex "
           "ratio of 4).\n";
  return notes.str();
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

    // The meshes to run on: those given, or else CGAL's armadillo and elephant; then --only.
    std::vector<Input> inputs;
    if(options.meshes.empty())
      for(const char* name : default_meshes)
        inputs.push_back({name, (fs::path(GCS_CGAL_MESHES) / (std::string(name) + ".off")).string()});
    else
      for(const std::string& path : options.meshes)
        inputs.push_back({fs::path(path).stem().string(), path});
    if(!options.only.empty())
    {
      inputs.erase(std::remove_if(inputs.begin(), inputs.end(),
                                  [&](const Input& input) { return input.name != options.only; }),
                   inputs.end());
      if(inputs.empty())
      {
        std::cerr << "scaling_vs_mcf: --only " << options.only << ": no such mesh\n";
        print_usage(std::cerr);
        return 2;
      }
    }

    std::ofstream output;
    if(!options.output.empty())
    {
      output.open(options.output);
      if(!output)
      {
        std::cerr << "scaling_vs_mcf: cannot write `" << options.output << "`\n";
        return 2;
      }
    }

    // The title, the date, the machine and the exact command line, then a section per mesh.
    std::string command;
    for(int i = 0; i < argc; ++i)
      command += (i > 0 ? " " : "") + shell_quoted(argv[i]);
    Document document;
    document.add("# Scaling: graph contraction (ours) vs CGAL's mean curvature flow (MCF) on Loop-subdivided "
                 "meshes\n\n" +
                 current_date() + " · " + machine_description() + " · CGAL " + CGAL_VERSION_STR + " · `" + command +
                 "`\n\n");

    std::vector<std::string> notes;
    int failures = 0;
    for(const Input& input : inputs)
    {
      if(!fs::exists(input.path))
      {
        notes.push_back(input.name + ": skipped, `" + input.path + "` not found.");
        continue;
      }
      failures += benchmark(input, options, document, notes);
    }

    std::string tail = measurement_notes(options);
    for(const std::string& note : notes)
      tail += "- " + note + "\n";
    document.add(tail);
    if(output.is_open())
    {
      output << document.text();
      output.close();
      if(!output)
        std::cerr << "scaling_vs_mcf: writing `" << options.output << "` failed\n";
    }
    return failures == 0 ? 0 : 1;
  }
  catch(const std::exception& e)
  {
    std::cerr << "scaling_vs_mcf: " << e.what() << std::endl;
    return 1;
  }
}
