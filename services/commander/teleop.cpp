#include "services/commander/teleop.hpp"

#include <algorithm>
#include <cmath>

namespace tvmpc::commander {

namespace {

constexpr uint8_t kJsButton = 0x01;
constexpr uint8_t kJsAxis = 0x02;
constexpr uint8_t kJsInit = 0x80;

bool Upright(Mode m) { return m == Mode::kBalance || m == Mode::kLocomotion; }

// Velocity change requested: only meaningful while upright; balance starts a trot.
InputResult Move(HighCommand* cmd) {
  if (!Upright(cmd->mode)) return InputResult::kIgnored;
  if (cmd->mode == Mode::kBalance) {
    cmd->mode = Mode::kLocomotion;
    if (cmd->gait == Gait::kStand) cmd->gait = Gait::kTrot;
  }
  return InputResult::kChanged;
}

void Stop(HighCommand* cmd) {
  cmd->velocity_body_m_s.setZero();
  cmd->yaw_rate_rad_s = 0;
}

InputResult Space(HighCommand* cmd) {
  switch (cmd->mode) {
    case Mode::kPassive:
    case Mode::kLieDown:
    case Mode::kDamping: cmd->mode = Mode::kStandUp; break;
    default:
      Stop(cmd);
      cmd->mode = Mode::kBalance;
      cmd->gait = Gait::kStand;
      break;
  }
  return InputResult::kChanged;
}

double Stick(int16_t value, double deadzone) {
  const double x = std::clamp(static_cast<double>(value) / 32767.0, -1.0, 1.0);
  if (std::abs(x) <= deadzone) return 0.0;
  return (x - std::copysign(deadzone, x)) / (1.0 - deadzone);
}

}  // namespace

InputResult ApplyKey(char key, const TeleopSettings& s, HighCommand* cmd) {
  Eigen::Vector3d& v = cmd->velocity_body_m_s;
  auto step = [&](double* value, double delta, double limit) {
    const InputResult r = Move(cmd);
    if (r == InputResult::kChanged) *value = std::clamp(*value + delta, -limit, limit);
    return r;
  };
  switch (key) {
    case 'w': return step(&v.x(), s.speed_step_m_s, s.max_speed_m_s);
    case 's': return step(&v.x(), -s.speed_step_m_s, s.max_speed_m_s);
    case 'a': return step(&v.y(), s.speed_step_m_s, s.max_lateral_speed_m_s);
    case 'd': return step(&v.y(), -s.speed_step_m_s, s.max_lateral_speed_m_s);
    case 'q': return step(&cmd->yaw_rate_rad_s, s.yaw_step_rad_s, s.max_yaw_rate_rad_s);
    case 'e': return step(&cmd->yaw_rate_rad_s, -s.yaw_step_rad_s, s.max_yaw_rate_rad_s);
    case ' ': return Space(cmd);
    case '0':
      if (!Upright(cmd->mode)) return InputResult::kIgnored;
      Stop(cmd);
      cmd->mode = Mode::kBalance;
      cmd->gait = Gait::kStand;
      return InputResult::kChanged;
    case '1': case '2': case '3': case '4': case '5': case '6':
      if (!Upright(cmd->mode)) return InputResult::kIgnored;
      cmd->mode = Mode::kLocomotion;
      cmd->gait = static_cast<Gait>(key - '0');  // 1 trot .. 6 gallop (Gait order)
      return InputResult::kChanged;
    case 'l':
      if (cmd->mode != Mode::kBalance && cmd->mode != Mode::kStandUp) return InputResult::kIgnored;
      Stop(cmd);
      cmd->mode = Mode::kLieDown;
      return InputResult::kChanged;
    case 'x':
      Stop(cmd);
      cmd->mode = Mode::kDamping;
      return InputResult::kChanged;
    case 'p':
      Stop(cmd);
      cmd->mode = Mode::kPassive;
      return InputResult::kChanged;
    case 27:
    case 'z': return InputResult::kQuit;
    default: return InputResult::kIgnored;
  }
}

InputResult ApplyJoystick(const JoystickEvent& e, const TeleopSettings& s, HighCommand* cmd) {
  const uint8_t type = e.type & static_cast<uint8_t>(~kJsInit);
  if (type == kJsAxis) {
    const double x = Stick(e.value, s.joystick_deadzone);
    Eigen::Vector3d& v = cmd->velocity_body_m_s;
    double* target = nullptr;
    double value = 0;
    switch (e.number) {
      case 0: target = &v.y(); value = -x * s.max_lateral_speed_m_s; break;  // stick right = -y
      case 1: target = &v.x(); value = -x * s.max_speed_m_s; break;          // stick up = negative axis
      case 3: target = &cmd->yaw_rate_rad_s; value = -x * s.max_yaw_rate_rad_s; break;
      default: return InputResult::kIgnored;
    }
    if (*target == value) return InputResult::kIgnored;
    if (value != 0 && Move(cmd) == InputResult::kIgnored) return InputResult::kIgnored;
    if (!Upright(cmd->mode)) return InputResult::kIgnored;
    *target = value;
    return InputResult::kChanged;
  }
  if (type == kJsButton && e.value == 1 && (e.type & kJsInit) == 0) {
    switch (e.number) {
      case 0: return ApplyKey(' ', s, cmd);
      case 1: return ApplyKey('x', s, cmd);
      case 2: return ApplyKey('1', s, cmd);
      case 3: return ApplyKey('0', s, cmd);
      default: return InputResult::kIgnored;
    }
  }
  return InputResult::kIgnored;
}

}  // namespace tvmpc::commander
