# End-to-end tests (label integration): the whole stack in lockstep through deploy/launch, one DDS
# domain per test (tests/harness), asserted on the commander's run summary. One CTest entry per
# test class of test_e2e.py; they share the machine's cores, so they run one at a time
# (RESOURCE_LOCK) and take ~30-60 s each. test_configs.py (unit) checks the e2e configs.
function(tvmpc_e2e_test name selector timeout)
  add_test(NAME ${name} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_e2e.py ${selector})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS integration RESOURCE_LOCK tvmpc_e2e
    ENVIRONMENT "TVMPC_BUILD_DIR=${PROJECT_BINARY_DIR};TVMPC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# Same, for the classes of test_paper.py.
function(tvmpc_paper_test name selector timeout)
  add_test(NAME ${name} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_paper.py ${selector})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS integration RESOURCE_LOCK tvmpc_e2e
    ENVIRONMENT "TVMPC_BUILD_DIR=${PROJECT_BINARY_DIR};TVMPC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

if(TVMPC_BUILD_TESTS)
  add_test(NAME e2e_paper_configs COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_paper.py PaperConfigs)
  set_tests_properties(e2e_paper_configs PROPERTIES TIMEOUT 60 LABELS unit)
  # deploy/plot needs python3-matplotlib, installed for the Debian interpreter (deploy/setup).
  add_test(NAME plot_figures COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot.py)
  set_tests_properties(plot_figures PROPERTIES TIMEOUT 120 LABELS unit)
  add_test(NAME e2e_configs COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_configs.py)
  set_tests_properties(e2e_configs PROPERTIES TIMEOUT 60 LABELS unit
    ENVIRONMENT "TVMPC_BUILD_DIR=${PROJECT_BINARY_DIR};TVMPC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(TARGET tvmpc_recorder AND TARGET tvmpc_probe)
    add_test(NAME recorder_process COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_recorder.py)
    set_tests_properties(recorder_process PROPERTIES TIMEOUT 120 LABELS integration
      ENVIRONMENT "TVMPC_BUILD_DIR=${PROJECT_BINARY_DIR};TVMPC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
  set(_e2e_targets tvmpc_sim_bridge tvmpc_state_estimator tvmpc_mpc_planner tvmpc_wbc_service tvmpc_commander
                   tvmpc_probe)
  set(_e2e_ready TRUE)
  foreach(t ${_e2e_targets})
    if(NOT TARGET ${t})
      set(_e2e_ready FALSE)
    endif()
  endforeach()
  if(_e2e_ready)
    tvmpc_e2e_test(e2e_stand Stand 180)
    tvmpc_e2e_test(e2e_trot Trot 240)
    tvmpc_e2e_test(e2e_trot_realtime TrotRealtime 240)
    tvmpc_e2e_test(e2e_trot_convex TrotConvex 240)
    tvmpc_e2e_test(e2e_turn Turn 240)
    tvmpc_e2e_test(e2e_bound Bound 180)
    tvmpc_e2e_test(e2e_pronk Pronk 180)
    tvmpc_e2e_test(e2e_trot_push_side TrotPushSide 240)
    tvmpc_e2e_test(e2e_stand_push_side StandPushSide 240)
    # The paper's terrain and roll motions (test_paper.py, one class each; docs/results.md "Simbody runs").
    tvmpc_paper_test(e2e_paper_slope25 Slope25 300)
    tvmpc_paper_test(e2e_paper_slope20 Slope20 300)
    tvmpc_paper_test(e2e_paper_slope20_estimated Slope20Estimated 300)
    tvmpc_paper_test(e2e_paper_v_valley35 VValley35 300)
    tvmpc_paper_test(e2e_paper_roll30 Roll30 300)
    tvmpc_paper_test(e2e_paper_fast_turn FastTurn 300)
    tvmpc_paper_test(e2e_paper_leap Leap 300)
    tvmpc_paper_test(e2e_paper_leap_realtime LeapRealtime 300)
    # The slope family (tests/e2e/terrain_family.py): the 25 deg slope with its fall line along each world axis, and
    # 30 deg at mu 0.8 along +x and the diagonal (the diagonal 25 deg one is e2e_paper_slope25).
    tvmpc_paper_test(e2e_paper_slope25_plus_x Slope25PlusX 300)
    tvmpc_paper_test(e2e_paper_slope25_minus_x Slope25MinusX 300)
    tvmpc_paper_test(e2e_paper_slope25_plus_y Slope25PlusY 300)
    tvmpc_paper_test(e2e_paper_slope25_minus_y Slope25MinusY 300)
    tvmpc_paper_test(e2e_paper_slope30_plus_x Slope30PlusX 300)
    tvmpc_paper_test(e2e_paper_slope30_diagonal Slope30Diagonal 300)
    # A test whose acceptance criterion is not met yet gets the label known_failing: runnable with
    # `ctest -L known_failing`; deploy/setup --test names such tests and excludes the label from the gate.
    tvmpc_paper_test(e2e_paper_slope25_estimated_plus_x Slope25EstimatedPlusX 300)
    set_tests_properties(e2e_paper_slope25_estimated_plus_x PROPERTIES LABELS "integration;known_failing")
    # Passes 7 of 8 runs (one fall mid-trot after a WBC safety trip): not reliable enough for the gate yet.
    tvmpc_paper_test(e2e_paper_v_valley30_mu04 VValley30Mu04 300)
    set_tests_properties(e2e_paper_v_valley30_mu04 PROPERTIES LABELS "integration;known_failing")
    # Issue 16's push target (16 N s sideways mid-trot): the robot falls.
    tvmpc_e2e_test(e2e_trot_push_side_16ns TrotPushSide16Ns 240)
    set_tests_properties(e2e_trot_push_side_16ns PROPERTIES LABELS "integration;known_failing")
    # Issue 21's leap-then-trot: lands about 10 cm short of the target and drifts 3-5 cm down the slope while
    # trotting across, so a hind stance foot ends past the platform's lower edge.
    tvmpc_paper_test(e2e_paper_leap_then_trot LeapThenTrot 300)
    set_tests_properties(e2e_paper_leap_then_trot PROPERTIES LABELS "integration;known_failing")
  endif()
endif()
