# Commander (services/commander): scenario timeline / teleop -> HighCmd_, run metrics and summary.
#   tvmpc_commander_core  DDS-free: scenario loader, timeline, metrics, summary JSON, teleop mapping
#   tvmpc_commander_msgs  translation to and from the DDS messages
#   tvmpc_commander       the executable
tvmpc_library(tvmpc_commander_core
  SOURCES scenario.cpp timeline.cpp run_metrics.cpp commander_core.cpp commander_config.cpp summary_json.cpp
          teleop.cpp teleop_devices.cpp
  DEPS tvmpc_config nlohmann_json::nlohmann_json)
tvmpc_library(tvmpc_commander_msgs SOURCES commander_messages.cpp DEPS tvmpc_commander_core tvmpc_dds)

add_executable(tvmpc_commander main.cpp)
target_link_libraries(tvmpc_commander PRIVATE tvmpc_commander_msgs tvmpc_service)
tvmpc_warnings(tvmpc_commander)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/commander_test.cpp)
  tvmpc_test(commander_tests SOURCES tests/commander_test.cpp DEPS tvmpc_commander_msgs LABELS unit TIMEOUT 60)
endif()
