find_package(GTest REQUIRED)
include(GoogleTest)

get_filename_component(SVS_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)

add_library(svs_test_common INTERFACE)
target_include_directories(svs_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_compile_definitions(svs_test_common INTERFACE
  SVS_SHARED_DATA_DIR="${SVS_SHARED_DATA_DIR}"
  SVS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(svs_test_common INTERFACE GTest::gtest GTest::gtest_main svs_warnings)

# One terrain cache for the suite (terrain.mesh = lod builds a DEM's pyramid
# there on first use): each DEM is prepped once per build tree, not once per
# test, and nothing is written under the user's ~/.cache.
set(SVS_TEST_CACHE_DIR "${CMAKE_BINARY_DIR}/terrain-cache")

# svs_add_test(name SOURCES ... LIBS ...) — one gtest binary, tests discovered by ctest.
# RESOURCE_LOCK name: its tests never run beside others holding the same lock.
function(svs_add_test name)
  cmake_parse_arguments(T "" "RESOURCE_LOCK" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE svs_test_common ${T_LIBS})
  set(lock)
  if(T_RESOURCE_LOCK)
    set(lock RESOURCE_LOCK ${T_RESOURCE_LOCK})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "SVS_CACHE_DIR=${SVS_TEST_CACHE_DIR}" ${lock})
endfunction()

# The same cache for the script tests (add_test) of the calling folder: call
# at the end of a tests/ CMakeLists that has them.
function(svs_script_tests_use_cache)
  get_property(script_tests DIRECTORY PROPERTY TESTS)
  if(script_tests)
    set_property(TEST ${script_tests} APPEND PROPERTY ENVIRONMENT "SVS_CACHE_DIR=${SVS_TEST_CACHE_DIR}")
  endif()
endfunction()

add_subdirectory(terrain)
add_subdirectory(lod)
add_subdirectory(datalink)
add_subdirectory(fuzz)
add_subdirectory(symbology)
add_subdirectory(sim)
add_subdirectory(display)
add_subdirectory(app)
add_subdirectory(replay)
add_subdirectory(bench)

