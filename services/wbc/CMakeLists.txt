# Whole-body controller service (docs/wbc.md).
#   tvmpc_wbc_core     DDS-free core: config, modes, plan following, safety (WbcCore)
#   tvmpc_wbc_msgs     FromMsg/ToMsg between the core's structs and the DDS messages
#   tvmpc_wbc_service  the executable (main.cpp: config, DDS endpoints, lockstep-aware loop)
tvmpc_library(tvmpc_wbc_core
  SOURCES control_modes.cpp plan_follower.cpp wbc_config.cpp wbc_core.cpp
  DEPS tvmpc_wbc tvmpc_gait tvmpc_model tvmpc_config)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

tvmpc_library(tvmpc_wbc_msgs SOURCES msg_translation.cpp DEPS tvmpc_wbc_core tvmpc_dds)
add_executable(tvmpc_wbc_service main.cpp)
target_link_libraries(tvmpc_wbc_service PRIVATE tvmpc_wbc_msgs tvmpc_service)
target_compile_definitions(tvmpc_wbc_service PRIVATE TVMPC_WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tvmpc_warnings(tvmpc_wbc_service)
