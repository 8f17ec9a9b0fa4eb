# bps: the headless command line. One source file per subcommand (app/bps/*_command.cpp) plus
# small shared helpers; see app/bps/main.cpp.
file(GLOB BPS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bps/*.cpp)
add_executable(bps ${BPS_CLI_SOURCES})
# nlohmann-json is a private dependency of bps_core, so bps links it itself (summary.json).
target_link_libraries(bps PRIVATE bps_core nlohmann_json::nlohmann_json bps_warnings)
target_compile_definitions(bps PRIVATE BPS_VERSION="${PROJECT_VERSION}")
if(BPS_HAVE_MPI)
  # The MPI mover and session (app/bps/mpi_*.cpp); core/ never sees MPI.
  target_link_libraries(bps PRIVATE MPI::MPI_C)
  # mpi.h under a C++ compiler pulls in the removed C++ bindings unless told not to: bps
  # calls the C API only.
  target_compile_definitions(bps PRIVATE BPS_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()

add_subdirectory(workbench)
add_subdirectory(emulator)
