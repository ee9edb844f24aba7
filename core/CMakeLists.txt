# SPDX-License-Identifier: GPL-3.0-or-later
# The engine: data, physics, learning, planning and files. No Qt Widgets, no display.
file(GLOB_RECURSE OCEANRL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oceanrl_core STATIC ${OCEANRL_CORE_SOURCES})
target_include_directories(oceanrl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# HDF5 itself (under netCDF-4) only to silence its per-thread error printing (NcVariable.cpp).
pkg_search_module(OCEANRL_HDF5 REQUIRED IMPORTED_TARGET hdf5 hdf5-serial)
target_link_libraries(oceanrl_core
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::NETCDF_CXX4 PkgConfig::OCEANRL_HDF5 PkgConfig::LIBCRYPTO GDAL::GDAL)
# The version in the marker of the folders oceanrl writes and in policy files.
target_compile_definitions(oceanrl_core PRIVATE OCEANRL_VERSION="${PROJECT_VERSION}")
# Where the bundled files are: a configured source, so that a new prefix compiles that one
# file again (a per-file definition would change the target's flags and rebuild them all).
configure_file(ocean/BuildPlaces.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/BuildPlaces.cpp @ONLY)
target_sources(oceanrl_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/BuildPlaces.cpp)
if(NOT OCEANRL_VECTOR_CLONES)
  set_property(SOURCE rl/Trainer.cpp APPEND PROPERTY COMPILE_DEFINITIONS OCEANRL_NO_VECTOR_CLONES)
endif()
