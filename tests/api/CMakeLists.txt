aeroel_test(case_test unit case_test.cc LIBS aeroel_api)
aeroel_test(structure_results_test unit structure_results_test.cc LIBS aeroel_api)
aeroel_test(preset_energy_test verification preset_energy_test.cc LIBS aeroel_api)
aeroel_test(flow_case_test unit flow_case_test.cc LIBS aeroel_api)
