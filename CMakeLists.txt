cmake_minimum_required(VERSION 3.25)
project(Sluice VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every executable in build/bin, which etc/bashrc puts on PATH for a checkout.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Installed, the executables find libsluice.so relative to themselves ($ORIGIN), so an installed tree runs
# wherever it is moved; libraries from outside the system's directories (a VTK of its own) stay on the RPATH.
include(GNUInstallDirs)
set(SLUICE_INSTALL_LIBDIR ${CMAKE_INSTALL_LIBDIR}/sluice)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${SLUICE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

option(SLUICE_TESTS "Build the test suite" ON)
option(SLUICE_BENCHMARKS "Build the benchmarks" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)
# Debian 12's VTK fails a bare find_package(VTK): name the components used.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonTransforms IOXML IOGeometry
             FiltersCore FiltersGeneral FiltersSources)
# Runs over several processes (sluice -parallel): Open MPI and Zoltan, on where both are found.
find_package(MPI COMPONENTS CXX QUIET)
find_package(Zoltan CONFIG QUIET)
if(MPI_CXX_FOUND AND Zoltan_FOUND)
  set(mpiDefault ON)
else()
  set(mpiDefault OFF)
endif()
option(SLUICE_MPI "Build with MPI and Zoltan (domain decomposition, sluice -parallel)" ${mpiDefault})
if(SLUICE_MPI AND NOT (MPI_CXX_FOUND AND Zoltan_FOUND))
  message(FATAL_ERROR "SLUICE_MPI needs Open MPI and Zoltan: apt-get install libopenmpi-dev openmpi-bin libtrilinos-zoltan-dev")
endif()
message(STATUS "Sluice with MPI (-parallel): ${SLUICE_MPI}")

add_compile_options(-Wall -Wextra)
# The pair loops' `omp simd` reductions (no OpenMP runtime: TBB runs the threads). Sluice neither reads errno
# nor traps floating-point exceptions; assuming so lets GCC turn the branches of a pair's arithmetic (the
# limiter, sqrt) into selects, without which those loops do not vectorise. Results stay IEEE arithmetic.
add_compile_options(-fopenmp-simd -fno-math-errno -fno-trapping-math)
# A vectorised sum over a row must group its pairs by their place in the row, not by where the row lies in memory:
# no iterations peeled, and no loop versions, for alignment (AVX2's unaligned loads cost the same). Otherwise a
# particle's sums would change in the last bit with the layout of the neighbour list, which differs from process
# to process in a decomposed run.
add_compile_options(--param=vect-max-peeling-for-alignment=0 --param=vect-max-version-for-alignment-checks=0)
# The instruction set of a Release build: AVX2 and FMA by default (the pair loops gain from both); a binary to run
# elsewhere, a Debian package, names a baseline such as x86-64-v2.
set(SLUICE_MARCH x86-64-v3 CACHE STRING "-march of a Release build (native, x86-64-v2, x86-64-v3, ...)")
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-march=${SLUICE_MARCH})
endif()

# The libraries' headers that nearly every file includes, parsed once per target rather than once per file:
# parsing them was most of a test file's compile time.
set(SLUICE_PRECOMPILED <vector> <string> <filesystem> <map> <Eigen/Core> <Eigen/Geometry> <fmt/format.h>
    <tbb/parallel_for.h> <tbb/parallel_reduce.h> <yaml-cpp/yaml.h>)

add_subdirectory(solver)
add_subdirectory(utilities)

if(SLUICE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SLUICE_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# cmake --install build --prefix P: OpenFOAM's layout in FHS places. The applications in P/bin, the library they
# link in P/lib/sluice (private: nothing else links it), and P/share/sluice/{etc,tutorials}, where etc/bashrc
# finds the rest from its own location. Tests and benchmarks are not installed.
install(TARGETS sluiceSolver sluiceParticles sluicePostProcess sluiceListTimes RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS sluice LIBRARY DESTINATION ${SLUICE_INSTALL_LIBDIR})
install(FILES etc/bashrc etc/RunFunctions DESTINATION ${CMAKE_INSTALL_DATADIR}/sluice/etc)
# The tutorials as committed: a run's output in the source tree (time directories, .pvd, logs) stays behind.
install(DIRECTORY tutorials/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sluice/tutorials USE_SOURCE_PERMISSIONS
        REGEX "/tutorials/[^/]+/([0-9][^/]*|particles\\.pvd.*|log\\..*|postProcessing)$" EXCLUDE)

# A Debian package of the installed tree: cpack -G DEB in build/. The runtime dependencies are read off the
# shared libraries by dpkg-shlibdeps (libyaml-cpp, libtbb, libvtk9, libfmt, ...).
set(CPACK_PACKAGE_NAME sluice)
set(CPACK_PACKAGE_VENDOR "Sluice developers")
set(CPACK_PACKAGE_CONTACT "Sluice developers <sluice@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "SPH solver for free-surface and internal flows (Riemann WCSPH)")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "Sluice developers <sluice@example.org>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_BINARY_DIR}/solver)
include(CPack)
