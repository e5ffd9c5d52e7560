cmake_minimum_required(VERSION 3.25)
project(Sluice VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every executable in build/bin, where etc/RunFunctions finds them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SLUICE_TESTS "Build the test suite" ON)
option(SLUICE_BENCHMARKS "Build the benchmarks" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)
# Debian 12's VTK fails a bare find_package(VTK): name the components used.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonTransforms IOXML IOGeometry
             FiltersCore FiltersGeneral FiltersSources)

add_compile_options(-Wall -Wextra)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-march=x86-64-v2)
endif()

execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SLUICE_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SLUICE_GIT)
  set(SLUICE_GIT "unknown")
endif()

add_subdirectory(solver)
add_subdirectory(utilities)

if(SLUICE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SLUICE_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
