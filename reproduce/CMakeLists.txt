# Figure reproduction: one recipe per figure of the seed paper, a plan executor with a run cache,
# and the figure outputs (PNG, SVG, PDF, CSV, provenance).
add_library(grainflow_reproduce STATIC
  conduction_figures.cpp
  fig1_hcs_snapshots.cpp
  fig2_haff.cpp
  fig3_shear_snapshot.cpp
  fig4_stress_vs_n.cpp
  fig5_conduction.cpp
  fig6_external_force.cpp
  fig7_knudsen.cpp
  figure_output.cpp
  plan_executor.cpp
  recipes_common.cpp
  run_data.cpp
  snapshot_helpers.cpp
)
target_link_libraries(grainflow_reproduce PUBLIC grainflow_engine grainflow_analysis grainflow_render)
find_package(Threads REQUIRED)
target_link_libraries(grainflow_reproduce PUBLIC Threads::Threads)
