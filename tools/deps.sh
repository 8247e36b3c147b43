#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with, only those missing.
# One list for the quick start, the test command and CI.
set -euo pipefail
packages=(
  cmake g++ make pkg-config python3
  qt6-base-dev qt6-base-dev-tools qt6-charts-dev qt6-3d-dev qt6-svg-dev libqt6opengl6-dev libgl-dev
  libeigen3-dev libgdal-dev gdal-bin libgeographiclib-dev nlohmann-json3-dev libbenchmark-dev
  xvfb xauth xdotool imagemagick libgl1-mesa-dri fonts-dejavu-core matchbox-window-manager x11-utils
  clang libclang-rt-14-dev llvm
)
# matchbox-window-manager and x11-utils (xprop) are for tools/clickthrough.sh: xdotool needs a window manager to
# give the app's windows focus and a place; matchbox is the lightest in Debian that needs no configuration (every
# application window full-screen and focused, dialogs centred), so the windows' geometry is the same every run.
# clang, libclang-rt-14-dev (libFuzzer and the sanitizers' runtimes) and llvm (llvm-symbolizer, for readable
# sanitizer stacks) build and run the fuzz targets and the sanitizer build (tools/fuzz.sh, tools/sanitize.sh).
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "Installing: ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
