# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (configure with -DOCEANRL_FUZZ=ON and clang; see packaging/fuzz.sh).
# The whole tree is compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists); only these executables link libFuzzer's main.
add_library(oceanrl_fuzz_inputs STATIC FuzzInputs.cpp ${PROJECT_SOURCE_DIR}/app/Args.cpp
  ${PROJECT_SOURCE_DIR}/app/CommonOptions.cpp)
target_include_directories(oceanrl_fuzz_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(oceanrl_fuzz_inputs PUBLIC oceanrl_core PRIVATE PkgConfig::NETCDF_CXX4)

if(OCEANRL_FUZZ)
  # target|entry point|format (1 = netCDF-3 inputs only, 2 = netCDF-4/HDF5 only, 0 = any)
  set(OCEANRL_FUZZ_TARGETS
    "netcdf|netcdfInput|1" "netcdf_hdf5|netcdfInput|2"
    "policy|policyInput|1" "policy_hdf5|policyInput|2"
    "config|configInput|0" "study|studyInput|0" "cli|commandLineInput|0")
  foreach(spec ${OCEANRL_FUZZ_TARGETS})
    string(REPLACE "|" ";" spec "${spec}")
    list(GET spec 0 target)
    list(GET spec 1 input)
    list(GET spec 2 format)
    add_executable(fuzz_${target} fuzz_target.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE OCEANRL_FUZZ_INPUT=${input}
      OCEANRL_FUZZ_FORMAT=${format})
    target_link_libraries(fuzz_${target} PRIVATE oceanrl_fuzz_inputs)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
