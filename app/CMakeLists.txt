# SPDX-License-Identifier: GPL-3.0-or-later
# The `oceanrl` executable: headless subcommands, or the desktop window with no arguments.
file(GLOB OCEANRL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Pictures.h has two implementations: with Qt (the window, `render`, plots via ui/) or without.
if(OCEANRL_GUI)
  list(REMOVE_ITEM OCEANRL_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/Pictures_none.cpp)
else()
  list(REMOVE_ITEM OCEANRL_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/Pictures_qt.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cmd_gui.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_render.cpp)
endif()
add_executable(oceanrl ${OCEANRL_APP_SOURCES})
target_include_directories(oceanrl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(oceanrl PRIVATE oceanrl_core $<$<BOOL:${OCEANRL_GUI}>:oceanrl_ui>)
target_compile_definitions(oceanrl PRIVATE OCEANRL_VERSION="${PROJECT_VERSION}"
  OCEANRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS oceanrl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
