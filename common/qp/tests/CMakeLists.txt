tvmpc_test(qp_tests
  SOURCES solver_test.cpp reference_problems_test.cpp allocation_test.cpp problem_io_test.cpp
          random_problems.cpp
  DEPS tvmpc_qp
  LABELS unit
  TIMEOUT 60)
if(TARGET qp_tests)
  # Eigen's runtime allocation check (set_is_malloc_allowed) in the allocation test.
  target_compile_definitions(qp_tests PRIVATE EIGEN_RUNTIME_NO_MALLOC)
endif()
