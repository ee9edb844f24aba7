# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(oceanrl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OCEANRL_BUILD_TESTS "Build the test suite" ON)
option(OCEANRL_BUILD_BENCH "Build the benchmarks" ON)
option(OCEANRL_GUI "Build the desktop app, `render` and the plots (Qt 6, QCustomPlot)" ON)
option(OCEANRL_INSTALL_DATA "Install the bundled data files (install component `data`)" ON)
include(GNUInstallDirs)
# Where an installed oceanrl finds its bundled data (data/) and study presets (sweeps/).
set(OCEANRL_INSTALL_DATADIR "${CMAKE_INSTALL_FULL_DATADIR}/oceanrl")
option(OCEANRL_SANITIZE "Build with AddressSanitizer and UBSan (halts on the first report)" OFF)
option(OCEANRL_TSAN "Build with ThreadSanitizer" OFF)
option(OCEANRL_VECTOR_CLONES "Compile the training loop for AVX2 and AVX-512 as well" ON)
option(OCEANRL_FUZZ "Build the libFuzzer targets in fuzz/ (clang; ASan and UBSan)" OFF)

if(OCEANRL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
if(OCEANRL_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(OCEANRL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
add_compile_options(-Wall -Wextra)
# A seed gives the same numbers on every processor: the training loop is also compiled for
# AVX2 and AVX-512 (core/rl/Trainer.cpp), and a multiply and an add fused into one rounding
# there would give other results than the baseline x86-64 code.
add_compile_options(-ffp-contract=off)

find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF_CXX4 REQUIRED IMPORTED_TARGET netcdf-cxx4)
pkg_check_modules(LIBCRYPTO REQUIRED IMPORTED_TARGET libcrypto)
find_package(nlohmann_json 3.10 REQUIRED)
# No-go polygons (GeoJSON, KML, GeoPackage, Shapefile) and paths to check are read by GDAL/OGR.
find_package(GDAL CONFIG REQUIRED)
find_package(Threads REQUIRED)
if(OCEANRL_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Test)
  find_package(QCustomPlotQt6 REQUIRED)
endif()

add_subdirectory(core)
if(OCEANRL_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
include(packaging/Install.cmake)
if(OCEANRL_BUILD_TESTS OR OCEANRL_FUZZ)
  add_subdirectory(fuzz)
endif()

if(OCEANRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OCEANRL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
