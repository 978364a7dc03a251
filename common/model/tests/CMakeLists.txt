tvmpc_test(model_tests
  SOURCES robot_model_test.cpp kinematics_test.cpp dynamics_test.cpp no_allocation_test.cpp
          model_config_test.cpp
  DEPS tvmpc_model tvmpc_allocation_counter
  LABELS unit
  TIMEOUT 120)
if(TARGET model_tests)
  tvmpc_uses_simbody(model_tests)  # dynamics_test.cpp cross-checks against Simbody
endif()

# The committed URDF must be exactly what its generator writes (no hand edits). Debian's
# python3 (with python3-numpy) is used explicitly: a pyenv python3 on PATH may lack numpy.
if(TVMPC_BUILD_TESTS AND EXISTS /usr/bin/python3)
  add_test(NAME model_urdf_up_to_date
    COMMAND sh -c "/usr/bin/python3 '${PROJECT_SOURCE_DIR}/common/model/tools/make_mini_cheetah_urdf.py' | diff -u '${PROJECT_SOURCE_DIR}/configs/robot/mini_cheetah.urdf' -")
  set_tests_properties(model_urdf_up_to_date PROPERTIES LABELS unit TIMEOUT 30)
endif()
