# Launcher and harness tests (Python unittest scripts; see docs/usage.md). They start real
# processes; each test leases its own DDS domain, so they may run in parallel.

# tvmpc_python_test(NAME SCRIPT TIMEOUT [unittest selectors...])
function(tvmpc_python_test name script timeout)
  add_test(NAME ${name} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS integration
    ENVIRONMENT "TVMPC_BUILD_DIR=${PROJECT_BINARY_DIR};TVMPC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

if(TVMPC_BUILD_TESTS)
  tvmpc_python_test(launcher_validation test_validation.py 120)
  tvmpc_python_test(launcher_domains test_domains.py 30)
  tvmpc_python_test(launcher_terrain_check test_terrain_check.py 120)
  # Heartbeats travel over real DDS through tvmpc_probe (services/probe).
  if(TARGET tvmpc_probe)
    tvmpc_python_test(launcher_startup test_lifecycle.py 120 Startup)
    tvmpc_python_test(launcher_teardown test_lifecycle.py 120 Teardown)
    tvmpc_python_test(launcher_demo test_demo.py 120)
    if(TARGET tvmpc_sim_bridge)
      tvmpc_python_test(launcher_sim_idle test_sim_idle.py 120)
      tvmpc_python_test(launcher_config_overrides test_config_overrides.py 300)
    endif()
  endif()
endif()
