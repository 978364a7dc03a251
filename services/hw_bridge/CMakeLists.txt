# Hardware bridge: SPIne + IMU drivers, safety layer, core (tvmpc_hw), emulated devices (tvmpc_hw_emulation,
# tvmpc_hw_emulator) and the DDS wiring (tvmpc_hw_bridge). See docs/hardware.md.
tvmpc_library(tvmpc_hw
  SOURCES
    device.cpp
    spine_frames.cpp
    joint_conventions.cpp
    spi_transport.cpp
    spine_device.cpp
    mip_protocol.cpp
    serial_port.cpp
    imu_device.cpp
    safety_layer.cpp
    hw_bridge_core.cpp
    hw_bridge_config.cpp
  DEPS tvmpc_config)

tvmpc_library(tvmpc_hw_emulation
  SOURCES
    emulator/spine_board_emulator.cpp
    emulator/mip_imu_emulator.cpp
  DEPS tvmpc_hw)

tvmpc_test(hw_tests
  SOURCES
    tests/spine_frames_test.cpp
    tests/joint_conventions_test.cpp
    tests/mip_protocol_test.cpp
    tests/safety_layer_test.cpp
    tests/spine_device_test.cpp
    tests/msg_translation_test.cpp
    tests/hw_bridge_config_test.cpp
  DEPS tvmpc_hw tvmpc_hw_emulation tvmpc_hw_msgs tvmpc_allocation_counter
  LABELS unit
  TIMEOUT 60)

add_executable(tvmpc_hw_emulator emulator/emulator_main.cpp)
target_link_libraries(tvmpc_hw_emulator PRIVATE tvmpc_hw_emulation CLI11::CLI11)
tvmpc_warnings(tvmpc_hw_emulator)

# DDS side: message translation (unit-tested) and the bridge executable.
tvmpc_library(tvmpc_hw_msgs SOURCES msg_translation.cpp DEPS tvmpc_hw tvmpc_dds)
add_executable(tvmpc_hw_bridge main.cpp)
target_link_libraries(tvmpc_hw_bridge PRIVATE tvmpc_hw_msgs tvmpc_service)
tvmpc_warnings(tvmpc_hw_bridge)

# Multi-process tests: the real tvmpc_hw_bridge on emulated devices (and tvmpc_sim_bridge for the swap).
if(TVMPC_BUILD_TESTS)
  tvmpc_library(tvmpc_hw_emulated_config SOURCES tests/emulated_config.cpp DEPS tvmpc_test_support)
  target_compile_definitions(tvmpc_hw_emulated_config PRIVATE TVMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
tvmpc_test(hw_bridge_process_test
  SOURCES tests/hw_bridge_process_test.cpp
  DEPS tvmpc_hw tvmpc_dds tvmpc_hw_emulated_config
  LABELS integration
  TIMEOUT 120)
tvmpc_test(hw_swap_test
  SOURCES tests/swap_test.cpp
  DEPS tvmpc_dds tvmpc_config tvmpc_hw_emulated_config
  LABELS integration
  TIMEOUT 120)
foreach(test_target hw_bridge_process_test hw_swap_test)
  if(TARGET ${test_target})
    add_dependencies(${test_target} tvmpc_hw_bridge tvmpc_hw_emulator)
  endif()
endforeach()
if(TARGET hw_swap_test AND TARGET tvmpc_sim_bridge)
  add_dependencies(hw_swap_test tvmpc_sim_bridge)
endif()

if(TVMPC_BUILD_BENCHMARKS)
  add_executable(hw_bench bench/hw_bench.cpp)
  target_link_libraries(hw_bench PRIVATE tvmpc_hw_emulation benchmark::benchmark)
  tvmpc_warnings(hw_bench)
endif()
