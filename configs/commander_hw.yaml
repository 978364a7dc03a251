# Commander on the robot (deploy/compositions/hw_trot.yaml): configs/commander.yaml with the estimate as motion source.
motion_source: body_state      # hardware: no ground truth; time and metrics from the estimate
progress_period_s: 1.0         # wall time between progress lines on stderr
min_command_interval_s: 0.02   # velocity ramps: at most one HighCmd_ per this much scenario time
stall_timeout_s: 10.0          # wall time without trunk samples that ends a started scenario (failed)
teleop:                        # interactive mode (no --scenario): keyboard and joystick
  speed_step_m_s: 0.1
  yaw_step_rad_s: 0.2
  max_speed_m_s: 1.0
  max_lateral_speed_m_s: 0.4
  max_yaw_rate_rad_s: 1.5
  joystick_device: /dev/input/js0
  joystick_deadzone: 0.1
  resend_period_s: 0.5
