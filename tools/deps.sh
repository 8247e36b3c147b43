#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with, only those missing.
# One list for the quick start, the test command and CI.
set -euo pipefail
packages=(
  cmake g++ make pkg-config python3
  qt6-base-dev qt6-base-dev-tools qt6-charts-dev qt6-3d-dev qt6-svg-dev libqt6opengl6-dev libgl-dev
  libeigen3-dev libgdal-dev libcurl4-openssl-dev gdal-bin libgeographiclib-dev nlohmann-json3-dev libbenchmark-dev
  xvfb xauth xdotool imagemagick libgl1-mesa-dri fonts-dejavu-core matchbox-window-manager x11-utils
  clang libclang-rt-14-dev llvm
  locales ccache
)
# matchbox-window-manager and x11-utils (xprop) are for tools/clickthrough.sh: xdotool needs a window manager to
# give the app's windows focus and a place; matchbox is the lightest in Debian that needs no configuration (every
# application window full-screen and focused, dialogs centred), so the windows' geometry is the same every run.
# clang, libclang-rt-14-dev (libFuzzer and the sanitizers' runtimes) and llvm (llvm-symbolizer, for readable
# sanitizer stacks) build and run the fuzz targets and the sanitizer build (tools/fuzz.sh, tools/sanitize.sh).
# locales: the tests run the core and the app under comma-decimal locales (de_DE, fr_FR, vi_VN), generated below.
# ccache: rebuilds (tools/build.sh) reuse what an earlier build compiled.
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# The comma-decimal locales the tests use, generated once (locale -a lists them as de_DE.utf8, ...).
wanted_locales=(de_DE.UTF-8 fr_FR.UTF-8 vi_VN.UTF-8)
generate=()
for l in "${wanted_locales[@]}"; do
  locale -a 2>/dev/null | grep -qix "${l%.UTF-8}.utf8" || generate+=("$l")
done
if [ ${#generate[@]} -gt 0 ]; then
  echo "Generating locales: ${generate[*]}" >&2
  for l in "${generate[@]}"; do
    $sudo sed -i -E "s/^# *(${l//./\\.} UTF-8)/\\1/" /etc/locale.gen
    grep -qx "$l UTF-8" /etc/locale.gen || echo "$l UTF-8" | $sudo tee -a /etc/locale.gen > /dev/null
  done
  $sudo locale-gen > /dev/null
fi
