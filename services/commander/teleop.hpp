#pragma once
// Interactive control: key presses and joystick events mapped onto a HighCommand. Pure logic
// (teleop_devices.hpp reads the raw terminal and /dev/input/js*).
//
// Keys: w/s forward/backward velocity ±step, a/d left/right velocity ±step, q/e yaw rate
// left/right ±step (a velocity key in balance starts trotting); space: passive/lie down/damping
// → stand up, stand up → balance, otherwise stop (zero velocity, balance); digits 1..6 gaits
// trot, bound, pronk, pace, walk, gallop (locomotion), 0 stand in place (balance); l lie down;
// x damping; p passive; Esc or z quits. Joystick: left stick x/y lateral/forward velocity, right
// stick x yaw rate (scaled to the maxima), button 0 = space, 1 = damping, 2 = trot, 3 = stop.
#include <cstdint>
#include <string>

#include "services/commander/timeline.hpp"

namespace tvmpc::commander {

struct TeleopSettings {
  double speed_step_m_s = 0.1;
  double yaw_step_rad_s = 0.2;
  double max_speed_m_s = 1.0;          // |v_x| limit
  double max_lateral_speed_m_s = 0.4;  // |v_y| limit
  double max_yaw_rate_rad_s = 1.5;
  double joystick_deadzone = 0.1;  // fraction of full stick travel ignored around the centre
  std::string joystick_device = "/dev/input/js0";
  double resend_period_s = 0.5;  // the current command is re-sent this often (wall time)
};

enum class InputResult { kIgnored, kChanged, kQuit };

InputResult ApplyKey(char key, const TeleopSettings& settings, HighCommand* cmd);

// The fields of Linux's struct js_event (linux/joystick.h) that matter here.
struct JoystickEvent {
  uint8_t type = 0;    // JS_EVENT_BUTTON 0x01, JS_EVENT_AXIS 0x02, JS_EVENT_INIT 0x80 (or-ed)
  uint8_t number = 0;  // axis or button index
  int16_t value = 0;   // axis -32767..32767; button 0/1
};

InputResult ApplyJoystick(const JoystickEvent& event, const TeleopSettings& settings, HighCommand* cmd);

}  // namespace tvmpc::commander
