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
    tests/alloc_counter.cpp
  DEPS tvmpc_hw tvmpc_hw_emulation tvmpc_hw_msgs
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

tvmpc_test(hw_bridge_process_test
  SOURCES tests/hw_bridge_process_test.cpp
  DEPS tvmpc_hw tvmpc_dds
  LABELS integration
  TIMEOUT 120)
if(TARGET hw_bridge_process_test)
  add_dependencies(hw_bridge_process_test tvmpc_hw_bridge tvmpc_hw_emulator)
endif()
