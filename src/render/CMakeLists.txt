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
