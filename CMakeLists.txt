cmake_minimum_required(VERSION 3.25)
project(gfxlab LANGUAGES C CXX)

# ---- options -----------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The student handout has no solutions/: there the default is the stubs.
set(GFXLAB_DEFAULT_IMPL "solutions")
if(NOT IS_DIRECTORY "${CMAKE_SOURCE_DIR}/solutions")
  set(GFXLAB_DEFAULT_IMPL "assignments")
endif()
set(GFXLAB_IMPL "${GFXLAB_DEFAULT_IMPL}" CACHE STRING
    "Student code to build: 'solutions', 'assignments', or a path to a directory laid out like them")
option(GFXLAB_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# The test suites and the benchmarks are the instructor's (they hold the framework to the references
# and the solutions): the student handout has neither folder, and there both are off.
set(GFXLAB_HAS_SUITES OFF)
if(IS_DIRECTORY "${CMAKE_SOURCE_DIR}/tests" AND IS_DIRECTORY "${CMAKE_SOURCE_DIR}/bench")
  set(GFXLAB_HAS_SUITES ON)
endif()
option(GFXLAB_BUILD_TESTS "Build the GoogleTest suites" ${GFXLAB_HAS_SUITES})
option(GFXLAB_BUILD_BENCHMARKS "Build the Google Benchmark targets" ${GFXLAB_HAS_SUITES})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ccache, where installed (scripts/install-deps.sh installs it): a rebuild reuses what was compiled.
# Its base_dir is this tree, so paths inside it are hashed relative to the compiler's working
# directory: another copy of the tree built at the same place inside it (a clean clone, the handout's
# and the Gradescope tests' trees, tree/build) reuses what this one compiled, file for file. The
# launcher (cmake/compiler-launcher.sh) also makes the sanitizer build's precompiled headers
# cacheable: each is made beside a checksum of what it was made from, which ccache hashes instead.
find_program(GFXLAB_CCACHE ccache)
find_program(GFXLAB_BASH bash)
if(GFXLAB_CCACHE AND GFXLAB_BASH AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${GFXLAB_BASH}" "${CMAKE_SOURCE_DIR}/cmake/compiler-launcher.sh"
                                  "${CMAKE_SOURCE_DIR}" "${GFXLAB_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()

# LLVM's linker where installed (scripts/install-deps.sh installs it): it links a test binary in a
# quarter of the time GNU ld takes (measured: 0.76 s against 3.0 s for the sanitizer build's gfxlab_tests).
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld GFXLAB_HAVE_LLD)
if(GFXLAB_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

if(GFXLAB_IMPL STREQUAL "solutions" OR GFXLAB_IMPL STREQUAL "assignments")
  set(GFXLAB_IMPL_DIR "${CMAKE_SOURCE_DIR}/${GFXLAB_IMPL}")
else()
  get_filename_component(GFXLAB_IMPL_DIR "${GFXLAB_IMPL}" ABSOLUTE)
endif()
if(NOT IS_DIRECTORY "${GFXLAB_IMPL_DIR}")
  message(FATAL_ERROR "GFXLAB_IMPL: '${GFXLAB_IMPL}' is not a directory (looked for ${GFXLAB_IMPL_DIR})")
endif()
message(STATUS "gfxlab: student code from ${GFXLAB_IMPL_DIR}")

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Glad.cmake)

# ---- dependencies (Debian 12 packages; see scripts/install-deps.sh) ----------
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(assimp 5 REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_subdirectory(framework)

# The executables live at the build directory's root:
#   build/gfxlab        the student's tools (render, compare, sweep, view, ...): links the student code;
#                       `gfxlab grade` hands over to gfxlab-grade beside it
#   build/gfxlab-check  the check runner: the student code and each check's produce(), nothing else;
#                       only ever started by the grader, in the sandbox
#   build/gfxlab-grade  the grader: judges, goldens, results.json and the report; links no student code
add_executable(gfxlab framework/cli/main.cpp)
target_link_libraries(gfxlab PRIVATE gfxlab_cli gfxlab_student)
add_executable(gfxlab-check)
target_link_libraries(gfxlab-check PRIVATE gfxlab_check_main gfxlab_student)
add_executable(gfxlab-grade framework/cli/grade_main.cpp)
target_link_libraries(gfxlab-grade PRIVATE gfxlab_grade gfxlab_expectations gfxlab_registry_judges CLI11::CLI11)
# The student code is checked for calls it may not make before the two programs that run it link it.
add_dependencies(gfxlab gfxlab_student_symbols)
add_dependencies(gfxlab-check gfxlab_student_symbols)
# The runner holds no symbol table: no address of a framework function is there to read at run time.
if(NOT GFXLAB_SANITIZE)
  target_link_options(gfxlab-check PRIVATE -s)
endif()
# The build kit the autograder compiles submissions with, in the sandbox (cmake/CheckKit.cmake,
# grade/runner_build.h): made from this build (the stubs' build, gradescope/setup.sh) into check-kit/.
set(GFXLAB_KIT_STUDENT_DIR "${CMAKE_BINARY_DIR}/student" CACHE PATH
    "Where the autograder lays each submission (the directory its runner reads GLSL from)")
add_custom_target(gfxlab-check-kit
  COMMAND "${CMAKE_COMMAND}" "-DBUILD=${CMAKE_BINARY_DIR}" "-DSOURCE=${CMAKE_SOURCE_DIR}"
          "-DIMPL_DIR=${GFXLAB_IMPL_DIR}" "-DSTUDENT_DIR=${GFXLAB_KIT_STUDENT_DIR}" "-DKIT=${CMAKE_BINARY_DIR}/check-kit"
          "-DNM=${CMAKE_NM}" "-DLISTS=${CMAKE_BINARY_DIR}/student_symbols/gfxlab_student.cmake"
          -P "${CMAKE_SOURCE_DIR}/cmake/CheckKit.cmake"
  DEPENDS gfxlab-check
  COMMENT "Making the check runner's build kit (check-kit/)"
  VERBATIM)
# The student directory the grader binds into the sandbox by default (--student-dir overrides it):
# configuration, not student code.
target_compile_definitions(gfxlab-grade PRIVATE GFXLAB_DEFAULT_STUDENT_DIR="${GFXLAB_IMPL_DIR}")
add_dependencies(gfxlab gfxlab-grade gfxlab-check)
foreach(exe gfxlab gfxlab-check gfxlab-grade)
  gfxlab_warnings(${exe})
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
endforeach()

if(GFXLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GFXLAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
