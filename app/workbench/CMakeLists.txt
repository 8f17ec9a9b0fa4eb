# bps-workbench: the Qt desktop application. Everything but main.cpp is the library
# bps_workbench_lib, so that the GUI tests (tests/app/workbench) drive the very same classes.
file(GLOB BPS_WORKBENCH_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM BPS_WORKBENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(bps_workbench_lib STATIC ${BPS_WORKBENCH_SOURCES})
set_target_properties(bps_workbench_lib PROPERTIES AUTOMOC ON)
target_include_directories(bps_workbench_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bps_workbench_lib PUBLIC bps_widgets PRIVATE bps_warnings)
target_compile_definitions(bps_workbench_lib PUBLIC BPS_VERSION="${PROJECT_VERSION}")

# The icons live in the executable: a static library's resources would need Q_INIT_RESOURCE.
qt_add_executable(bps-workbench main.cpp ${PROJECT_SOURCE_DIR}/resources/workbench.qrc)
set_target_properties(bps-workbench PROPERTIES AUTORCC ON)
target_link_libraries(bps-workbench PRIVATE bps_workbench_lib bps_warnings)

# English and Turkish: translations/*.ts compiled to .qm and embedded in the library as
# :/i18n/bps_<lang>.qm (the tests load them too). `cmake --build ... --target update_translations`
# runs lupdate over app/workbench, widgets/, the option schema's strings in core/ and the
# figure catalogue's titles.
file(GLOB BPS_TS_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/*.ts)
file(GLOB_RECURSE BPS_TRANSLATED_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
     ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h
     # The option schema's labels and tooltips (QT_TRANSLATE_NOOP("OptionSchema", ...) in core/).
     ${PROJECT_SOURCE_DIR}/core/experiment/*.cpp
     # The thesis figures' titles (QT_TRANSLATE_NOOP("FigureCatalog", ...)).
     ${PROJECT_SOURCE_DIR}/core/figures/figure_catalog.cpp)
qt_add_translations(bps_workbench_lib
  TS_FILES ${BPS_TS_FILES}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none
  SOURCES ${BPS_TRANSLATED_SOURCES})
