# Simulator bridge: Simbody model of the Mini Cheetah on the DDS bus (docs/simulator.md).
# tvmpc_sim: the DDS-free core (terrain, contact, motor model, SimCore); every file including Simbody
# headers is compiled with -UNDEBUG through tvmpc_uses_simbody.
tvmpc_library(tvmpc_sim
  SOURCES terrain.cpp contact_model.cpp motor_model.cpp sim_config.cpp simbody_robot.cpp sim_core.cpp
  DEPS tvmpc_config urdfdom::urdfdom_model)
tvmpc_uses_simbody(tvmpc_sim)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
