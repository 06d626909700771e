#!/usr/bin/env bash
# Installs the Debian 12 packages hymesh needs to build, test and render, if any is missing.
# As root it runs apt-get itself; otherwise it prints the exact apt-get line and stops.
# Usage: scripts/install-deps.sh [--all]   (--all adds what only the tests use: clang and its
#        sanitizer/libFuzzer runtime for the hardening runs,
#        xvfb for the viewer under a virtual display, gmsh and python3-meshio to read our meshes,
#        ffmpeg for the MP4 animations)
#        scripts/install-deps.sh --web   (only what scripts/web.sh needs: emscripten, chromium for
#        the web tests, and Dear ImGui's core sources from Debian's imgui source package, unpacked
#        into ${HYMESH_WEB_CACHE:-$HOME/.cache/hymesh-web}/imgui)
set -euo pipefail

build_pkgs=(cmake g++ make pkg-config libglm-dev nlohmann-json3-dev catch2 libstb-dev
            libosmesa6-dev libglfw3-dev libimgui-dev libgl-dev libgif-dev libcli11-dev libfmt-dev
            fonts-dejavu-core)
test_pkgs=(xvfb xauth gmsh python3-meshio clang libclang-rt-14-dev ffmpeg)

want=("${build_pkgs[@]}")
if [[ "${1:-}" == "--all" ]]; then want+=("${test_pkgs[@]}"); fi
if [[ "${1:-}" == "--web" ]]; then exec "$(dirname "$0")/install-web-deps.sh"; fi

missing=()
for p in "${want[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

line="apt-get install -y --no-install-recommends ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "hymesh: missing Debian packages; run as root:" >&2
  echo "  apt-get update && $line" >&2
  exit 1
fi
echo "hymesh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# shellcheck disable=SC2086
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
