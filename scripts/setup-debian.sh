#!/usr/bin/env bash
# Installs every Debian 12 package that hdrl's build, tests, benchmarks and plots need.
# Idempotent and non-interactive; skips apt entirely when everything is already there.
set -euo pipefail

packages=(
  g++ cmake make                 # C++20 toolchain (g++ 12) and CMake presets
  libeigen3-dev                  # dense math, vectorised sin/cos and matrix products
  libcli11-dev                   # the hdrl command line
  libtomlplusplus-dev            # TOML config files
  nlohmann-json3-dev             # summary.json, rollout JSON lines
  libfmt-dev                     # formatting (g++ 12 has no std::format)
  libgtest-dev libgmock-dev      # the test suite
  libbenchmark-dev               # micro-benchmarks
  clang libclang-rt-dev          # the fuzzers (libFuzzer, AddressSanitizer, UBSan)
  clang-format-14                # the style test: every C++ file in .clang-format's style
  libbox2d-dev                   # LunarLander's physics (Box2D 2.4)
  zlib1g-dev                     # the CRC-32 that guards checkpoint files
  libtorch-dev                   # the DQN baselines (LibTorch 1.13; -DHDRL_WITH_TORCH=OFF skips)
  libopenblas0-openmp            # LibTorch's BLAS: without it libblas.so.3 is the reference one,
                                 # several times slower (and its threads follow OpenMP's)
  python3 python3-matplotlib     # learning-curve plots
  pybind11-dev python3-dev       # the Python module hdrl
  python3-numpy python3-pytest   # its arrays, and its tests
  pkgconf                        # pkg-config: finds cairo, and the suite runs it on hdrl.pc
  libcairo2-dev libgif-dev       # hdrl render's pictures (PNG) and animations (GIF)
  openmpi-bin libopenmpi-dev     # experiments shared by the processes of an MPI job
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
echo "setup: installing ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
  "${missing[@]}"
