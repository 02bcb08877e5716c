# The grainflow command line: one binary, subcommands.
add_executable(grainflow
  grainflow.cpp
  command_run.cpp
)
target_link_libraries(grainflow PRIVATE grainflow_engine)
if(TARGET grainflow_analysis)
  target_link_libraries(grainflow PRIVATE grainflow_analysis)
endif()
