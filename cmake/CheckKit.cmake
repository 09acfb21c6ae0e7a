cmake_minimum_required(VERSION 3.25)
# The check runner's build kit: what the autograder's sandboxed build of a submission may see
# (grade/runner_build.h). Made by the trusted build, before any submission exists:
#   cmake -DBUILD=<build dir> -DSOURCE=<source dir> -DIMPL_DIR=<student dir of this build>
#         -DSTUDENT_DIR=<where the autograder lays submissions> -DKIT=<out> -DNM=<nm>
#         -DLISTS=<student_symbols/gfxlab_student.cmake> -P cmake/CheckKit.cmake
# The kit holds:
#   include/        the framework headers student code reaches (the include closure of the contracts
#                   and of this build's student files), and no other file of the tree: no check
#                   source, no golden, no reference implementation's source, no solution
#   glad/include/   the generated GL loader's headers
#   link/           the objects and libraries gfxlab-check links besides the student's objects, and
#                   implementation_name.cpp.o compiled for STUDENT_DIR
#   prebuilt/NN_x/  each of this build's student files beside its object: a submitted file with the
#                   same bytes is not compiled again
#   compile.args    the compiler's command line for one student file, one argument a line
#                   (@SOURCE@ and @OUTPUT@ stand for the file and its object, @KIT@ for where the
#                   kit is: it is copied out of the build directory before use)
#   link.args       the linker's command line (@STUDENT_OBJECTS@, @OUTPUT@), stripping the runner (-s)
#   forbidden.txt   the names student objects may not use (cmake/StudentSymbols.cmake's list)
#   nm, student_dir the symbol lister's real path; the directory submissions are laid in (compiled into
#                   implementation_name.cpp.o: the runner reads the student's GLSL from there)
# Every path in the two command lines is an absolute path in /usr or in the kit, so the build in the
# sandbox needs nothing else.
foreach(var BUILD SOURCE IMPL_DIR STUDENT_DIR KIT NM LISTS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "CheckKit: -D${var}=... is required")
  endif()
endforeach()
file(REAL_PATH "${BUILD}" BUILD)
file(REAL_PATH "${SOURCE}" SOURCE)
file(REAL_PATH "${IMPL_DIR}" IMPL_DIR)
file(REMOVE_RECURSE "${KIT}")
file(MAKE_DIRECTORY "${KIT}/include" "${KIT}/glad/include" "${KIT}/link" "${KIT}/prebuilt")
set(glad_include "${BUILD}/generated/glad/include")

# ---- the compile command of one student file (compile_commands.json) --------------------------------
file(READ "${BUILD}/compile_commands.json" commands)
string(JSON count LENGTH "${commands}")
math(EXPR last "${count} - 1")
set(student_command "")
set(name_command "")
foreach(i RANGE ${last})
  string(JSON command GET "${commands}" ${i} command)
  if(NOT command MATCHES " -o [^ ]*/gfxlab_student\\.dir/")
    continue()
  endif()
  if(command MATCHES "implementation_name\\.cpp\\.o ")
    set(name_command "${command}")
  elseif(NOT student_command)
    set(student_command "${command}")
  endif()
endforeach()
if(NOT student_command OR NOT name_command)
  message(FATAL_ERROR "CheckKit: no gfxlab_student compile command in ${BUILD}/compile_commands.json")
endif()

# `command` as a list with the kit's paths, without -o/-c and the student-directory definitions.
function(kit_compile_args command out)
  separate_arguments(args UNIX_COMMAND "${command}")
  set(result "")
  set(skip "")
  foreach(arg IN LISTS args)
    if(skip)
      set(skip "")
      continue()
    endif()
    if(arg STREQUAL "-o" OR arg STREQUAL "-c")
      set(skip 1)
      continue()
    endif()
    if(arg MATCHES "^-DGFXLAB_STUDENT_")
      continue()
    endif()
    string(REPLACE "-I${SOURCE}/framework" "-I${KIT}/include" arg "${arg}")
    string(REPLACE "${glad_include}" "${KIT}/glad/include" arg "${arg}")
    if(arg MATCHES "^(-I|/)" AND NOT arg MATCHES "^(-I)?(/usr/|${KIT})")
      message(FATAL_ERROR "CheckKit: the compile command names ${arg}, which the sandbox does not show")
    endif()
    list(APPEND result "${arg}")
  endforeach()
  # The compiler by its real path: /usr/bin/c++ is a link through /etc/alternatives, which the
  # sandbox does not show.
  list(GET result 0 compiler)
  file(REAL_PATH "${compiler}" compiler)
  list(REMOVE_AT result 0)
  list(PREPEND result "${compiler}")
  list(APPEND result -fdiagnostics-color=never -pipe)
  set(${out} "${result}" PARENT_SCOPE)
endfunction()
kit_compile_args("${student_command}" compile_args)
list(JOIN compile_args "\n" text)
string(REPLACE "${KIT}" "@KIT@" text "${text}")  # the kit is copied out of the build directory
file(WRITE "${KIT}/compile.args" "${text}\n-c\n@SOURCE@\n-o\n@OUTPUT@\n")

# ---- the headers student code reaches ---------------------------------------------------------------
# The include closure, by the compiler itself (-M), of every contract and every student file.
file(GLOB contracts "${SOURCE}/framework/contracts/*.h")
file(GLOB student_sources "${IMPL_DIR}/*/*.cpp")
separate_arguments(closure_args UNIX_COMMAND "${name_command}")
list(FILTER closure_args EXCLUDE REGEX "^-o$|\\.o$|^-c$|\\.cpp$")
set(closure "")
foreach(file IN LISTS contracts student_sources)
  execute_process(COMMAND ${closure_args} -x c++ -M -MF "${KIT}/deps.d" -E "${file}" OUTPUT_QUIET
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "CheckKit: could not list what ${file} includes:\n${err}")
  endif()
  file(READ "${KIT}/deps.d" deps)
  string(REGEX REPLACE "\\\\\n" " " deps "${deps}")
  string(REGEX REPLACE "^[^:]*:" "" deps "${deps}")
  separate_arguments(deps UNIX_COMMAND "${deps}")
  list(APPEND closure ${deps})
endforeach()
file(REMOVE "${KIT}/deps.d")
list(REMOVE_DUPLICATES closure)
foreach(header IN LISTS closure)
  file(REAL_PATH "${header}" real)
  if(real MATCHES "^${SOURCE}/framework/(.*\\.h)$")
    set(into "${KIT}/include/${CMAKE_MATCH_1}")
  elseif(real MATCHES "^${glad_include}/(.*)$")
    set(into "${KIT}/glad/include/${CMAKE_MATCH_1}")
  else()
    continue()  # a system header (/usr), or the student file itself
  endif()
  get_filename_component(dir "${into}" DIRECTORY)
  file(COPY "${real}" DESTINATION "${dir}")
endforeach()

# ---- the link ---------------------------------------------------------------------------------------
file(READ "${BUILD}/CMakeFiles/gfxlab-check.dir/link.txt" link_command)
separate_arguments(link UNIX_COMMAND "${link_command}")
set(link_args "")
set(students_placed "")
set(next_is_output "")
foreach(arg IN LISTS link)
  if(next_is_output)
    list(APPEND link_args "@OUTPUT@")
    set(next_is_output "")
  elseif(arg STREQUAL "-o")
    list(APPEND link_args -o)
    set(next_is_output 1)
  elseif(arg MATCHES "/gfxlab_student\\.dir/")
    if(NOT students_placed)
      list(APPEND link_args "@STUDENT_OBJECTS@" "${KIT}/link/implementation_name.cpp.o")
      set(students_placed 1)
    endif()
  elseif(NOT arg MATCHES "^-" AND EXISTS "${BUILD}/${arg}" AND NOT IS_ABSOLUTE "${arg}")
    string(REGEX REPLACE "^.*CMakeFiles/" "" flat "${arg}")
    string(REPLACE "/" "-" flat "${flat}")
    file(COPY_FILE "${BUILD}/${arg}" "${KIT}/link/${flat}")
    list(APPEND link_args "${KIT}/link/${flat}")
  elseif(IS_ABSOLUTE "${arg}" AND NOT arg MATCHES "^/usr/")
    message(FATAL_ERROR "CheckKit: the link names ${arg}, which the sandbox does not show")
  else()
    list(APPEND link_args "${arg}")
  endif()
endforeach()
list(GET link_args 0 linker)
file(REAL_PATH "${linker}" linker)
list(REMOVE_AT link_args 0)
list(PREPEND link_args "${linker}")
list(APPEND link_args -s)  # stripped: no symbol table in the binary that runs student code
list(JOIN link_args "\n" text)
string(REPLACE "${KIT}" "@KIT@" text "${text}")
file(WRITE "${KIT}/link.args" "${text}\n")

# implementation_name.cpp (framework code, compiled here with the tree's own flags) for the directory
# the autograder lays submissions in.
separate_arguments(name_args UNIX_COMMAND "${name_command}")
list(FILTER name_args EXCLUDE REGEX "^-o$|\\.o$|^-c$|\\.cpp$|^-DGFXLAB_STUDENT_")
execute_process(COMMAND ${name_args} "-DGFXLAB_STUDENT_IMPL=\"submission\"" "-DGFXLAB_STUDENT_DIR=\"${STUDENT_DIR}\""
                        -c "${SOURCE}/framework/student/implementation_name.cpp"
                        -o "${KIT}/link/implementation_name.cpp.o"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "CheckKit: could not compile implementation_name.cpp:\n${err}")
endif()

# ---- this build's student files, compiled ------------------------------------------------------------
foreach(file IN LISTS student_sources)
  file(RELATIVE_PATH rel "${IMPL_DIR}" "${file}")
  file(RELATIVE_PATH from_framework "${SOURCE}/framework" "${file}")
  string(REPLACE "../" "__/" object_rel "${from_framework}")
  set(object "${BUILD}/framework/CMakeFiles/gfxlab_student.dir/${object_rel}.o")
  if(NOT EXISTS "${object}")
    message(FATAL_ERROR "CheckKit: no object for ${file} (looked for ${object}); build gfxlab-check first")
  endif()
  get_filename_component(dir "${KIT}/prebuilt/${rel}" DIRECTORY)
  file(MAKE_DIRECTORY "${dir}")
  file(COPY_FILE "${file}" "${KIT}/prebuilt/${rel}")
  file(COPY_FILE "${object}" "${KIT}/prebuilt/${rel}.o")
endforeach()

# ---- what student objects may not use ----------------------------------------------------------------
execute_process(COMMAND "${CMAKE_COMMAND}" "-DNM=${NM}" "-DLISTS=${LISTS}" "-DFORBIDDEN_OUT=${KIT}/forbidden.txt"
                        -P "${CMAKE_CURRENT_LIST_DIR}/StudentSymbols.cmake" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "CheckKit: could not list the framework's symbols")
endif()
file(REAL_PATH "${NM}" nm)
file(WRITE "${KIT}/nm" "${nm}\n")
file(WRITE "${KIT}/student_dir" "${STUDENT_DIR}\n")  # the runner reads the student's GLSL from there
message(STATUS "CheckKit: wrote ${KIT}")
