# Vocabulary types shared by modules that may not depend on each other
# (terrain and datalink both stand alone): Result/Error and the clock.
add_library(svs_core INTERFACE)
add_library(svs::core ALIAS svs_core)
target_include_directories(svs_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(svs_core INTERFACE cxx_std_20)
