# The core library: plants, policies, rewards, filters, samplers, experiments.
# No Qt here (STYLE.md): Eigen, Boost and nlohmann-json only.
file(GLOB_RECURSE BPS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The presets in resources/presets/ are compiled into the library as strings.
file(GLOB BPS_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
set(BPS_PRESET_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/preset_data.cpp)
# The file list crosses the command line with '|' between names (a ';' would split it).
string(REPLACE ";" "|" BPS_PRESET_LIST "${BPS_PRESET_FILES}")
add_custom_command(
  OUTPUT ${BPS_PRESET_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${BPS_PRESET_SOURCE} -DINPUTS=${BPS_PRESET_LIST}
          -P ${PROJECT_SOURCE_DIR}/core/experiment/presets/embed_presets.cmake
  DEPENDS ${BPS_PRESET_FILES} ${PROJECT_SOURCE_DIR}/core/experiment/presets/embed_presets.cmake
  COMMENT "Embedding experiment presets"
  VERBATIM)

# Hot loops over particles and lanes: -O3 vectorises them (measured with `bps bench`).
set_source_files_properties(
  plants/cart_pole.cpp filters/particle_filter.cpp filters/resampling.cpp
  rewards/quadratic_reward.cpp
  PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release,RelWithDebInfo>:-O3>")
# The ballbot's Cholesky solve takes square roots of positive pivots: without errno, sqrt is one
# instruction that vectorises across particles (nothing reads errno).
set_source_files_properties(plants/ballbot/ballbot.cpp PROPERTIES COMPILE_OPTIONS
  "$<$<CONFIG:Release,RelWithDebInfo>:-O3;-fno-math-errno>")

add_library(bps_core STATIC ${BPS_CORE_SOURCES} ${BPS_PRESET_SOURCE})
target_include_directories(bps_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bps_core
  PUBLIC Eigen3::Eigen Boost::headers
  PRIVATE nlohmann_json::nlohmann_json bps_warnings)

# The device core on its own, as a lab would build it for its real-time target (issue 15,
# point 3): the protocol, the device core and exactly the core sources they need, compiled with
# -fno-exceptions -fno-rtti, so that anything the device side must not use fails to build here.
# The same sources are in bps_core: never link both into one executable (duplicate symbols).
# tests/CMakeLists.txt runs a DeviceCore built from it (core.link.device_portable_check).
file(GLOB BPS_DEVICE_PORTABLE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/link/protocol/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/link/device/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/plants/pantograph/*.cpp)
list(APPEND BPS_DEVICE_PORTABLE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/rollout/plant.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/rollout/random.cpp)
add_library(bps_device_portable STATIC ${BPS_DEVICE_PORTABLE_SOURCES})
target_include_directories(bps_device_portable PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(bps_device_portable PUBLIC -fno-exceptions -fno-rtti)
target_link_libraries(bps_device_portable PUBLIC Eigen3::Eigen Boost::headers
                      PRIVATE bps_warnings)
