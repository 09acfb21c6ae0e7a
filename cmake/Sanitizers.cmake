# -DGFXLAB_SANITIZE=ON builds everything with AddressSanitizer + UndefinedBehaviorSanitizer.
# At -O1 with line tables only (-g1): reports still name each frame's file and line, and a unit
# compiles in about half the time it takes at -O2 -g (measured on modules/05_shading/module.cpp:
# 13.5 s at -O2 -g, 6.9 s at -O1 -g1). These come after the build type's flags, so they win.
if(GFXLAB_SANITIZE)
  # The debug info names paths relative to the tree, so ccache (base_dir the tree) shares these units
  # with another copy of the tree, a clean clone in CI (otherwise -g hashes the working directory).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -O1 -g1 "-fdebug-prefix-map=${CMAKE_SOURCE_DIR}=.")
  add_link_options(-fsanitize=address,undefined)
  # The code asks this one name whatever the compiler (GCC defines __SANITIZE_ADDRESS__, clang has
  # __has_feature(address_sanitizer)): no RLIMIT_AS, ASan's options for the sandbox's children, and the
  # few test workloads cut for a build that runs several times slower.
  add_compile_definitions(GFXLAB_SANITIZER_BUILD=1)
endif()
