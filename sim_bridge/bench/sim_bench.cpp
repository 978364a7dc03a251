// sim_bench: real-time factor of the simulator core alone (in-process, no DDS), for a robot standing on
// flat ground under a joint PD at 2 ms ticks. Prints one line per variant:
//   constant command (the PD target never changes), and a command that changes every tick (stand PD with
//   a 1 Hz hip sway, what a controller does), for each integrator setting; plus the deviation of each
//   variant's trunk trajectory from a tight-accuracy reference run (CPodes, accuracy 1e-5).
// RTF is simulated time / CPU time of this process (wall-clock RTF in brackets; the machine is shared).
// Replay mode: the low_cmd stream of a recorded closed-loop run (deploy/launch ... --record FILE.jsonl) is
// fed open-loop to SimCore tick by tick (the bridge's order: Sense, SubmitCommand, Step), from the default
// config (configs/sim_bridge.yaml, folded start on flat ground, as the sim_trot composition). Prints CPU
// seconds per simulated second, internal steps / realizations / rejected steps per tick, and the largest
// trunk position difference from the recorded ground truth (0 when the physics code is unchanged: the
// replay is bit-identical) and from a tight-accuracy replay (CPodes 1e-5, only with --reference).
// Figures are recorded in docs/simulator.md.
// Usage: sim_bench [seconds_of_sim_time=4] [--integrator METHOD[:FIXED_STEP_S[:ACCURACY]] ...]
//        sim_bench --replay FILE.jsonl [--seconds S] [--reference] [--accuracy A ...]
//                  [--integrator METHOD[:FIXED_STEP_S[:ACCURACY]] ...]   (e.g. semi_explicit_euler2:0.00025)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "sim_bridge/bench/recording_replay.hpp"
#include "sim_bridge/integrator_factory.hpp"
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

// The simulator config every variant starts from: configs/sim_bridge.yaml of the source tree, or --config FILE.
std::string& ConfigPathSlot() {
  static std::string path = std::string(TVMPC_SOURCE_DIR) + "/configs/sim_bridge.yaml";
  return path;
}
const std::string& ConfigPath() { return ConfigPathSlot(); }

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

double MaxTrunkDeviation(const Result& a, const Result& ref) {
  double worst = 0.0;
  for (size_t i = 0; i < std::min(a.trunk.size(), ref.trunk.size()); ++i) {
    worst = std::max(worst, (a.trunk[i] - ref.trunk[i]).norm());
  }
  return worst;
}

struct ReplayResult {
  double cpu_s = 0.0;
  int ticks = 0;
  tvmpc::sim::IntegratorStats stats;
  std::vector<Eigen::Vector3d> trunk;  // every tick, after Step (trunk position of tick k + 1)
};

ReplayResult Replay(const SimConfig& c, const tvmpc::sim::bench::Recording& rec, int ticks) {
  SimCore sim(c, tvmpc::sim::LoadTerrain(c.terrain_file));
  ReplayResult r;
  tvmpc::sim::LowStateOutput ls;
  tvmpc::sim::GroundTruthOutput gt;
  r.trunk.reserve(static_cast<size_t>(ticks));
  const double cpu0 = CpuSeconds();
  for (int k = 0; k < ticks; ++k) {
    sim.Sense(&ls);  // the bridge publishes low_state and ground truth every tick
    sim.GetGroundTruth(&gt);
    if (k > 0) r.trunk.push_back(gt.position_W);
    if (rec.has_command[static_cast<size_t>(k)]) sim.SubmitCommand(rec.commands[static_cast<size_t>(k)]);
    if (sim.Step() != tvmpc::sim::StepStatus::kOk) {
      std::fprintf(stderr, "replay: integrator failed at tick %d\n", k);
      break;
    }
    r.ticks = k + 1;
  }
  sim.GetGroundTruth(&gt);
  r.trunk.push_back(gt.position_W);
  r.cpu_s = CpuSeconds() - cpu0;
  r.stats = sim.integrator_stats();
  return r;
}

// Largest |a - b| over the ticks both have (b may hold NaN for ticks not recorded); trunk[i] is tick i + 1.
double MaxDeviation(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b, size_t b_offset) {
  double worst = 0.0;
  for (size_t i = 0; i < a.size() && i + b_offset < b.size(); ++i) {
    if (b[i + b_offset].allFinite()) worst = std::max(worst, (a[i] - b[i + b_offset]).norm());
  }
  return worst;
}

// One replay variant: an integrator setting applied to the default config.
struct ReplaySetting {
  std::string label;
  tvmpc::sim::IntegratorConfig integrator;
};

// "semi_explicit_euler h=0.1 ms" (fixed step; "expl." when the contact damping is explicit) or "cpodes 3e-03".
std::string SettingLabel(const tvmpc::sim::IntegratorConfig& c) {
  const std::string name = tvmpc::sim::IntegratorMethodName(c.method);
  char label[96];
  if (c.fixed_step_s > 0.0) {
    std::snprintf(label, sizeof(label), "%s h=%.3g ms%s", name.c_str(), 1e3 * c.fixed_step_s,
                  c.implicit_contact_damping ? "" : " expl.");
  } else {
    std::snprintf(label, sizeof(label), "%s %.0e", name.c_str(), c.accuracy);
  }
  return label;
}

// "--integrator METHOD[:FIXED_STEP_S[:ACCURACY[:implicit|explicit]]]" (e.g. semi_explicit_euler:0.000125);
// false on a bad spec.
bool ParseIntegratorSpec(const std::string& spec, const SimConfig& base, ReplaySetting* out) {
  std::string error;
  out->integrator = base.integrator;
  if (!tvmpc::sim::ParseIntegratorSpec(spec, base.time.tick_s, &out->integrator, &error)) {
    std::fprintf(stderr, "sim_bench: --integrator %s\n", error.c_str());
    return false;
  }
  out->label = SettingLabel(out->integrator);
  return true;
}

int RunReplay(const std::string& path, double seconds, bool reference, const std::vector<ReplaySetting>& settings) {
  const SimConfig base = tvmpc::sim::LoadSimConfig(ConfigPath());
  const int max_ticks = static_cast<int>(std::min(seconds / base.time.tick_s + 0.5, 1e8));
  const tvmpc::sim::bench::Recording rec = tvmpc::sim::bench::LoadRecording(path, max_ticks);
  const int ticks = std::min<int>(max_ticks, static_cast<int>(rec.commands.size()));
  const double sim_s = ticks * base.time.tick_s;
  const int first = static_cast<int>(std::find(rec.has_command.begin(), rec.has_command.end(), true) -
                                     rec.has_command.begin());
  if (first > 0) {
    std::printf("note: the recording has no low_cmd before tick %d (recorder joined late): the replay is not the "
                "recorded run, its deviation from the recording is not a physics check\n",
                first);
  }
  std::printf("sim_bench replay of %s: %d ticks (%.2f s of sim time), default config (%s); CPU s per "
              "simulated s (RTF = its inverse)\n",
              path.c_str(), ticks, sim_s, SettingLabel(base.integrator).c_str());
  ReplayResult ref;
  if (reference) {
    SimConfig c = base;
    c.integrator = tvmpc::sim::IntegratorConfig{};  // CPodes, variable step
    c.integrator.accuracy = 1e-5;
    ref = Replay(c, rec, ticks);
    std::printf("  %-22s CPU %.3f s/s (RTF %.2fx)\n", "reference cpodes 1e-5", ref.cpu_s / sim_s, sim_s / ref.cpu_s);
  }
  std::vector<ReplaySetting> todo = settings;
  if (todo.empty()) {
    todo.push_back({SettingLabel(base.integrator) + " (config)", base.integrator});
  }
  for (const ReplaySetting& setting : todo) {
    SimConfig c = base;
    c.integrator = setting.integrator;
    const ReplayResult r = Replay(c, rec, ticks);
    const double per_tick = 1.0 / std::max(1, r.ticks);
    const char* name = setting.label.c_str();
    std::printf("  %-26s CPU %.3f s/s (RTF %.2fx)  per tick: steps %.2f, realizations %.1f, rejected steps %.2f, "
                "Newton failures %.2f; max trunk deviation from the recording %.2e m",
                name, r.cpu_s / sim_s, sim_s / r.cpu_s, r.stats.steps_taken * per_tick,
                r.stats.realizations * per_tick, r.stats.error_test_failures * per_tick,
                r.stats.convergence_failures * per_tick, MaxDeviation(r.trunk, rec.trunk_position, 1));
    if (reference) std::printf(", from the 1e-5 reference %.2e m", MaxDeviation(r.trunk, ref.trunk, 0));
    std::printf("\n");
  }
  return 0;
}

}  // namespace

constexpr const char* kUsage =
    "usage: sim_bench [SECONDS=4] [--config FILE] [--integrator SPEC ...]\n"
    "       sim_bench --replay FILE.jsonl [--seconds S] [--reference] [--accuracy A ...] [--integrator SPEC ...]\n"
    "SPEC: METHOD[:FIXED_STEP_S[:ACCURACY[:implicit|explicit]]], e.g. semi_explicit_euler:2e-4 or\n"
    "      semi_explicit_euler:1e-4::explicit (contact damping integrated explicitly); methods: cpodes,\n"
    "      runge_kutta_merson, runge_kutta_3, runge_kutta_2, explicit_euler, semi_explicit_euler,\n"
    "      semi_explicit_euler2, verlet. Prints CPU s per simulated s; docs/simulator.md has the figures.\n";

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::printf("%s", kUsage);
      return 0;
    }
  }
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--config") ConfigPathSlot() = argv[i + 1];
  }
  if (argc > 1 && std::string(argv[1]) == "--replay") {
    if (argc < 3) {
      std::fprintf(stderr, "%s", kUsage);
      return 2;
    }
    double seconds = 1e9;
    bool reference = false;
    std::vector<ReplaySetting> settings;
    const SimConfig defaults = tvmpc::sim::LoadSimConfig(ConfigPath());
    for (int i = 3; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--seconds" && i + 1 < argc) {
        seconds = std::atof(argv[++i]);
      } else if (arg == "--config" && i + 1 < argc) {
        ++i;  // read above
      } else if (arg == "--reference") {
        reference = true;
      } else if (arg == "--accuracy" && i + 1 < argc) {
        ReplaySetting cpodes;
        ParseIntegratorSpec(std::string("cpodes:0:") + argv[++i], defaults, &cpodes);
        settings.push_back(cpodes);
      } else if (arg == "--integrator" && i + 1 < argc) {
        ReplaySetting setting;
        if (!ParseIntegratorSpec(argv[++i], defaults, &setting)) return 2;
        settings.push_back(setting);
      } else {
        std::fprintf(stderr, "sim_bench: unknown argument %s\n", arg.c_str());
        return 2;
      }
    }
    return RunReplay(argv[2], seconds, reference, settings);
  }
  const double seconds = argc > 1 && argv[1][0] != '-' ? std::atof(argv[1]) : 4.0;
  const SimConfig base = tvmpc::sim::LoadSimConfig(ConfigPath());
  std::vector<Variant> chosen;  // --integrator SPEC ...: these instead of the built-in list
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--config") ++i;
    if (i >= argc || std::string(argv[i]) != "--integrator") continue;
    ReplaySetting setting;
    if (i + 1 >= argc || !ParseIntegratorSpec(argv[i + 1], base, &setting)) return 2;
    chosen.push_back({setting.label, [setting](SimConfig* c) { c->integrator = setting.integrator; }});
    ++i;
  }
  const int ticks = static_cast<int>(seconds / base.time.tick_s);
  auto integ = [](IntegratorMethod m, double accuracy, bool restart) {
    return [=](SimConfig* c) {
      c->integrator.method = m;
      c->integrator.accuracy = accuracy;
      c->integrator.restart_on_command = restart;
    };
  };
  auto fixed = [](IntegratorMethod m, double step_s) {
    return [=](SimConfig* c) {
      c->integrator.method = m;
      c->integrator.fixed_step_s = step_s;
    };
  };
  auto rotors = [&](IntegratorMethod m, double accuracy) {
    return [=](SimConfig* c) {
      integ(m, accuracy, true)(c);
      c->rotors.enabled = true;
    };
  };
  const std::vector<Variant> builtin = {
      {"cpodes 1e-3", integ(IntegratorMethod::kCpodes, 1e-3, false)},
      {"cpodes 3e-3", integ(IntegratorMethod::kCpodes, 3e-3, false)},
      {"cpodes 1e-2", integ(IntegratorMethod::kCpodes, 1e-2, false)},
      {"cpodes 1e-3 restart", integ(IntegratorMethod::kCpodes, 1e-3, true)},
      {"cpodes blend 0.5 ms", [&](SimConfig* c) { integ(IntegratorMethod::kCpodes, 1e-3, false)(c); c->command_blend_s = 5e-4; }},
      {"cpodes blend 1 ms", [&](SimConfig* c) { integ(IntegratorMethod::kCpodes, 1e-3, false)(c); c->command_blend_s = 1e-3; }},
      {"rk-merson 1e-3", integ(IntegratorMethod::kRungeKuttaMerson, 1e-3, true)},
      {"rotors, rk-merson 1e-3", rotors(IntegratorMethod::kRungeKuttaMerson, 1e-3)},
      {"semi-expl. euler h=0.5ms", fixed(IntegratorMethod::kSemiExplicitEuler, 5e-4)},
      {"semi-expl. euler h=0.25ms", fixed(IntegratorMethod::kSemiExplicitEuler, 2.5e-4)},
      {"semi-expl. euler2 h=0.5ms", fixed(IntegratorMethod::kSemiExplicitEuler2, 5e-4)},
      {"verlet h=0.5ms", fixed(IntegratorMethod::kVerlet, 5e-4)},
      {"rk3 h=0.5ms", fixed(IntegratorMethod::kRungeKutta3, 5e-4)},
      {"rk2 h=0.5ms", fixed(IntegratorMethod::kRungeKutta2, 5e-4)},
  };
  const std::vector<Variant>& variants = chosen.empty() ? builtin : chosen;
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
        std::printf("  max trunk deviation from reference %.2e m\n", MaxTrunkDeviation(r, ref));
      }
    }
  }
  return 0;
}
