// Checks shared by the tests: the properties every skeleton must have,
// computed independently of the package's own bookkeeping (CGAL's
// Side_of_triangle_mesh for insideness, Boost.Graph for components).
#ifndef GCS_TEST_SKELETON_CHECKS_H
#define GCS_TEST_SKELETON_CHECKS_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace gcs_test {

/// One of CGAL's sample meshes (the folder CMake unpacked), or a failed
/// requirement naming the fix.
template <class M>
M read_cgal_mesh(const std::string& name)
{
  const std::string path = std::string(GCS_CGAL_MESHES) + "/" + name;
  M mesh;
  BOOST_REQUIRE_MESSAGE(CGAL::IO::read_polygon_mesh(path, mesh),
                        "cannot read " << path << " (install libcgal-demo and re-run cmake)");
  return mesh;
}

/// Connected components of a skeleton graph.
template <class Skeleton>
std::size_t skeleton_components(const Skeleton& s)
{
  if(boost::num_vertices(s) == 0) return 0;
  std::vector<std::size_t> comp(boost::num_vertices(s));
  return boost::connected_components(s, comp.data());
}

/// Cycle rank (first Betti number) of a skeleton graph: E - V + C.
template <class Skeleton>
long cycle_rank(const Skeleton& s)
{
  return long(boost::num_edges(s)) - long(boost::num_vertices(s)) + long(skeleton_components(s));
}

/// Genus of a closed connected mesh from its Euler characteristic.
template <class Mesh>
long mesh_genus(const Mesh& m)
{
  const long chi = long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m));
  return (2 - chi) / 2;
}

/// Describes the first violation of the mapping guarantees, or returns "".
/// Every vertex is in exactly one node's `vertices`, that node is the one
/// `node_of` gives, no node is empty, and, if `connected`, each node's
/// vertices are connected on the surface: through edges, and for polygonal
/// faces through the face (two vertices of one face are neighbours).
template <class Mesh, class Skeleton, class NodeMap>
std::string mapping_violation(const Mesh& mesh, const Skeleton& s, const NodeMap& node_of, bool connected = true)
{
  using vd = typename boost::graph_traits<Mesh>::vertex_descriptor;
  std::map<vd, std::size_t> owner;
  for(auto n : CGAL::make_range(vertices(s)))
  {
    if(s[n].vertices.empty()) return "node " + std::to_string(n) + " has no vertex";
    for(vd v : s[n].vertices)
    {
      if(!owner.emplace(v, n).second) return "a vertex is in two nodes";
      if(get(node_of, v) != n) return "vertex_to_node disagrees with skeleton[n].vertices";
    }
  }
  if(owner.size() != num_vertices(mesh)) return "not every vertex is mapped";
  if(!connected) return "";
  for(auto n : CGAL::make_range(vertices(s)))
  {
    // Breadth-first search inside the cluster.
    std::map<vd, bool> seen;
    std::vector<vd> queue(1, s[n].vertices.front());
    seen[queue[0]] = true;
    for(std::size_t h = 0; h < queue.size(); ++h)
      for(auto hd : CGAL::halfedges_around_target(halfedge(queue[h], mesh), mesh))
      {
        if(is_border(hd, mesh))
        {
          const vd w = source(hd, mesh);
          if(owner[w] == n && !seen[w]) { seen[w] = true; queue.push_back(w); }
          continue;
        }
        for(vd w : CGAL::vertices_around_face(hd, mesh))
          if(owner[w] == n && !seen[w]) { seen[w] = true; queue.push_back(w); }
      }
    if(queue.size() != s[n].vertices.size())
      return "the cluster of node " + std::to_string(n) + " is not connected on the surface";
  }
  return "";
}

/// Fraction of skeleton nodes strictly inside the closed mesh (CGAL's
/// Side_of_triangle_mesh, independent of the package's own test).
template <class Mesh, class Skeleton>
double fraction_inside(const Mesh& mesh, const Skeleton& s)
{
  using K = typename CGAL::Kernel_traits<typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>::value_type>::Kernel;
  CGAL::Side_of_triangle_mesh<Mesh, K> side(mesh);
  std::size_t inside = 0;
  for(auto n : CGAL::make_range(vertices(s)))
    if(side(typename K::Point_3(s[n].point.x(), s[n].point.y(), s[n].point.z())) == CGAL::ON_BOUNDED_SIDE) ++inside;
  return boost::num_vertices(s) ? double(inside) / double(boost::num_vertices(s)) : 1.;
}

/// Number of skeleton edges that leave the closed mesh: an end not strictly
/// inside (Side_of_triangle_mesh) or a segment that meets the surface
/// (an AABB_tree of the mesh's triangles).
template <class Mesh, class Skeleton>
std::size_t edges_leaving(const Mesh& mesh, const Skeleton& s)
{
  using K = typename CGAL::Kernel_traits<typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>::value_type>::Kernel;
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> >;
  CGAL::Side_of_triangle_mesh<Mesh, K> side(mesh);
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  const auto point = [&s](typename boost::graph_traits<Skeleton>::vertex_descriptor n) {
    return typename K::Point_3(s[n].point.x(), s[n].point.y(), s[n].point.z());
  };
  std::size_t leaving = 0;
  for(auto e : CGAL::make_range(edges(s)))
  {
    const typename K::Point_3 a = point(source(e, s)), b = point(target(e, s));
    if(side(a) != CGAL::ON_BOUNDED_SIDE || side(b) != CGAL::ON_BOUNDED_SIDE ||
       (a != b && tree.do_intersect(typename K::Segment_3(a, b))))
      ++leaving;
  }
  return leaving;
}

} // namespace gcs_test

#endif
