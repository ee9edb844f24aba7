# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per folder: its sources, libraries and, with RUNS_CLI, the path of the
# real executable (and an offscreen Qt platform for the pictures it draws).
function(oceanrl_add_tests name folder)
  cmake_parse_arguments(T "RUNS_CLI" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${T_LIBS})
  target_compile_definitions(${name} PRIVATE OCEANRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(properties "")
  if(T_RUNS_CLI)
    target_compile_definitions(${name} PRIVATE OCEANRL_EXE="$<TARGET_FILE:oceanrl>")
    add_dependencies(${name} oceanrl)
    set(properties PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES ${properties})
endfunction()

# HDF5's C API, for the tests that make hostile netCDF-4 files (tests/support/HostileFiles.h).
pkg_search_module(OCEANRL_TEST_HDF5 REQUIRED IMPORTED_TARGET hdf5 hdf5-serial)

# Core tests link only the engine: no Qt at all.
oceanrl_add_tests(oceanrl_core_tests core LIBS oceanrl_core GTest::gtest GTest::gtest_main
  PkgConfig::OCEANRL_TEST_HDF5 GDAL::GDAL)
if(OCEANRL_GUI)
  # Command-line tests run the real executable as a user would (with its pictures).
  oceanrl_add_tests(oceanrl_cli_tests cli RUNS_CLI
    LIBS oceanrl_core GTest::gtest GTest::gtest_main PkgConfig::OCEANRL_TEST_HDF5 GDAL::GDAL)
  # UI tests run offscreen; test_continue.cpp compares the app with the CLI.
  oceanrl_add_tests(oceanrl_ui_tests ui RUNS_CLI LIBS oceanrl_ui Qt6::Test GTest::gtest
    PkgConfig::OCEANRL_TEST_HDF5)
endif()

# The cluster scripts of packaging/ run as their schedulers would run them, then merged.
foreach(mode slurm pbs parallel)
  add_test(NAME JobArrays.${mode}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/job_arrays.sh ${mode} $<TARGET_FILE:oceanrl>
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(JobArrays.${mode} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()

# The installable files (desktop entry, AppStream, MIME type, completion) and the build
# without Qt.
add_subdirectory(packaging)
# Inputs the fuzz targets (fuzz/) once crashed on, fed to the same entry points.
add_executable(oceanrl_fuzz_regression_tests fuzz-regressions/test_fuzz_regressions.cpp)
target_link_libraries(oceanrl_fuzz_regression_tests PRIVATE oceanrl_fuzz_inputs GTest::gtest
  GTest::gtest_main)
target_compile_definitions(oceanrl_fuzz_regression_tests PRIVATE
  OCEANRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(oceanrl_fuzz_regression_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
