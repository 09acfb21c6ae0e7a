# gfxlab is layered; each layer is one library (or two, for the checks) and uses only the layers
# above it in this table, which configure time holds the includes to (gfxlab_layer below: an
# `#include "dir/..."` of a dir its layer may not use stops the configure, naming the file and line).
#   layer        library                 dirs                 uses
#   core         gfxlab_core             core/ image/         -
#   scene        gfxlab_scene            scene/               core
#   geometry     gfxlab_geometry         geometry/            core scene
#   gl           gfxlab_gl               gl/                  core (OSMesa + GLFW contexts, FBOs, shaders)
#   module API   gfxlab_module_api       module_api/          core scene geometry gl (the Module interface,
#                                                             render, sweep, check kinds, the module list)
#   modules      gfxlab_modules          contracts/ modules/  the above (one folder per module: wiring,
#                                                             pipeline, GL host code, scene sections; the
#                                                             shared software pipeline)
#                gfxlab_truth            modules/*/truth.cpp and ground_truth.cpp, 04's precision table,
#                                        geometry's clipper and double ray test: the references, which the
#                                        check runner never links (module_api/ground_truth.h)
#                gfxlab_check_runs       each module's checks.cpp and the check kinds compiled with
#                                        GFXLAB_CHECK_RUNNER (produce() only; module_api/check.h)
#                gfxlab_check_judges     the same without it (judge() only, no student function referenced;
#                                        in the handout, which has no references, the check kinds alone)
#                gfxlab_registry_*       the registry: the runner's, the tools' (with the truths), the judges' 
#   grade        gfxlab_check_runner     grade/ check_runner, artifact_io (the child's side of a check)
#                gfxlab_sandbox          grade/sandbox, runner_build (a child process in bubblewrap, with
#                                        limits; a submission's runner built in it)
#                gfxlab_grade            grade/ grader, report (the grading parent: links no student code)
#                gfxlab_expectations     grade/ expectations (the visible checks' expectations as files)
#                                        grade/ uses the module API only: the programs hand it the modules
#   viewer       gfxlab_viewer           viewer/              the module API (`gfxlab view`, Dear ImGui)
#   cli          gfxlab_cli              cli/                 everything (the `gfxlab` subcommands, handout)
# gfxlab_student is the student code chosen by GFXLAB_IMPL (assignments/, solutions/ or a submission), an
# object library linked into each executable that runs student code.
# Executables (top-level CMakeLists.txt): gfxlab (the student's tools: cli + student code),
# gfxlab-check (the check runner: check_runs + student code, no reference, started by the grader in the
# sandbox) and gfxlab-grade (the grader: grade + check_judges + the references, no student code).
set(GFXLAB_FRAMEWORK_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# gfxlab_layer(<name> DIRS <dir>... USES <dir>...): stops the configure when a file under one of
# DIRS includes "<top>/..." for a <top> that is neither one of DIRS nor one of USES.
function(gfxlab_layer name)
  cmake_parse_arguments(LAYER "" "" "DIRS;USES" ${ARGN})
  set(allowed ${LAYER_DIRS} ${LAYER_USES})
  foreach(dir ${LAYER_DIRS})
    file(GLOB_RECURSE files CONFIGURE_DEPENDS "${GFXLAB_FRAMEWORK_DIR}/${dir}/*.h" "${GFXLAB_FRAMEWORK_DIR}/${dir}/*.cpp")
    foreach(file ${files})
      file(STRINGS "${file}" includes REGEX "^#include \"[a-z0-9_]+/")
      foreach(line ${includes})
        string(REGEX REPLACE "^#include \"([a-z0-9_]+)/.*" "\\1" top "${line}")
        if(NOT top IN_LIST allowed)
          file(RELATIVE_PATH shown "${CMAKE_SOURCE_DIR}" "${file}")
          string(REPLACE ";" ", " uses "${allowed}")
          message(FATAL_ERROR "${shown}: `${line}` reaches up a layer: the ${name} layer may include "
                              "only ${uses} (framework/CMakeLists.txt)")
        endif()
      endforeach()
    endforeach()
  endforeach()
endfunction()

gfxlab_layer(core DIRS core image)
gfxlab_layer(scene DIRS scene USES core image)
gfxlab_layer(geometry DIRS geometry USES core image scene)
gfxlab_layer(gl DIRS gl USES core image)
gfxlab_layer("module API" DIRS module_api USES core image scene geometry gl)
gfxlab_layer(modules DIRS contracts modules USES core image scene geometry gl module_api)
gfxlab_layer(grade DIRS grade USES core image module_api)
gfxlab_layer(viewer DIRS viewer USES core image scene geometry gl module_api)
# (cli/ may use every layer.)

# No module finds itself, or another, through the registry: a module's files name what they use.
file(GLOB_RECURSE module_files "${GFXLAB_FRAMEWORK_DIR}/modules/*/*")
foreach(file ${module_files})
  file(STRINGS "${file}" registry_includes REGEX "^#include \"modules/registry.h\"")
  if(registry_includes)
    file(RELATIVE_PATH shown "${CMAKE_SOURCE_DIR}" "${file}")
    message(FATAL_ERROR "${shown}: a module folder includes the registry (modules/registry.h)")
  endif()
endforeach()

# The sources of the references (gfxlab_truth below), which no other library compiles.
set(GFXLAB_TRUTH_REGEX "/(modules/[^/]*/(truth|ground_truth)|modules/04_zbuffer/precision|geometry/(polygon_clip_reference|ray))\\.cpp$")

# gfxlab_glob_matching(<out> <regex> <dir>...): the .cpp files under the dirs whose path matches regex.
function(gfxlab_glob_matching out regex)
  gfxlab_glob(files ${ARGN})
  list(FILTER files INCLUDE REGEX "${regex}")
  set(${out} ${files} PARENT_SCOPE)
endfunction()

function(gfxlab_glob out)
  set(files)
  foreach(dir ${ARGN})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS "${dir}/*.cpp")
    list(APPEND files ${found})
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

gfxlab_glob(CORE_SOURCES core image)
add_library(gfxlab_core STATIC ${CORE_SOURCES})
target_include_directories(gfxlab_core PUBLIC "${GFXLAB_FRAMEWORK_DIR}")
target_compile_definitions(gfxlab_core PUBLIC GLM_FORCE_CXX17)
# The tree's path, on the one unit that needs it: every other unit compiles the same in another tree
# (ccache reuses it there, CMakeLists.txt).
set_property(SOURCE core/paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS GFXLAB_SOURCE_ROOT="${CMAKE_SOURCE_DIR}")
target_link_libraries(gfxlab_core PUBLIC glm::glm PkgConfig::STB)
gfxlab_warnings(gfxlab_core)

gfxlab_glob(SCENE_SOURCES scene)
add_library(gfxlab_scene STATIC ${SCENE_SOURCES})
target_link_libraries(gfxlab_scene PUBLIC gfxlab_core nlohmann_json::nlohmann_json PRIVATE tinyobjloader::tinyobjloader
                      TinyGLTF::TinyGLTF assimp::assimp)
gfxlab_warnings(gfxlab_scene)

gfxlab_glob(GEOMETRY_SOURCES geometry)
list(FILTER GEOMETRY_SOURCES EXCLUDE REGEX "${GFXLAB_TRUTH_REGEX}")
add_library(gfxlab_geometry STATIC ${GEOMETRY_SOURCES})
target_link_libraries(gfxlab_geometry PUBLIC gfxlab_scene)
gfxlab_warnings(gfxlab_geometry)

gfxlab_glob(GL_SOURCES gl)
add_library(gfxlab_gl STATIC ${GL_SOURCES})
# OSMesa is loaded at run time, on the first headless context (gl/osmesa_context.cpp): its headers at
# build time, its soname (libOSMesa.so.8) compiled into that one unit.
find_library(GFXLAB_OSMESA_FILE NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
file(REAL_PATH "${GFXLAB_OSMESA_FILE}" osmesa_file)
get_filename_component(osmesa_file "${osmesa_file}" NAME)
string(REGEX MATCH "^lib[^.]+\\.so\\.[0-9]+" osmesa_soname "${osmesa_file}")
if(NOT osmesa_soname)
  set(osmesa_soname "${osmesa_file}")
endif()
set_property(SOURCE gl/osmesa_context.cpp APPEND PROPERTY COMPILE_DEFINITIONS GFXLAB_OSMESA_LIBRARY="${osmesa_soname}")
target_include_directories(gfxlab_gl PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(gfxlab_gl PUBLIC gfxlab_core glad PRIVATE ${CMAKE_DL_LIBS} glfw)
if(GFXLAB_SANITIZE)
  # Loaded at start under the sanitizers (dlopen then finds it): LeakSanitizer's stop-the-world tracer
  # crashes now and then at exit on the dynamic TLS of a library loaded later ("Tracer caught signal
  # 11", 2 of 489 tests in one run; a known sanitizer-runtime bug).
  target_link_libraries(gfxlab_gl PRIVATE PkgConfig::OSMESA)
endif()
target_compile_definitions(gfxlab_gl PUBLIC $<$<CONFIG:Debug>:GFXLAB_GL_DEBUG=1>)
gfxlab_warnings(gfxlab_gl)

gfxlab_glob(MODULE_API_SOURCES module_api)
list(FILTER MODULE_API_SOURCES EXCLUDE REGEX "/module_api/check_kinds\\.cpp$")
add_library(gfxlab_module_api STATIC ${MODULE_API_SOURCES})
target_link_libraries(gfxlab_module_api PUBLIC gfxlab_geometry gfxlab_gl PRIVATE nlohmann_json::nlohmann_json)
gfxlab_warnings(gfxlab_module_api)

# Student code is an object library: every executable links (and so contains) exactly one student
# implementation (gfxlab_student here; the grader's fixture submissions bring their own), so the
# framework libraries below never pull one in themselves.
file(GLOB STUDENT_SOURCES CONFIGURE_DEPENDS "${GFXLAB_IMPL_DIR}/*/*.cpp")
if(NOT STUDENT_SOURCES)
  message(FATAL_ERROR "GFXLAB_IMPL: no student sources (*/*.cpp) under ${GFXLAB_IMPL_DIR}")
endif()

# gfxlab_add_student(<name> <implementation name> <directory> <sources>...): an object library of
# student code, which also records the implementation's name and the directory its GLSL files are
# read from at run time (module_api/implementation.h). The two are defined in one generated unit
# (student/implementation_name.cpp with its definitions in front), not on the library: every other
# unit then compiles the same in any tree for any implementation, so ccache shares them (build/'s
# solutions with the handout test's tree, the stubs between the Gradescope setups of two clones).
function(gfxlab_add_student name implementation directory)
  set(name_unit "${CMAKE_CURRENT_BINARY_DIR}/${name}_name/implementation_name.cpp")
  file(GENERATE OUTPUT "${name_unit}"
       CONTENT "#define GFXLAB_STUDENT_IMPL \"${implementation}\"\n#define GFXLAB_STUDENT_DIR \"${directory}\"\n#include \"student/implementation_name.cpp\"\n")
  add_library(${name} OBJECT ${ARGN} "${name_unit}")
  target_link_libraries(${name} PUBLIC gfxlab_geometry gfxlab_gl)
  gfxlab_warnings(${name})
endfunction()
gfxlab_add_student(gfxlab_student "${GFXLAB_IMPL}" "${GFXLAB_IMPL_DIR}" ${STUDENT_SOURCES})

gfxlab_glob(MODULE_SOURCES modules)
list(FILTER MODULE_SOURCES EXCLUDE REGEX "/modules/(.*/checks|registry)\\.cpp$")
list(FILTER MODULE_SOURCES EXCLUDE REGEX "${GFXLAB_TRUTH_REGEX}")
add_library(gfxlab_modules STATIC ${MODULE_SOURCES})
# The references (module_api/ground_truth.h): each module's truth.cpp and ground_truth.cpp, module
# 04's precision table, and geometry's clipper and double ray-triangle test. The student's tools and the
# grader link them; the check runner never does (issue 29: no submission finds a reference of its tasks
# in its own process).
# The student handout holds none of them (cli/handout.h): there is no gfxlab_truth, the tools show no
# ground truth, and the grader reads the visible checks' expectations from data/expected/, which the
# instructor's build wrote (grade/expectations.h). The list of them is written beside the programs,
# where `gfxlab handout` reads which files to leave out.
gfxlab_glob_matching(TRUTH_SOURCES "${GFXLAB_TRUTH_REGEX}" modules geometry)
set(truth_list "")
foreach(file ${TRUTH_SOURCES})
  file(RELATIVE_PATH relative "${CMAKE_SOURCE_DIR}" "${file}")
  string(APPEND truth_list "${relative}\n")
endforeach()
file(WRITE "${CMAKE_BINARY_DIR}/references.txt" "${truth_list}")
if(TRUTH_SOURCES)
  set(GFXLAB_HAS_REFERENCES ON PARENT_SCOPE)
  set(GFXLAB_HAS_REFERENCES ON)
  add_library(gfxlab_truth STATIC ${TRUTH_SOURCES})
  target_link_libraries(gfxlab_truth PUBLIC gfxlab_modules PRIVATE nlohmann_json::nlohmann_json)
  gfxlab_warnings(gfxlab_truth)
else()
  set(GFXLAB_HAS_REFERENCES OFF PARENT_SCOPE)
  set(GFXLAB_HAS_REFERENCES OFF)
  message(STATUS "gfxlab: no references here (the student handout): the grader judges the visible checks "
                 "against data/expected/, and sweep, compare and view show no ground truth")
endif()
target_link_libraries(gfxlab_modules PUBLIC gfxlab_module_api PRIVATE nlohmann_json::nlohmann_json)
gfxlab_warnings(gfxlab_modules)

# Every check is written once and compiled twice (module_api/check.h): GFXLAB_RUNS(...) survives only
# in the runner's compilation, GFXLAB_EXPECTS(...) only in the grader's. The judges' side links the
# references; the runner's side does not.
# In the handout the judges' side is the check kinds alone: its checks come from files.
file(GLOB CHECK_SOURCES CONFIGURE_DEPENDS "modules/*/checks.cpp")
list(APPEND CHECK_SOURCES module_api/check_kinds.cpp)
add_library(gfxlab_check_runs STATIC ${CHECK_SOURCES})
target_compile_definitions(gfxlab_check_runs PUBLIC GFXLAB_CHECK_RUNNER)
target_link_libraries(gfxlab_check_runs PUBLIC gfxlab_modules PRIVATE nlohmann_json::nlohmann_json)
gfxlab_warnings(gfxlab_check_runs)
if(GFXLAB_HAS_REFERENCES)
  add_library(gfxlab_check_judges STATIC ${CHECK_SOURCES})
  target_link_libraries(gfxlab_check_judges PUBLIC gfxlab_truth PRIVATE nlohmann_json::nlohmann_json)
else()
  add_library(gfxlab_check_judges STATIC module_api/check_kinds.cpp)
  target_link_libraries(gfxlab_check_judges PUBLIC gfxlab_modules)
  target_compile_definitions(gfxlab_check_judges PUBLIC GFXLAB_CHECKS_FROM_FILES)
endif()
gfxlab_warnings(gfxlab_check_judges)

# The registry is compiled three times: the check runner's (the Module factories, no truth), the
# student tools' (factories and truth factories, GFXLAB_WITH_TRUTH) and the grader's (neither).
add_library(gfxlab_registry_runner STATIC modules/registry.cpp)
target_link_libraries(gfxlab_registry_runner PUBLIC gfxlab_check_runs)
add_library(gfxlab_registry_tools STATIC modules/registry.cpp)
target_link_libraries(gfxlab_registry_tools PUBLIC gfxlab_check_runs)
if(GFXLAB_HAS_REFERENCES)
  target_compile_definitions(gfxlab_registry_tools PRIVATE GFXLAB_WITH_TRUTH)
  target_link_libraries(gfxlab_registry_tools PUBLIC gfxlab_truth)
endif()
add_library(gfxlab_registry_judges STATIC modules/registry.cpp)
target_link_libraries(gfxlab_registry_judges PUBLIC gfxlab_check_judges)
foreach(registry gfxlab_registry_runner gfxlab_registry_tools gfxlab_registry_judges)
  gfxlab_warnings(${registry})
endforeach()

add_library(gfxlab_artifacts STATIC grade/artifact_io.cpp)
target_link_libraries(gfxlab_artifacts PUBLIC gfxlab_module_api PRIVATE nlohmann_json::nlohmann_json)
gfxlab_warnings(gfxlab_artifacts)

add_library(gfxlab_check_runner STATIC grade/check_runner.cpp)
target_link_libraries(gfxlab_check_runner PUBLIC gfxlab_artifacts)
gfxlab_warnings(gfxlab_check_runner)
# The runner's main(), compiled once for gfxlab-check and the grader tests' fixture runners.
add_library(gfxlab_check_main OBJECT cli/check_main.cpp)
target_link_libraries(gfxlab_check_main PUBLIC gfxlab_check_runner gfxlab_registry_runner)
gfxlab_warnings(gfxlab_check_main)

add_library(gfxlab_sandbox STATIC grade/sandbox.cpp grade/runner_build.cpp)
target_link_libraries(gfxlab_sandbox PUBLIC gfxlab_core)
gfxlab_warnings(gfxlab_sandbox)

add_library(gfxlab_grade STATIC grade/grader.cpp grade/report.cpp)
target_link_libraries(gfxlab_grade PUBLIC gfxlab_artifacts gfxlab_sandbox PRIVATE nlohmann_json::nlohmann_json)
gfxlab_warnings(gfxlab_grade)
# The visible checks' expectations as files (the handout's grader reads them; the instructor's writes them).
add_library(gfxlab_expectations STATIC grade/expectations.cpp)
target_link_libraries(gfxlab_expectations PUBLIC gfxlab_artifacts gfxlab_check_judges PRIVATE nlohmann_json::nlohmann_json)
gfxlab_warnings(gfxlab_expectations)

# Dear ImGui's headers come from the pkg-config target's include directory, which CMake passes as -isystem
# (imported targets' include directories are system ones), so they are exempt from our warnings.
gfxlab_glob(VIEWER_SOURCES viewer)
add_library(gfxlab_viewer STATIC ${VIEWER_SOURCES})
target_link_libraries(gfxlab_viewer PUBLIC gfxlab_module_api PRIVATE glfw PkgConfig::IMGUI)
gfxlab_warnings(gfxlab_viewer)

add_library(gfxlab_cli STATIC cli/commands.cpp cli/handout.cpp)
target_link_libraries(gfxlab_cli PUBLIC gfxlab_check_runner gfxlab_registry_tools gfxlab_viewer CLI11::CLI11
                      PRIVATE nlohmann_json::nlohmann_json)
gfxlab_warnings(gfxlab_cli)

# What student code may call, held at build time (cmake/StudentSymbols.cmake): a call into the modules'
# own code (their wiring, checks, references), the module API or the framework's clipper stops the build
# naming the file and the call. What the contracts give (modules/NN_x/given.cpp, the software pipeline)
# and the lower layers stay callable. gfxlab_student_symbols(<student object library>) makes the target
# <library>_symbols, which the executables that link that student code depend on.
find_program(GFXLAB_CXXFILT NAMES c++filt llvm-cxxfilt)
function(gfxlab_student_symbols student)
  set(module_objects
      "$<FILTER:$<TARGET_OBJECTS:gfxlab_modules>,EXCLUDE,/(software_pipeline/[^/]*|[^/]*/given)\\.cpp\\.o$>")
  set(truth_objects "")
  set(truth_target "")
  if(GFXLAB_HAS_REFERENCES)
    set(truth_objects ";$<TARGET_OBJECTS:gfxlab_truth>")
    set(truth_target gfxlab_truth)
  endif()
  set(lists "${CMAKE_BINARY_DIR}/student_symbols/${student}.cmake")
  file(GENERATE OUTPUT "${lists}"
       CONTENT "set(STUDENT_OBJECTS \"$<TARGET_OBJECTS:${student}>\")
set(FRAMEWORK_OBJECTS \"${module_objects};$<TARGET_OBJECTS:gfxlab_module_api>;$<TARGET_OBJECTS:gfxlab_check_runs>${truth_objects}\")
")
  set(stamp "${CMAKE_BINARY_DIR}/student_symbols/${student}.ok")
  add_custom_command(
    OUTPUT "${stamp}"
    COMMAND "${CMAKE_COMMAND}" "-DNM=${CMAKE_NM}" "-DCXXFILT=${GFXLAB_CXXFILT}" "-DLISTS=${lists}" "-DSTAMP=${stamp}"
            -P "${CMAKE_SOURCE_DIR}/cmake/StudentSymbols.cmake"
    DEPENDS ${student} $<TARGET_OBJECTS:${student}> gfxlab_modules gfxlab_module_api gfxlab_check_runs ${truth_target}
            "${lists}"
            "${CMAKE_SOURCE_DIR}/cmake/StudentSymbols.cmake"
    COMMENT "Checking what ${student}'s code calls"
    VERBATIM)
  add_custom_target(${student}_symbols DEPENDS "${stamp}")
endfunction()
gfxlab_student_symbols(gfxlab_student)

# The sanitizer build (CI's second compile of the framework, clang) precompiles the standard, GLM and JSON
# headers once per library: measured 221 s -> 184 s for these libraries from cold at -j2. Not the Release
# build: its units are shared through ccache with the handout's and the Gradescope tests' trees, and a
# precompiled header is a file of one tree that every unit of that tree would then depend on.
if(GFXLAB_SANITIZE)
  set(GFXLAB_FRAMEWORK_PCH <algorithm> <functional> <map> <memory> <optional> <string> <vector> <glm/glm.hpp>
                           <nlohmann/json.hpp>)
  set(pch_libs gfxlab_scene gfxlab_geometry gfxlab_gl gfxlab_module_api gfxlab_modules gfxlab_check_runs
               gfxlab_check_judges gfxlab_grade gfxlab_viewer gfxlab_cli)
  if(GFXLAB_HAS_REFERENCES)
    list(APPEND pch_libs gfxlab_truth)
  endif()
  foreach(lib ${pch_libs})
    target_precompile_headers(${lib} PRIVATE ${GFXLAB_FRAMEWORK_PCH})
  endforeach()
endif()
