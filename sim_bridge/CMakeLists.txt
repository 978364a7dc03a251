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

if(TVMPC_BUILD_BENCHMARKS)
  add_executable(sim_bench bench/sim_bench.cpp)
  target_link_libraries(sim_bench PRIVATE tvmpc_sim)
  target_compile_definitions(sim_bench PRIVATE TVMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  tvmpc_warnings(sim_bench)
endif()
