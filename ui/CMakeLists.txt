# The desktop views and the training worker thread.
file(GLOB_RECURSE OCEANRL_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(oceanrl_ui STATIC ${OCEANRL_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
set_target_properties(oceanrl_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(oceanrl_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(oceanrl_ui PUBLIC oceanrl_core Qt6::Core Qt6::Gui Qt6::Widgets
  Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
