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
    tests/alloc_counter.cpp
  DEPS tvmpc_hw tvmpc_hw_emulation
  LABELS unit
  TIMEOUT 60)

add_executable(tvmpc_hw_emulator emulator/emulator_main.cpp)
target_link_libraries(tvmpc_hw_emulator PRIVATE tvmpc_hw_emulation CLI11::CLI11)
tvmpc_warnings(tvmpc_hw_emulator)
