# Terrain LOD (issue 3): pyramid format, selector, geomorph, pager — no GL.
svs_add_test(test_lod
  SOURCES test_pyramid.cpp test_lod_selector.cpp test_tile_pager.cpp
  LIBS svs::terrain
  LABELS "terrain;lod")
target_include_directories(test_lod PRIVATE ${CMAKE_SOURCE_DIR}/tests/terrain)

# The chunked-LOD pass through real GL (headless EGL, Mesa llvmpipe).
svs_add_test(test_lod_gl
  SOURCES test_terrain_lod_pass.cpp
  LIBS svs::display svs::terrain PkgConfig::GLES
  LABELS "terrain;lod;gl")
target_include_directories(test_lod_gl PRIVATE ${CMAKE_SOURCE_DIR}/display/src ${CMAKE_SOURCE_DIR}/tests/terrain)
