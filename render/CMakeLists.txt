# render: off-screen subject displays (OSMesa), PNG frames and videos from trial logs.
# Reads logs and the task; never changes simulation state.
find_package(PNG REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(dyadsim_render
  display.cpp
  font.cpp
  gl_paint.cpp
  osmesa_context.cpp
  png.cpp
  video.cpp
  render.cpp
)
target_link_libraries(dyadsim_render PUBLIC dyadsim_scenarios PRIVATE PkgConfig::OSMESA PNG::PNG)
