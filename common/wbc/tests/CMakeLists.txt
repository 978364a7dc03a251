# WBC library unit tests (KinWBC priority, WBIC dynamics/pyramids, no allocation, config).
tvmpc_test(wbc_tests
  SOURCES wbc_test_support.cpp kin_wbc_test.cpp wbic_test.cpp wbc_settings_config_test.cpp
  DEPS tvmpc_wbc tvmpc_allocation_counter LABELS unit TIMEOUT 60)
