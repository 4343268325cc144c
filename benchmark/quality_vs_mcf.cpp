// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Quality benchmark: CGAL::extract_graph_contraction_skeleton() and CGAL's
// CGAL::extract_mean_curvature_flow_skeleton(), both with their default
// parameters, side by side, in one process, measured by the package's
// evaluation module (CGAL/Graph_contraction_skeleton/evaluation.h):
//
//   1. the shapes of gcs_test::ground_truth_catalogue() (known skeletons:
//      node error, recall, precision, leaves);
//   2. a set of CGAL's closed sample meshes (GCS_CGAL_MESHES);
//   3. the meshes of ../shared/data/meshes (relative to the source folder),
//      or of --shared DIR, when that folder exists;
//   4. noisy and remeshed copies of a few of them, each compared with the
//      clean mesh's skeleton by the same method.
//
// Then a summary per method against the quality targets of the issue.
//
// Usage: quality_vs_mcf [--quick] [--no-mcf] [--shared DIR] [--output FILE]
//                       [--only NAME_SUBSTRING] [--mcf-max-vertices N]
//
// The Markdown goes to stdout (and to FILE with --output); progress to stderr.
// Exit code: 0, also when targets are missed or a mesh cannot be read (both
// are reported); 1 if a method or a measurement threw on some input (the error
// is in the table); 2 on a usage error.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Graph_contraction_skeleton/evaluation.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/random_perturbation.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/extract_graph_contraction_skeleton.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>
#include <CGAL/version.h>

#include "generated_shapes.h"

#include "benchmark_common.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cctype>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

// Set by benchmark/CMakeLists.txt: CGAL's sample meshes, and the default shared folder.
#ifndef GCS_CGAL_MESHES
#define GCS_CGAL_MESHES "."
#endif
#ifndef GCS_SHARED_MESHES
#define GCS_SHARED_MESHES "../shared/data/meshes"
#endif

namespace {

namespace fs = std::filesystem;
namespace gcs = CGAL::Graph_contraction_skeleton;
namespace PMP = CGAL::Polygon_mesh_processing;

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
// MCF's skeleton type, which extract_graph_contraction_skeleton() fills too.
using Skeleton = CGAL::Mean_curvature_flow_skeletonization<Mesh>::Skeleton;
using Truth = std::vector<gcs::Ground_truth_polyline<Point> >;
using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------
// The inputs
// ---------------------------------------------------------------------------

// CGAL's closed sample meshes: those of benchmark_vs_mcf, then a few more of
// positive genus and some larger genus-0 ones.
const char* const cgal_meshes[] = {"eight",  "knot1",       "knot2",   "elephant", "hand",       "elk",
                                   "femur",  "anchor_dense", "dino",   "triceratops", "homer",   "camel",
                                   "man",    "diplodocus",  "armadillo", "refined_elephant"};

// The quick subset.
const char* const quick_generated[] = {"capsule", "torus", "genus2", "tube_junction_3"};
const char* const quick_cgal[] = {"elephant"};

// The clean meshes whose noisy and remeshed copies are run, by their row name.
// The generated ones' copies are also measured against the ground truth: the
// stars with a stub two radii long and the thin tube on a thick body are where
// noise or a coarser mesh most easily costs or adds an arm; two ladders
// (loops_1, a square ring, and loops_5) are where the corners and T
// junctions move from copy to copy.
const char* const perturbed_bases[] = {"elephant",          "knot1",             "genus2",
                                       "tube_junction_4",   "trefoil_knot",      "uneven_junction_3",
                                       "uneven_junction_5", "uneven_junction_6", "thin_tube_on_body",
                                       "loops_1",           "loops_5"};

struct Perturbation
{
  enum Kind { NOISE, REMESH } kind;
  double amount;  // NOISE: max displacement / mean edge length; REMESH: target edge / mean edge length
  std::string label;
};

const Perturbation perturbations[] = {{Perturbation::NOISE, 0.005, "noise 0.5%"},
                                      {Perturbation::NOISE, 0.01, "noise 1%"},
                                      {Perturbation::NOISE, 0.02, "noise 2%"},
                                      {Perturbation::REMESH, 0.5, "remeshed 0.5×"},
                                      {Perturbation::REMESH, 2.0, "remeshed 2×"}};
const char* const quick_perturbation = "noise 1%";

constexpr unsigned perturbation_seed = 1;
constexpr unsigned remeshing_iterations = 3;

enum class Set { GENERATED, CGAL_DATA, SHARED, PERTURBED };

const char* set_name(Set s)
{
  switch(s)
  {
  case Set::GENERATED: return "generated";
  case Set::CGAL_DATA: return "CGAL";
  case Set::SHARED: return "shared";
  case Set::PERTURBED: return "perturbed";
  }
  return "?";
}

// A mesh CGAL cannot read, or that cannot be made a polygon mesh.
struct Unreadable : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// What loading an input gives.
struct Loaded
{
  Mesh mesh;
  bool has_truth = false;
  Truth truth;
  long expected_genus = -1;  // from the generator or the shared folder's meshes.tsv; -1 if unknown
  std::string note;          // what was done to the file (repairs)
};

// One input to run.
struct Case
{
  Set set;
  std::string name;
  std::function<Loaded()> load;  // not for PERTURBED
  std::string base;              // PERTURBED: the name of the clean input
  Perturbation perturbation{Perturbation::NOISE, 0, ""};
};

// ---------------------------------------------------------------------------
// Command line
// ---------------------------------------------------------------------------

struct Options
{
  bool quick = false;
  bool run_mcf = true;
  std::string shared = fs::path(GCS_SHARED_MESHES).lexically_normal().string();
  std::string output;
  std::string only;
  std::size_t mcf_max_vertices = 0;  // 0: no limit
};

void print_usage(std::ostream& out)
{
  out << "usage: quality_vs_mcf [--quick] [--no-mcf] [--shared DIR] [--output FILE] [--only NAME_SUBSTRING]\n"
         "                      [--mcf-max-vertices N]\n"
         "  --quick               a few generated shapes, CGAL's elephant and one noisy copy\n"
         "  --no-mcf              do not run CGAL's mean curvature flow skeleton\n"
         "  --shared DIR          the folder of extra meshes (default "
      << fs::path(GCS_SHARED_MESHES).lexically_normal().string() << ")\n"
         "  --output FILE         also write the Markdown to FILE\n"
         "  --only S              only the inputs whose name contains S (and the clean input of a copy)\n"
         "  --mcf-max-vertices N  skip MCF on meshes of more than N vertices (default: no limit)\n";
}

enum class Parse_result { RUN, HELP, ERROR };

Parse_result parse_command_line(int argc, char** argv, Options& options)
{
  for(int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](std::string& out) {
      if(i + 1 == argc) return false;
      out = argv[++i];
      return true;
    };
    if(arg == "--quick") options.quick = true;
    else if(arg == "--no-mcf") options.run_mcf = false;
    else if(arg == "--shared") { if(!value(options.shared)) return Parse_result::ERROR; }
    else if(arg == "--output") { if(!value(options.output) || options.output.empty()) return Parse_result::ERROR; }
    else if(arg == "--only") { if(!value(options.only)) return Parse_result::ERROR; }
    else if(arg == "--mcf-max-vertices")
    {
      std::string n;
      if(!value(n)) return Parse_result::ERROR;
      char* end = nullptr;
      const unsigned long long v = std::strtoull(n.c_str(), &end, 10);
      if(n.empty() || *end != '\0') return Parse_result::ERROR;
      options.mcf_max_vertices = std::size_t(v);
    }
    else if(arg == "-h" || arg == "--help") return Parse_result::HELP;
    else return Parse_result::ERROR;
  }
  return Parse_result::RUN;
}

using gcs_benchmark::shell_quoted;

// ---------------------------------------------------------------------------
// Reading meshes
// ---------------------------------------------------------------------------

Loaded load_cgal_mesh(const std::string& name)
{
  const fs::path path = fs::path(GCS_CGAL_MESHES) / (name + ".off");
  if(!fs::exists(path)) throw Unreadable("`" + path.string() + "` not found (install libcgal-demo, re-run cmake)");
  Loaded loaded;
  if(!CGAL::IO::read_polygon_mesh(path.string(), loaded.mesh) || num_faces(loaded.mesh) == 0)
    throw Unreadable("CGAL::IO::read_polygon_mesh() read no polygon mesh from `" + path.string() + "`");
  return loaded;
}

Loaded load_generated(const gcs_test::Named_shape& entry)
{
  gcs_test::Shape shape = entry.make();
  Loaded loaded;
  loaded.mesh = std::move(shape.mesh);
  loaded.has_truth = true;
  for(const gcs_test::Polyline_truth& pl : shape.skeleton) loaded.truth.push_back({pl.points, pl.radius});
  loaded.expected_genus = shape.genus;
  return loaded;
}

std::size_t duplicate_points(const std::vector<Point>& points)
{
  std::set<std::array<double, 3> > seen;
  std::size_t duplicates = 0;
  for(const Point& p : points) duplicates += !seen.insert({p.x(), p.y(), p.z()}).second;
  return duplicates;
}

bool file_mentions(const fs::path& path, const std::string& word)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(&head[0], std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  return head.find(word) != std::string::npos;
}

// Builds `mesh` from the soup if the soup is a polygon mesh as it is.
bool soup_to_mesh(const std::vector<Point>& points, const std::vector<std::vector<std::size_t> >& polygons, Mesh& mesh)
{
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return false;
  mesh.clear();
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return true;
}

// A mesh of the shared folder. The file is read as a polygon soup; then, in this order:
//  - it is used as stored if it is a polygon mesh and closed, or has no duplicated points;
//  - else, if it has duplicated points, they are merged
//    (merge_duplicate_points_in_polygon_soup) and the result used if it is a polygon mesh
//    and closed (or if the stored soup was no mesh at all);
//  - else it is used as stored if it is a polygon mesh;
//  - else repaired (repair_polygon_soup, dropping all copies of duplicated faces, then
//    orient_polygon_soup, which splits non-manifold vertices).
Loaded load_shared(const fs::path& path, long expected_genus)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(path.string(), points, polygons, CGAL::parameters::verbose(false)))
    throw Unreadable("CGAL::IO::read_polygon_soup() fails on it");
  if(polygons.empty())
    throw Unreadable("CGAL's reader finds " + std::to_string(points.size()) + " points and no face" +
                     (file_mentions(path, "element tristrips")
                        ? std::string(" (its faces are PLY triangle strips, which CGAL 5.5's reader ignores)")
                        : std::string()));
  for(const auto& polygon : polygons)
    for(std::size_t v : polygon)
      if(v >= points.size()) throw Unreadable("a face refers to a missing vertex");

  Loaded loaded;
  loaded.expected_genus = expected_genus;
  const std::size_t duplicates = duplicate_points(points);
  Mesh as_stored;
  const bool is_mesh = soup_to_mesh(points, polygons, as_stored);
  if(is_mesh && (duplicates == 0 || CGAL::is_closed(as_stored)))
  {
    loaded.mesh = std::move(as_stored);
    if(duplicates > 0)
      loaded.note = "used as stored (" + std::to_string(duplicates) +
                    " points share another's coordinates but are distinct vertices of a closed mesh)";
    return loaded;
  }
  if(duplicates > 0)
  {
    std::vector<Point> merged_points = points;
    std::vector<std::vector<std::size_t> > merged_polygons = polygons;
    const std::size_t merged = PMP::merge_duplicate_points_in_polygon_soup(merged_points, merged_polygons);
    Mesh welded;
    if(soup_to_mesh(merged_points, merged_polygons, welded) && (CGAL::is_closed(welded) || !is_mesh))
    {
      loaded.mesh = std::move(welded);
      loaded.note = "welded " + std::to_string(merged) +
                    " duplicated points (PMP::merge_duplicate_points_in_polygon_soup) before building the mesh";
      return loaded;
    }
  }
  if(is_mesh)
  {
    loaded.mesh = std::move(as_stored);
    return loaded;
  }
  const std::size_t points_before = points.size(), polygons_before = polygons.size();
  PMP::repair_polygon_soup(points, polygons, CGAL::parameters::erase_all_duplicates(true).require_same_orientation(false));
  const std::size_t points_repaired = points.size(), polygons_repaired = polygons.size();
  const bool oriented_as_is = PMP::orient_polygon_soup(points, polygons);
  if(!soup_to_mesh(points, polygons, loaded.mesh))
    throw Unreadable("not a polygon mesh, even after PMP::repair_polygon_soup() and PMP::orient_polygon_soup()");
  std::ostringstream note;
  note << "not a polygon mesh as stored; repaired: PMP::repair_polygon_soup (all copies of duplicated faces "
          "erased) took it from "
       << points_before << " points / " << polygons_before << " faces to " << points_repaired << " / "
       << polygons_repaired << ", then PMP::orient_polygon_soup "
       << (oriented_as_is ? "changed no vertex" : "split non-manifold vertices") << ", giving "
       << points.size() << " vertices";
  loaded.note = note.str();
  return loaded;
}

// The files of the shared folder with their genus, from its meshes.tsv (or every mesh file).
std::vector<std::pair<std::string, long> > shared_files(const fs::path& folder)
{
  std::vector<std::pair<std::string, long> > files;
  std::ifstream table(folder / "meshes.tsv");
  std::string line;
  if(table && std::getline(table, line))
  {
    auto split = [](const std::string& l) {
      std::vector<std::string> fields;
      std::istringstream in(l);
      for(std::string f; std::getline(in, f, '\t');) fields.push_back(f);
      return fields;
    };
    const std::vector<std::string> header = split(line);
    const auto file_column = std::size_t(std::find(header.begin(), header.end(), "file") - header.begin());
    const auto genus_column = std::size_t(std::find(header.begin(), header.end(), "genus") - header.begin());
    while(std::getline(table, line))
    {
      const std::vector<std::string> fields = split(line);
      if(file_column >= fields.size()) continue;
      long genus = -1;
      if(genus_column < fields.size())
      {
        const std::string& g = fields[genus_column];  // "22(welded)", "0(pinch split)", "3"
        std::size_t digits = 0;
        while(digits < g.size() && std::isdigit(static_cast<unsigned char>(g[digits]))) ++digits;
        if(digits > 0) genus = std::stol(g.substr(0, digits));
      }
      files.emplace_back(fields[file_column], genus);
    }
    if(!files.empty()) return files;
  }
  std::vector<std::string> names;
  for(const auto& entry : fs::directory_iterator(folder))
  {
    const std::string ext = entry.path().extension().string();
    if(ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl") names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  for(const std::string& n : names) files.emplace_back(n, -1L);
  return files;
}

// ---------------------------------------------------------------------------
// Perturbed copies
// ---------------------------------------------------------------------------

double mean_edge_length(const Mesh& mesh)
{
  double sum = 0;
  for(Mesh::Edge_index e : mesh.edges()) sum += PMP::edge_length(e, mesh);
  return mesh.number_of_edges() ? sum / double(mesh.number_of_edges()) : 0.;
}

double bbox_diagonal(const Mesh& mesh)
{
  const CGAL::Bbox_3 b = PMP::bbox(mesh);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

Mesh perturbed_copy(const Mesh& clean, const Perturbation& p)
{
  Mesh copy = clean;
  const double edge = mean_edge_length(clean);
  if(p.kind == Perturbation::NOISE)
    PMP::random_perturbation(copy, p.amount * edge,
                             CGAL::parameters::random_seed(perturbation_seed).do_project(false));
  else
  {
    PMP::isotropic_remeshing(faces(copy), p.amount * edge, copy,
                             CGAL::parameters::number_of_iterations(remeshing_iterations));
    copy.collect_garbage();
  }
  return copy;
}

// ---------------------------------------------------------------------------
// Running and measuring
// ---------------------------------------------------------------------------

enum Method { OURS = 0, MCF = 1 };
const char* const method_names[2] = {"ours", "MCF"};

// The mesh's own facts, from an evaluation of the empty skeleton.
struct Mesh_info
{
  std::size_t vertices = 0, faces = 0, components = 0, closed_components = 0;
  long genus = 0;
  bool closed = false;
};

Mesh_info info_of(const Mesh& mesh)
{
  const gcs::Skeleton_evaluation e = gcs::evaluate_skeleton(mesh, Skeleton());
  Mesh_info info;
  info.vertices = num_vertices(mesh);
  info.faces = num_faces(mesh);
  info.components = e.mesh_components;
  info.closed_components = e.closed_mesh_components;
  info.genus = e.mesh_genus;
  info.closed = info.faces > 0 && e.closed_mesh_components == e.mesh_components;
  return info;
}

std::string genus_cell(const Mesh_info& info)
{
  std::string cell = std::to_string(info.genus);
  if(!info.closed || info.components != 1)
  {
    cell += " (";
    if(!info.closed) cell += "open";
    if(!info.closed && info.components != 1) cell += ", ";
    if(info.components != 1) cell += std::to_string(info.components) + " components";
    cell += ")";
  }
  return cell;
}

// Why CGAL's MCF cannot take `mesh` (it needs a closed, connected, manifold
// triangle mesh without degenerate faces, and can crash on anything else), or "".
std::string mcf_refusal(const Mesh& mesh, const Mesh_info& info)
{
  if(info.faces == 0) return "no face";
  if(!CGAL::is_triangle_mesh(mesh)) return "not a triangle mesh";
  if(!info.closed) return "not closed";
  if(info.components != 1) return std::to_string(info.components) + " components";
  // A vertex is non-manifold when the fan around its halfedge misses some of the halfedges
  // pointing to it. (One pass over the halfedges: PMP::is_non_manifold_vertex() visits all the
  // mesh's halfedges for every vertex, which is quadratic.)
  std::vector<std::size_t> incoming(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  for(Mesh::Halfedge_index h : mesh.halfedges()) ++incoming[std::size_t(mesh.target(h))];
  std::size_t non_manifold = 0, degenerate = 0;
  for(Mesh::Vertex_index v : mesh.vertices())
  {
    if(mesh.is_isolated(v)) continue;
    std::size_t fan = 0;
    for(Mesh::Halfedge_index h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
    {
      (void)h;
      ++fan;
    }
    non_manifold += fan != incoming[std::size_t(v)];
  }
  if(non_manifold > 0) return std::to_string(non_manifold) + " non-manifold vertices";
  for(Mesh::Face_index f : mesh.faces())
    if(PMP::is_degenerate_triangle_face(f, mesh)) ++degenerate;
  if(degenerate > 0) return std::to_string(degenerate) + (degenerate == 1 ? " degenerate face" : " degenerate faces");
  return {};
}

// One method on one input.
struct Method_result
{
  std::string status;  // empty if it ran and was measured; else why not ("— (not closed)", "error: ...")
  bool failed = false;  // status is an error (the method or a measure threw)
  bool not_run_by_policy = false;  // skipped by an option or the vertex limit
  double seconds = 0;
  double evaluation_seconds = 0;  // the measures (progress output only)
  Skeleton skeleton;
  gcs::Skeleton_evaluation ev;
  bool has_truth = false;
  gcs::Ground_truth_evaluation gt;
  bool compared = false;  // perturbed copies: compared with the clean skeleton
  bool topology_unchanged = false;
  double hausdorff_over_diagonal = 0;
  std::string note;

  bool ran() const { return status.empty(); }
};

// One input, both methods.
struct Case_result
{
  Set set;
  std::string name;
  std::string load_status;  // empty if loaded
  bool load_failed = false;  // an error, not a "cannot read"
  Mesh_info info;
  long expected_genus = -1;
  bool has_truth = false;  // a ground-truth skeleton (generated shapes and their copies)
  std::string note;
  std::array<Method_result, 2> method;
  bool loaded() const { return load_status.empty(); }
};

// The clean input of perturbed copies.
struct Clean
{
  Mesh mesh;
  bool has_truth = false;
  Truth truth;
  double diagonal = 0;
  std::array<const Method_result*, 2> result{{nullptr, nullptr}};
};

std::string short_error(const std::exception& e)
{
  std::string what = e.what();
  if(what.size() > 160) what = what.substr(0, 157) + "...";
  return "error: " + what;
}

void run_method(Method m, const Mesh& mesh, const Mesh_info& info, const Loaded* truth_source, const Options& options,
                Method_result& r)
{
  if(m == MCF)
  {
    if(!options.run_mcf)
    {
      r.status = "skipped (--no-mcf)";
      r.not_run_by_policy = true;
      return;
    }
    const std::string refusal = mcf_refusal(mesh, info);
    if(!refusal.empty())
    {
      r.status = "— (MCF needs a closed connected manifold mesh: " + refusal + ")";
      return;
    }
    if(options.mcf_max_vertices > 0 && info.vertices > options.mcf_max_vertices)
    {
      r.status = "skipped (over " + std::to_string(options.mcf_max_vertices) + " vertices, time limit policy)";
      r.not_run_by_policy = true;
      return;
    }
  }
  try
  {
    const auto start = Clock::now();
    if(m == OURS)
    {
      const gcs::Skeletonization_report report = CGAL::extract_graph_contraction_skeleton(mesh, r.skeleton);
      r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      if(!report.topology_verified)
        r.note = "topology not certified" + (report.message.empty() ? std::string() : ": " + report.message);
      else if(!report.message.empty())
        r.note = report.message;
    }
    else
    {
      CGAL::extract_mean_curvature_flow_skeleton(mesh, r.skeleton);
      r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    }
  }
  catch(const std::exception& e)
  {
    r.status = short_error(e);
    r.failed = true;
    return;
  }
  try
  {
    const auto start = Clock::now();
    r.ev = gcs::evaluate_skeleton(mesh, r.skeleton);
    if(truth_source != nullptr && truth_source->has_truth)
    {
      r.gt = gcs::evaluate_against_ground_truth(r.skeleton, truth_source->truth);
      r.has_truth = true;
    }
    r.evaluation_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  }
  catch(const std::exception& e)
  {
    r.status = "evaluation " + short_error(e);
    r.failed = true;
  }
}

void compare_with_clean(const Method_result& clean, double diagonal, Method_result& copy)
{
  if(!copy.ran()) return;
  if(clean.ran())
  {
    copy.compared = true;
    copy.topology_unchanged =
      copy.ev.cycle_rank == clean.ev.cycle_rank && copy.ev.skeleton_components == clean.ev.skeleton_components;
    copy.hausdorff_over_diagonal = gcs::skeleton_hausdorff_distance(clean.skeleton, copy.skeleton) / diagonal;
  }
  else
    copy.note += std::string(copy.note.empty() ? "" : "; ") + "no clean skeleton to compare with (" + clean.status + ")";
}

// ---------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------

std::string fixed(double value, int digits)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

// A fraction rounded down, so that 1.0000 means all.
std::string fraction(double value)
{
  if(std::isnan(value)) return "n/a";
  return fixed(std::floor(value * 10000.) / 10000., 4);
}

std::string percent(double value, int digits = 2)
{
  if(std::isinf(value)) return "∞";
  return fixed(100. * value, digits) + "%";
}

std::string yes_no(bool b) { return b ? "yes" : "**no**"; }

std::string cell_text(const std::string& text)
{
  std::string cell;
  for(char c : text)
  {
    if(c == '|') cell += "\\|";
    else if(c == '\n' || c == '\r' || c == '\t') cell += ' ';
    else cell += c;
  }
  return cell.empty() ? std::string(" ") : cell;
}

enum Column
{
  C_SET, C_INPUT, C_VERTICES, C_GENUS, C_METHOD, C_TIME, C_NODES, C_RANK, C_TOPOLOGY, C_INSIDE, C_EDGES_INSIDE,
  C_MAPPED,
  C_REL_OWN, C_REL_ANY, C_CENTRED, C_ERR_MEAN, C_ERR_P95, C_ERR_MAX, C_RECALL, C_PRECISION, C_LEAVES,
  C_UNCHANGED, C_HAUSDORFF, C_NOTES, NUMBER_OF_COLUMNS
};

const char* const column_titles[NUMBER_OF_COLUMNS] = {
  "set", "input", "vertices", "genus", "method", "time (s)", "nodes", "cycle rank", "topology ok",
  "nodes inside", "edges inside", "vertices mapped", "reliability own node", "reliability any node",
  "centredness mean", "node error mean", "node error p95", "node error max", "recall", "precision", "leaves (skeleton / truth)",
  "topology unchanged", "Hausdorff / diagonal", "notes"};

using Row = std::vector<std::string>;

std::string row_text(const Row& row)
{
  std::string line = "|";
  for(const std::string& cell : row) line += " " + cell_text(cell) + " |";
  return line + "\n";
}

std::string table_header()
{
  std::string text = row_text(Row(std::begin(column_titles), std::end(column_titles)));
  text += "|";
  for(int c = 0; c < NUMBER_OF_COLUMNS; ++c)
    text += (c == C_SET || c == C_INPUT || c == C_GENUS || c == C_METHOD || c == C_NOTES) ? "---|" : "---:|";
  return text + "\n";
}

std::vector<Row> rows_of(const Case_result& c)
{
  std::vector<Row> rows;
  if(!c.loaded())
  {
    Row row(NUMBER_OF_COLUMNS, "—");
    row[C_SET] = set_name(c.set);
    row[C_INPUT] = c.name;
    row[C_METHOD] = "both";
    row[C_NOTES] = c.load_status;
    rows.push_back(row);
    return rows;
  }
  for(int m : {OURS, MCF})
  {
    const Method_result& r = c.method[m];
    Row row(NUMBER_OF_COLUMNS, "—");
    row[C_SET] = set_name(c.set);
    row[C_INPUT] = c.name;
    row[C_VERTICES] = std::to_string(c.info.vertices);
    row[C_GENUS] = genus_cell(c.info);
    row[C_METHOD] = method_names[m];
    std::string notes;
    if(m == OURS && !c.note.empty()) notes = "input: " + c.note;
    auto add_note = [&](const std::string& n) {
      if(!n.empty()) notes += (notes.empty() ? "" : "; ") + n;
    };
    if(!r.ran())
    {
      add_note(r.status);
      row[C_NOTES] = notes;
      rows.push_back(row);
      continue;
    }
    add_note(r.note);
    const gcs::Skeleton_evaluation& e = r.ev;
    row[C_TIME] = fixed(r.seconds, 3);
    row[C_NODES] = std::to_string(e.nodes);
    row[C_RANK] = std::to_string(e.cycle_rank) + (e.skeleton_components != 1
                                                     ? " (" + std::to_string(e.skeleton_components) + " components)"
                                                     : std::string());
    row[C_TOPOLOGY] = yes_no(e.topology_matches);
    row[C_INSIDE] = fraction(e.fraction_nodes_inside);
    row[C_EDGES_INSIDE] = fraction(e.fraction_edges_inside);
    row[C_MAPPED] = fraction(e.fraction_vertices_mapped);
    row[C_REL_OWN] = fraction(e.reliability_own_node);
    row[C_REL_ANY] = fraction(e.reliability_any_node);
    row[C_CENTRED] = fixed(e.centredness_mean, 3);
    if(r.has_truth)
    {
      row[C_ERR_MEAN] = fixed(r.gt.node_error_mean, 3);
      row[C_ERR_P95] = fixed(r.gt.node_error_p95, 3);
      row[C_ERR_MAX] = fixed(r.gt.node_error_max, 3);
      row[C_RECALL] = fraction(r.gt.recall);
      row[C_PRECISION] = fraction(r.gt.precision);
      row[C_LEAVES] = std::to_string(r.gt.skeleton_leaves) + " / " + std::to_string(r.gt.truth_leaves);
    }
    if(r.compared)
    {
      row[C_UNCHANGED] = yes_no(r.topology_unchanged);
      row[C_HAUSDORFF] = percent(r.hausdorff_over_diagonal);
    }
    row[C_NOTES] = notes;
    rows.push_back(row);
  }
  return rows;
}

using gcs_benchmark::current_date;
using gcs_benchmark::machine_description;

// ---------------------------------------------------------------------------
// The summary against the targets
// ---------------------------------------------------------------------------

// A target: the inputs it applies to, and whether a method's result meets it.
struct Target
{
  std::string text;
  std::string scope;
  std::function<bool(const Case_result&)> applies;
  // Returns met; sets `value` to the measured value shown with a failure.
  std::function<bool(const Case_result&, int method, std::string& value)> met;
  bool ours_only = false;
};

bool real_closed(const Case_result& c) { return c.loaded() && c.info.closed; }

std::vector<Target> targets()
{
  auto main_set = [](const Case_result& c) {
    return (c.set == Set::GENERATED || c.set == Set::CGAL_DATA) && c.loaded() && c.info.closed;
  };
  auto generated = [](const Case_result& c) { return c.set == Set::GENERATED && c.loaded(); };
  auto real = [](const Case_result& c) {
    return (c.set == Set::CGAL_DATA || c.set == Set::SHARED) && real_closed(c);
  };
  auto shared = [](const Case_result& c) { return c.set == Set::SHARED && real_closed(c); };
  auto perturbed = [](const Case_result& c) { return c.set == Set::PERTURBED && c.loaded(); };
  auto ev = [](const Case_result& c, int m) -> const gcs::Skeleton_evaluation& { return c.method[m].ev; };

  auto topology = [ev](const Case_result& c, int m, std::string& v) {
    v = "cycle rank " + std::to_string(ev(c, m).cycle_rank) + ", " + std::to_string(ev(c, m).skeleton_components) +
        " components, genus " + std::to_string(c.info.genus);
    return ev(c, m).topology_matches;
  };
  auto inside = [ev](const Case_result& c, int m, std::string& v) {
    v = fraction(ev(c, m).fraction_nodes_inside);
    return ev(c, m).fraction_nodes_inside == 1.;
  };
  auto mapped = [ev](const Case_result& c, int m, std::string& v) {
    v = fraction(ev(c, m).fraction_vertices_mapped);
    return ev(c, m).fraction_vertices_mapped == 1.;
  };
  auto reliability = [ev](const Case_result& c, int m, std::string& v) {
    v = percent(ev(c, m).reliability_own_node);
    return ev(c, m).reliability_own_node >= 0.995;
  };
  auto truth = [](const Case_result& c, int m) -> const gcs::Ground_truth_evaluation& { return c.method[m].gt; };

  std::vector<Target> t;
  t.push_back({"cycle rank = genus, one skeleton component per mesh component (topology ok)",
               "generated + CGAL, closed", main_set, topology});
  t.push_back({"every node inside", "generated + CGAL, closed", main_set, inside});
  t.push_back({"every edge inside (not one of the issue's targets)", "generated + CGAL, closed", main_set,
               [ev](const Case_result& c, int m, std::string& v) {
                 v = fraction(ev(c, m).fraction_edges_inside);
                 return ev(c, m).fraction_edges_inside == 1.;
               }});
  t.push_back({"every vertex mapped", "generated + CGAL, closed", main_set, mapped});
  t.push_back({"node error mean ≤ 6% of the local radius", "generated", generated,
               [truth](const Case_result& c, int m, std::string& v) {
                 v = fixed(truth(c, m).node_error_mean, 3);
                 return truth(c, m).node_error_mean <= 0.06;
               }});
  t.push_back({"node error p95 ≤ 20% of the local radius", "generated", generated,
               [truth](const Case_result& c, int m, std::string& v) {
                 v = fixed(truth(c, m).node_error_p95, 3);
                 return truth(c, m).node_error_p95 <= 0.20;
               }});
  Target no_worse{"node error mean no worse than MCF's", "generated", generated,
                  [truth](const Case_result& c, int, std::string& v) {
                    if(!c.method[MCF].ran())
                    {
                      v = "MCF did not run";
                      return false;
                    }
                    v = fixed(truth(c, OURS).node_error_mean, 3) + " vs MCF " + fixed(truth(c, MCF).node_error_mean, 3);
                    return truth(c, OURS).node_error_mean <= truth(c, MCF).node_error_mean;
                  }};
  no_worse.ours_only = true;
  t.push_back(no_worse);
  t.push_back({"recall ≥ 0.99", "generated", generated, [truth](const Case_result& c, int m, std::string& v) {
                 v = fraction(truth(c, m).recall);
                 return truth(c, m).recall >= 0.99;
               }});
  t.push_back({"precision ≥ 0.99", "generated", generated, [truth](const Case_result& c, int m, std::string& v) {
                 v = fraction(truth(c, m).precision);
                 return truth(c, m).precision >= 0.99;
               }});
  t.push_back({"reliability (own node visible) ≥ 99.5%", "real meshes: CGAL + shared, closed", real, reliability});
  t.push_back({"topology unchanged under noise / remeshing", "perturbed copies", perturbed,
               [](const Case_result& c, int m, std::string& v) {
                 const Method_result& r = c.method[m];
                 if(!r.compared)
                 {
                   v = "not compared";
                   return false;
                 }
                 v = "cycle rank " + std::to_string(r.ev.cycle_rank) + ", " + std::to_string(r.ev.skeleton_components) +
                     " components";
                 return r.topology_unchanged;
               }});
  t.push_back({"Hausdorff(clean, copy) ≤ 2% of the diagonal", "perturbed copies", perturbed,
               [](const Case_result& c, int m, std::string& v) {
                 const Method_result& r = c.method[m];
                 if(!r.compared)
                 {
                   v = "not compared";
                   return false;
                 }
                 v = percent(r.hausdorff_over_diagonal);
                 return r.hausdorff_over_diagonal <= 0.02;
               }});
  // The evaluator also judges noisy and coarse copies against the
  // known skeleton: the ground-truth targets on the generated shapes' copies.
  auto perturbed_truth = [](const Case_result& c) { return c.set == Set::PERTURBED && c.loaded() && c.has_truth; };
  t.push_back({"(extra) recall and precision ≥ 0.99, leaves = truth's", "perturbed copies of generated shapes",
               perturbed_truth, [truth](const Case_result& c, int m, std::string& v) {
                 const gcs::Ground_truth_evaluation& g = truth(c, m);
                 v = "recall " + fraction(g.recall) + ", precision " + fraction(g.precision) + ", leaves " +
                     std::to_string(g.skeleton_leaves) + " / " + std::to_string(g.truth_leaves);
                 return g.recall >= 0.99 && g.precision >= 0.99 && g.skeleton_leaves == g.truth_leaves;
               }});
  t.push_back({"(extra) node error mean ≤ 6%, p95 ≤ 20% of the local radius", "perturbed copies of generated shapes",
               perturbed_truth, [truth](const Case_result& c, int m, std::string& v) {
                 const gcs::Ground_truth_evaluation& g = truth(c, m);
                 v = "mean " + fixed(g.node_error_mean, 3) + ", p95 " + fixed(g.node_error_p95, 3);
                 return g.node_error_mean <= 0.06 && g.node_error_p95 <= 0.20;
               }});
  // The same measures on the shared meshes, outside the sets.
  t.push_back({"(extra) topology ok", "shared, closed", shared, topology});
  t.push_back({"(extra) every node inside", "shared, closed", shared, inside});
  t.push_back({"(extra) every vertex mapped", "shared, closed", shared, mapped});
  return t;
}

struct Target_outcome
{
  std::size_t inputs = 0, met = 0;
  std::vector<std::string> failures;  // "name (value)"
  std::vector<std::string> not_run;   // "name (why)"
};

Target_outcome evaluate_target(const Target& target, const std::vector<Case_result>& results, int m)
{
  Target_outcome o;
  for(const Case_result& c : results)
  {
    if(!target.applies(c)) continue;
    ++o.inputs;
    const Method_result& r = c.method[m];
    if(!r.ran() || (target.ours_only && !c.method[OURS].ran()))
    {
      const std::string why = !r.ran() ? r.status : c.method[OURS].status;
      if(r.not_run_by_policy) o.not_run.push_back(c.name + " (" + why + ")");
      else o.failures.push_back(c.name + " (" + why + ")");
      continue;
    }
    std::string value;
    if(target.met(c, m, value)) ++o.met;
    else o.failures.push_back(c.name + " (" + value + ")");
  }
  return o;
}

std::string join(const std::vector<std::string>& items)
{
  std::string text;
  for(const std::string& s : items) text += (text.empty() ? "" : ", ") + s;
  return text;
}

std::string summary(const std::vector<Case_result>& results)
{
  std::ostringstream out;
  out << "## Summary against the targets\n\n"
         "Met = inputs meeting the target / inputs it applies to. An input where a method threw, or that it "
         "refused, counts as a failure; one skipped by an option or the time limit policy is listed as not run.\n\n"
         "| target | applies to | ours: met | ours: failures | MCF: met | MCF: failures |\n"
         "|---|---|---:|---|---:|---|\n";
  for(const Target& t : targets())
  {
    out << "| " << cell_text(t.text) << " | " << cell_text(t.scope);
    for(int m : {OURS, MCF})
    {
      if(t.ours_only && m == MCF)
      {
        out << " | — | (the reference)";
        continue;
      }
      const Target_outcome o = evaluate_target(t, results, m);
      if(o.inputs == 0)
      {
        out << " | — | no input";
        continue;
      }
      std::string failures = o.failures.empty() ? (o.not_run.empty() ? "none" : "") : join(o.failures);
      if(!o.not_run.empty()) failures += (failures.empty() ? "" : "; ") + std::string("not run: ") + join(o.not_run);
      out << " | " << o.met << " / " << o.inputs << " | " << cell_text(failures);
    }
    out << " |\n";
  }

  // Time, on the inputs where both ran.
  double seconds[2] = {0, 0};
  std::size_t both = 0;
  for(const Case_result& c : results)
    if(c.loaded() && c.method[OURS].ran() && c.method[MCF].ran())
    {
      ++both;
      for(int m : {OURS, MCF}) seconds[m] += c.method[m].seconds;
    }
  out << "\nSkeletonization time summed over the " << both << " inputs where both methods ran: ours "
      << fixed(seconds[OURS], 1) << " s, MCF " << fixed(seconds[MCF], 1) << " s.\n";
  return out.str();
}

// ---------------------------------------------------------------------------
// Driver
// ---------------------------------------------------------------------------

bool name_listed(const char* const* begin, const char* const* end, const std::string& name)
{
  return std::find_if(begin, end, [&](const char* n) { return name == n; }) != end;
}

std::string perturbed_name(const std::string& base, const Perturbation& p) { return base + " · " + p.label; }

// The cases to run, in order: generated, CGAL, shared, perturbed.
std::vector<Case> plan(const Options& options, std::vector<std::string>& notes)
{
  std::vector<Case> all;
  for(const gcs_test::Named_shape& entry : gcs_test::ground_truth_catalogue())
  {
    if(options.quick && !name_listed(std::begin(quick_generated), std::end(quick_generated), entry.name)) continue;
    all.push_back({Set::GENERATED, entry.name, [entry] { return load_generated(entry); }, "", {}});
  }
  for(const char* name : cgal_meshes)
  {
    if(options.quick && !name_listed(std::begin(quick_cgal), std::end(quick_cgal), name)) continue;
    const std::string n = name;
    all.push_back({Set::CGAL_DATA, n, [n] { return load_cgal_mesh(n); }, "", {}});
  }
  if(options.quick)
    notes.push_back("--quick: the shared meshes are not run.");
  else if(!fs::is_directory(options.shared))
    notes.push_back("The shared folder `" + options.shared + "` does not exist: its meshes are skipped.");
  else
    for(const auto& file : shared_files(options.shared))
    {
      const fs::path path = fs::path(options.shared) / file.first;
      const long genus = file.second;
      all.push_back({Set::SHARED, "shared/" + file.first, [path, genus] { return load_shared(path, genus); }, "", {}});
    }
  for(const char* base : perturbed_bases)
  {
    bool base_planned = false;
    for(const Case& c : all) base_planned |= c.name == base;
    if(!base_planned) continue;
    for(const Perturbation& p : perturbations)
    {
      if(options.quick && (std::string(base) != "elephant" || p.label != quick_perturbation)) continue;
      Case c{Set::PERTURBED, perturbed_name(base, p), {}, base, p};
      all.push_back(c);
    }
  }

  // --only: the matching cases, and the clean input of a matching copy.
  std::set<std::string> keep;
  for(const Case& c : all)
    if(options.only.empty() || c.name.find(options.only) != std::string::npos)
    {
      keep.insert(c.name);
      if(c.set == Set::PERTURBED) keep.insert(c.base);
    }
  std::vector<Case> cases;
  for(const Case& c : all)
    if(keep.count(c.name)) cases.push_back(c);
  return cases;
}

std::string describe_inputs(const Options& options)
{
  std::ostringstream out;
  out << "## Inputs and policies\n\n"
         "- **generated**: every shape of `gcs_test::ground_truth_catalogue()` (test/generated_shapes.h), with "
         "its ground-truth skeleton; node errors are distances to the true curve over the local radius.\n"
         "- **CGAL**: CGAL's sample meshes (`"
      << GCS_CGAL_MESHES << "`):";
  for(const char* n : cgal_meshes) out << " " << n;
  out << " (`.off`).\n"
         "- **shared**: every mesh of `meshes.tsv` in `"
      << options.shared
      << "` (not part of the repository; skipped when the folder is missing). Read as a polygon soup: used as stored "
         "when it is a polygon mesh and closed or has no duplicated points; else duplicated points are welded "
         "(`PMP::merge_duplicate_points_in_polygon_soup`) if that gives a closed polygon mesh; else used as stored if "
         "it is a polygon mesh; else repaired (`PMP::repair_polygon_soup` erasing all copies of duplicated faces, then "
         "`PMP::orient_polygon_soup`). What was done is in the notes column; a file CGAL cannot read is reported.\n"
         "- **perturbed**: copies of";
  for(const char* n : perturbed_bases) out << " " << n;
  out << ": `PMP::random_perturbation` with a maximum displacement of 0.5%, 1% and 2% of the mean edge length "
         "(random_seed "
      << perturbation_seed
      << ", `do_project(false)`: the vertices leave the surface), and `PMP::isotropic_remeshing` ("
      << remeshing_iterations
      << " iterations) to half and twice the mean edge length. Each copy's skeleton is compared with the clean "
         "mesh's skeleton by the same method.\n"
         "- **MCF** is run only on meshes it can take: closed, one component, manifold, triangles, no degenerate "
         "face (it may crash otherwise); the others get \"—\" and the reason. ";
  if(!options.run_mcf) out << "MCF was not run (--no-mcf). ";
  if(options.mcf_max_vertices > 0)
    out << "Time limit policy: MCF is skipped on meshes of more than " << options.mcf_max_vertices << " vertices. ";
  else
    out << "No time limit policy was needed: MCF ran on every mesh it can take. ";
  out << "\n\n";
  return out.str();
}

std::string column_notes()
{
  return "Columns: *genus* from the mesh (sum over components, border loops capped; `evaluate_skeleton`). "
         "*cycle rank* = edges − nodes + components of the skeleton. *topology ok*: `topology_matches` "
         "(one skeleton component per mesh component, of cycle rank = its genus, no unused node). *nodes inside*, "
         "*edges inside* (both nodes inside, the segment meeting no face), *vertices mapped*, *reliability* "
         "(vertices visible from their own node / from one of the 16 nearest nodes) are fractions, rounded down (1.0000 means all); n/a on open meshes. *centredness mean*: 0 is "
         "centred. *node error*: distance to the true curve / local radius (generated shapes, and copies of "
         "them, against the clean shape's truth). *recall* / *precision*: the fraction of the true curve within "
         "one radius of the skeleton / of the skeleton within one radius of the true curve. *topology unchanged*: "
         "the copy's skeleton has the cycle rank and the number of components of the clean mesh's skeleton by "
         "the same method. *Hausdorff / diagonal*: `skeleton_hausdorff_distance(clean, copy)` over the clean "
         "mesh's bounding-box diagonal. *time*: wall clock (std::chrono::steady_clock) around the "
         "skeletonization call only (`CGAL::extract_graph_contraction_skeleton(mesh, skeleton)`, default "
         "parameters, seed 0; `CGAL::extract_mean_curvature_flow_skeleton(mesh, skeleton)`).\n\n";
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    Options options;
    switch(parse_command_line(argc, argv, options))
    {
    case Parse_result::HELP: print_usage(std::cout); return 0;
    case Parse_result::ERROR: print_usage(std::cerr); return 2;
    case Parse_result::RUN: break;
    }
    std::ofstream output;
    if(!options.output.empty())
    {
      output.open(options.output);
      if(!output)
      {
        std::cerr << "quality_vs_mcf: cannot write `" << options.output << "`\n";
        return 2;
      }
    }

    const auto start = Clock::now();
    std::string command;
    for(int i = 0; i < argc; ++i) command += (i > 0 ? " " : "") + shell_quoted(argv[i]);
    std::vector<std::string> notes;
    const std::vector<Case> cases = plan(options, notes);

    std::ostringstream head;
    head << "# Skeleton quality: graph contraction (ours) vs CGAL's mean curvature flow (MCF)\n\n"
         << "Generated by `" << command << "` on " << current_date() << ", on " << machine_description()
         << ", CGAL " << CGAL_VERSION_STR
         << ". Both methods ran in the same process, one after the other on each input, with their default "
            "parameters.\n\n"
         << describe_inputs(options) << "## Results\n\n";
    const std::string header = head.str() + table_header();
    std::cout << header << std::flush;
    std::string table;

    std::vector<Case_result> results;
    results.reserve(cases.size());
    std::map<std::string, Clean> clean;
    std::set<std::string> bases;
    for(const Case& c : cases)
      if(c.set == Set::PERTURBED) bases.insert(c.base);

    int errors = 0;
    for(std::size_t i = 0; i < cases.size(); ++i)
    {
      const Case& c = cases[i];
      results.emplace_back();
      Case_result& result = results.back();
      result.set = c.set;
      result.name = c.name;
      std::cerr << "[quality_vs_mcf] (" << i + 1 << "/" << cases.size() << ") " << c.name << ": loading" << std::endl;

      Loaded loaded;
      const Loaded* truth_source = nullptr;
      const auto load_start = Clock::now();
      try
      {
        if(c.set == Set::PERTURBED)
        {
          const auto it = clean.find(c.base);
          if(it == clean.end()) throw Unreadable("the clean input `" + c.base + "` did not load");
          loaded.mesh = perturbed_copy(it->second.mesh, c.perturbation);
          loaded.has_truth = it->second.has_truth;
          loaded.truth = it->second.truth;
        }
        else
          loaded = c.load();
        if(!CGAL::is_triangle_mesh(loaded.mesh))
        {
          PMP::triangulate_faces(loaded.mesh);
          loaded.note += std::string(loaded.note.empty() ? "" : "; ") + "faces triangulated (PMP::triangulate_faces)";
        }
        truth_source = &loaded;
        result.has_truth = loaded.has_truth;
        result.info = info_of(loaded.mesh);
        result.expected_genus = loaded.expected_genus;
        result.note = loaded.note;
        if(loaded.expected_genus >= 0 && loaded.expected_genus != result.info.genus)
          result.note += std::string(result.note.empty() ? "" : "; ") + "genus " + std::to_string(result.info.genus) +
                         " differs from the expected " + std::to_string(loaded.expected_genus);
      }
      catch(const Unreadable& e)
      {
        result.load_status = std::string("cannot read: ") + e.what();
      }
      catch(const std::exception& e)
      {
        result.load_status = short_error(e);
        result.load_failed = true;
        ++errors;
      }

      std::cerr << "[quality_vs_mcf]   " << (result.loaded() ? "loaded" : result.load_status) << " in "
                << fixed(std::chrono::duration<double>(Clock::now() - load_start).count(), 2) << " s" << std::endl;
      if(result.loaded())
        for(Method m : {OURS, MCF})
        {
          std::cerr << "[quality_vs_mcf] (" << i + 1 << "/" << cases.size() << ") " << c.name << ": "
                    << method_names[m] << " on " << result.info.vertices << " vertices" << std::endl;
          run_method(m, loaded.mesh, result.info, truth_source, options, result.method[m]);
          Method_result& r = result.method[m];
          if(r.failed) ++errors;
          if(c.set == Set::PERTURBED)
          {
            const Clean& base = clean.at(c.base);
            const auto compare_start = Clock::now();
            compare_with_clean(*base.result[m], base.diagonal, r);
            std::cerr << "[quality_vs_mcf]   compared with the clean skeleton in "
                      << fixed(std::chrono::duration<double>(Clock::now() - compare_start).count(), 2) << " s"
                      << std::endl;
          }
          std::cerr << "[quality_vs_mcf]   " << (r.ran() ? fixed(r.seconds, 2) + " s, " + std::to_string(r.ev.nodes) +
                                                             " nodes, cycle rank " + std::to_string(r.ev.cycle_rank) +
                                                             "; measured in " + fixed(r.evaluation_seconds, 2) + " s"
                                                         : r.status)
                    << std::endl;
        }

      if(c.set != Set::PERTURBED && bases.count(c.name) && result.loaded())
      {
        Clean& k = clean[c.name];
        k.mesh = loaded.mesh;
        k.has_truth = loaded.has_truth;
        k.truth = loaded.truth;
        k.diagonal = bbox_diagonal(loaded.mesh);
        for(int m : {OURS, MCF}) k.result[m] = &result.method[m];
      }

      std::string rows;
      for(const Row& row : rows_of(result)) rows += row_text(row);
      std::cout << rows << std::flush;
      table += rows;
    }

    const double total = std::chrono::duration<double>(Clock::now() - start).count();
    std::ostringstream tail;
    tail << "\n" << column_notes() << summary(results) << "\n";
    tail << "Total run time of the benchmark (loading, generating, both methods, all measures): " << fixed(total, 1)
         << " s.\n";
    if(!notes.empty())
    {
      tail << "\n";
      for(const std::string& n : notes) tail << "- " << n << "\n";
    }
    std::cout << tail.str() << std::flush;
    if(output.is_open())
    {
      output << header << table << tail.str();
      if(!output) std::cerr << "quality_vs_mcf: writing `" << options.output << "` failed\n";
    }
    std::cerr << "[quality_vs_mcf] done in " << fixed(total, 1) << " s" << std::endl;
    return errors == 0 ? 0 : 1;
  }
  catch(const std::exception& e)
  {
    std::cerr << "quality_vs_mcf: " << e.what() << std::endl;
    return 1;
  }
}
