# SPDX-License-Identifier: GPL-3.0-or-later
find_package(benchmark REQUIRED)
file(GLOB OCEANRL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${OCEANRL_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE oceanrl_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE OCEANRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The large-file benchmark writes its NetCDF input itself.
target_link_libraries(bench_large_file PRIVATE PkgConfig::NETCDF_CXX4)
