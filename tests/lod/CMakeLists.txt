# Terrain LOD (issue 3): pyramid format, selector, geomorph, pager — no GL.
svs_add_test(test_lod
  SOURCES test_pyramid.cpp test_lod_selector.cpp test_tile_pager.cpp test_regions.cpp
  LIBS svs::terrain
  LABELS "terrain;lod")
target_include_directories(test_lod PRIVATE ${CMAKE_SOURCE_DIR}/tests/terrain)

# The chunked-LOD pass through real GL (headless EGL, Mesa llvmpipe).
svs_add_test(test_lod_gl
  SOURCES test_terrain_lod_pass.cpp
  LIBS svs::display svs::terrain PkgConfig::GLES
  LABELS "terrain;lod;gl")
target_include_directories(test_lod_gl PRIVATE ${CMAKE_SOURCE_DIR}/display/src ${CMAKE_SOURCE_DIR}/tests/terrain)

# `svs prep` end to end: build, then a rerun that does nothing (77: no shared data here).
add_test(NAME Svs.PrepRerunOnUnchangedInputIsANoOp COMMAND sh -c
  "[ -f \"$1\" ] || { [ \"$CI\" = true ] && exit 1; exit 77; }; \"$0\" prep -q \"$1\" -o \"$2\" --force && \"$0\" prep -q \"$1\" -o \"$2\""
  $<TARGET_FILE:svs> ${SVS_SHARED_DATA_DIR}/dem/N22W160.hgt ${CMAKE_CURRENT_BINARY_DIR}/kauai.svsp)
set_tests_properties(Svs.PrepRerunOnUnchangedInputIsANoOp PROPERTIES LABELS "cli;lod" SKIP_RETURN_CODE 77
  PASS_REGULAR_EXPRESSION "prep: 1944 tiles in 7 levels.*\nprep: .*kauai.svsp is up to date \\(1944 tiles")

svs_script_tests_use_cache()
