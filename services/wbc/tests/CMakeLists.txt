# WBC service tests: core unit tests, and the core in closed loop with the simulator core (in-process).
tvmpc_test(wbc_service_tests
  SOURCES core_test_support.cpp control_modes_test.cpp wbc_core_test.cpp
  DEPS tvmpc_wbc_core tvmpc_allocation_counter LABELS unit TIMEOUT 60)
tvmpc_test(wbc_sim_tests
  SOURCES core_test_support.cpp sim_loop.cpp sim_balance_test.cpp
  DEPS tvmpc_wbc_core tvmpc_sim LABELS integration TIMEOUT 300)
# The service as a process with the real simulator bridge and state estimator (lockstep, unique domain).
# (targets defined later in the tree are fine for DEPS and add_dependencies).
tvmpc_test(wbc_process_tests
  SOURCES wbc_process_test.cpp
  DEPS tvmpc_dds tvmpc_test_support LABELS integration TIMEOUT 120)
if(TARGET wbc_process_tests)
  add_dependencies(wbc_process_tests tvmpc_wbc_service tvmpc_sim_bridge tvmpc_state_estimator)
endif()
tvmpc_test(wbc_msgs_tests SOURCES msg_translation_test.cpp DEPS tvmpc_wbc_msgs LABELS unit TIMEOUT 60)
tvmpc_test(wbc_planner_loss_tests
  SOURCES wbc_planner_loss_test.cpp
  DEPS tvmpc_dds tvmpc_test_support LABELS integration TIMEOUT 150)
if(TARGET wbc_planner_loss_tests)
  add_dependencies(wbc_planner_loss_tests tvmpc_wbc_service tvmpc_sim_bridge tvmpc_state_estimator)
endif()
