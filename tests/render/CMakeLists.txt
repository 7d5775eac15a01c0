# The renderer: scenes to pixels, PNG and GIF files, and a policy's episodes as pictures. A build
# without cairo and giflib has no renderer to test (tests/cli checks its refusal).
if(NOT HDRL_WITH_RENDER)
  return()
endif()
foreach(unit rasterise png gif_writer render_episodes)
  hdrl_test(${unit}_test ${unit}_test.cpp)
  target_link_libraries(${unit}_test PRIVATE hdrl_render)
endforeach()
# The GIF test reads its files back with giflib's decoder.
target_link_libraries(gif_writer_test PRIVATE GIF::GIF)
