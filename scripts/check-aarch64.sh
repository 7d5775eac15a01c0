#!/usr/bin/env bash
# Checks that the portable build works on aarch64 from an x86-64 Debian 12 machine: installs a
# cross toolchain, the arm64 builds of the libraries and qemu, then cross-compiles the release
# build (without LibTorch) and runs the whole test suite under qemu user-mode emulation
# (`cmake --workflow --preset aarch64`). Installing is idempotent and skips apt when everything
# is there.
set -euo pipefail
cd "$(dirname "$0")/.."

# With their recommends: the cross compiler's C library and headers (libc6-dev-arm64-cross) are
# one of g++-aarch64-linux-gnu's.
toolchain=(
  crossbuild-essential-arm64     # aarch64-linux-gnu-g++ 12
  qemu-user                      # qemu-aarch64, CMAKE_CROSSCOMPILING_EMULATOR of the toolchain file
  qemu-user-binfmt               # the kernel's handler that hands aarch64 executables to qemu
)
host=(
  cmake make
  libeigen3-dev libcli11-dev nlohmann-json3-dev  # header-only: the same headers for any CPU
  python3 python3-matplotlib     # hdrl experiment's plots: the emulated hdrl runs the host's python
)
arm64=(  # compiled libraries: their arm64 builds, beside the host's in the multiarch layout
  libfmt-dev:arm64 libtomlplusplus-dev:arm64 libgtest-dev:arm64 libgmock-dev:arm64
  libbenchmark-dev:arm64 libbox2d-dev:arm64 zlib1g-dev:arm64
)

missing_of() {
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      echo "$package"
  done
}
mapfile -t missing_toolchain < <(missing_of "${toolchain[@]}")
mapfile -t missing_libraries < <(missing_of "${host[@]}" "${arm64[@]}")

as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
apt_get=("${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get)
if [ $((${#missing_toolchain[@]} + ${#missing_libraries[@]})) -eq 0 ]; then
  echo "check-aarch64: all packages are installed"
else
  echo "check-aarch64: installing ${missing_toolchain[*]} ${missing_libraries[*]}"
  dpkg --print-foreign-architectures | grep -qx arm64 || "${as_root[@]}" dpkg --add-architecture arm64
  "${apt_get[@]}" update -qq
  # --no-remove: an arm64 library must match the host's version of it (Multi-Arch: same);
  # where apt cannot have both, it stops rather than remove host packages to make room.
  [ ${#missing_toolchain[@]} -eq 0 ] ||
    "${apt_get[@]}" install -y -qq --no-remove "${missing_toolchain[@]}"
  [ ${#missing_libraries[@]} -eq 0 ] ||
    "${apt_get[@]}" install -y -qq --no-remove --no-install-recommends "${missing_libraries[@]}"
fi

# The command-line tests run the built hdrl from a shell, and `hdrl experiment` starts itself
# for each trial: both exec the aarch64 binary, which works only with qemu registered as its
# binfmt_misc handler. systemd registers it at boot; without systemd (a container) it is done
# here, which needs binfmt_misc mountable (root, or a privileged container).
binfmt=/proc/sys/fs/binfmt_misc
if [ ! -e "$binfmt/qemu-aarch64" ]; then
  if [ ! -e "$binfmt/register" ] && ! "${as_root[@]}" mount -t binfmt_misc binfmt_misc "$binfmt"; then
    echo "check-aarch64: cannot mount binfmt_misc, so the tests could not exec the aarch64 hdrl" >&2
    exit 1
  fi
  grep -v '^#' /usr/lib/binfmt.d/qemu-aarch64.conf | "${as_root[@]}" tee "$binfmt/register" >/dev/null
fi

cmake --workflow --preset aarch64
