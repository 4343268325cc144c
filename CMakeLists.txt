cmake_minimum_required(VERSION 3.18)
project(Graph_contraction_skeleton VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------
# Build settings
# ---------------------------------------------------------------------------
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(GCS_CCACHE ccache)
if(GCS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${GCS_CCACHE})
endif()

set(GCS_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(GCS_TOP_LEVEL ON)
endif()
option(GCS_BUILD_TESTS "Build the tests" ${GCS_TOP_LEVEL})
option(GCS_BUILD_EXAMPLES "Build the examples" ${GCS_TOP_LEVEL})
option(GCS_BUILD_BENCHMARK "Build the benchmark against CGAL's MCF" ${GCS_TOP_LEVEL})
option(GCS_BUILD_TOOL "Build the skeletonize command-line tool" ${GCS_TOP_LEVEL})

find_package(CGAL 5.5 REQUIRED)

# ---------------------------------------------------------------------------
# The package: a header-only INTERFACE target.
#   add_subdirectory(graph-contraction-skeleton)  or  find_package(Graph_contraction_skeleton)
#   target_link_libraries(app PRIVATE CGAL::Graph_contraction_skeleton)
# ---------------------------------------------------------------------------
add_library(Graph_contraction_skeleton INTERFACE)
add_library(CGAL::Graph_contraction_skeleton ALIAS Graph_contraction_skeleton)
target_include_directories(Graph_contraction_skeleton INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Graph_contraction_skeleton INTERFACE CGAL::CGAL)
target_compile_features(Graph_contraction_skeleton INTERFACE cxx_std_17)

# TBB runs the parallel parts (CGAL::Parallel_tag, the default
# CGAL::Parallel_if_available_tag); without it everything runs sequentially,
# with the same results.
option(GCS_WITH_TBB "Link with TBB (libtbb-dev) for the parallel parts" ON)
set(GCS_HAS_TBB OFF)
if(GCS_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(Graph_contraction_skeleton INTERFACE CGAL::TBB_support)
    set(GCS_HAS_TBB ON)
  else()
    message(STATUS "TBB not found: the skeletonization runs sequentially")
  endif()
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Graph_contraction_skeleton EXPORT Graph_contraction_skeletonTargets)
set(GCS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Graph_contraction_skeleton)
install(EXPORT Graph_contraction_skeletonTargets NAMESPACE CGAL:: DESTINATION ${GCS_CMAKE_DIR})
configure_package_config_file(cmake/Graph_contraction_skeletonConfig.cmake.in
  ${CMAKE_BINARY_DIR}/Graph_contraction_skeletonConfig.cmake INSTALL_DESTINATION ${GCS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/Graph_contraction_skeletonConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_BINARY_DIR}/Graph_contraction_skeletonConfig.cmake
              ${CMAKE_BINARY_DIR}/Graph_contraction_skeletonConfigVersion.cmake
        DESTINATION ${GCS_CMAKE_DIR})

# ---------------------------------------------------------------------------
# CGAL's sample meshes (Debian: libcgal-demo ships them as data.tar.gz).
# ---------------------------------------------------------------------------
set(GCS_CGAL_DATA_ARCHIVE /usr/share/doc/libcgal-dev/data.tar.gz CACHE FILEPATH "CGAL's data archive")
set(GCS_CGAL_MESHES ${CMAKE_BINARY_DIR}/cgal-data/data/meshes)
if(NOT EXISTS ${GCS_CGAL_MESHES}/elephant.off AND EXISTS ${GCS_CGAL_DATA_ARCHIVE})
  message(STATUS "Unpacking CGAL's sample meshes from ${GCS_CGAL_DATA_ARCHIVE}")
  file(ARCHIVE_EXTRACT INPUT ${GCS_CGAL_DATA_ARCHIVE} DESTINATION ${CMAKE_BINARY_DIR}/cgal-data
       PATTERNS data/meshes/*.off)
endif()

if(GCS_BUILD_TOOL)
  add_subdirectory(tools)
endif()
if(GCS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(GCS_BUILD_BENCHMARK)
  add_subdirectory(benchmark)
endif()
if(GCS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
