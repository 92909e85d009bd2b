#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Callipack's one entry point for a fresh Debian 12 machine (run as root, from anywhere):
#
#   packaging/bootstrap.sh run    install what is needed, build Release in build/, and open the
#                                 editor on the bundled sample — or, with no display, render the
#                                 sample in batch and print the SVG's path
#   packaging/bootstrap.sh test   install, build, and run the whole test suite (ctest)
#
# Installing is idempotent: packages already present are not touched, so a second run only builds.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="$root/build"
mode="${1:-}"

case "$mode" in
  run|test|deps) ;;
  *) echo "usage: $0 run|test|deps" >&2; exit 2 ;;
esac

install_packages() {
  mapfile -t wanted < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$here/debian-packages.txt")
  local missing=()
  for p in "${wanted[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "bootstrap: all ${#wanted[@]} Debian packages are installed"
    return
  fi
  echo "bootstrap: installing ${#missing[@]} Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

configure_and_build() {
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" --parallel "$(nproc)"
}

install_packages
[ "$mode" = deps ] && exit 0
configure_and_build

sample="$build/share/callipack/samples/sample.callipack"
case "$mode" in
  run)
    if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
      exec "$build/bin/callipack" "$sample"
    fi
    echo "bootstrap: no display; rendering the sample in batch instead"
    "$build/bin/callipack-cli" render "$sample" --out "$build/sample.svg"
    ;;
  test)
    cd "$build"
    ctest --output-on-failure --parallel "$(nproc)" --timeout 600
    ;;
esac
