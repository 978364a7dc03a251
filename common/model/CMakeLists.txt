# Rigid-body model of the quadruped: URDF loader (urdfdom), leg kinematics, floating-base
# dynamics. Pure C++ + Eigen; docs/model.md.
tvmpc_library(tvmpc_model
  SOURCES robot_model.cpp coordinates.cpp leg_kinematics.cpp dynamics.cpp model_config.cpp
  DEPS urdfdom::urdfdom_model tvmpc_config)

add_subdirectory(tests)
if(TVMPC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
