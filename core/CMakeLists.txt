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
# Where the bundled files are (ocean/DataFiles.cpp alone: a new prefix recompiles one file).
set_source_files_properties(ocean/DataFiles.cpp PROPERTIES COMPILE_DEFINITIONS
  "OCEANRL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";OCEANRL_INSTALL_DATADIR=\"${OCEANRL_INSTALL_DATADIR}\"")
if(NOT OCEANRL_VECTOR_CLONES)
  set_property(SOURCE rl/Trainer.cpp APPEND PROPERTY COMPILE_DEFINITIONS OCEANRL_NO_VECTOR_CLONES)
endif()
