# Warnings are errors for gfxlab's own code (generated and system code is exempt).
function(gfxlab_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                              -Wnon-virtual-dtor -Woverloaded-virtual -Werror>)
endfunction()
