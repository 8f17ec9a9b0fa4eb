cmake_minimum_required(VERSION 3.25)
project(BayesianPolicySearch VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "A workbench for Bayesian policy search by MCMC")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -O2 for the project; the few numeric kernels that need the vectoriser's full cost model ask
# for -O3 themselves (core/CMakeLists.txt). A global -O3 trips GCC 12's false -Wrestrict in
# std::string (GCC bug 105329), which -Werror would turn into a failed build.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")

option(BPS_BUILD_TESTS "Build the test suite" ON)
# MPI (issue 13): `mpirun -np R bps run FILE` spreads a tempered SMC run's moves over R ranks
# (app/bps/mpi_*.cpp). Optional: without it (not found, or OFF) bps runs on one process.
option(BPS_WITH_MPI "Build bps with MPI (OpenMPI's C API) when it is found" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

if(BPS_WITH_MPI)
  # FindMPI's C component checks its library with the C compiler (bps calls the C API from C++).
  enable_language(C)
  find_package(MPI QUIET COMPONENTS C)
endif()
if(BPS_WITH_MPI AND MPI_C_FOUND)
  set(BPS_HAVE_MPI ON)
  message(STATUS "MPI ${MPI_C_VERSION} found: bps runs tempered SMC across ranks under mpirun")
else()
  set(BPS_HAVE_MPI OFF)
  message(STATUS "MPI not used (BPS_WITH_MPI=${BPS_WITH_MPI}, found: ${MPI_C_FOUND}): "
                 "bps runs on one process")
endif()

# Warnings apply to the project's own targets only.
add_library(bps_warnings INTERFACE)
target_compile_options(bps_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Qt for the GUI (widgets/, app/workbench) and the tests; core/ never links it.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Svg Test LinguistTools)
qt_standard_project_setup()

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)

if(BPS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
