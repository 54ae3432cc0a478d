# Pure logic: no GL context needed.
svs_add_test(test_display SOURCES test_frame_clock.cpp test_camera.cpp test_shader_source.cpp test_atmosphere.cpp
  test_display_health.cpp test_degrade.cpp test_declutter_layers.cpp
  LIBS svs::display svs::shaders LABELS display)

# Real GL through headless EGL (Mesa llvmpipe) and an X11 window (Xvfb).
svs_add_test(test_display_gl SOURCES test_gl_shaders.cpp test_golden_kauai.cpp
test_rendering_methods.cpp test_lod_renderer.cpp test_pfd_render.cpp test_fused_source.cpp
  test_sea_and_depth.cpp test_skyline.cpp
  LIBS svs::display svs::app svs::shaders svs::terrain svs::symbology svs_openimageio PkgConfig::X11 PkgConfig::GLES LABELS "display;gl")
target_include_directories(test_display_gl PRIVATE ${CMAKE_SOURCE_DIR}/display/src)

# Geo-spatial layers (trajectory, runways, traffic): geometry and symbol rules, then GL.
svs_add_test(test_trajectory SOURCES test_trajectory.cpp
  LIBS svs::display svs::terrain svs::symbology svs::app LABELS display)
target_include_directories(test_trajectory PRIVATE ${CMAKE_SOURCE_DIR}/display/src)
svs_add_test(test_trajectory_gl SOURCES test_trajectory_gl.cpp
  LIBS svs::display svs::app svs::terrain svs::symbology svs_openimageio PkgConfig::GLES LABELS "display;gl")
target_include_directories(test_trajectory_gl PRIVATE ${CMAKE_SOURCE_DIR}/display/src)

# Weather layers on Kauai with the real NEXRAD + GFS data (svs::sim_weather converts them).
svs_add_test(test_display_weather SOURCES test_weather_render.cpp
  LIBS svs::display svs::app svs::sim_weather svs::datalink svs_openimageio LABELS "display;gl")

# Windows on the X server (Xvfb): the presented frame against the headless
# render, and the interactive window end to end (svs run --window, keys from
# xdotool). They read their window's pixels back, so no two run at once (a
# window over another's would change what the other reads).
svs_add_test(test_interactive_window SOURCES test_interactive_window.cpp test_x11_window.cpp
  LIBS svs::display svs::app svs::terrain svs::symbology svs_openimageio PkgConfig::X11 PkgConfig::GLES
  LABELS "display;gl;cli" RESOURCE_LOCK x11_display)
target_include_directories(test_interactive_window PRIVATE ${CMAKE_SOURCE_DIR}/display/src)
target_compile_definitions(test_interactive_window PRIVATE SVS_BINARY="$<TARGET_FILE:svs>")
add_dependencies(test_interactive_window svs)

# The svs program end to end.
set(svs_cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${svs_cli_dir})
add_test(NAME Svs.DemoRunsWithoutArgumentsOrData COMMAND svs WORKING_DIRECTORY ${svs_cli_dir})
set_tests_properties(Svs.DemoRunsWithoutArgumentsOrData PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "frames 150 \\| p50 [0-9.]+ ms \\| p99 [0-9.]+ ms")
add_test(NAME Svs.RunWritesTimingJsonAndFrames
  COMMAND ${CMAKE_COMMAND} -DSVS=$<TARGET_FILE:svs> -DOUT=${svs_cli_dir}/run
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
set_tests_properties(Svs.RunWritesTimingJsonAndFrames PROPERTIES LABELS cli)
add_test(NAME Svs.RejectsUnknownConfigKey
  COMMAND svs render --config ${CMAKE_CURRENT_SOURCE_DIR}/data/unknown_key.toml -o ${svs_cli_dir}/x.png)
set_tests_properties(Svs.RejectsUnknownConfigKey PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "unknown key 'camera.altitude'")
add_test(NAME Svs.RejectsBadFlagValue COMMAND svs render --lat 123 -o ${svs_cli_dir}/x.png)
set_tests_properties(Svs.RejectsBadFlagValue PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "--lat: expected a number in \\[-90.0, 90.0\\], got '123'")
add_test(NAME Svs.RejectsMissingDem COMMAND svs render --dem /nonexistent/N00E000.hgt -o ${svs_cli_dir}/x.png)
set_tests_properties(Svs.RejectsMissingDem PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "svs: error: .*/nonexistent/N00E000.hgt")
add_test(NAME Svs.NamesMissingEglDisplay COMMAND ${CMAKE_COMMAND} -E env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json
  $<TARGET_FILE:svs> render -o ${svs_cli_dir}/x.png)
set_tests_properties(Svs.NamesMissingEglDisplay PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "svs: error: no EGL display for headless rendering \\(.*surfaceless")
# The window path of the program; skipped (77) without DISPLAY except on CI.
add_test(NAME Svs.RunsInAnX11Window COMMAND sh -c
  "if [ -z \"$DISPLAY\" ]; then [ \"$CI\" = true ] && exit 1; exit 77; fi; exec \"$0\" run --window --frames 10 --capture-every 0 --out-dir \"$1\""
  $<TARGET_FILE:svs> ${svs_cli_dir}/window)
set_tests_properties(Svs.RunsInAnX11Window PROPERTIES LABELS cli SKIP_RETURN_CODE 77 RESOURCE_LOCK x11_display
  PASS_REGULAR_EXPRESSION "X11 window.*frames 10 \\| p50")
# KMS errors that need no display (the qemu guest of scripts/kernel-tests.sh runs the real one).
add_test(NAME Svs.KmsRejectsBadMode COMMAND svs run --kms --mode 640x --frames 1 --out-dir ${svs_cli_dir}/kms)
set_tests_properties(Svs.KmsRejectsBadMode PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "svs: error: --mode: expected WIDTHxHEIGHT or WIDTHxHEIGHT@HZ, got '640x'")
add_test(NAME Svs.KmsNamesMissingDrmDevice COMMAND sh -c
  "if ls /dev/dri/card* >/dev/null 2>&1; then exit 77; fi; exec \"$0\" run --kms --frames 1 --out-dir \"$1\""
  $<TARGET_FILE:svs> ${svs_cli_dir}/kms)
set_tests_properties(Svs.KmsNamesMissingDrmDevice PROPERTIES LABELS cli SKIP_RETURN_CODE 77
  PASS_REGULAR_EXPRESSION "svs: error: no DRM device: no /dev/dri/card\\*")
add_test(NAME Svs.KmsExcludesWindow COMMAND svs run --kms --window --frames 1 --out-dir ${svs_cli_dir}/kms)
set_tests_properties(Svs.KmsExcludesWindow PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "exclude each other")
# docs/config.md's key table is what the program says it accepts.
add_test(NAME Svs.ConfigReferenceMatchesDocs
  COMMAND ${CMAKE_COMMAND} -DSVS=$<TARGET_FILE:svs> -DDOC=${CMAKE_SOURCE_DIR}/docs/config.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_config_doc.cmake)
set_tests_properties(Svs.ConfigReferenceMatchesDocs PROPERTIES LABELS cli)

svs_script_tests_use_cache()

# The golden tolerance as a program: scripts/kernel-tests.sh compares the KMS
# screen grabbed from the qemu guest with svs render's frame.
add_executable(svs_image_match image_match.cpp)
target_link_libraries(svs_image_match PRIVATE svs_warnings svs::display svs_openimageio)
