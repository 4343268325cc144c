# Benchmark of the graph contraction skeleton against CGAL's mean curvature
# flow skeleton (Surface_mesh_skeletonization), which needs Eigen.
#
#   benchmark_vs_mcf [--repeat N] [--no-mcf] [--extra] [MESH ...]
#
# Without MESH arguments it runs on CGAL's sample meshes, unpacked by the
# root CMakeLists.txt into GCS_CGAL_MESHES.

find_package(Eigen3 3.1 REQUIRED)
include(CGAL_Eigen3_support)

add_executable(benchmark_vs_mcf benchmark_vs_mcf.cpp)
target_link_libraries(benchmark_vs_mcf PRIVATE CGAL::Graph_contraction_skeleton CGAL::Eigen3_support)
target_compile_definitions(benchmark_vs_mcf PRIVATE GCS_CGAL_MESHES="${GCS_CGAL_MESHES}")

# Quality benchmark: both methods through the evaluation module, on the
# generated shapes with ground truth (test/generated_shapes.h), CGAL's sample
# meshes, the meshes of ../shared/data/meshes when present, and noisy and
# remeshed copies.
#
#   quality_vs_mcf [--quick] [--no-mcf] [--shared DIR] [--output FILE] [--only NAME_SUBSTRING]
add_executable(quality_vs_mcf quality_vs_mcf.cpp)
target_link_libraries(quality_vs_mcf PRIVATE CGAL::Graph_contraction_skeleton CGAL::Eigen3_support)
target_include_directories(quality_vs_mcf PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_compile_definitions(quality_vs_mcf PRIVATE GCS_CGAL_MESHES="${GCS_CGAL_MESHES}"
                           GCS_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/data/meshes")

# Scaling benchmark: both methods on 0 to K Loop subdivisions of armadillo.off
# and elephant.off, each run in a child process of its own for its peak memory
# and its time limit.
#
#   scaling_vs_mcf [--max-subdivisions K] [--only NAME] [--no-mcf] [--mcf-time-limit S]
#                  [--our-time-limit S] [--output FILE] [MESH ...]
add_executable(scaling_vs_mcf scaling_vs_mcf.cpp)
target_link_libraries(scaling_vs_mcf PRIVATE CGAL::Graph_contraction_skeleton CGAL::Eigen3_support)
target_compile_definitions(scaling_vs_mcf PRIVATE GCS_CGAL_MESHES="${GCS_CGAL_MESHES}")
