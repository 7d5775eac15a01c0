# One library per concern; hdrl::hdrl is all of them, for the command line and for embedding.
add_subdirectory(core)
add_subdirectory(envs)
add_subdirectory(hdc)
add_subdirectory(replay)
add_subdirectory(agents)
add_subdirectory(run)
add_subdirectory(experiment)
add_subdirectory(export)
if(HDRL_WITH_RENDER)
  if(NOT hdrl_render_found)
    message(FATAL_ERROR "HDRL_WITH_RENDER needs cairo (found by pkg-config) and giflib 5 (Debian: "
      "libcairo2-dev, libgif-dev, pkgconf; scripts/setup-debian.sh installs them), or configure "
      "with -DHDRL_WITH_RENDER=OFF.")
  endif()
  add_subdirectory(render)
endif()
add_subdirectory(cli)

add_library(hdrl_all INTERFACE)
target_link_libraries(hdrl_all INTERFACE hdrl_core hdrl_envs hdrl_hdc hdrl_replay hdrl_agents hdrl_run
  hdrl_experiment hdrl_export)
add_library(hdrl::hdrl ALIAS hdrl_all)
