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

# scripts/plot_loops.py on a one-cycle pitching run (the SVG parsed as XML).
add_test(NAME FlowOutputs.LoopPlotIsValidSvg
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_loops_test.py $<TARGET_FILE:aeroel>
          ${PROJECT_SOURCE_DIR}/scripts/plot_loops.py)
set_tests_properties(FlowOutputs.LoopPlotIsValidSvg PROPERTIES LABELS service)

# scripts/plot_response.py on a one-period run of pitch-plunge-u4 (the SVG parsed as XML), on
# the default grid: time-accurate runs on grids of 80 x 25 and smaller go unstable at the
# trailing edge within a period (README, known limitations).
add_test(NAME AeroelasticOutputs.ResponsePlotIsValidSvg
  COMMAND sh -c "rm -rf response_run && $<TARGET_FILE:aeroel> run --preset pitch-plunge-u4 --set time.periods=1 --set time.steps_per_period=16 --set time.subiterations=5 --out response_run >/dev/null 2>&1 && python3 ${PROJECT_SOURCE_DIR}/scripts/plot_response.py response_run --out response_run/response.svg && python3 -c \"import sys, xml.dom.minidom as m; m.parse(sys.argv[1])\" response_run/response.svg"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(AeroelasticOutputs.ResponsePlotIsValidSvg PROPERTIES LABELS service)

# A flexible run's outputs through the command line (summary, series.csv, skin.csv, skin.vtp,
# flow.vts) and scripts/plot_flexible.py on them, every SVG parsed as XML and the VTK files
# checked by check_vts.py: 20 steps of flexible-fixed-a0 with each coupling method, and 16
# steps of the pitch/plunge preset, flexible and rigid.
add_test(NAME FlexibleOutputs.PlotsAreValidSvg
  COMMAND sh -c "rm -rf flex_a0 flex_a0_int flex_pp flex_pp_rigid && A=$<TARGET_FILE:aeroel> && P=${PROJECT_SOURCE_DIR}/scripts/plot_flexible.py && X='import sys, xml.dom.minidom as m; [m.parse(f) for f in sys.argv[1:]]' && $A run --preset flexible-fixed-a0 --set time.t_end_s=0.04 --out flex_a0 >/dev/null 2>&1 && $A run --preset flexible-pp-u1.19 --set time.periods=0.16 --out flex_pp >/dev/null 2>&1 && $A run --preset flexible-pp-u1.19 --set time.periods=0.16 --set structure.type=rigid --out flex_pp_rigid >/dev/null 2>&1 && $A run --preset flexible-fixed-a0 --set time.t_end_s=0.04 --set coupling.method=integrated --out flex_a0_int >/dev/null 2>&1 && test -s flex_a0/skin.csv && for d in flex_a0 flex_a0_int; do python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vts.py $d/flow.vts density velocity relative_velocity pressure mach cp && python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vts.py $d/skin.vtp elastic_displacement node || exit 1; done && python3 $P shapes flex_a0 --amplify 10 --out flex_a0/shapes.svg && python3 $P normal flex_a0 --out flex_a0/normal.svg && python3 $P phase flex_pp flex_pp_rigid --out flex_pp/phase.svg && python3 $P compare flex_pp_rigid flex_pp --out flex_pp/compare.svg && python3 -c \"$X\" flex_a0/shapes.svg flex_a0/normal.svg flex_pp/phase.svg flex_pp/compare.svg"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(FlexibleOutputs.PlotsAreValidSvg PROPERTIES LABELS service)

# A flutter boundary through the command line on two threads (tests/api/small_boundary.json:
# the preset section on an 80 x 25 grid at M 0.3 and 0.5) and scripts/plot_boundary.py on it:
# the SVG parsed as XML, one marker per run of runs.csv and one per crossing of boundary.csv.
add_test(NAME BoundaryOutputs.PlotIsValidSvg
  COMMAND sh -c "rm -rf boundary_run && $<TARGET_FILE:aeroel> run ${CMAKE_CURRENT_SOURCE_DIR}/small_boundary.json --jobs 2 --out boundary_run >/dev/null 2>&1 && python3 ${PROJECT_SOURCE_DIR}/scripts/plot_boundary.py boundary_run --out boundary_run/boundary.svg >/dev/null && python3 -c \"import sys, csv, xml.dom.minidom as m; d = m.parse(sys.argv[1]); cls = lambda e: e.getAttribute('class'); runs = [e for e in d.getElementsByTagName('circle') if cls(e).startswith('run')]; marks = [e for e in d.getElementsByTagName('rect') + d.getElementsByTagName('path') if cls(e).startswith('crossing')]; n_runs = len(list(csv.DictReader(open(sys.argv[2])))); n_cross = len(list(csv.DictReader(open(sys.argv[3])))); assert len(runs) == n_runs > 0, (len(runs), n_runs); assert len(marks) == n_cross > 0, (len(marks), n_cross)\" boundary_run/boundary.svg boundary_run/runs.csv boundary_run/boundary.csv"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(BoundaryOutputs.PlotIsValidSvg PROPERTIES LABELS service)
