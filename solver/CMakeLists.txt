# Shared: effects and function objects register themselves from static objects, which a shared library runs at
# load; a new one is a new file in its folder, and no list here.
file(GLOB EFFECTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.cpp)
file(GLOB FUNCTIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/functions/*.cpp)
add_library(sluice SHARED
  case/Arguments.cpp
  case/CaseFiles.cpp
  case/Dict.cpp
  case/TimeTable.cpp
  core/BodyLoads.cpp
  core/Simulation.cpp
  ${EFFECTS}
  ${FUNCTIONS}
  io/BodyStates.cpp
  io/TimeDirectory.cpp
  io/TimeSelection.cpp
  motion/RigidBodyDynamics.cpp
  motion/RigidMotion.cpp
  neighbours/NeighbourSearch.cpp
  time/RunTime.cpp
  app/CaseLoader.cpp
  app/PostProcess.cpp
  app/RunCase.cpp
  app/TimeLoop.cpp
)
if(SLUICE_MPI)
  target_sources(sluice PRIVATE parallel/MpiSession.cpp parallel/ZoltanDecomposition.cpp)
  target_include_directories(sluice PRIVATE ${Zoltan_INCLUDE_DIRS})
  target_link_libraries(sluice PRIVATE MPI::MPI_CXX ${Zoltan_LIBRARIES})
else()
  target_sources(sluice PRIVATE parallel/WithoutMpi.cpp)
endif()
target_include_directories(sluice PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sluice PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt TBB::tbb
                      VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_definitions(sluice PRIVATE SLUICE_VERSION="${PROJECT_VERSION}")
target_precompile_headers(sluice PRIVATE ${SLUICE_PRECOMPILED})
# The banner's build id (generated/BuildId.hpp): the commit at build time, not at configure time.
set(buildId ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildId.hpp)
add_custom_target(sluiceBuildId
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${buildId}
          "-DDETAILS=${CMAKE_BUILD_TYPE} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildId.cmake
  BYPRODUCTS ${buildId} VERBATIM)
add_dependencies(sluice sluiceBuildId)
target_include_directories(sluice PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(sluiceSolver app/sluice.cpp)
set_target_properties(sluiceSolver PROPERTIES OUTPUT_NAME sluice)
target_link_libraries(sluiceSolver PRIVATE sluice)
