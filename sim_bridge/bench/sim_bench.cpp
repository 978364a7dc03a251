// sim_bench: real-time factor of the simulator core alone (in-process, no DDS), for a robot standing on
// flat ground under a joint PD at 2 ms ticks. Prints one line per variant:
//   constant command (the PD target never changes), and a command that changes every tick (stand PD with
//   a 1 Hz hip sway, what a controller does), for each integrator setting; plus the deviation of each
//   variant's trunk trajectory from a tight-accuracy reference run (CPodes, accuracy 1e-5).
// RTF is simulated time / CPU time of this process (wall-clock RTF in brackets; the machine is shared).
// Figures are recorded in docs/simulator.md.
// Usage: sim_bench [seconds_of_sim_time=4]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "sim_bridge/sim_core.hpp"

namespace {

using tvmpc::sim::IntegratorMethod;
using tvmpc::sim::LowCmdInput;
using tvmpc::sim::SimConfig;
using tvmpc::sim::SimCore;

struct Variant {
  std::string name;
  std::function<void(SimConfig*)> tweak;
};

double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

LowCmdInput StandCommand(int tick, bool sway) {
  LowCmdInput cmd;
  const double leg_q[3] = {0.0, -0.8, 1.6};
  for (int j = 0; j < tvmpc::sim::kNumJoints; ++j) {
    cmd.joints[j].mode = 1;
    cmd.joints[j].q = leg_q[j % 3];
    cmd.joints[j].kp = 60.0;
    cmd.joints[j].kd = 2.0;
  }
  if (sway) {
    for (int leg = 0; leg < 4; ++leg) cmd.joints[3 * leg + 1].q += 0.15 * std::sin(2 * M_PI * 1.0 * tick * 0.002);
  }
  return cmd;
}

struct Result {
  double wall_s = 0.0;
  double cpu_s = 0.0;
  std::vector<Eigen::Vector3d> trunk;  // trunk position every 50 ticks
  int64_t steps = 0;
};

Result Run(const SimConfig& base, const Variant& v, bool sway, int ticks) {
  SimConfig c = base;
  v.tweak(&c);
  c.initial.pose = tvmpc::sim::InitialPose::kStanding;
  SimCore sim(c, tvmpc::sim::FlatTerrain(0.8));
  Result r;
  tvmpc::sim::LowStateOutput ls;
  tvmpc::sim::GroundTruthOutput gt;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = CpuSeconds();
  for (int k = 0; k < ticks; ++k) {
    sim.Sense(&ls);
    sim.SubmitCommand(StandCommand(k, sway));
    if (sim.Step() != tvmpc::sim::StepStatus::kOk) {
      std::fprintf(stderr, "%s: integrator failed at tick %d\n", v.name.c_str(), k);
      break;
    }
    if (k % 50 == 0) {
      sim.GetGroundTruth(&gt);
      r.trunk.push_back(gt.position_W);
    }
  }
  r.cpu_s = CpuSeconds() - cpu0;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.steps = sim.integrator_stats().steps_taken;
  return r;
}

double MaxDeviation(const Result& a, const Result& ref) {
  double worst = 0.0;
  for (size_t i = 0; i < std::min(a.trunk.size(), ref.trunk.size()); ++i) {
    worst = std::max(worst, (a.trunk[i] - ref.trunk[i]).norm());
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 4.0;
  const SimConfig base = tvmpc::sim::LoadSimConfig(std::string(TVMPC_SOURCE_DIR) + "/configs/sim_bridge.yaml");
  const int ticks = static_cast<int>(seconds / base.time.tick_s);
  auto integ = [](IntegratorMethod m, double accuracy, bool restart) {
    return [=](SimConfig* c) {
      c->integrator.method = m;
      c->integrator.accuracy = accuracy;
      c->integrator.restart_on_command = restart;
    };
  };
  auto rotors = [&](IntegratorMethod m, double accuracy) {
    return [=](SimConfig* c) {
      integ(m, accuracy, true)(c);
      c->rotors.enabled = true;
    };
  };
  const std::vector<Variant> variants = {
      {"cpodes 1e-3 (default)", integ(IntegratorMethod::kCpodes, 1e-3, false)},
      {"cpodes 1e-3 restart", integ(IntegratorMethod::kCpodes, 1e-3, true)},
      {"cpodes blend 0.5 ms", [&](SimConfig* c) { integ(IntegratorMethod::kCpodes, 1e-3, false)(c); c->command_blend_s = 5e-4; }},
      {"cpodes blend 1 ms", [&](SimConfig* c) { integ(IntegratorMethod::kCpodes, 1e-3, false)(c); c->command_blend_s = 1e-3; }},
      {"rk-merson 1e-3", integ(IntegratorMethod::kRungeKuttaMerson, 1e-3, true)},
      {"rotors, rk-merson 1e-3", rotors(IntegratorMethod::kRungeKuttaMerson, 1e-3)},
  };
  const Variant reference{"reference cpodes 1e-5", integ(IntegratorMethod::kCpodes, 1e-5, true)};
  std::printf("sim_bench: %.1f s of sim time, tick %.4f s, standing PD on flat ground; RTF = sim time / CPU time "
              "of this process (wall-clock RTF in brackets)\n",
              seconds, base.time.tick_s);
  for (bool sway : {false, true}) {
    const Result ref = Run(base, reference, sway, ticks);
    std::printf("%s command:\n", sway ? "changing (1 Hz sway)" : "constant");
    std::printf("  %-24s RTF %6.2fx [%6.2fx]  steps/tick %5.2f\n", reference.name.c_str(), seconds / ref.cpu_s,
                seconds / ref.wall_s, static_cast<double>(ref.steps) / ticks);
    for (const Variant& v : variants) {
      const Result r = Run(base, v, sway, ticks);
      std::printf("  %-24s RTF %6.2fx [%6.2fx]  steps/tick %5.2f", v.name.c_str(), seconds / r.cpu_s,
                  seconds / r.wall_s, static_cast<double>(r.steps) / ticks);
      if (v.name.rfind("rotors", 0) == 0) {
        std::printf("  (other physics: no reference)\n");
      } else {
        std::printf("  max trunk deviation from reference %.2e m\n", MaxDeviation(r, ref));
      }
    }
  }
  return 0;
}
