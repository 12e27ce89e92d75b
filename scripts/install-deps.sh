#!/usr/bin/env bash
# Installs the Debian 12 packages rsec needs, only those that are missing.
# Idempotent: a second run installs nothing and takes a second.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libompl-dev libfcl-dev libtbb-dev libeigen3-dev libassimp-dev libhdf5-dev
  libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  # robots: URDF (urdfdom) and SRDF (tinyxml, urdfdom's own parser)
  liburdfdom-dev libtinyxml-dev
  # MoveIt's planning scenes and motion plan requests (YAML)
  libyaml-cpp-dev
  # OMPL 1.5's CMake config links these by path; libompl-dev does not pull them in.
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  # rsec import --graphml (boost::read_graphml)
  libboost-graph-dev
  # scripts/fuzz.sh: clang with libFuzzer (libclang-common-14-dev)
  clang
  # rsec batch under mpirun (docs/CLUSTER.md), and the tests that run it
  libopenmpi-dev openmpi-bin python3
  # the h5py example of docs/FORMAT.md, run by the tests
  python3-h5py python3-scipy
  # the Python module (apps/python) and its tests (tests/python)
  pybind11-dev python3-dev python3-numpy python3-pytest
  # rsec view embeds Debian's three.js; the tests open its page in headless Chromium
  libjs-three chromium
)
# Plots of `rsec batch`; it skips them with a warning when gnuplot is absent.
optional=(gnuplot-nox)

missing=()
for p in "${packages[@]}" "${optional[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
