find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
# `cmake --build build --target gfxlab_benchmarks` builds them all.
add_custom_target(gfxlab_benchmarks)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE gfxlab_registry_tools gfxlab_student benchmark::benchmark
                                        tinyobjloader::tinyobjloader)
  gfxlab_warnings(${name})
  add_dependencies(gfxlab_benchmarks ${name})
endforeach()

# ray_bench measures module 09's BVH against Embree 3 (Debian's libembree-dev, from install-deps).
find_package(embree 3 REQUIRED)
target_link_libraries(ray_bench PRIVATE embree)

# meshes_bench measures module 11's half-edge build against OpenMesh (Debian's libopenmesh-dev, from
# install-deps).
find_package(OpenMesh REQUIRED)
target_link_libraries(meshes_bench PRIVATE OpenMeshCore)

# bezier_bench measures module 12's tessellations against GLU's NURBS tessellator (Debian's
# libglu1-mesa-dev; scripts/install-deps.sh does not list it yet). GLU's few GL calls go to GLVND's
# libOpenGL, not to gfxlab's OSMesa (loaded apart at run time): it needs no context.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
if(NOT TARGET OpenGL::GLU)
  message(FATAL_ERROR "bezier_bench needs GLU (Debian's libglu1-mesa-dev)")
endif()
target_link_libraries(bezier_bench PRIVATE OpenGL::GLU)
