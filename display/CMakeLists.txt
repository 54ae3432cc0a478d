# The passes are every file in src/passes/ (as the shaders are every file in
# shaders/): a new pass is its shader, its class and its line in the pass table.
file(GLOB SVS_DISPLAY_PASS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/passes/*.cpp)
list(SORT SVS_DISPLAY_PASS_SOURCES)
add_library(svs_display
  ${SVS_DISPLAY_PASS_SOURCES}
  src/platform/egl_common.cpp
  src/platform/headless_platform.cpp
  src/platform/x11_platform.cpp
  src/platform/kms_platform.cpp
  src/platform/evdev_keys.cpp
  src/gl/gl_objects.cpp
  src/shader_source.cpp
  src/camera.cpp
  src/frame_clock.cpp
  src/display_health.cpp
  src/degrade.cpp
  src/terrain_coverage.cpp
  src/capture.cpp
  src/image_compare.cpp
  src/renderer.cpp
  src/sea_surface.cpp
  src/gbuffer.cpp
  src/atmosphere.cpp
  src/terrain_vertices.cpp
  src/layers/layer_geometry.cpp
  src/weather_scales.cpp
  src/declutter_layers.cpp)
add_library(svs::display ALIAS svs_display)
target_include_directories(svs_display PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(svs_display
  PUBLIC svs::core svs::terrain svs::symbology svs::datalink glm::glm
  PRIVATE svs_warnings svs::shaders PkgConfig::EGL PkgConfig::GLES PkgConfig::X11 PkgConfig::DRM PkgConfig::GBM
          svs_openimageio spdlog::spdlog)

