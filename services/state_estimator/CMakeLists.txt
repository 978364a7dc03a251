# State estimator service (docs/estimation.md): core (no DDS), message translation, executable.
tvmpc_library(tvmpc_estimator_core SOURCES estimator_config.cpp estimator_core.cpp
              DEPS tvmpc_estimation tvmpc_model tvmpc_config)
tvmpc_library(tvmpc_estimator_translation SOURCES msg_translation.cpp DEPS tvmpc_estimator_core tvmpc_dds)
add_executable(tvmpc_state_estimator main.cpp)
target_link_libraries(tvmpc_state_estimator PRIVATE tvmpc_estimator_translation tvmpc_service)
tvmpc_warnings(tvmpc_state_estimator)

tvmpc_test(estimator_tests SOURCES tests/estimator_core_test.cpp DEPS tvmpc_estimator_translation tvmpc_allocation_counter
           LABELS unit TIMEOUT 60)

# Integration with the real simulator bridge (both as processes, lockstep, unique domain).
tvmpc_test(estimator_sim_tests SOURCES tests/estimator_sim_test.cpp DEPS tvmpc_dds tvmpc_test_support
           LABELS integration TIMEOUT 180)
if(TARGET estimator_sim_tests)
  add_dependencies(estimator_sim_tests tvmpc_state_estimator tvmpc_sim_bridge)
endif()

if(TVMPC_BUILD_BENCHMARKS)
  add_executable(estimator_bench bench/estimator_bench.cpp)
  target_link_libraries(estimator_bench PRIVATE tvmpc_estimator_core)
  target_compile_definitions(estimator_bench PRIVATE TVMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  tvmpc_warnings(estimator_bench)
endif()
