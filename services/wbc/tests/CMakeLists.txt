# WBC service tests: core unit tests, and the core in closed loop with the simulator core (in-process).
tvmpc_test(wbc_service_tests
  SOURCES core_test_support.cpp control_modes_test.cpp wbc_core_test.cpp
  DEPS tvmpc_wbc_core tvmpc_allocation_counter LABELS unit TIMEOUT 60)
tvmpc_test(wbc_sim_tests
  SOURCES core_test_support.cpp sim_loop.cpp sim_balance_test.cpp
  DEPS tvmpc_wbc_core tvmpc_sim LABELS integration TIMEOUT 300)
