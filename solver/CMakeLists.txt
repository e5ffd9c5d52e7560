add_library(sluice STATIC
  case/Arguments.cpp
  case/CaseFiles.cpp
  case/Dict.cpp
  core/Simulation.cpp
  effects/ArtificialViscosity.cpp
  effects/DensityFilter.cpp
  effects/EffectRegistry.cpp
  effects/FixedWalls.cpp
  effects/FreeSurfaceReinitialisation.cpp
  effects/Gravity.cpp
  effects/LaminarViscosity.cpp
  effects/Periodic.cpp
  io/TimeDirectory.cpp
  neighbours/NeighbourSearch.cpp
  time/RunTime.cpp
  app/RunCase.cpp
)
target_include_directories(sluice PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sluice PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt TBB::tbb
                      VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_definitions(sluice PRIVATE SLUICE_VERSION="${PROJECT_VERSION}"
                           SLUICE_BUILD="${SLUICE_GIT} ${CMAKE_BUILD_TYPE} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
# Effects register themselves from static objects; link every object so that none is dropped.
add_library(sluice::whole INTERFACE IMPORTED GLOBAL)
set_target_properties(sluice::whole PROPERTIES INTERFACE_LINK_LIBRARIES "$<LINK_LIBRARY:WHOLE_ARCHIVE,sluice>")

add_executable(sluiceSolver app/sluice.cpp)
set_target_properties(sluiceSolver PROPERTIES OUTPUT_NAME sluice)
target_link_libraries(sluiceSolver PRIVATE sluice::whole)
