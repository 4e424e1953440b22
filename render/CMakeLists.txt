# testbed_render: recorded trajectories -> frames (OSMesa), PNG files and MP4 (ffmpeg).
# It sees the simulations only through testbed_trajectory: no Box2D or ODE here.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

# The font asset, compiled in as a string so rendering never looks for files at run time.
set(font_asset ${PROJECT_SOURCE_DIR}/assets/fonts/testbed-5x7.txt)
set(font_source ${CMAKE_CURRENT_BINARY_DIR}/font_asset.cpp)
add_custom_command(
  OUTPUT ${font_source}
  COMMAND ${CMAKE_COMMAND} -DIN=${font_asset} -DOUT=${font_source}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_font.cmake
  DEPENDS ${font_asset} ${CMAKE_CURRENT_SOURCE_DIR}/embed_font.cmake
  COMMENT "Embedding the bitmap font")

add_library(testbed_render
  scenes/acrobot.cpp
  scenes/doublepole.cpp
  bitmap_font.cpp
  image.cpp
  scenes/keepaway.cpp
  mp4_check.cpp
  osmesa_context.cpp
  painter.cpp
  render.cpp
  scene.cpp
  timeline.cpp
  video_writer.cpp
  ${font_source})
testbed_include_root(testbed_render render ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(testbed_render PUBLIC testbed_trajectory PRIVATE PkgConfig::OSMESA PNG::PNG)
