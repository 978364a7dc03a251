# tvmpc_probe: topic probe for humans, Python test harnesses and the launcher.
tvmpc_library(tvmpc_probe_lib SOURCES probe.cpp DEPS tvmpc_dds_json tvmpc_service)

add_executable(tvmpc_probe main.cpp)
target_link_libraries(tvmpc_probe PRIVATE tvmpc_probe_lib)
tvmpc_warnings(tvmpc_probe)

tvmpc_test(tvmpc_probe_test SOURCES probe_test.cpp DEPS tvmpc_dds_json tvmpc_test_support LABELS integration TIMEOUT 120)
if(TARGET tvmpc_probe_test)
  add_dependencies(tvmpc_probe_test tvmpc_probe)
endif()
