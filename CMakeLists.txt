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

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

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
