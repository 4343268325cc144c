# The command-line tool. --method mcf runs CGAL's mean curvature flow
# skeletonization, which needs Eigen.
find_package(Eigen3 3.1 REQUIRED)
include(CGAL_Eigen3_support)

add_executable(skeletonize skeletonize.cpp)
target_link_libraries(skeletonize PRIVATE CGAL::Graph_contraction_skeleton CGAL::Eigen3_support)
