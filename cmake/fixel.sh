#!/usr/bin/env bash
# The README's two commands:
#   bash cmake/fixel.sh main   install what is missing, build host-release, and run the
#                              main job: compare fixed point with the double reference on
#                              host_sim/scenes/default.json, writing images + report to out/
#   bash cmake/fixel.sh test   install what is missing, build the host preset (ASan+UBSan,
#                              plus the ARM firmware sub-builds) and run every CTest test
# Both are idempotent: packages already installed are not touched, and the build
# only rebuilds what changed. Packages come from cmake/debian-packages.txt.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

install_missing() {
  local pkgs missing=() p cmd
  mapfile -t pkgs < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' -e '/^$/d' cmake/debian-packages.txt)
  for p in "${pkgs[@]}"; do
    # "package:command" = the package, unless the command already exists (from elsewhere).
    cmd=""
    [[ $p == *:* ]] && { cmd=${p#*:}; p=${p%%:*}; }
    [ -n "$cmd" ] && command -v "$cmd" >/dev/null && continue
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  echo "fixel: installing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

case "${1:-}" in
  main)
    install_missing
    cmake --workflow --preset release
    out=out/default
    build/host-release/host_sim/fixel-sim compare --scene host_sim/scenes/default.json --outdir "$out"
    echo "fixel: images and report written to $out/ (fixed.png float.png diff.png sheet.png report.txt report.json)"
    ;;
  test)
    install_missing
    cmake --workflow --preset test
    ;;
  *)
    echo "usage: bash cmake/fixel.sh main|test" >&2
    exit 2
    ;;
esac
