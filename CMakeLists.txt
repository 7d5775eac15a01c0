cmake_minimum_required(VERSION 3.25)
project(hdrl VERSION 0.1.0 DESCRIPTION "Hyperdimensional reinforcement learning" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A target's files are compiled together, a few to a unit: each file alone paid again for the
# headers they share (CLI11, fmt, Eigen, LibTorch), and the command's 16 files compiled in a
# third of the time together. So names local to a file (an anonymous namespace, static) must
# be unique within its library. -DCMAKE_UNITY_BUILD=OFF compiles file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HDRL_NATIVE "Compile for the host's best instruction set (-march=native); the default build runs on any x86-64 or aarch64 CPU" OFF)
option(HDRL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HDRL_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(HDRL_BUILD_FUZZERS "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
option(HDRL_WITH_TORCH "Build the DQN baselines (ddqn, tdqn, bdqn) on LibTorch" ON)
# Experiments across machines (mpirun -np P hdrl experiment ...); a sanitized build leaves MPI out,
# whose library's allocations at exit the leak checker would report.
find_package(MPI COMPONENTS CXX QUIET)
set(hdrl_mpi_found OFF)
if(MPI_CXX_FOUND AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(hdrl_mpi_found ON)
endif()
option(HDRL_WITH_MPI "Share an experiment's trials among the processes of an MPI job (Open MPI; on when found)"
       ${hdrl_mpi_found})
# Pictures of episodes (hdrl render): cairo draws them, giflib writes the animation.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(hdrl_cairo QUIET IMPORTED_TARGET cairo)
endif()
find_package(GIF 5 QUIET)
set(hdrl_render_found OFF)
if(hdrl_cairo_FOUND AND GIF_FOUND)
  set(hdrl_render_found ON)
endif()
option(HDRL_WITH_RENDER "Build hdrl render, episodes as PNG frames and a GIF (cairo and giflib; on when found)"
       ${hdrl_render_found})
include(python/find_dependencies.cmake)
option(HDRL_BUILD_PYTHON "Build the Python module hdrl (pybind11; on when pybind11 is found)"
       ${hdrl_python_found})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(ZLIB REQUIRED)
if(HDRL_WITH_TORCH)
  find_package(Torch QUIET)
  if(NOT Torch_FOUND)
    message(FATAL_ERROR "LibTorch was not found: install Debian's libtorch-dev (scripts/setup-debian.sh "
      "does), or configure with -DHDRL_WITH_TORCH=OFF to build hdrl without the DQN baselines.")
  endif()
endif()

# Warnings for our own code only: the dependencies come in as SYSTEM includes.
add_library(hdrl_warnings INTERFACE)
target_compile_options(hdrl_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual
  -Wold-style-cast -Wimplicit-fallthrough)

# GCC 12's own AVX-512 intrinsics header declares self-initialised placeholders (GCC bug
# 105593, fixed in 13), reported as (maybe-)uninitialized wherever Eigen's packet code is
# inlined into ours: code built for AVX-512 turns both off, the rest keeps them. Clang has the
# first warning but not the second, and neither false alarm.
set(hdrl_avx512_header_warnings_off
    "$<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized;-Wno-maybe-uninitialized>")

add_library(hdrl_arch INTERFACE)
if(HDRL_NATIVE)
  target_compile_options(hdrl_arch INTERFACE -march=native ${hdrl_avx512_header_warnings_off})
endif()
# Both for building our code only: a library of ours, installed, passes neither to its users.
set(hdrl_own_code $<BUILD_INTERFACE:hdrl_warnings> $<BUILD_INTERFACE:hdrl_arch>)

# The installed layout, which the build tree mirrors (bin/, share/hdrl/): programs find their
# data and the DQN plugin relative to their own file, so that no build path is compiled in.
include(GNUInstallDirs)
file(RELATIVE_PATH HDRL_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/hdrl)
file(RELATIVE_PATH HDRL_PLUGINS_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/hdrl)
set(HDRL_PLUGINS_INSTALL_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/hdrl)
include(cmake/plugins.cmake)
cmake_path(ABSOLUTE_PATH HDRL_DATA_FROM_BIN BASE_DIRECTORY ${PROJECT_BINARY_DIR}/bin NORMALIZE
           OUTPUT_VARIABLE build_data_dir)
file(MAKE_DIRECTORY ${build_data_dir})
foreach(data experiments configs scripts)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${data} ${build_data_dir}/${data} SYMBOLIC)
endforeach()

add_subdirectory(src)
if(HDRL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(examples)
include(cmake/install.cmake)

if(HDRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HDRL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(HDRL_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(fuzz)
endif()
