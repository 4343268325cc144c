// Watches Algorithm 1 one outer iteration at a time: node, edge and triangle
// counts after each step, then the certified result of run().
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Graph_contraction_skeletonization.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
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
  CGAL::Graph_contraction_skeletonization<Mesh> skeletonizer(mesh, gcs::parameters::reduction_ratio(0.7));
  while(skeletonizer.step())
    std::cout << "iteration " << skeletonizer.iterations() << ": " << skeletonizer.number_of_nodes()
              << " nodes, " << skeletonizer.number_of_edges() << " edges, "
              << skeletonizer.inessential_triangles().size() << " inessential and "
              << skeletonizer.essential_triangles().size() << " essential triangles\n";

  // run() certifies (and if needed repairs) the topology of the converged graph.
  const auto report = skeletonizer.run();
  for(const auto& c : report.components)
    std::cout << "component: genus " << c.genus << ", skeleton cycle rank " << c.cycle_rank << "\n";
  CGAL::Graph_contraction_skeletonization<Mesh>::Skeleton skeleton;
  skeletonizer.convert_to_skeleton(skeleton);
  std::cout << boost::num_vertices(skeleton) << " nodes in the final skeleton\n";
  return report.topology_verified ? 0 : 1;
}
