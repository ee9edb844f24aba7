# The `oceanrl` executable: headless subcommands, or the desktop window with no arguments.
file(GLOB OCEANRL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(oceanrl ${OCEANRL_APP_SOURCES})
target_include_directories(oceanrl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(oceanrl PRIVATE oceanrl_core oceanrl_ui)
target_compile_definitions(oceanrl PRIVATE OCEANRL_VERSION="${PROJECT_VERSION}"
  OCEANRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS oceanrl RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION share/oceanrl/data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/sweeps/ DESTINATION share/oceanrl/sweeps)
