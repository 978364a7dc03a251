#include "common/wbc/wbc_settings_config.hpp"

namespace tvmpc::wbc {
namespace {

Eigen::Vector3d NonNegative3(const config::Node& node, const std::string& key) {
  const Eigen::VectorXd v = node.GetVector(key, 3);
  node.Check(v.allFinite() && (v.array() >= 0.0).all(), key, "three finite numbers >= 0");
  return v;
}

TaskGains ReadGains(const config::Node& node) {
  TaskGains g;
  g.kp = NonNegative3(node, "kp_per_s2");
  g.kd = NonNegative3(node, "kd_per_s");
  return g;
}

}  // namespace

WbcSettings ReadWbcSettings(const config::Node& section) {
  WbcSettings s;
  s.body_position = ReadGains(section.Child("body_position"));
  s.body_orientation = ReadGains(section.Child("body_orientation"));
  s.foot = ReadGains(section.Child("swing_foot"));
  s.weight_floating_base = section.Get<double>("weight_floating_base");
  section.Check(s.weight_floating_base > 0.0, "weight_floating_base", "a positive weight");
  s.weight_force = section.Get<double>("weight_force");
  section.Check(s.weight_force > 0.0, "weight_force", "a positive weight");
  s.fz_min_n = section.Get<double>("fz_min_n");
  s.fz_max_n = section.Get<double>("fz_max_n");
  section.Check(s.fz_min_n >= 0.0 && s.fz_max_n > s.fz_min_n, "fz_max_n", "0 <= fz_min_n < fz_max_n");
  s.pinv_tolerance = section.GetOr<double>("pinv_tolerance", 1e-10);
  section.Check(s.pinv_tolerance > 0.0 && s.pinv_tolerance < 1e-2, "pinv_tolerance", "a number in (0, 0.01)");
  return s;
}

}  // namespace tvmpc::wbc
