# Hardware bridge on EMULATED devices (tvmpc_hw_emulator): rehearsals and compositions that swap the
# simulator for the hardware bridge without a robot. Identical to hw_bridge.yaml except spine.transport,
# the device paths and safety.enable_on_start (the first valid low_cmd enables, once; faults still latch).
# Every key is described in docs/hardware.md. Units are in the key names. The robot name (topic prefix)
# comes from --robot, as for every service.
rate_hz: 500.0              # one SPIne exchange and one LowState_ per tick
dry_run: false              # true (or --dry-run): read sensors, never enable the motors
shutdown_damping_s: 0.5     # on SIGINT/SIGTERM: damp this long, then motors off and exit

spine:
  transport: emulator-socket         # spidev | emulator-socket (emulated boards served by tvmpc_hw_emulator)
  devices: [/tmp/tvmpc_hw_emulated/spine0.sock, /tmp/tvmpc_hw_emulated/spine1.sock]   # board 0: FR + FL, board 1: HR + HL
  speed_hz: 6000000
  emulator_timeout_ms: 5    # only for emulator-socket

conventions:                # robot <-> board, per leg FR, FL, HR, HL
  abad_sign: [-1, -1, 1, 1]
  hip_sign: [-1, 1, -1, 1]
  hip_offset_rad: [1.5707963267948966, -1.5707963267948966, -1.5707963267948966, 1.5707963267948966]
  knee_scale: [-0.6429, 0.6429, -0.6429, 0.6429]
  knee_offset_rad: [4.35, 4.35, 4.35, 4.35]
  torque_limit_nm: [17.0, 17.0, 26.0]   # ab/ad, hip, knee

imu:
  device: /tmp/tvmpc_hw_emulated/imu
  baud: 921600
  timeout_s: 0.05
  quaternion_direction: sensor_to_ned   # sensor_to_ned | ned_to_sensor
  R_body_sensor: [1, 0, 0,  0, -1, 0,  0, 0, -1]   # row-major, sensor axes x fwd, y right, z down
  gravity_m_s2: 9.80665

safety:                     # per joint type: ab/ad, hip, knee
  cmd_timeout_s: 0.02       # watchdog: no valid low_cmd this long -> damping
  enable_ramp_s: 1.0
  enable_on_start: true     # emulated devices only: the controller enables by sending commands
  damping_kd: [1.0, 1.0, 1.0]
  kp_max: [150.0, 150.0, 150.0]
  kd_max: [10.0, 10.0, 10.0]
  q_min_rad: [-1.2, -3.6, 0.2]
  q_max_rad: [1.2, 3.6, 2.9]
  qd_max_rad_s: [40.0, 40.0, 26.0]
  max_link_failures: 5
