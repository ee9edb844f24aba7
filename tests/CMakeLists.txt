# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)

# Core tests link only the engine: no Qt at all.
file(GLOB OCEANRL_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(oceanrl_core_tests ${OCEANRL_CORE_TEST_SOURCES})
target_link_libraries(oceanrl_core_tests PRIVATE oceanrl_core GTest::gtest GTest::gtest_main)
target_compile_definitions(oceanrl_core_tests PRIVATE
  OCEANRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(oceanrl_core_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

# Command-line tests run the real executable as a user would (with its pictures: GUI builds).
file(GLOB OCEANRL_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(OCEANRL_CLI_TEST_SOURCES AND OCEANRL_GUI)
  add_executable(oceanrl_cli_tests ${OCEANRL_CLI_TEST_SOURCES})
  target_link_libraries(oceanrl_cli_tests PRIVATE oceanrl_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(oceanrl_cli_tests PRIVATE
    OCEANRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OCEANRL_EXE="$<TARGET_FILE:oceanrl>")
  add_dependencies(oceanrl_cli_tests oceanrl)
  gtest_discover_tests(oceanrl_cli_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
    PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()

# UI tests run offscreen.
file(GLOB OCEANRL_UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
if(OCEANRL_UI_TEST_SOURCES AND OCEANRL_GUI)
  add_executable(oceanrl_ui_tests ${OCEANRL_UI_TEST_SOURCES})
  target_link_libraries(oceanrl_ui_tests PRIVATE oceanrl_ui Qt6::Test GTest::gtest)
  target_compile_definitions(oceanrl_ui_tests PRIVATE
    OCEANRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OCEANRL_EXE="$<TARGET_FILE:oceanrl>")
  add_dependencies(oceanrl_ui_tests oceanrl)  # test_continue.cpp compares with the CLI
  gtest_discover_tests(oceanrl_ui_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
    PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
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
