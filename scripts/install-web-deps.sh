#!/usr/bin/env bash
# Installs what the browser build (scripts/web.sh) needs, and nothing else: Debian's emscripten,
# chromium (headless, for tests/web), python3, and Dear ImGui's core sources. libimgui-dev ships only
# a native libimgui.a, so the sources come from Debian's imgui source package (`apt-get source`,
# which needs a deb-src entry; one is added for bookworm main if none exists). They are unpacked
# once into $HYMESH_WEB_CACHE (default ~/.cache/hymesh-web)/imgui. Called by install-deps.sh --web.
set -euo pipefail

cache="${HYMESH_WEB_CACHE:-$HOME/.cache/hymesh-web}"
pkgs=(emscripten chromium python3 dpkg-dev)

missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
need_src=0
[[ -f "$cache/imgui/imgui.cpp" ]] || need_src=1
[[ ${#missing[@]} -eq 0 && $need_src -eq 0 ]] && exit 0

if [[ $(id -u) -ne 0 ]]; then
  echo "hymesh: the web build needs root once: apt-get install ${missing[*]:-}; a deb-src entry and apt-get source imgui" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
src_list=/etc/apt/sources.list.d/hymesh-deb-src.sources
if [[ $need_src -eq 1 ]] && ! grep -rqs '^Types:.*deb-src\|^deb-src' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  # Same mirror as the first deb entry, main only.
  uri=$(grep -rhs '^URIs:' /etc/apt/sources.list.d/debian.sources | head -1 | awk '{print $2}')
  uri=${uri:-http://deb.debian.org/debian}
  printf 'Types: deb-src\nURIs: %s\nSuites: bookworm\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
    "$uri" > "$src_list"
fi
apt-get update -qq
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "hymesh: installing ${missing[*]}" >&2
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if [[ $need_src -eq 1 ]]; then
  tmp=$(mktemp -d)
  (cd "$tmp" && apt-get source -qq --download-only imgui >/dev/null && dpkg-source -x --no-check ./imgui_*.dsc src >/dev/null)
  mkdir -p "$cache/imgui"
  cp "$tmp"/src/*.cpp "$tmp"/src/*.h "$cache/imgui/"
  cp -r "$tmp"/src/backends "$cache/imgui/"
  rm -rf "$tmp"
  echo "hymesh: imgui sources in $cache/imgui" >&2
fi
