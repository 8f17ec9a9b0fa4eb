# bps-pantograph-emulator: the device core (core/link/device) run against a simulated pantograph
# in real time at 1 kHz, over UDP, a pseudo-terminal or a serial line, with fault injection.
file(GLOB BPS_EMULATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bps-pantograph-emulator ${BPS_EMULATOR_SOURCES})
target_link_libraries(bps-pantograph-emulator PRIVATE bps_core bps_warnings)
