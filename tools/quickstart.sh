#!/usr/bin/env bash
# The README's quick start on a fresh Debian 12 machine:
#   tools/quickstart.sh reproduce   install what is missing, build, run `camstick reproduce`
#   tools/quickstart.sh test        install what is missing, build, run the whole test suite
#   tools/quickstart.sh bench       install what is missing, build, run the benchmarks
# Works as root and with sudo. Installs only the Debian packages that are missing.
set -euo pipefail

mode=${1:-reproduce}
case "$mode" in reproduce|test|bench) ;; *)
  echo "usage: $0 reproduce|test|bench" >&2; exit 2 ;;
esac

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CAMSTICK_BUILD_DIR:-$here/build}

packages=(
  build-essential cmake ninja-build git pkg-config ccache
  libeigen3-dev libceres-dev libopencv-dev libopencv-contrib-dev libosmesa6-dev zlib1g-dev
  libbullet-dev libyaml-cpp-dev libcli11-dev libfmt-dev libspdlog-dev
  nlohmann-json3-dev libssl-dev libgtest-dev libgmock-dev libbenchmark-dev
  libroscpp-dev librosbag-dev libtf2-ros-dev libtf2-geometry-msgs-dev
  libgeometry-msgs-dev libsensor-msgs-dev libdiagnostic-msgs-dev libtf2-msgs-dev catkin ros-core python3-rostopic
  python3-rosbag python3-geometry-msgs python3-sensor-msgs python3-tf2-msgs
  python3-matplotlib python3-numpy libopenmpi-dev openmpi-bin clang-14 libclang-rt-14-dev
  libsqlite3-dev libzstd-dev liblz4-dev
  cyclonedds-dev cyclonedds-tools libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless iproute2
)
# The ROS 2 tests run the MCAP project's and Foxglove's own npm libraries (the build runs
# `npm ci`): Debian's nodejs and npm, unless a node and npm are installed already.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
  echo "quickstart: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  "${sudo[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc)
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build "$build" -j "$jobs"

cd "$here"
case "$mode" in
  reproduce) "$build/cli/camstick" reproduce --out results ;;
  test) ctest --test-dir "$build" --output-on-failure -j "$jobs" ;;
  bench) "$build/bench/camstick_bench" --benchmark_out=results/bench.json --benchmark_out_format=json ;;
esac
