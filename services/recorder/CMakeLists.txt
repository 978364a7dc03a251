# Recorder (services/recorder): every topic to a JSON-lines log (log_format.hpp), and --replay.
tvmpc_library(tvmpc_recorder_format SOURCES log_format.cpp DEPS nlohmann_json::nlohmann_json)

add_executable(tvmpc_recorder main.cpp)
target_link_libraries(tvmpc_recorder PRIVATE tvmpc_recorder_format tvmpc_dds_json tvmpc_service)
tvmpc_warnings(tvmpc_recorder)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/recorder_test.cpp)
  tvmpc_test(recorder_tests SOURCES tests/recorder_test.cpp DEPS tvmpc_recorder_format tvmpc_dds_json
             LABELS unit TIMEOUT 60)
endif()
