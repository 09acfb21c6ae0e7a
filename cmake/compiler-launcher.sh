#!/usr/bin/env bash
# The compiler launcher (CMakeLists.txt): every unit through ccache, with base_dir the source tree,
# so another copy of the tree (a clean clone, the handout's and the Gradescope tests' trees) reuses
# what this one compiled.
#
# A precompiled header (clang's -emit-pch, the sanitizer build's) holds the absolute path of the
# tree it was made in, so its bytes differ in every clone, and ccache, which hashes the header a
# unit includes, missed every unit that used one: the sanitizer build compiled from cold in each
# clean clone. So the header itself is made by the compiler alone, and beside it goes
# <header>.sum, which ccache hashes in its place (pch_external_checksum): the preprocessed text it
# was made from (the same in every clone) and its flags with the tree's path taken out. (Made
# without the time stamps of the headers it holds, as ccache asks of clang.)
#
# usage: compiler-launcher.sh <source dir> <ccache> <compiler> <arguments...>
set -euo pipefail
source_dir="$1" ccache="$2"
shift 2
export CCACHE_BASEDIR="$source_dir" CCACHE_SLOPPINESS=pch_defines,time_macros CCACHE_PCH_EXTSUM=true

# A unit that uses one names it (and the header it was made from) after -Xclang, where ccache does
# not make a path relative to base_dir: here it is made relative, as ccache does the others.
if [[ " $* " != *" -emit-pch "* ]]; then
  arguments=() after_xclang=false
  for argument in "$@"; do
    if $after_xclang && [[ "$argument" == "$source_dir"/* ]]; then
      argument="$(realpath --relative-to=. "$argument")"
    fi
    [ "$argument" = "-Xclang" ] && after_xclang=true || after_xclang=false
    arguments+=("$argument")
  done
  exec "$ccache" "${arguments[@]}"
fi

"$@" -Xclang -fno-pch-timestamp

# The same command, preprocessing only: without its output, its -c and its -emit-pch.
preprocess=() output=""
while [ $# -gt 0 ]; do
  case "$1" in
    -o) output="$2"; shift 2 ;;
    -c) shift ;;
    -Xclang) if [ "${2:-}" = "-emit-pch" ]; then shift 2; else preprocess+=("$1" "$2"); shift 2; fi ;;
    *) preprocess+=("$1"); shift ;;
  esac
done
{
  printf '%s\n' "${preprocess[@]}" | sed "s|$source_dir|.|g"
  "${preprocess[@]}" -w -E -P -o -
} | sha256sum >"$output.sum"
