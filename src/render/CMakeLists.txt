# Pictures of episodes: cairo rasterises the environments' scenes, giflib animates them. Built
# only with HDRL_WITH_RENDER, so that nothing else in hdrl needs either library.
add_library(hdrl_render STATIC
  cairo_image.cpp
  gif_writer.cpp
  palette.cpp
  png.cpp
  rasterise.cpp
  render_episodes.cpp)
target_link_libraries(hdrl_render PUBLIC hdrl_core
  PRIVATE fmt::fmt PkgConfig::hdrl_cairo GIF::GIF ${hdrl_own_code})

# libhdrl_render_plugin.so, beside hdrl in bin/ and installed in lib/hdrl (hdrl/plugin.hpp).
set_target_properties(hdrl_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
hdrl_add_plugin(hdrl_render_plugin render_plugin.cpp hdrl_render)
