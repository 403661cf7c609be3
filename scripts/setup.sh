#!/usr/bin/env bash
# Installs what Five-Bar Lab needs on Debian 12, only what is missing:
#   apt packages, Dear ImGui 1.86 sources (Debian source package, into the ignored
#   third_party/imgui), and playwright-core for the browser tests (tests/browser/node_modules).
# Idempotent: a second run installs nothing and takes well under a second.
#   scripts/setup.sh            everything (native, web, tests)
#   scripts/setup.sh web        only what building and serving the web app needs
#   scripts/setup.sh validate   everything, plus Simbody and gnuplot for scripts/validate.sh
#                               and the Simbody rows of scripts/bench.sh
# A failed step prints its command's own error output (and setup exits non-zero).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
what=${1:-all}

web_pkgs=(emscripten libeigen3-dev nlohmann-json3-dev fonts-dejavu-core cmake ninja-build
          python3 xz-utils gzip fonttools terser)
all_pkgs=("${web_pkgs[@]}" g++ clang-14 libclang-rt-14-dev catch2 libosmesa6-dev libglfw3-dev
          libstb-dev pkg-config chromium xvfb xauth nodejs npm ffmpeg)
# ffmpeg: optional for the tool (render --video says how to install it), needed by the tests.
validate_pkgs=("${all_pkgs[@]}" libsimbody-dev gnuplot-nox)
case "$what" in
  web) pkgs=("${web_pkgs[@]}") ;;
  all) pkgs=("${all_pkgs[@]}") ;;
  validate) pkgs=("${validate_pkgs[@]}") ;;
  *) echo "setup: unknown target '$what' (all, web, validate)" >&2; exit 2 ;;
esac

# Runs a step quietly; on failure prints the step's own output (the reason) and exits.
run_step() {
  local what_=$1; shift
  local log
  log=$(mktemp)
  if ! "$@" >"$log" 2>&1; then
    echo "setup: FAILED: $what_ ($*)" >&2
    tail -40 "$log" >&2
    rm -f "$log"
    exit 1
  fi
  rm -f "$log"
}

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
# Node and npm may come from elsewhere than apt (e.g. nodesource): accept any working ones.
if command -v node >/dev/null && command -v npm >/dev/null; then
  missing=("${missing[@]/#nodejs/}"); missing=("${missing[@]/#npm/}")
fi
read -r -a missing <<<"${missing[*]:-}"

# deb-src twin of the main sources, for `apt-get source imgui`.
src_list=/etc/apt/sources.list.d/fivebar-deb-src.sources
need_src_update=0
if [ ! -f "$src_list" ]; then
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    sed 's/^Types:.*/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | as_root tee "$src_list" >/dev/null
  else
    grep -h '^deb ' /etc/apt/sources.list 2>/dev/null | sed 's/^deb /deb-src /' \
      | as_root tee /etc/apt/sources.list.d/fivebar-deb-src.list >/dev/null
    as_root touch "$src_list"
  fi
  need_src_update=1
fi

imgui_dir="$here/third_party/imgui"
if [ ${#missing[@]} -gt 0 ] || { [ ! -f "$imgui_dir/imgui.cpp" ] && [ $need_src_update = 1 ]; }; then
  echo "setup: apt-get update"
  run_step "apt-get update" as_root apt-get update -qq
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  run_step "apt-get install" as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
    --no-install-recommends "${missing[@]}"
fi

if [ ! -f "$imgui_dir/imgui.cpp" ]; then
  echo "setup: fetching Dear ImGui sources (Debian source package imgui)"
  dl="$here/third_party/.download"
  rm -rf "$dl" && mkdir -p "$dl"
  if ! (cd "$dl" && apt-get source --download-only imgui >/dev/null 2>&1); then
    run_step "apt-get update" as_root apt-get update -qq
    run_step "apt-get source imgui" bash -c "cd '$dl' && apt-get source --download-only imgui"
  fi
  tarball=$(ls "$dl"/imgui_*.orig.tar.* | head -1)
  rm -rf "$imgui_dir" && mkdir -p "$imgui_dir"
  tar xf "$tarball" -C "$imgui_dir" --strip-components=1
  rm -rf "$dl"
  grep -q 'IMGUI_VERSION  *"1.86' "$imgui_dir/imgui.h" || echo "setup: warning: ImGui is not 1.86"
fi

if [ "$what" != web ]; then
  bdir="$here/tests/browser"
  if [ ! -d "$bdir/node_modules/playwright-core" ]; then
    echo "setup: npm install (playwright-core)"
    run_step "npm install (playwright-core)" bash -c "cd '$bdir' && npm install --no-audit --no-fund"
  fi
fi
echo "setup: ok"
