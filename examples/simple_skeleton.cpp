// Extracts the skeleton of a mesh and prints, per node, its position and
// how many mesh vertices it carries; writes the skeleton's polylines.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/extract_graph_contraction_skeleton.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <fstream>
#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Skeletonization = CGAL::Graph_contraction_skeletonization<Mesh>;
using Skeleton = Skeletonization::Skeleton;
namespace gcs = CGAL::Graph_contraction_skeleton;

int main(int argc, char** argv)
{
  const char* file = argc > 1 ? argv[1] : "elephant.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh))
  {
    std::cerr << "cannot read " << file << "\n";
    return 2;
  }

  Skeleton skeleton;
  auto node_of = mesh.add_property_map<Mesh::Vertex_index, std::size_t>("v:node").first;
  const gcs::Skeletonization_report report = CGAL::extract_graph_contraction_skeleton(
    mesh, skeleton, node_of, gcs::parameters::combine(gcs::parameters::random_seed(1u),
                                                      gcs::parameters::eccentricity_weight(1.0)));

  std::cout << boost::num_vertices(skeleton) << " nodes, " << boost::num_edges(skeleton) << " edges, "
            << report.iterations << " iterations, topology "
            << (report.topology_verified ? "verified" : "NOT verified: " + report.message) << "\n";
  for(auto v : CGAL::make_range(vertices(skeleton)))
    std::cout << "node " << v << " at " << skeleton[v].point << " carries " << skeleton[v].vertices.size()
              << " vertices\n";
  std::cout << "vertex 0 belongs to node " << node_of[Mesh::Vertex_index(0)] << "\n";
  return report.topology_verified ? 0 : 1;
}
