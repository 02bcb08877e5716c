# The simulator library: headers are templates on the dimension; the .cpp files hold the
# non-template parts, the explicit 2D/3D instantiations, configuration and run-file I/O.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

add_library(grainflow_engine STATIC
  config.cpp
  h5_file.cpp
  initial_state.cpp
  progress.cpp
  checkpoint.cpp
  stop_signals.cpp
  run_driver.cpp
  run_file_reader.cpp
  run_file_writer.cpp
)
target_include_directories(grainflow_engine PUBLIC ${PROJECT_SOURCE_DIR})

# The engine revision (a digest of these sources) for run files and the reproduction cache.
file(GLOB engine_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(engine_revision_header ${CMAKE_CURRENT_BINARY_DIR}/generated/engine/engine_revision.h)
add_custom_command(OUTPUT ${engine_revision_header}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${engine_revision_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/EngineRevision.cmake
  DEPENDS ${engine_sources} ${PROJECT_SOURCE_DIR}/cmake/EngineRevision.cmake
  COMMENT "engine revision digest")
add_custom_target(grainflow_engine_revision DEPENDS ${engine_revision_header})
add_dependencies(grainflow_engine grainflow_engine_revision)
target_include_directories(grainflow_engine PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(grainflow_engine SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(grainflow_engine PUBLIC grainflow_options Eigen3::Eigen ${HDF5_C_LIBRARIES}
  Boost::program_options)
target_compile_definitions(grainflow_engine PUBLIC ${HDF5_C_DEFINITIONS})
