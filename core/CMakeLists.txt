# The engine: data, physics, learning, planning and files. No Qt Widgets, no display.
file(GLOB_RECURSE OCEANRL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oceanrl_core STATIC ${OCEANRL_CORE_SOURCES})
target_include_directories(oceanrl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(oceanrl_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::NETCDF_CXX4)
