#include "sim_bridge/bench/recording_replay.hpp"

#include <fstream>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace tvmpc::sim::bench {

Recording LoadRecording(const std::string& path, int max_ticks) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the recording");
  Recording rec;
  std::vector<bool>& have_cmd = rec.has_command;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("\"topic\":\"low_cmd\"") == std::string::npos &&
        line.find("\"topic\":\"sim/ground_truth\"") == std::string::npos) {
      continue;
    }
    const nlohmann::json j = nlohmann::json::parse(line);
    const nlohmann::json& data = j.at("data");
    const int64_t tick = data.at("tick").get<int64_t>();
    if (tick < 0 || tick >= max_ticks) continue;
    const size_t k = static_cast<size_t>(tick);
    if (j.at("topic") == "low_cmd") {
      if (have_cmd.size() <= k) {
        have_cmd.resize(k + 1, false);
        rec.commands.resize(k + 1);
      }
      if (have_cmd[k]) continue;
      const nlohmann::json& motors = data.at("motors");
      if (motors.size() < static_cast<size_t>(kNumJoints)) throw std::runtime_error(path + ": low_cmd with < 12 motors");
      LowCmdInput& cmd = rec.commands[k];
      cmd.tick = k;
      for (int m = 0; m < kNumJoints; ++m) {
        const nlohmann::json& mj = motors[static_cast<size_t>(m)];
        JointCommand& jc = cmd.joints[static_cast<size_t>(m)];
        jc.mode = mj.at("mode").get<uint8_t>();
        jc.q = mj.at("q").get<double>();
        jc.dq = mj.at("dq").get<double>();
        jc.kp = mj.at("kp").get<double>();
        jc.kd = mj.at("kd").get<double>();
        jc.tau = mj.at("tau").get<double>();
      }
      have_cmd[k] = true;
    } else {
      if (rec.trunk_position.size() <= k) rec.trunk_position.resize(k + 1, Eigen::Vector3d::Constant(nan));
      const nlohmann::json& p = data.at("position");
      rec.trunk_position[k] = Eigen::Vector3d(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>());
    }
  }
  if (rec.commands.empty()) throw std::runtime_error(path + ": no low_cmd in the recording");
  return rec;
}

}  // namespace tvmpc::sim::bench
