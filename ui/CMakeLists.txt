# SPDX-License-Identifier: GPL-3.0-or-later
# The desktop views and the training worker thread.
# Qt6 Svg (Debian: qt6-svg-dev) writes the SVG exports of the map and the plots.
find_package(Qt6 REQUIRED COMPONENTS Svg)
file(GLOB OCEANRL_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/map/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/map/*.h)
add_library(oceanrl_ui STATIC ${OCEANRL_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
set_target_properties(oceanrl_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(oceanrl_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(oceanrl_ui PUBLIC oceanrl_core Qt6::Core Qt6::Gui Qt6::Widgets
  Qt6::PrintSupport Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)
# Where to look for the bundled data when running from a build tree.
target_compile_definitions(oceanrl_ui PRIVATE OCEANRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# App throughput harness: training speed in the app vs headless, update rate, event-loop stall.
add_executable(oceanrl_app_throughput ${CMAKE_CURRENT_SOURCE_DIR}/bench/app_throughput.cpp)
target_link_libraries(oceanrl_app_throughput PRIVATE oceanrl_ui Qt6::Test)
