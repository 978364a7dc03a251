# Unit and offline closed-loop tests of the MPC (no Simbody, no DDS).
tvmpc_test(mpc_tests
  SOURCES test_support.cpp srbm_test.cpp condensed_qp_test.cpp heuristics_test.cpp closed_loop_test.cpp tv_mpc_test.cpp riccati_ipm_test.cpp
          no_allocation_test.cpp
  DEPS tvmpc_mpc tvmpc_allocation_counter LABELS unit TIMEOUT 120)

# The convex-MPC baseline's tests: a separate binary.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/convex_mpc_test.cpp)
  tvmpc_test(convex_mpc_tests SOURCES convex_mpc_test.cpp test_support.cpp DEPS tvmpc_mpc tvmpc_allocation_counter
            LABELS unit TIMEOUT 60)
endif()
