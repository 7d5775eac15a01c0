add_executable(hdrl
  main.cpp
  env_options.cpp
  progress_line.cpp
  train_command.cpp
  train_run.cpp
  stop_signals.cpp
  rollout_command.cpp
  envs_command.cpp
  eval_command.cpp
  act_command.cpp
  export_command.cpp
  experiment_command.cpp
  plot_command.cpp
  plot_script.cpp
  chosen_policy.cpp
  render_command.cpp
  bench_command.cpp)
target_link_libraries(hdrl PRIVATE hdrl::hdrl CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  ${hdrl_own_code})
target_compile_definitions(hdrl PRIVATE HDRL_VERSION="${PROJECT_VERSION}")
# CLI11 is header-only and takes over a second to parse: once for all the command's files.
target_precompile_headers(hdrl PRIVATE <CLI/CLI.hpp>)
if(HDRL_WITH_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "HDRL_WITH_MPI needs MPI: install Open MPI (Debian: openmpi-bin, "
      "libopenmpi-dev; scripts/setup-debian.sh does), or configure with -DHDRL_WITH_MPI=OFF.")
  endif()
  # libhdrl_mpi_plugin.so, beside hdrl in bin/ and installed in lib/hdrl (hdrl/plugin.hpp).
  hdrl_add_plugin(hdrl_mpi_plugin mpi_job.cpp hdrl_core fmt::fmt MPI::MPI_CXX)
  target_sources(hdrl PRIVATE mpi_job_loader.cpp)
  set_source_files_properties(mpi_job_loader.cpp PROPERTIES COMPILE_DEFINITIONS
    "HDRL_MPI_PLUGIN_NAME=\"$<TARGET_FILE_NAME:hdrl_mpi_plugin>\"")
  add_dependencies(hdrl hdrl_mpi_plugin)
else()
  target_sources(hdrl PRIVATE mpi_job_unavailable.cpp)
endif()
if(HDRL_WITH_RENDER)
  target_sources(hdrl PRIVATE render_pictures.cpp)
  set_source_files_properties(render_pictures.cpp PROPERTIES COMPILE_DEFINITIONS
    "HDRL_RENDER_PLUGIN_NAME=\"$<TARGET_FILE_NAME:hdrl_render_plugin>\"")
  add_dependencies(hdrl hdrl_render_plugin)
else()
  target_sources(hdrl PRIVATE render_pictures_unavailable.cpp)
endif()
# build/<preset>/bin/hdrl: the one path the README and the scripts use.
set_target_properties(hdrl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# `hdrl experiment` and `hdrl plot` find their experiment files and plot scripts in share/hdrl
# beside its bin/ (in the build tree, links to the sources' experiments/, configs/ and scripts/),
# and plot
# with a python3 that has matplotlib: Debian's (python3-matplotlib) when another python3 comes
# first on PATH without it. HDRL_PYTHON in the environment overrides it at run time.
set(HDRL_PYTHON "python3" CACHE STRING "python3 with matplotlib, for hdrl experiment's plots")
foreach(candidate /usr/bin/python3 python3)
  execute_process(COMMAND ${candidate} -c "import matplotlib" RESULT_VARIABLE no_matplotlib
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_matplotlib EQUAL 0)
    set(HDRL_PYTHON ${candidate} CACHE STRING "" FORCE)
    break()
  endif()
endforeach()
target_compile_definitions(hdrl PRIVATE HDRL_DATA_FROM_BIN="${HDRL_DATA_FROM_BIN}"
                                        HDRL_PYTHON="${HDRL_PYTHON}")
