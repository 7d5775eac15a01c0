# Cross-compiles for 64-bit Arm Linux with Debian's cross toolchain (crossbuild-essential-arm64)
# against the arm64 libraries of Debian's multiarch layout (NAME:arm64 packages), and runs the
# results (try_run, gtest_discover_tests, ctest) under qemu user-mode emulation (qemu-user).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# Libraries, headers and CMake package files come from the cross toolchain's own tree and from
# /usr, where multiarch keeps arm64 libraries in lib/aarch64-linux-gnu and the headers (shared
# by every architecture) in include; never from elsewhere, such as /usr/local, where a library
# is most likely built for the host. Programs (python3, the emulator) are the host's.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /usr)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# The programs find the dynamic loader and the C and C++ runtimes where Debian's multiarch keeps
# them (libc6:arm64 and libstdc++6:arm64, on which the arm64 libraries depend), as the programs
# they start through binfmt_misc do. With -L /usr/aarch64-linux-gnu qemu would also look up every
# path they open or exec in the cross toolchain's tree first; a test that starts hdrl from a
# shell then never got its shell, and ran until stopped.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64)

# pkg-config (cairo, for hdrl render) reads the arm64 packages' .pc files only: the host's would
# hand the cross linker x86-64 libraries. Without libcairo2-dev:arm64 the renderer is left out.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)
