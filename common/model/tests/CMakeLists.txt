tvmpc_test(model_tests
  SOURCES robot_model_test.cpp kinematics_test.cpp dynamics_test.cpp no_allocation_test.cpp
          model_config_test.cpp
  DEPS tvmpc_model
  LABELS unit
  TIMEOUT 120)
if(TARGET model_tests)
  tvmpc_uses_simbody(model_tests)  # dynamics_test.cpp cross-checks against Simbody
endif()
