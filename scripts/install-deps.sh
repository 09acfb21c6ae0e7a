#!/usr/bin/env bash
# Installs the Debian 12 packages gfxlab needs, only those that are missing.
# Idempotent and quick when everything is present (one dpkg query, no network).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git clang-format
  clang libclang-rt-14-dev llvm  # the sanitizer build's compiler, its ASan runtime, llvm-symbolizer
  libglfw3-dev          # window + GL context for `gfxlab view`
  libglm-dev            # vector / matrix maths
  libosmesa6-dev        # headless GL (Mesa llvmpipe) for grading and tests
  mesa-common-dev libgl-dev
  libimgui-dev          # Dear ImGui 1.86 (with GLFW and OpenGL3 backends)
  libstb-dev            # stb_image / stb_image_write
  python3-glad          # glad 2: generates the GL loader at configure time
  libtinyobjloader-dev  # OBJ meshes
  libtinygltf-dev       # glTF 2.0 meshes
  libassimp-dev         # PLY and STL meshes (the Stanford scans, 3D-printing files)
  nlohmann-json3-dev    # scene files
  libcli11-dev          # command line
  libgtest-dev libgmock-dev  # tests
  libbenchmark-dev      # benchmarks
  libembree-dev         # Embree 3: the ray-tracing benchmark's anchor (bench/ray_bench)
  libopenmesh-dev       # OpenMesh 9: the half-edge benchmark's anchor (bench/meshes_bench)
  libglu1-mesa-dev      # GLU's NURBS tessellator: the Bezier benchmark's anchor (bench/bezier_bench)
  python3-skimage       # scikit-image's marching cubes (Lewiner): the implicit-surface anchor (bench/implicit_bench)
  xvfb xauth            # viewer tests under a virtual X server
  bubblewrap            # grader sandbox
  ccache                # compiler cache: rebuilds reuse what was compiled
  lld                   # LLVM's linker: links in a quarter of GNU ld's time
  chromium              # headless browser for the report test
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
