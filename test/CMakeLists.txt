# Two test binaries (CGAL templates compile slowly: keep them few), each
# registered suite by suite so that `ctest -j2` runs them in parallel, and
# the command-line tool run once per input format.
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_package(Eigen3 3.1 REQUIRED)   # CGAL's MCF, for the compatibility test
include(CGAL_Eigen3_support)

if(NOT EXISTS ${GCS_CGAL_MESHES}/elephant.off)
  message(WARNING "CGAL's sample meshes were not found in ${GCS_CGAL_MESHES}: "
                  "install libcgal-demo (it ships ${GCS_CGAL_DATA_ARCHIVE}) and re-run cmake; "
                  "the tests that read them will fail.")
endif()
set(GCS_TOOL_INPUTS ${CMAKE_CURRENT_BINARY_DIR}/tool-inputs)
file(MAKE_DIRECTORY ${GCS_TOOL_INPUTS})

function(gcs_add_test_binary name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Graph_contraction_skeleton CGAL::Eigen3_support
                                        Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
                             GCS_CGAL_MESHES="${GCS_CGAL_MESHES}" GCS_TOOL_INPUTS="${GCS_TOOL_INPUTS}")
  foreach(suite ${ARGN})
    add_test(NAME ${name}.${suite} COMMAND ${name} --run_test=${suite} --log_level=message)
  endforeach()
endfunction()

gcs_add_test_binary(test_skeleton_properties generated_shapes ground_truth cgal_meshes reproducibility)
gcs_add_test_binary(test_api_and_inputs mesh_types_and_kernels mcf_compatibility parameters_and_steps
                    unusual_input tool_inputs evaluation topology_certificate lloyd_clustering
                    slicing_pieces)
set_tests_properties(test_api_and_inputs.tool_inputs PROPERTIES FIXTURES_SETUP tool_inputs)

# The tool, once per input format, and its refusals.
foreach(ext off obj ply stl)
  add_test(NAME skeletonize.${ext}
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:skeletonize> -DINPUT=${GCS_TOOL_INPUTS}/elephant.${ext}
                   -DEXPECT=ok -DGENUS=3 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/tool-${ext}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tool_run.cmake)
  set_tests_properties(skeletonize.${ext} PROPERTIES FIXTURES_REQUIRED tool_inputs)
endforeach()
add_test(NAME skeletonize.errors
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:skeletonize> -DINPUT=${GCS_TOOL_INPUTS}/bowtie.off
                 -DEXPECT=errors -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/tool-errors
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tool_run.cmake)
set_tests_properties(skeletonize.errors PROPERTIES FIXTURES_REQUIRED tool_inputs)
# The tool with --method mcf --evaluate on elephant, and with --ground-truth on a box, both methods.
add_test(NAME skeletonize.mcf
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:skeletonize> -DINPUT=${GCS_TOOL_INPUTS}/elephant.off
                 -DEXPECT=ok -DGENUS=3 -DMETHOD=mcf -DEVALUATE=ON -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/tool-mcf
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tool_run.cmake)
set_tests_properties(skeletonize.mcf PROPERTIES FIXTURES_REQUIRED tool_inputs)
add_test(NAME skeletonize.ground_truth
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:skeletonize> -DEXPECT=ground_truth
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/tool-ground-truth
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tool_run.cmake)
