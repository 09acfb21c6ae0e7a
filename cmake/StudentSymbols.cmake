# What student code may call, held at build time:
#   cmake -DNM=<nm> -DCXXFILT=<c++filt> -DLISTS=<file> -DSTAMP=<file> -P cmake/StudentSymbols.cmake
#   cmake -DNM=<nm> -DLISTS=<file> -DFORBIDDEN_OUT=<file> -P cmake/StudentSymbols.cmake
# LISTS sets STUDENT_OBJECTS (the student code's objects) and FRAMEWORK_OBJECTS (the objects of the
# framework code student code may not call: the modules' wiring, pipelines and references, the module
# API, the checks, the framework's own clipper). A student object that references a function one of
# those defines stops the build, naming the file and the call: calling the framework's reference
# (its double-precision shading, its clipper) would pass a check without doing the task. What the
# contracts give (modules/NN_x/given.cpp, the software pipeline) and the lower layers (core, image,
# scene, geometry, gl) stay callable. Symbols of namespace gfxlab are compared mangled (one word each),
# demangled only for the message. A weak reference ([[gnu::weak]], nm's w) or a weak definition (W) of
# such a name is treated as a call: the linker binds either to the framework's strong definition.
# With FORBIDDEN_OUT, it only writes the names student code may not use there, one a line (the
# autograder's sandboxed build checks the submission's objects against that list: grade/runner_build.h).
cmake_minimum_required(VERSION 3.25)
include("${LISTS}")
# Objects only: a library's object list also names its precompiled header (the sanitizer build's).
list(FILTER FRAMEWORK_OBJECTS INCLUDE REGEX "\\.o$")
list(FILTER STUDENT_OBJECTS INCLUDE REGEX "\\.o$")

# One nm for all the framework's objects, one for all the student's (-A: each line names its object).
execute_process(COMMAND "${NM}" -A --defined-only ${FRAMEWORK_OBJECTS} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "StudentSymbols: ${NM} failed on the framework's objects")
endif()
# Strong definitions only (T text, D data, R read-only, B bss): weak ones (inline functions, templates)
# are the headers' and are everyone's.
string(REGEX MATCHALL " [TDRB] _ZNK?6gfxlab[A-Za-z0-9_.$]+" lines "${out}")
set(defined "|")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "^ [TDRB] " "" symbol "${line}")
  string(APPEND defined "${symbol}|")
endforeach()
if(FORBIDDEN_OUT)
  string(REPLACE "|" "\n" names "${defined}")
  string(STRIP "${names}" names)
  file(WRITE "${FORBIDDEN_OUT}" "${names}\n")
  return()
endif()

# Every symbol of the student's objects: undefined (U, and w / v for a weak reference) and defined weak
# (W / V), each of which the linker may bind to a framework definition.
execute_process(COMMAND "${NM}" -A ${STUDENT_OBJECTS} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "StudentSymbols: ${NM} failed on the student's objects")
endif()
string(REGEX MATCHALL "[^\n]*:[ 0-9a-f]* [UwvWV] _ZNK?6gfxlab[A-Za-z0-9_.$]+" lines "${out}")
set(problems "")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "^.* [UwvWV] " "" symbol "${line}")
  string(FIND "${defined}" "|${symbol}|" at)
  if(at GREATER -1)
    string(REGEX REPLACE ":[ 0-9a-f]* [UwvWV] .*$" "" object "${line}")
    string(REGEX REPLACE "^.*\\.dir/" "" source "${object}")
    string(REGEX REPLACE "\\.o$" "" source "${source}")
    string(REPLACE "__/" "" source "${source}")
    execute_process(COMMAND "${CXXFILT}" "${symbol}" OUTPUT_VARIABLE shown OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(APPEND problems "\n  ${source}: calls ${shown}")
  endif()
endforeach()

if(problems)
  message(FATAL_ERROR "student code calls framework code it may not call:${problems}\n"
                      "Student code may call what its contract declares (framework/contracts/) and the "
                      "framework's lower layers (core, image, scene, geometry, gl), not the modules' own "
                      "code: write the task yourself.")
endif()
file(WRITE "${STAMP}" "ok\n")
