# hdrl_add_plugin(TARGET SOURCE LIBRARY...): a module that hdrl loads only when it is needed
# (hdrl/plugin.hpp), written as lib<TARGET>.so beside hdrl in bin/, where the loader looks in the
# build tree as it looks in lib/hdrl once installed.
function(hdrl_add_plugin target source)
  add_library(${target} MODULE ${source})
  target_link_libraries(${target} PRIVATE ${ARGN} ${hdrl_own_code})
  set_target_properties(${target} PROPERTIES PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endfunction()
