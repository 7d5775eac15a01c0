# `cmake --install`: the command, its plugins (DQN, render, MPI), the libraries and headers, and the package files
# that let another project use them: find_package(hdrl) with hdrl::hdrl, or pkg-config's hdrl.
include(CMakePackageConfigHelpers)

# The static libraries in link order, each user before what it uses (pkg-config's order), each
# exported as hdrl::NAME (hdrl_core as hdrl::core); hdrl_all, all of them, as hdrl::hdrl, the
# name the build tree's own targets link.
set(hdrl_static_libraries hdrl_export hdrl_experiment hdrl_run hdrl_agents hdrl_dqn_factory
  hdrl_off_policy hdrl_hdc hdrl_replay hdrl_envs hdrl_core)
set(pc_libs "")
foreach(library ${hdrl_static_libraries})
  string(REGEX REPLACE "^hdrl_" "" export_name ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${export_name})
  string(APPEND pc_libs " -l${library}")
endforeach()
set_target_properties(hdrl_all PROPERTIES EXPORT_NAME hdrl)
# The renderer is hdrl::render, apart from hdrl::hdrl, so that a project which draws nothing
# needs neither cairo nor giflib.
set(render_headers_exclusion "")
if(HDRL_WITH_RENDER)
  set_target_properties(hdrl_render PROPERTIES EXPORT_NAME render)
  install(TARGETS hdrl_render EXPORT hdrlTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
else()
  set(render_headers_exclusion PATTERN render EXCLUDE)
endif()

install(TARGETS ${hdrl_static_libraries} hdrl_all EXPORT hdrlTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS hdrl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(HDRL_WITH_TORCH)
  install(TARGETS hdrl_dqn_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/hdrl)
endif()
if(HDRL_WITH_RENDER)
  install(TARGETS hdrl_render_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/hdrl)
endif()
if(HDRL_WITH_MPI)
  install(TARGETS hdrl_mpi_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/hdrl)
endif()
# dqn_agent.hpp is the plugin's own: its library is inside the plugin, not installed.
install(DIRECTORY include/hdrl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN dqn_agent.hpp EXCLUDE ${render_headers_exclusion})
install(DIRECTORY experiments configs DESTINATION ${CMAKE_INSTALL_DATADIR}/hdrl)
install(PROGRAMS scripts/plot_experiment.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hdrl/scripts)

set(cmake_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/hdrl)
install(EXPORT hdrlTargets NAMESPACE hdrl:: DESTINATION ${cmake_package_dir})
configure_package_config_file(cmake/hdrlConfig.cmake.in ${PROJECT_BINARY_DIR}/hdrlConfig.cmake
                              INSTALL_DESTINATION ${cmake_package_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hdrlConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hdrlConfig.cmake ${PROJECT_BINARY_DIR}/hdrlConfigVersion.cmake
        DESTINATION ${cmake_package_dir})

# pkg-config: the paths relative to the .pc file itself, so that a moved installation still works.
set(pkgconfig_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH pc_to_prefix ${CMAKE_INSTALL_PREFIX}/${pkgconfig_dir} ${CMAKE_INSTALL_PREFIX})
set(pc_arch "")
if(HDRL_NATIVE)
  set(pc_arch " -march=native")  # as hdrl_core's installed interface says, and why
endif()
configure_file(cmake/hdrl.pc.in ${PROJECT_BINARY_DIR}/hdrl.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/hdrl.pc DESTINATION ${pkgconfig_dir})
