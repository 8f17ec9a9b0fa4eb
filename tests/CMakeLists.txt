# Every tests/**/*_test.cpp is one QtTest executable run by CTest; the test name is the path
# below tests/ with '/' replaced by '.', e.g. core.plants.cart_pole_test.
set(CMAKE_AUTOMOC ON)

file(GLOB BPS_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(bps_test_support STATIC ${BPS_TEST_SUPPORT_SOURCES})
target_include_directories(bps_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bps_test_support PUBLIC bps_core Qt6::Core Qt6::Test PRIVATE bps_warnings)

file(GLOB_RECURSE BPS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The MPI test (tests/app/bps_mpi_test.cpp) runs bps under mpirun: only with MPI.
if(NOT BPS_HAVE_MPI)
  list(FILTER BPS_TEST_SOURCES EXCLUDE REGEX "/app/bps_mpi_test\\.cpp$")
endif()
foreach(source ${BPS_TEST_SOURCES})
  file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "\\.cpp$" "" stem ${relative})
  string(REPLACE "/" "." test_name ${stem})
  string(REPLACE "/" "_" target_name ${stem})
  add_executable(${target_name} ${source})
  target_link_libraries(${target_name} PRIVATE bps_test_support bps_warnings)
  # GUI tests: tests/widgets/** drive the widget library, tests/app/workbench/** the application.
  if(relative MATCHES "^widgets/")
    target_link_libraries(${target_name} PRIVATE bps_widgets)
  elseif(relative MATCHES "^app/workbench/")
    target_link_libraries(${target_name} PRIVATE bps_workbench_lib)
    # The scripted-mode tests run the real executable; the figure tests also compare with bps.
    add_dependencies(${target_name} bps-workbench bps)
    target_compile_definitions(${target_name} PRIVATE
                               BPS_WORKBENCH_PATH="$<TARGET_FILE:bps-workbench>"
                               BPS_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations")
  endif()
  # Tests that drive the command line find it here; committed test data (tests/data) there.
  target_compile_definitions(${target_name} PRIVATE BPS_CLI_PATH="$<TARGET_FILE:bps>"
                             BPS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_test(NAME ${test_name} COMMAND ${target_name})
  set_tests_properties(${test_name} PROPERTIES TIMEOUT 900
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()

# The command-line tests (tests/app) run the built bps executable, so build it first; they use
# moc for their test class (set per target, so this works with or without CMAKE_AUTOMOC).
file(GLOB BPS_APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp)
if(NOT BPS_HAVE_MPI)
  list(FILTER BPS_APP_TEST_SOURCES EXCLUDE REGEX "/bps_mpi_test\\.cpp$")
endif()
foreach(source ${BPS_APP_TEST_SOURCES})
  get_filename_component(stem ${source} NAME_WE)
  add_dependencies(app_${stem} bps)
  set_target_properties(app_${stem} PROPERTIES AUTOMOC ON)
endforeach()

if(BPS_HAVE_MPI)
  target_compile_definitions(app_bps_mpi_test PRIVATE BPS_MPIRUN_PATH="${MPIEXEC_EXECUTABLE}")
endif()
# The MPI mover's blocks and packing are plain C++: tested with or without MPI (its MPI part is
# compiled out here, as BPS_HAVE_MPI is not defined for the test).
target_sources(app_mpi_particle_mover_test PRIVATE
               ${PROJECT_SOURCE_DIR}/app/bps/mpi_particle_mover.cpp)
target_include_directories(app_mpi_particle_mover_test PRIVATE ${PROJECT_SOURCE_DIR}/app/bps)

# The CI check that every CMake package the build found is installed by .ci/install-dependencies
# (through Depends, not Recommends). It asks dpkg and apt-cache, so it exists on Debian only.
find_program(BPS_DPKG dpkg)
find_program(BPS_APT_CACHE apt-cache)
if(BPS_DPKG AND BPS_APT_CACHE)
  add_test(NAME ci.check_cmake_packages_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/check_cmake_packages_test.sh
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
endif()

# The libFuzzer target for the link decoder (clang only).
add_subdirectory(fuzz)

# The portable device core's check (core/CMakeLists.txt, bps_device_portable): a plain C++
# program built like a lab's target (-fno-exceptions -fno-rtti, no Qt, no bps_core) that runs a
# DeviceCore through a handshake, enable, homing and an episode against a small HAL, and fails
# if anything allocates after the core is constructed.
add_executable(device_portable_check core/link/device/device_portable_check.cpp)
set_target_properties(device_portable_check PROPERTIES AUTOMOC OFF)
target_link_libraries(device_portable_check PRIVATE bps_device_portable bps_warnings)
add_test(NAME core.link.device_portable_check COMMAND device_portable_check)
set_tests_properties(core.link.device_portable_check PROPERTIES TIMEOUT 120)

# The emulator's safety tests (tests/app/emulator) run bps-pantograph-emulator as a child
# process and talk to it over UDP and a pseudo-terminal with their own small client.
file(GLOB BPS_EMULATOR_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/app/emulator/*_test.cpp)
file(GLOB BPS_EMULATOR_TEST_SUPPORT CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/app/emulator/emulator_*.cpp)
list(FILTER BPS_EMULATOR_TEST_SUPPORT EXCLUDE REGEX "_test\\.cpp$")
foreach(source ${BPS_EMULATOR_TEST_SOURCES})
  get_filename_component(stem ${source} NAME_WE)
  target_sources(app_emulator_${stem} PRIVATE ${BPS_EMULATOR_TEST_SUPPORT})
  add_dependencies(app_emulator_${stem} bps-pantograph-emulator)
  target_compile_definitions(app_emulator_${stem} PRIVATE
                             BPS_EMULATOR_PATH="$<TARGET_FILE:bps-pantograph-emulator>")
endforeach()

# The hardware session's end-to-end tests (tests/app/hw_*_test.cpp) run `bps hw` against the
# emulator as a child process, with the emulator tests' process wrapper.
file(GLOB BPS_HW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/hw_*_test.cpp)
foreach(source ${BPS_HW_TEST_SOURCES})
  get_filename_component(stem ${source} NAME_WE)
  target_sources(app_${stem} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app/emulator/emulator_process.cpp)
  add_dependencies(app_${stem} bps-pantograph-emulator)
  target_compile_definitions(app_${stem} PRIVATE
                             BPS_EMULATOR_PATH="$<TARGET_FILE:bps-pantograph-emulator>")
endforeach()

# The workbench's hardware session test runs the emulator as a child process.
add_dependencies(app_workbench_hardware_session_test bps-pantograph-emulator)
target_compile_definitions(app_workbench_hardware_session_test PRIVATE
                           BPS_EMULATOR_PATH="$<TARGET_FILE:bps-pantograph-emulator>")

# The ballbot's generated equations are current: the generator (Debian's python3-sympy) run
# into the build tree must reproduce the committed core/plants/ballbot/ballbot_equations.inc.
add_test(NAME core.plants.ballbot_equations_current
         COMMAND bash -c "/usr/bin/python3 \"$0\" \"$1\" && cmp \"$1\" \"$2\" || { echo 'core/plants/ballbot/ballbot_equations.inc is stale: run core/plants/ballbot/generate_ballbot_equations.py' >&2; exit 1; }"
                 ${PROJECT_SOURCE_DIR}/core/plants/ballbot/generate_ballbot_equations.py
                 ${PROJECT_BINARY_DIR}/ballbot_equations_check.inc
                 ${PROJECT_SOURCE_DIR}/core/plants/ballbot/ballbot_equations.inc)
set_tests_properties(core.plants.ballbot_equations_current PROPERTIES TIMEOUT 300)
