aeroel_test(case_test unit case_test.cc LIBS aeroel_api)
aeroel_test(json_input_test unit json_input_test.cc LIBS aeroel_api)
aeroel_test(structure_results_test unit structure_results_test.cc LIBS aeroel_api)
aeroel_test(preset_energy_test verification preset_energy_test.cc LIBS aeroel_api)
aeroel_test(flow_case_test unit flow_case_test.cc LIBS aeroel_api)
aeroel_test(aeroelastic_case_test unit aeroelastic_case_test.cc LIBS aeroel_api)
aeroel_test(flutter_boundary_case_test unit flutter_boundary_case_test.cc LIBS aeroel_api)
aeroel_test(flexible_case_test unit flexible_case_test.cc LIBS aeroel_api)
aeroel_test(flexible_runs_test validation flexible_runs_test.cc LIBS aeroel_api)

# The command line's flow outputs, read back by an independent XML parser (check_vts.py).
# 300 iterations are enough for a flow field with shocks forming; the check is of the file.
add_test(NAME FlowOutputs.VtkFilesParseStrictly
  COMMAND sh -c "rm -rf flow_outputs && $<TARGET_FILE:aeroel> run --preset naca0012-transonic --set numerics.max_iterations=300 --out flow_outputs >/dev/null 2>&1; test -f flow_outputs/summary.json && test -f flow_outputs/surface.csv && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vts.py flow_outputs/flow.vts density velocity pressure mach cp && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vts.py flow_outputs/grid.vts && $<TARGET_FILE:aeroel> grid --preset naca0012-subsonic --out grid_only >/dev/null && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vts.py grid_only/grid.vts"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(FlowOutputs.VtkFilesParseStrictly PROPERTIES LABELS service)

# The figures (scripts/plot_*.py on clients/python/aeroel/plots.py) need matplotlib, which
# Debian packages for its own interpreter (python3-matplotlib): the plot tests run
# /usr/bin/python3, whichever python3 comes first on PATH. plots_test.py reads each figure
# back: its format, its size in inches and its series (gids), with the standard library.
find_program(AEROEL_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
# One string, not a list: it is spliced into the sh -c commands below.
set(check_figure "${AEROEL_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plots_test.py check")

# Every plot script and subcommand on small run directories that the test writes, in SVG,
# PNG and PDF.
add_test(NAME Plots.EveryScriptsFigureReadsBack
  COMMAND ${AEROEL_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plots_test.py ${PROJECT_SOURCE_DIR}/scripts)
set_tests_properties(Plots.EveryScriptsFigureReadsBack PROPERTIES LABELS unit TIMEOUT 300)

# scripts/plot_loops.py on a one-cycle pitching run: both loops, the measured points numbered.
add_test(NAME FlowOutputs.LoopPlotIsValidSvg
  COMMAND ${AEROEL_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_loops_test.py $<TARGET_FILE:aeroel>
          ${PROJECT_SOURCE_DIR}/scripts/plot_loops.py)
set_tests_properties(FlowOutputs.LoopPlotIsValidSvg PROPERTIES LABELS service)

# scripts/plot_response.py on a one-period run of pitch-plunge-u4 (alpha and h: 2 series), as
# SVG and PNG, on the default grid: time-accurate runs on grids of 80 x 25 and smaller go
# unstable at the trailing edge within a period (README, known limitations).
add_test(NAME AeroelasticOutputs.ResponsePlotIsValidSvg
  COMMAND sh -c "rm -rf response_run && $<TARGET_FILE:aeroel> run --preset pitch-plunge-u4 --set time.periods=1 --set time.steps_per_period=16 --set time.subiterations=5 --out response_run >/dev/null 2>&1 && for f in response.svg response.png; do ${AEROEL_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/plot_response.py response_run --out response_run/$f || exit 1; done && ${check_figure} response_run/response.svg --size 6.4x5.8 --series 2 && ${check_figure} response_run/response.png --size 6.4x5.8"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(AeroelasticOutputs.ResponsePlotIsValidSvg PROPERTIES LABELS service)

# A flexible run's outputs through the command line (summary, series.csv, skin.csv, skin.vtp,
# flow.vts) and scripts/plot_flexible.py on them, every figure read back and the VTK files
# checked by check_vts.py: 20 steps of flexible-fixed-a0 with each coupling method, and 16
# steps of the pitch/plunge preset, flexible and rigid. The shapes are the undeformed one and
# 4 snapshots spread over the run: 5 series.
add_test(NAME FlexibleOutputs.PlotsAreValidSvg
  COMMAND sh -c "rm -rf flex_a0 flex_a0_int flex_pp flex_pp_rigid && A=$<TARGET_FILE:aeroel> && P='${AEROEL_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/plot_flexible.py' && C='${check_figure}' && $A run --preset flexible-fixed-a0 --set time.t_end_s=0.04 --out flex_a0 >/dev/null 2>&1 && $A run --preset flexible-pp-u1.19 --set time.periods=0.16 --out flex_pp >/dev/null 2>&1 && $A run --preset flexible-pp-u1.19 --set time.periods=0.16 --set structure.type=rigid --out flex_pp_rigid >/dev/null 2>&1 && $A run --preset flexible-fixed-a0 --set time.t_end_s=0.04 --set coupling.method=integrated --out flex_a0_int >/dev/null 2>&1 && test -s flex_a0/skin.csv && for d in flex_a0 flex_a0_int; do python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vts.py $d/flow.vts density velocity relative_velocity pressure mach cp && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vts.py $d/skin.vtp elastic_displacement node || exit 1; done && $P shapes flex_a0 --amplify 10 --out flex_a0/shapes.svg && $P normal flex_a0 --out flex_a0/normal.svg && $P phase flex_pp flex_pp_rigid --out flex_pp/phase.svg && $P compare flex_pp_rigid flex_pp --out flex_pp/compare.svg && $C flex_a0/shapes.svg --size 6.7x4.6 --series 5 && $C flex_a0/normal.svg --size 6x4.4 --series 2 && $C flex_pp/phase.svg --size 6x5 --series 2 && $C flex_pp/compare.svg --size 6x4.4 --series 2"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(FlexibleOutputs.PlotsAreValidSvg PROPERTIES LABELS service)

# A flutter boundary through the command line on two threads (tests/api/small_boundary.json:
# the preset section on an 80 x 25 grid at M 0.3 and 0.5) and scripts/plot_boundary.py on it:
# one marker per run of runs.csv and one per crossing of boundary.csv.
add_test(NAME BoundaryOutputs.PlotIsValidSvg
  COMMAND sh -c "rm -rf boundary_run && $<TARGET_FILE:aeroel> run ${CMAKE_CURRENT_SOURCE_DIR}/small_boundary.json --jobs 2 --out boundary_run >/dev/null 2>&1 && ${AEROEL_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/plot_boundary.py boundary_run --out boundary_run/boundary.svg >/dev/null && runs=$(($(wc -l < boundary_run/runs.csv) - 1)) && crossings=$(($(wc -l < boundary_run/boundary.csv) - 1)) && test $runs -gt 0 && test $crossings -gt 0 && ${check_figure} boundary_run/boundary.svg --size 7.8x4 --markers series-runs=$runs --markers series-crossings=$crossings"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(BoundaryOutputs.PlotIsValidSvg PROPERTIES LABELS service)
