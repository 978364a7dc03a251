# Simulator core tests (in-process, no DDS).
tvmpc_test(sim_tests
  SOURCES sim_test_util.cpp terrain_contact_test.cpp motor_model_test.cpp sim_core_test.cpp msg_conversion_test.cpp
          config_and_urdf_test.cpp
  DEPS tvmpc_sim_msgs LABELS unit TIMEOUT 300)

# Multi-process: the tvmpc_sim_bridge executable in lockstep on a unique DDS domain.
tvmpc_test(sim_bridge_process_test SOURCES sim_bridge_process_test.cpp
  DEPS tvmpc_dds tvmpc_service LABELS integration TIMEOUT 120)
add_dependencies(sim_bridge_process_test tvmpc_sim_bridge)

# No heap allocation in the bridge code of the tick after warm-up (counting operator new).
tvmpc_test(sim_allocation_test SOURCES sim_test_util.cpp sim_allocation_test.cpp
  DEPS tvmpc_sim tvmpc_allocation_counter LABELS unit TIMEOUT 120)
