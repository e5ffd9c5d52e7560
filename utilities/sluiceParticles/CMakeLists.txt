add_library(sluiceParticleGenerator STATIC ParticleGenerator.cpp Shapes.cpp SurfaceGeometry.cpp)
target_include_directories(sluiceParticleGenerator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sluiceParticleGenerator PUBLIC sluice
                      PRIVATE VTK::IOGeometry VTK::FiltersCore VTK::FiltersGeneral VTK::CommonTransforms)

add_executable(sluiceParticles sluiceParticles.cpp)
target_link_libraries(sluiceParticles PRIVATE sluiceParticleGenerator)
