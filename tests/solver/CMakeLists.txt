aeroel_test(beam_element_test unit structure/beam_element_test.cc LIBS aeroel_solver)
aeroel_test(modal_test verification structure/modal_test.cc LIBS aeroel_solver)
aeroel_test(static_solver_test verification structure/static_solver_test.cc LIBS aeroel_solver)
