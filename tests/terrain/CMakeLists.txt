svs_add_test(test_terrain
  SOURCES
    test_geodesy.cpp
    test_hgt_reader.cpp
    test_geotiff_reader.cpp
    test_malformed_files.cpp
    test_input_sanity.cpp
    test_void_fill.cpp
    test_procedural.cpp
    test_grid_mesh.cpp
    test_reader_fuzz.cpp
    test_mosaic.cpp
    test_terrain_rgb.cpp
    test_simplify.cpp
    test_runways.cpp
  LIBS svs::terrain
  LABELS terrain)

svs_script_tests_use_cache()
