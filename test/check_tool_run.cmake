# Runs the skeletonize tool and checks what it wrote.
#   EXPECT=ok:           INPUT is a closed mesh of genus GENUS; runs --method METHOD
#                        (gcs if not set; with --evaluate if EVALUATE is true) and checks
#                        the JSON, the three output files and their agreement.
#   EXPECT=ground_truth: writes a 10 x 1 x 1 box and a hand-written truth file (its axis)
#                        into WORKDIR, runs both methods with --ground-truth --evaluate and
#                        checks the "ground_truth" and "evaluation" objects.
#   EXPECT=errors:       usage errors, a missing file, INPUT (non-manifold), meshes that
#                        --method mcf refuses and bad ground-truth files must all exit with
#                        status 2 and a message on stderr.
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})

function(fail)
  message(FATAL_ERROR "skeletonize test: ${ARGN}")
endfunction()

# Writes the closed box [0, 10] x [0, 1] x [0, 1], outward oriented, to FILE:
# its vertices are the 44 integer points (x, y, z), x in 0..10, y and z in 0..1,
# vertex 4x + 2y + z; unit squares split into two triangles.
function(write_box file)
  set(text "")
  set(faces "")
  foreach(x RANGE 0 10)
    string(APPEND text "${x} 0 0\n${x} 0 1\n${x} 1 0\n${x} 1 1\n")
  endforeach()
  # The quads, each as four corners counter-clockwise seen from outside.
  set(quads "0 4 5 1" "2 3 7 6" "0 2 6 4" "1 5 7 3")  # sides y=0, y=1, z=0, z=1 of the slab [x, x+1]
  foreach(x RANGE 0 9)
    math(EXPR o "4 * ${x}")
    foreach(q ${quads})
      string(REPLACE " " ";" c "${q}")
      list(GET c 0 a)
      list(GET c 1 b)
      list(GET c 2 d)
      list(GET c 3 e)
      math(EXPR a "${a} + ${o}")
      math(EXPR b "${b} + ${o}")
      math(EXPR d "${d} + ${o}")
      math(EXPR e "${e} + ${o}")
      string(APPEND faces "3 ${a} ${b} ${d}\n3 ${a} ${d} ${e}\n")
    endforeach()
  endforeach()
  string(APPEND faces "3 0 1 3\n3 0 3 2\n3 40 42 43\n3 40 43 41\n")  # the caps x=0 and x=10
  file(WRITE ${file} "OFF\n44 84 0\n${text}${faces}")
endfunction()

# Runs the tool with ARGN and fails unless it exits with status 2 and prints an
# error message matching REGEX.
function(expect_refusal regex)
  execute_process(COMMAND ${TOOL} ${ARGN} WORKING_DIRECTORY ${WORKDIR}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    fail("'skeletonize ${ARGN}' exited with ${rc}, expected 2: ${err}")
  endif()
  if(NOT err MATCHES "skeletonize: " OR NOT err MATCHES "${regex}")
    fail("'skeletonize ${ARGN}' printed no error message matching '${regex}': ${err}")
  endif()
  string(REGEX REPLACE "\n\n.*" "" first "${err}")  # the message without the usage text
  message(STATUS "skeletonize ${ARGN}: ${first}")
endfunction()

# Sets J_<key> in the caller for every key of ARGN found in the JSON object
# JSON (keys may be paths "a.b"); fails on a missing key.
macro(json_get json)
  foreach(key ${ARGN})
    string(REPLACE "." ";" path "${key}")
    string(REPLACE "." "_" var "${key}")
    string(JSON J_${var} ERROR_VARIABLE jerr GET "${json}" ${path})
    if(jerr)
      fail("JSON has no '${key}': ${json}")
    endif()
  endforeach()
endmacro()

set(EVALUATION_KEYS nodes edges leaves skeleton_components cycle_rank mesh_components closed_mesh_components
                    mesh_genus topology_matches fraction_nodes_inside fraction_vertices_mapped
                    reliability_own_node reliability_any_node centredness_mean centredness_p95 centredness_max)
set(GROUND_TRUTH_KEYS file polylines nodes node_error_mean node_error_p95 node_error_max recall precision
                      skeleton_leaves truth_leaves)

if(EXPECT STREQUAL "errors")
  foreach(args "--no-such-flag;x.off" "" "${WORKDIR}/missing.off" "${INPUT}" "${INPUT};--seed;-3"
               "${INPUT};--reduction-ratio;2")
    execute_process(COMMAND ${TOOL} ${args} WORKING_DIRECTORY ${WORKDIR}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 2)
      fail("'skeletonize ${args}' exited with ${rc}, expected 2")
    endif()
    if(NOT err MATCHES "skeletonize: ")
      fail("'skeletonize ${args}' printed no error message")
    endif()
    message(STATUS "skeletonize ${args}: ${err}")
  endforeach()

  # --method mcf: a bad method name, the gcs-only options, and meshes MCF cannot take
  # (an open tetrahedron, two disjoint tetrahedra, quads); none may crash.
  file(WRITE ${WORKDIR}/open.off "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n")
  file(WRITE ${WORKDIR}/two.off "OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n"
             "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n")
  file(WRITE ${WORKDIR}/cube.off "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
             "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
  expect_refusal("--method expects gcs or mcf" open.off --method foo)
  expect_refusal("--seed applies to --method gcs only" open.off --method mcf --seed 1)
  expect_refusal("--max-iterations applies to --method gcs only" open.off --max-iterations 5 --method mcf)
  expect_refusal("--connected-clusters applies to --method gcs only" open.off --method mcf --connected-clusters)
  expect_refusal("--method mcf needs a closed.*not closed" open.off --method mcf --json)
  expect_refusal("--method mcf needs a closed.*2 connected components" two.off --method mcf)
  expect_refusal("--method mcf needs a closed.*not triangles" cube.off --method mcf)

  # --ground-truth: missing, malformed (short line, not a number) or empty files, all
  # refused before the mesh is even read (the input here does not exist) ...
  file(WRITE ${WORKDIR}/short.txt "# one point short\n3 0 0 0 1  1 0 0 1\n")
  file(WRITE ${WORKDIR}/word.txt "2 0 0 0 1 one 0 0 1\n")
  file(WRITE ${WORKDIR}/empty.txt "# nothing but a comment\n\n")
  foreach(truth missing.txt short.txt word.txt empty.txt)
    expect_refusal("ground truth '${truth}'" ${WORKDIR}/missing.off --ground-truth ${truth})
  endforeach()
  # ... and before the skeletonization of a valid mesh: no output is written.
  expect_refusal("ground truth 'short.txt'" open.off --ground-truth short.txt -o refused)
  if(EXISTS ${WORKDIR}/refused.skeleton.obj)
    fail("a refused ground truth still gave a skeleton")
  endif()
  return()
endif()

if(EXPECT STREQUAL "ground_truth")
  # The box's axis, by hand: one polyline of two points, radius 0.5 (the half-width).
  write_box(${WORKDIR}/box.off)
  file(WRITE ${WORKDIR}/axis.txt "# the axis of the box [0, 10] x [0, 1] x [0, 1]\n\n2  0.5 0.5 0.5 0.5  9.5 0.5 0.5 0.5\n")
  foreach(method gcs mcf)
    execute_process(COMMAND ${TOOL} box.off -o ${method} --method ${method} --json --quiet --evaluate
                            --ground-truth axis.txt
                    WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      fail("${method}: exit status ${rc}: ${err}")
    endif()
    json_get("${json}" method genus cycle_rank evaluation.cycle_rank evaluation.mesh_genus)
    foreach(key ${GROUND_TRUTH_KEYS})
      json_get("${json}" ground_truth.${key})
    endforeach()
    if(NOT J_method STREQUAL method OR NOT J_genus EQUAL 0 OR NOT J_cycle_rank EQUAL 0
       OR NOT J_evaluation_cycle_rank EQUAL 0 OR NOT J_evaluation_mesh_genus EQUAL 0)
      fail("${method}: method ${J_method}, genus ${J_genus}, cycle rank ${J_cycle_rank}, evaluation: cycle rank "
           "${J_evaluation_cycle_rank}, genus ${J_evaluation_mesh_genus}")
    endif()
    if(NOT J_ground_truth_file STREQUAL "axis.txt" OR NOT J_ground_truth_polylines EQUAL 1
       OR NOT J_ground_truth_truth_leaves EQUAL 2)
      fail("${method}: ground truth file ${J_ground_truth_file}, ${J_ground_truth_polylines} polylines, "
           "${J_ground_truth_truth_leaves} truth leaves; expected axis.txt, 1, 2")
    endif()
    # Every node of either skeleton lies within the box's half-width of its axis.
    foreach(key node_error_mean node_error_p95 node_error_max recall precision)
      if(NOT J_ground_truth_${key} MATCHES "^[0-9.e+-]+$" OR J_ground_truth_${key} LESS 0)
        fail("${method}: ground_truth.${key} is '${J_ground_truth_${key}}'")
      endif()
    endforeach()
    if(J_ground_truth_node_error_max GREATER 0.75 OR J_ground_truth_recall GREATER 1
       OR J_ground_truth_precision GREATER 1)
      fail("${method}: node error max ${J_ground_truth_node_error_max}, recall ${J_ground_truth_recall}, "
           "precision ${J_ground_truth_precision}")
    endif()
    message(STATUS "${method} on the box: ${J_ground_truth_nodes} nodes, node error mean "
                   "${J_ground_truth_node_error_mean} max ${J_ground_truth_node_error_max}, recall "
                   "${J_ground_truth_recall}, precision ${J_ground_truth_precision}")
  endforeach()
  return()
endif()

if(NOT METHOD)
  set(METHOD gcs)
endif()
set(args --method ${METHOD})
if(METHOD STREQUAL "gcs")
  list(APPEND args --seed 3)
endif()
if(EVALUATE)
  list(APPEND args --evaluate)
endif()
execute_process(COMMAND ${TOOL} ${INPUT} -o ${WORKDIR}/out --json --quiet ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("exit status ${rc}: ${err}")
endif()
json_get("${json}" vertices faces components genus nodes edges cycle_rank iterations seconds unmapped_vertices
                   input method)
if(NOT J_method STREQUAL METHOD)
  fail("JSON says method '${J_method}', expected ${METHOD}")
endif()
if(NOT J_seconds MATCHES "^[0-9.e+-]+$")
  fail("JSON 'seconds' is '${J_seconds}'")
endif()
if(NOT J_genus EQUAL GENUS OR NOT J_cycle_rank EQUAL GENUS OR NOT J_components EQUAL 1)
  fail("genus ${J_genus}, cycle rank ${J_cycle_rank}, components ${J_components}; expected genus ${GENUS}")
endif()
# gcs: the report's counts are numbers; with --connected-clusters no vertex is mapped apart from
# its node's patch and no branch is added, and the skeleton is the same unless the default run
# added branches (only the map's last steps differ).
if(METHOD STREQUAL "gcs")
  json_get("${json}" vertices_remapped nodes_added_on_edges vertices_mapped_apart branches_added)
  foreach(key vertices_remapped nodes_added_on_edges vertices_mapped_apart branches_added)
    if(NOT J_${key} MATCHES "^[0-9]+$")
      fail("JSON '${key}' is '${J_${key}}'")
    endif()
  endforeach()
  execute_process(COMMAND ${TOOL} ${INPUT} -o ${WORKDIR}/connected --json --quiet ${args} --connected-clusters
                  RESULT_VARIABLE rc OUTPUT_VARIABLE connected_json ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    fail("--connected-clusters: exit status ${rc}: ${err}")
  endif()
  string(JSON apart GET "${connected_json}" vertices_mapped_apart)
  string(JSON branches GET "${connected_json}" branches_added)
  string(JSON connected_nodes GET "${connected_json}" nodes)
  if(NOT apart EQUAL 0 OR NOT branches EQUAL 0 OR connected_nodes GREATER J_nodes)
    fail("--connected-clusters: ${apart} vertices mapped apart, ${branches} branches, ${connected_nodes} nodes "
         "(without: ${J_nodes})")
  endif()
  if(J_branches_added EQUAL 0)
    file(READ ${WORKDIR}/out.skeleton.obj skeleton_default)
    file(READ ${WORKDIR}/connected.skeleton.obj skeleton_connected)
    if(NOT skeleton_default STREQUAL skeleton_connected)
      fail("--connected-clusters changed a skeleton to which no branch was added")
    endif()
  endif()
endif()
if(EVALUATE)
  foreach(key ${EVALUATION_KEYS})
    json_get("${json}" evaluation.${key})
  endforeach()
  if(NOT J_evaluation_cycle_rank EQUAL GENUS OR NOT J_evaluation_mesh_genus EQUAL GENUS
     OR NOT J_evaluation_topology_matches OR NOT J_evaluation_nodes EQUAL J_nodes
     OR NOT J_evaluation_edges EQUAL J_edges)
    fail("evaluation: cycle rank ${J_evaluation_cycle_rank}, genus ${J_evaluation_mesh_genus}, topology matches "
         "${J_evaluation_topology_matches}, ${J_evaluation_nodes} nodes, ${J_evaluation_edges} edges; expected "
         "genus ${GENUS} and ${J_nodes} nodes, ${J_edges} edges")
  endif()
  # A closed mesh: the geometric metrics are numbers, not null.
  foreach(key fraction_nodes_inside fraction_vertices_mapped centredness_mean)
    if(NOT J_evaluation_${key} MATCHES "^[0-9.e+-]+$")
      fail("evaluation.${key} is '${J_evaluation_${key}}'")
    endif()
  endforeach()
endif()

# The skeleton file: v lines = nodes, l lines = edges, 1-based indices in range.
file(STRINGS ${WORKDIR}/out.skeleton.obj vlines REGEX "^v ")
file(STRINGS ${WORKDIR}/out.skeleton.obj llines REGEX "^l ")
list(LENGTH vlines nv)
list(LENGTH llines nl)
if(NOT nv EQUAL J_nodes OR NOT nl EQUAL J_edges)
  fail("skeleton.obj has ${nv} nodes and ${nl} edges, JSON says ${J_nodes} and ${J_edges}")
endif()
foreach(l ${llines})
  string(REGEX MATCH "^l ([0-9]+) ([0-9]+)$" m "${l}")
  if(NOT m OR CMAKE_MATCH_1 LESS 1 OR CMAKE_MATCH_2 LESS 1 OR CMAKE_MATCH_1 GREATER nv OR CMAKE_MATCH_2 GREATER nv)
    fail("bad edge line '${l}'")
  endif()
endforeach()
list(GET vlines 0 v0)
string(REGEX MATCH "^v [-0-9.e]+ [-0-9.e]+ [-0-9.e]+$" m "${v0}")
if(NOT m)
  fail("bad vertex line '${v0}'")
endif()

# The map: one line per input vertex, each a node index (or, for mcf only, -1 for a
# vertex in no node's list, as many as the JSON says); for gcs every node is used.
file(STRINGS ${WORKDIR}/out.map.txt map)
list(LENGTH map nm)
if(NOT nm EQUAL J_vertices)
  fail("map.txt has ${nm} lines for ${J_vertices} vertices")
endif()
set(unmapped ${map})
list(FILTER unmapped INCLUDE REGEX "^-1$")
list(LENGTH unmapped nu)
if(NOT nu EQUAL J_unmapped_vertices OR (METHOD STREQUAL "gcs" AND nu GREATER 0))
  fail("map.txt has ${nu} unmapped vertices, JSON says ${J_unmapped_vertices}")
endif()
list(REMOVE_DUPLICATES map)
list(REMOVE_ITEM map -1)
list(LENGTH map used)
if(METHOD STREQUAL "gcs" AND NOT used EQUAL J_nodes)
  fail("map.txt uses ${used} distinct nodes of ${J_nodes}")
endif()
foreach(n ${map})
  if(NOT n MATCHES "^[0-9]+$" OR NOT n LESS J_nodes)
    fail("map.txt has a bad node index '${n}'")
  endif()
endforeach()

# Polylines: 'k x1 y1 z1 ...' with 3k coordinates; every edge in exactly one polyline.
file(STRINGS ${WORKDIR}/out.polylines.txt plines)
set(segments 0)
foreach(p ${plines})
  string(REPLACE " " ";" fields "${p}")
  list(LENGTH fields nf)
  list(GET fields 0 k)
  math(EXPR expected "1 + 3 * ${k}")
  if(NOT nf EQUAL expected)
    fail("polyline '${p}' has ${nf} fields, expected ${expected}")
  endif()
  if(k GREATER 1)
    math(EXPR segments "${segments} + ${k} - 1")
  endif()
endforeach()
if(NOT segments EQUAL J_edges)
  fail("polylines hold ${segments} segments for ${J_edges} edges")
endif()
message(STATUS "${J_input}, ${METHOD}: ${J_vertices} vertices, ${J_nodes} nodes (${used} used by the map), cycle rank ${J_cycle_rank}, ${J_seconds} s")
