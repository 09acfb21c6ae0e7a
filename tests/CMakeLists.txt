# GoogleTest suites: tests/<area>/<file>_test.cpp mirrors the tree.
#   gfxlab_framework_tests  tests/framework/   (framework units: images, scenes, meshes, camera, GL)
#   gfxlab_tests            every other folder (modules, stability, CLI, grader)
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE FRAMEWORK_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/framework/*_test.cpp")
file(GLOB_RECURSE ALL_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
set(MODULE_TEST_SOURCES ${ALL_TEST_SOURCES})
list(REMOVE_ITEM MODULE_TEST_SOURCES ${FRAMEWORK_TEST_SOURCES})

function(gfxlab_test_binary name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${name} PRIVATE GFXLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  gfxlab_warnings(${name})
  if(GFXLAB_SANITIZE)
    set(sanitizer_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
                      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600 ENVIRONMENT "${sanitizer_env}")
endfunction()

gfxlab_test_binary(gfxlab_framework_tests ${FRAMEWORK_TEST_SOURCES})
target_link_libraries(gfxlab_framework_tests PRIVATE gfxlab_gl glfw GTest::gtest GTest::gmock GTest::gtest_main)

if(MODULE_TEST_SOURCES)
  gfxlab_test_binary(gfxlab_tests ${MODULE_TEST_SOURCES})
  target_link_libraries(gfxlab_tests PRIVATE gfxlab_cli gfxlab_student GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(gfxlab_tests PRIVATE GFXLAB_BINARY="$<TARGET_FILE:gfxlab>")
  add_dependencies(gfxlab_tests gfxlab)
endif()
