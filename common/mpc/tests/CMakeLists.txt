# Unit and offline closed-loop tests of the MPC (no Simbody, no DDS).
tvmpc_test(mpc_tests
  SOURCES test_support.cpp srbm_test.cpp condensed_qp_test.cpp heuristics_test.cpp closed_loop_test.cpp
          no_allocation_test.cpp
  DEPS tvmpc_mpc LABELS unit TIMEOUT 120)
