# -DGFXLAB_SANITIZE=ON builds everything with AddressSanitizer + UndefinedBehaviorSanitizer.
# At -O1 with line tables only (-g1): reports still name each frame's file and line, and a unit
# compiles in about half the time it takes at -O2 -g (measured on modules/shading_module.cpp:
# 13.5 s at -O2 -g, 6.9 s at -O1 -g1). These come after the build type's flags, so they win.
if(GFXLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
