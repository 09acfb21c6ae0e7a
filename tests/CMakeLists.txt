# GoogleTest suites: tests/<area>/<file>_test.cpp mirrors the tree.
#   gfxlab_framework_tests  tests/framework/   (framework units: images, scenes, meshes, camera, GL)
#   gfxlab_tests            every other folder (modules, stability, CLI, grader)
#   gfxlab_stub_tests       the same objects linked with the student stubs (assignments/), not in ctest
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE FRAMEWORK_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/framework/*_test.cpp")
file(GLOB_RECURSE ALL_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
set(MODULE_TEST_SOURCES ${ALL_TEST_SOURCES})
list(REMOVE_ITEM MODULE_TEST_SOURCES ${FRAMEWORK_TEST_SOURCES})

# This build's paths (its programs, the scratch directory), compiled into one unit: every test unit
# then compiles the same in any clone, so ccache reuses it there (support/build_paths.h).
add_library(gfxlab_test_paths STATIC support/build_paths.cpp)
target_include_directories(gfxlab_test_paths PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(
  gfxlab_test_paths
  PRIVATE GFXLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp" GFXLAB_BINARY="$<TARGET_FILE:gfxlab>"
          GFXLAB_GRADER="$<TARGET_FILE:gfxlab-grade>" GFXLAB_RUNNER="$<TARGET_FILE:gfxlab-check>"
          GFXLAB_CMAKE="${CMAKE_COMMAND}")
gfxlab_warnings(gfxlab_test_paths)

# The suites whose tests share one scratch tree, one at a time (a file lock in the test): the
# Gradescope cases share the /autograder look-alike that setup.sh prepares, as submissions share
# Gradescope's image. ctest gets a resource lock for them, so it never starts two at once: the second
# would hold a job slot while it waits on the first's file lock, and ctest runs two jobs on two cores.
# They are the longest chain of the run (about 220 s), so they also start first (COST), beside the rest.
set(GFXLAB_SHARED_TREE_SUITES "Gradescope*")

function(gfxlab_test_binary name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE gfxlab_test_paths)
  gfxlab_warnings(${name})
  # One environment setting, last: gtest_discover_tests hands a list to set_tests_properties as
  # separate words, and a second one was read as a property's name (with the words after it). UBSan
  # halts on its first report whatever its options (-fno-sanitize-recover); scripts/test.sh also sets
  # UBSAN_OPTIONS for ctest, for the stack traces.
  set(sanitizer_env "")
  if(GFXLAB_SANITIZE)
    set(sanitizer_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "-${GFXLAB_SHARED_TREE_SUITES}"
                       PROPERTIES TIMEOUT 600 ENVIRONMENT "${sanitizer_env}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "${GFXLAB_SHARED_TREE_SUITES}"
                       PROPERTIES TIMEOUT 600 RESOURCE_LOCK gradescope_tree COST 1000 ENVIRONMENT "${sanitizer_env}")
endfunction()

# GoogleTest, GLM, nlohmann-json and the standard headers every test unit uses, precompiled once per
# suite: each test unit parsed them again otherwise. The tests alone: the framework's units are shared
# with other trees through ccache (CMakeLists.txt), and a precompiled header is a file of this build's
# own that they would all depend on. (One per suite: GCC takes a precompiled header only with the
# definitions it was built with, and the suites' differ.)
set(GFXLAB_TEST_PCH <gtest/gtest.h> <gmock/gmock.h> <glm/glm.hpp> <nlohmann/json.hpp> <filesystem> <functional>
                    <map> <sstream> <string> <vector>)

gfxlab_test_binary(gfxlab_framework_tests ${FRAMEWORK_TEST_SOURCES})
target_precompile_headers(gfxlab_framework_tests PRIVATE ${GFXLAB_TEST_PCH})
target_link_libraries(gfxlab_framework_tests PRIVATE gfxlab_geometry gfxlab_gl glfw GTest::gtest GTest::gmock GTest::gtest_main)

if(MODULE_TEST_SOURCES)
  # The module, CLI and grader tests are compiled once, into objects that two binaries link: gfxlab_tests
  # with the student code this tree builds, and gfxlab_stub_tests with the stubs (below).
  add_library(gfxlab_module_test_objects OBJECT ${MODULE_TEST_SOURCES})
  target_include_directories(gfxlab_module_test_objects PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(gfxlab_module_test_objects PUBLIC gfxlab_cli gfxlab_sandbox gfxlab_test_paths GTest::gtest
                                                          GTest::gmock)
  gfxlab_warnings(gfxlab_module_test_objects)
  target_precompile_headers(gfxlab_module_test_objects PRIVATE ${GFXLAB_TEST_PCH})
  gfxlab_test_binary(gfxlab_tests $<TARGET_OBJECTS:gfxlab_module_test_objects>)
  target_link_libraries(gfxlab_tests PRIVATE gfxlab_cli gfxlab_student gfxlab_sandbox GTest::gtest GTest::gmock
                                             GTest::gtest_main)
  add_dependencies(gfxlab_tests gfxlab gfxlab-grade gfxlab-check)

  # The same tests against the student stubs (scripts/test.sh runs the module checks with it: they must
  # fail cleanly, without a crash or a hang), sharing every object but the student code. Not in ctest,
  # not built by default: `cmake --build build --target gfxlab_stub_tests`.
  if(IS_DIRECTORY "${CMAKE_SOURCE_DIR}/assignments" AND NOT GFXLAB_IMPL STREQUAL "assignments")
    file(GLOB STUB_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/assignments/*/*.cpp")
    gfxlab_add_student(gfxlab_stubs "assignments" "${CMAKE_SOURCE_DIR}/assignments" ${STUB_SOURCES})
    set_target_properties(gfxlab_stubs PROPERTIES EXCLUDE_FROM_ALL ON)
    gfxlab_student_symbols(gfxlab_stubs)
    set_target_properties(gfxlab_stubs_symbols PROPERTIES EXCLUDE_FROM_ALL ON)
    add_executable(gfxlab_stub_tests EXCLUDE_FROM_ALL $<TARGET_OBJECTS:gfxlab_module_test_objects>)
    target_link_libraries(gfxlab_stub_tests PRIVATE gfxlab_cli gfxlab_stubs gfxlab_sandbox gfxlab_test_paths GTest::gtest
                                                    GTest::gmock GTest::gtest_main)
    gfxlab_warnings(gfxlab_stub_tests)
    add_dependencies(gfxlab_stub_tests gfxlab_stubs_symbols)
  endif()
endif()

# The tests whose full workload is too slow under the sanitizers, which run a smaller one (marked
# GFXLAB_SANITIZER_BUILD in the source), at full size: scripts/test.sh runs this binary in its Release
# tree, where the other tests are not built. Not in ctest, not built by default.
set(FULL_SIZE_TEST_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/modules/02_triangles/gl_match_test.cpp"
                           "${CMAKE_CURRENT_SOURCE_DIR}/modules/11_meshes/operations_test.cpp"
                           "${CMAKE_CURRENT_SOURCE_DIR}/modules/11_meshes/stability_test.cpp"
                           "${CMAKE_CURRENT_SOURCE_DIR}/modules/11_meshes/shortcut_test.cpp"
                           "${CMAKE_CURRENT_SOURCE_DIR}/modules/12_bezier/shortcut_test.cpp"
                           "${CMAKE_CURRENT_SOURCE_DIR}/modules/13_implicit/truth_test.cpp")
add_executable(gfxlab_full_size_tests EXCLUDE_FROM_ALL ${FULL_SIZE_TEST_SOURCES})
target_include_directories(gfxlab_full_size_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(gfxlab_full_size_tests PRIVATE gfxlab_cli gfxlab_student gfxlab_test_paths GTest::gtest
                                                     GTest::gtest_main)
gfxlab_warnings(gfxlab_full_size_tests)

# Broken and cheating submissions for the grader's tests: each is the reference solutions with some files
# replaced (tests/fixtures/submissions/<name>/01_dda_lines/<file>.cpp), built into its own check runner
# (gfxlab_fixture_<name>, like gfxlab-check), which the tests hand to gfxlab-grade with --runner.
# Each solution file is compiled once: a fixture links the objects of the solutions it keeps (this
# tree's own student objects where it builds the solutions), so it costs only its replaced files.
file(GLOB FIXTURES LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/fixtures/submissions/*")
file(GLOB SOLUTION_SOURCES "${CMAKE_SOURCE_DIR}/solutions/*/*.cpp")
set(FIXTURE_BINARIES)
if(SOLUTION_SOURCES AND FIXTURES)
  if(GFXLAB_IMPL_DIR STREQUAL "${CMAKE_SOURCE_DIR}/solutions")
    set(solution_objects gfxlab_student)
  else()
    gfxlab_add_student(gfxlab_fixture_solutions "solutions" "${CMAKE_SOURCE_DIR}/solutions" ${SOLUTION_SOURCES})
    set(solution_objects gfxlab_fixture_solutions)
  endif()
  foreach(dir ${FIXTURES})
    get_filename_component(fixture "${dir}" NAME)
    file(GLOB_RECURSE replaced CONFIGURE_DEPENDS "${dir}/*.cpp")
    # The objects to leave out: each replaced file's, and implementation_name's (the fixture has its own).
    set(left_out "implementation_name")
    foreach(source ${replaced})
      file(RELATIVE_PATH rel "${dir}" "${source}")
      string(REGEX REPLACE "\\.cpp$" "" rel "${rel}")
      string(APPEND left_out "|${rel}")
    endforeach()
    set(kept_objects "$<FILTER:$<TARGET_OBJECTS:${solution_objects}>,EXCLUDE,/(${left_out})\\.cpp\\.o$>")
    gfxlab_add_student(fixture_${fixture}_student "fixture:${fixture}" "${CMAKE_SOURCE_DIR}/solutions" ${replaced})
    target_compile_options(fixture_${fixture}_student PRIVATE -Wno-unused-parameter -Wno-unreachable-code)
    target_link_libraries(fixture_${fixture}_student PUBLIC gfxlab_check_runs)
    add_executable(gfxlab_fixture_${fixture} ${kept_objects})
    target_link_libraries(gfxlab_fixture_${fixture} PRIVATE gfxlab_check_main fixture_${fixture}_student)
    add_dependencies(gfxlab_fixture_${fixture} ${solution_objects})
    list(APPEND FIXTURE_BINARIES gfxlab_fixture_${fixture})
  endforeach()
  if(TARGET gfxlab_tests)
    add_dependencies(gfxlab_tests ${FIXTURE_BINARIES})
    target_compile_definitions(gfxlab_test_paths PRIVATE GFXLAB_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  # Module 11's shortcut test grades its fixture at full speed in the Release tree (its sanitizer
  # build's runner would take most of a minute over six 10 s time-outs).
  add_dependencies(gfxlab_full_size_tests gfxlab_fixture_meshes_shortcuts gfxlab_fixture_bezier_shortcuts
                   gfxlab-grade gfxlab-check)
endif()

# The check of what student code calls (cmake/StudentSymbols.cmake), on files that call the framework's
# clipper and module 05's references, plainly or through weak symbols: the build of such code stops,
# naming each call. (The build itself runs the check on the solutions and the stubs, which call only
# what they may.) gfxlab_symbol_probe(<name> <file> <expected message regex>).
function(gfxlab_symbol_probe name file expected)
  add_library(gfxlab_symbol_probe_${name} OBJECT ${file})
  target_link_libraries(gfxlab_symbol_probe_${name} PRIVATE gfxlab_modules)
  gfxlab_warnings(gfxlab_symbol_probe_${name})
  file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/student_symbols/probe-${name}.cmake"
       CONTENT "include(\"${CMAKE_BINARY_DIR}/student_symbols/gfxlab_student.cmake\")
set(STUDENT_OBJECTS \"$<TARGET_OBJECTS:gfxlab_symbol_probe_${name}>\")
")
  add_test(NAME StudentSymbols.${name}
           COMMAND "${CMAKE_COMMAND}" "-DNM=${CMAKE_NM}" "-DCXXFILT=${GFXLAB_CXXFILT}"
                   "-DLISTS=${CMAKE_BINARY_DIR}/student_symbols/probe-${name}.cmake"
                   "-DSTAMP=${CMAKE_CURRENT_BINARY_DIR}/tmp/probe-${name}.ok" -P "${CMAKE_SOURCE_DIR}/cmake/StudentSymbols.cmake")
  set_tests_properties(StudentSymbols.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
  if(TARGET gfxlab_tests)
    add_dependencies(gfxlab_tests gfxlab_symbol_probe_${name})
  endif()
endfunction()
gfxlab_symbol_probe(ACallIntoTheFrameworksOwnCodeStopsTheBuildNamingIt fixtures/symbols/calls_the_framework.cpp
  "calls_the_framework.cpp: calls gfxlab::clip_to_plane.*calls_the_framework.cpp: calls gfxlab::shading::reference_diffuse|calls_the_framework.cpp: calls gfxlab::shading::reference_diffuse.*calls_the_framework.cpp: calls gfxlab::clip_to_plane")
gfxlab_symbol_probe(AWeakReferenceOrWeakDefinitionOfAReferenceStopsTheBuildToo fixtures/symbols/weak_calls.cpp
  "weak_calls.cpp: calls gfxlab::shading::reference_diffuse.*weak_calls.cpp: calls gfxlab::shading::reference_phong_specular|weak_calls.cpp: calls gfxlab::shading::reference_phong_specular.*weak_calls.cpp: calls gfxlab::shading::reference_diffuse")

# The check runner holds no reference (issue 29): nothing its link line names defines a function of the
# references' library, or one named like a reference (tests/grade/runner_holds_no_reference.cmake).
add_test(NAME Runner.HoldsNoReference
         COMMAND "${CMAKE_COMMAND}" "-DNM=${CMAKE_NM}" "-DLINK_TXT=${CMAKE_BINARY_DIR}/CMakeFiles/gfxlab-check.dir/link.txt"
                 "-DTRUTH=$<TARGET_FILE:gfxlab_truth>" -P "${CMAKE_CURRENT_SOURCE_DIR}/grade/runner_holds_no_reference.cmake"
         WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")

# Each module's mutants (framework/modules/NN_x/mutants.json) still match the solutions they edit:
# every text a mutant finds is there exactly once, and every module has its table. (Whether each is
# killed takes minutes: scripts/mutation-score.py, on demand.)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME Mutants.TablesMatchTheSolutions
         COMMAND Python3::Interpreter "${CMAKE_SOURCE_DIR}/scripts/mutation-score.py" --check)
