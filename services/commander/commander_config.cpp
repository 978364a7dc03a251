#include "services/commander/commander_config.hpp"

namespace tvmpc::commander {

CommanderConfig LoadCommanderConfig(const config::Node& root) {
  CommanderConfig c;
  c.motion_source = root.GetEnum<MotionSource>(
      "motion_source", {{"ground_truth", MotionSource::kGroundTruth}, {"body_state", MotionSource::kBodyState}});
  CommanderSettings& s = c.settings;
  s.progress_period_s = root.GetOr<double>("progress_period_s", s.progress_period_s);
  root.Check(s.progress_period_s > 0, "progress_period_s", "a period > 0 [s]");
  s.min_command_interval_s = root.GetOr<double>("min_command_interval_s", s.min_command_interval_s);
  root.Check(s.min_command_interval_s >= 0, "min_command_interval_s", "a time >= 0 [s]");
  s.stall_timeout_s = root.GetOr<double>("stall_timeout_s", s.stall_timeout_s);
  root.Check(s.stall_timeout_s > 0, "stall_timeout_s", "a time > 0 [s]");
  if (root.Has("teleop")) {
    const config::Node t = root.Child("teleop");
    TeleopSettings& k = c.teleop;
    k.speed_step_m_s = t.GetOr<double>("speed_step_m_s", k.speed_step_m_s);
    k.yaw_step_rad_s = t.GetOr<double>("yaw_step_rad_s", k.yaw_step_rad_s);
    k.max_speed_m_s = t.GetOr<double>("max_speed_m_s", k.max_speed_m_s);
    k.max_lateral_speed_m_s = t.GetOr<double>("max_lateral_speed_m_s", k.max_lateral_speed_m_s);
    k.max_yaw_rate_rad_s = t.GetOr<double>("max_yaw_rate_rad_s", k.max_yaw_rate_rad_s);
    k.joystick_deadzone = t.GetOr<double>("joystick_deadzone", k.joystick_deadzone);
    k.joystick_device = t.GetOr<std::string>("joystick_device", k.joystick_device);
    k.resend_period_s = t.GetOr<double>("resend_period_s", k.resend_period_s);
    for (const char* key : {"speed_step_m_s", "yaw_step_rad_s", "max_speed_m_s", "max_lateral_speed_m_s",
                            "max_yaw_rate_rad_s", "resend_period_s"}) {
      if (t.Has(key)) t.Check(t.Get<double>(key) > 0, key, "a number > 0");
    }
    t.Check(k.joystick_deadzone >= 0 && k.joystick_deadzone < 1, "joystick_deadzone", "a fraction in [0, 1)");
  }
  root.Finish();
  return c;
}

CommanderConfig LoadCommanderConfigFile(const std::string& path, const std::vector<std::string>& sets) {
  return LoadCommanderConfig(config::Node::LoadFile(path, sets));
}

}  // namespace tvmpc::commander
