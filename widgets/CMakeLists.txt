# Reusable Qt widgets: plots, experiment forms, plant drawings, export helpers. One folder per
# concept (widgets/plots, widgets/forms, widgets/animation, widgets/export); everything here
# depends on core/ and Qt only, never on app/.
file(GLOB_RECURSE BPS_WIDGET_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(bps_widgets STATIC ${BPS_WIDGET_SOURCES})
set_target_properties(bps_widgets PROPERTIES AUTOMOC ON)
target_include_directories(bps_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bps_widgets
  PUBLIC bps_core Qt6::Widgets Qt6::Charts Qt6::Svg
  PRIVATE bps_warnings)
