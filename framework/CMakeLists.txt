# gfxlab is layered; each layer is one library, and each only uses the ones above it:
#   gfxlab_core         core/ image/ scene/ geometry/   (no GL)
#   gfxlab_gl           gl/                             (OSMesa + GLFW contexts, FBOs, shaders)
#   gfxlab_modules      module/ modules/ (no checks)    (module interface, registry, wiring, pipelines, truths)
#   gfxlab_student      the student code chosen by GFXLAB_IMPL (assignments/, solutions/ or a submission),
#                       an object library linked into each executable that runs student code
#   gfxlab_check_runs   the checks' runner side: every *_checks.cpp compiled with GFXLAB_CHECK_RUNNER
#                       (produce() only, no expectation; module/check.h), and the check runner
#   gfxlab_check_judges the checks' grader side: the same files compiled without it (judge() only,
#                       no student function referenced)
#   gfxlab_sandbox      grade/sandbox.cpp                (a child process in bubblewrap, with limits)
#   gfxlab_grade        grade/ grader, report           (the grading parent: links no student code)
#   gfxlab_viewer       viewer/                         (`gfxlab view`: GLFW window, Dear ImGui)
#   gfxlab_cli          cli/ and grade/handout.cpp      (the `gfxlab` command's subcommands)
# Executables (top-level CMakeLists.txt): gfxlab (the student's tools: cli + student code),
# gfxlab-check (the check runner: check_runs + student code, started by the grader in the sandbox) and
# gfxlab-grade (the grader: grade + check_judges, no student code).
set(GFXLAB_FRAMEWORK_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

function(gfxlab_glob out)
  set(files)
  foreach(dir ${ARGN})
    file(GLOB found CONFIGURE_DEPENDS "${dir}/*.cpp")
    list(APPEND files ${found})
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

gfxlab_glob(CORE_SOURCES core image scene geometry)
add_library(gfxlab_core STATIC ${CORE_SOURCES})
target_include_directories(gfxlab_core PUBLIC "${GFXLAB_FRAMEWORK_DIR}")
target_compile_definitions(gfxlab_core PUBLIC GLM_FORCE_CXX17)
# The tree's path, on the one unit that needs it: every other unit compiles the same in another tree
# (ccache reuses it there, CMakeLists.txt).
set_property(SOURCE core/paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS GFXLAB_SOURCE_ROOT="${CMAKE_SOURCE_DIR}")
target_link_libraries(gfxlab_core PUBLIC glm::glm nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader
                      PkgConfig::STB)
gfxlab_warnings(gfxlab_core)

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

# Student code is an object library: every executable links (and so contains) exactly one student
# implementation (gfxlab_student here; the grader's fixture submissions bring their own), so the
# framework libraries below never pull one in themselves.
file(GLOB STUDENT_SOURCES CONFIGURE_DEPENDS "${GFXLAB_IMPL_DIR}/*/*.cpp")
if(NOT STUDENT_SOURCES)
  message(FATAL_ERROR "GFXLAB_IMPL: no student sources (*/*.cpp) under ${GFXLAB_IMPL_DIR}")
endif()

# gfxlab_add_student(<name> <implementation name> <directory> <sources>...): an object library of
# student code, which also records the implementation's name and the directory its GLSL files are
# read from at run time (module/implementation.h).
function(gfxlab_add_student name implementation directory)
  add_library(${name} OBJECT ${ARGN} "${CMAKE_SOURCE_DIR}/framework/student/implementation_name.cpp")
  target_link_libraries(${name} PUBLIC gfxlab_gl)
  target_compile_definitions(${name} PRIVATE GFXLAB_STUDENT_IMPL="${implementation}"
                                             GFXLAB_STUDENT_DIR="${directory}")
  gfxlab_warnings(${name})
endfunction()
gfxlab_add_student(gfxlab_student "${GFXLAB_IMPL}" "${GFXLAB_IMPL_DIR}" ${STUDENT_SOURCES})

gfxlab_glob(MODULE_SOURCES module modules)
list(FILTER MODULE_SOURCES EXCLUDE REGEX "/modules/(.*_checks|check_lists)\\.cpp$")
add_library(gfxlab_modules STATIC ${MODULE_SOURCES})
target_link_libraries(gfxlab_modules PUBLIC gfxlab_gl)
gfxlab_warnings(gfxlab_modules)

# Every check is written once and compiled twice (module/check.h): GFXLAB_RUNS(...) survives only in
# the runner's compilation, GFXLAB_EXPECTS(...) only in the grader's.
file(GLOB CHECK_SOURCES CONFIGURE_DEPENDS "modules/*_checks.cpp")
list(APPEND CHECK_SOURCES modules/check_lists.cpp grade/check_kinds.cpp grade/artifact_io.cpp)
add_library(gfxlab_check_runs STATIC ${CHECK_SOURCES} grade/check_runner.cpp)
target_compile_definitions(gfxlab_check_runs PUBLIC GFXLAB_CHECK_RUNNER)
target_link_libraries(gfxlab_check_runs PUBLIC gfxlab_modules)
gfxlab_warnings(gfxlab_check_runs)
# The runner's main(), compiled once for gfxlab-check and the grader tests' fixture runners.
add_library(gfxlab_check_main OBJECT cli/check_main.cpp)
target_link_libraries(gfxlab_check_main PUBLIC gfxlab_check_runs)
gfxlab_warnings(gfxlab_check_main)
add_library(gfxlab_check_judges STATIC ${CHECK_SOURCES})
target_link_libraries(gfxlab_check_judges PUBLIC gfxlab_modules)
gfxlab_warnings(gfxlab_check_judges)

add_library(gfxlab_sandbox STATIC grade/sandbox.cpp)
target_link_libraries(gfxlab_sandbox PUBLIC gfxlab_core)
gfxlab_warnings(gfxlab_sandbox)

add_library(gfxlab_grade STATIC grade/grader.cpp grade/report.cpp)
target_link_libraries(gfxlab_grade PUBLIC gfxlab_check_judges gfxlab_sandbox)
gfxlab_warnings(gfxlab_grade)

# Dear ImGui's headers come from the pkg-config target's include directory, which CMake passes as -isystem
# (imported targets' include directories are system ones), so they are exempt from our warnings.
gfxlab_glob(VIEWER_SOURCES viewer)
add_library(gfxlab_viewer STATIC ${VIEWER_SOURCES})
target_link_libraries(gfxlab_viewer PUBLIC gfxlab_modules PRIVATE glfw PkgConfig::IMGUI)
gfxlab_warnings(gfxlab_viewer)

add_library(gfxlab_cli STATIC cli/commands.cpp grade/handout.cpp)
target_link_libraries(gfxlab_cli PUBLIC gfxlab_check_runs gfxlab_viewer CLI11::CLI11)
gfxlab_warnings(gfxlab_cli)
