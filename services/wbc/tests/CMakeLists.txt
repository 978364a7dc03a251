# WBC service tests: core unit tests, and the core in closed loop with the simulator core (in-process).
tvmpc_test(wbc_service_tests
  SOURCES core_test_support.cpp control_modes_test.cpp wbc_core_test.cpp leap_flight_test.cpp
  DEPS tvmpc_wbc_core tvmpc_allocation_counter LABELS unit TIMEOUT 60)
tvmpc_test(wbc_sim_tests
  SOURCES core_test_support.cpp sim_loop.cpp sim_balance_test.cpp
  DEPS tvmpc_wbc_core tvmpc_sim LABELS integration TIMEOUT 300)
tvmpc_test(wbc_msgs_tests SOURCES msg_translation_test.cpp DEPS tvmpc_wbc_msgs LABELS unit TIMEOUT 60)
# Process tests (the service with the real simulator bridge and state estimator on a unique domain):
# lockstep stand/balance/push, planner loss, and the real-time start-up from sagged legs (outcomes only).
# (targets defined later in the tree are fine for DEPS and add_dependencies).
foreach(process_test wbc_process wbc_planner_loss wbc_realtime_startup)
  tvmpc_test(${process_test}_tests
    SOURCES ${process_test}_test.cpp
    DEPS tvmpc_dds tvmpc_test_support LABELS integration TIMEOUT 150)
  if(TARGET ${process_test}_tests)
    add_dependencies(${process_test}_tests tvmpc_wbc_service tvmpc_sim_bridge tvmpc_state_estimator)
  endif()
endforeach()
