#!/usr/bin/env bash
# Installs the Debian 12 packages the testbed needs (only those missing; needs root for
# that) and builds it in Release into ./build. Idempotent: run it as often as you like.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config libeigen3-dev libbullet-dev libyaml-cpp-dev
          libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev libssl-dev
          libslicot-dev liblapack-dev libblas-dev gnuplot-nox
          parallel  # GNU parallel: sharded sweeps (tools/cluster/parallel.sh)
          libosmesa6-dev libassimp-dev libpng-dev ffmpeg libfreetype-dev fonts-dejavu-core
          python3-dev python3-numpy python3-pybind11  # the Python module (docs/python.md)
          python3-pytest python3-matplotlib           # its tests; examples/python/compare.py
          clang libclang-rt-14-dev)  # clang and its runtimes: the fuzzing stage (tools/fuzz.sh)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# TESTBED_WERROR=ON in the environment (as .ci/run sets it) turns warnings into errors.
# What the configuration and the build print is also kept in build/setup.log (the last
# set-up's), where a test checks that a newcomer's build prints no warning.
mkdir -p build
{
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTESTBED_WERROR="${TESTBED_WERROR:-OFF}"
  cmake --build build -j"$(nproc)"
} 2>&1 | tee build/setup.log
echo "setup: built ./build/testbed (log: build/setup.log)"
echo "setup: the Python module: PYTHONPATH=$PWD/build/python /usr/bin/python3 -c 'import testbed'"
