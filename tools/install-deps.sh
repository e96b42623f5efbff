#!/usr/bin/env bash
# Installs every build, test and figure dependency of sacnav from Debian 12's own archive.
# Usage: tools/install-deps.sh [--no-ros] [--no-torch]
# Idempotent: packages already present are skipped by apt-get.
set -euo pipefail

want_ros=1
want_torch=1
for arg in "$@"; do
  case "$arg" in
    --no-ros) want_ros=0 ;;
    --no-torch) want_torch=0 ;;
    *) echo "install-deps.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake ninja-build pkg-config git
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libpng-dev
  python3 python3-matplotlib python3-numpy python3-yaml
  # The fuzz preset (fuzz/, docs/RELIABILITY.md): clang-14 with libFuzzer and its sanitizer runtimes.
  clang-14 libfuzzer-14-dev libclang-rt-14-dev
)
if [ "$want_torch" = 1 ]; then
  # libopenblas-dev must be named: without it torch falls back to the reference BLAS (35x slower).
  packages+=(libtorch-dev libopenblas-dev python3-torch)
  # OpenBLAS's OpenMP build beside it, for the test that the two-thread update keeps its bits there
  # (tests/rl/learner.cmake); Debian keeps the pthreads build the default (priority 100 > 95).
  packages+=(libopenblas0-openmp)
  # Experiment grids as Slurm job arrays (sacnav experiment --slurm); the test starts its own
  # single-node cluster with these daemons.
  packages+=(slurm-wlm munge)
fi
if [ "$want_ros" = 1 ]; then
  packages+=(
    libroscpp-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libstd-msgs-dev
    libvisualization-msgs-dev libtf2-ros-dev libtf2-geometry-msgs-dev librosbag-dev
    python3-rosmaster python3-roslaunch rosout python3-rostopic python3-rosbag python3-rosnode
    python3-sensor-msgs python3-nav-msgs python3-geometry-msgs python3-std-msgs
    python3-visualization-msgs catkin
    libros-rosgraph-msgs-dev python3-rospy python3-rosgraph
  )
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" = 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
