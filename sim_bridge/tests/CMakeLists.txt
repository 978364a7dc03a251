# Simulator core tests (in-process, no DDS).
tvmpc_test(sim_tests
  SOURCES sim_test_util.cpp terrain_contact_test.cpp motor_model_test.cpp sim_core_test.cpp
  DEPS tvmpc_sim LABELS unit TIMEOUT 300)
