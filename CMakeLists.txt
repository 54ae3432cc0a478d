cmake_minimum_required(VERSION 3.25)
project(svs VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SVS_WERROR "Treat compiler warnings as errors" OFF)
option(SVS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SVS_BUILD_TESTS "Build the test suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake /usr/share/cmake/geographiclib)

# Warnings for our own targets only (third-party headers come in as SYSTEM).
add_library(svs_warnings INTERFACE)
target_compile_options(svs_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast
  $<$<BOOL:${SVS_WERROR}>:-Werror>)

if(SVS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLES REQUIRED IMPORTED_TARGET glesv2)
pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11)
# KMS output (display/src/platform/kms_platform.cpp): libdrm for modesetting, GBM for the buffers.
pkg_check_modules(DRM REQUIRED IMPORTED_TARGET libdrm)
pkg_check_modules(GBM REQUIRED IMPORTED_TARGET gbm)
pkg_check_modules(TIFF REQUIRED IMPORTED_TARGET libtiff-4)
find_package(glm REQUIRED)
find_package(GeographicLib REQUIRED)
# Debian 12's OpenImageIOConfig.cmake lists /usr/include/opencv4 as an include
# directory without depending on OpenCV, so its imported target fails to
# generate; link the libraries directly instead.
find_library(OIIO_LIBRARY NAMES OpenImageIO REQUIRED)
find_library(OIIO_UTIL_LIBRARY NAMES OpenImageIO_Util REQUIRED)
find_path(OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
add_library(svs_openimageio INTERFACE)
target_include_directories(svs_openimageio SYSTEM INTERFACE ${OIIO_INCLUDE_DIR})
target_link_libraries(svs_openimageio INTERFACE ${OIIO_LIBRARY} ${OIIO_UTIL_LIBRARY})
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_library(GEOTIFF_LIBRARY NAMES geotiff REQUIRED)
find_path(GEOTIFF_INCLUDE_DIR geotiff.h PATH_SUFFIXES geotiff REQUIRED)

add_subdirectory(core)
add_subdirectory(shaders)
add_subdirectory(terrain)
add_subdirectory(datalink)
add_subdirectory(symbology)
add_subdirectory(sim)
add_subdirectory(display)
add_subdirectory(app)

if(SVS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
