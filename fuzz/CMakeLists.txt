# libFuzzer targets (configure with -DOCEANRL_FUZZ=ON and clang; see packaging/fuzz.sh).
# The whole tree is compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists); only these executables link libFuzzer's main.
add_library(oceanrl_fuzz_inputs STATIC FuzzInputs.cpp ${PROJECT_SOURCE_DIR}/app/Args.cpp
  ${PROJECT_SOURCE_DIR}/app/CommonOptions.cpp)
target_include_directories(oceanrl_fuzz_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(oceanrl_fuzz_inputs PUBLIC oceanrl_core PRIVATE PkgConfig::NETCDF_CXX4)

if(OCEANRL_FUZZ)
  foreach(target netcdf policy config study cli)
    set(input_netcdf netcdfInput)
    set(input_policy policyInput)
    set(input_config configInput)
    set(input_study studyInput)
    set(input_cli commandLineInput)
    add_executable(fuzz_${target} fuzz_target.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE OCEANRL_FUZZ_INPUT=${input_${target}})
    target_link_libraries(fuzz_${target} PRIVATE oceanrl_fuzz_inputs)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
