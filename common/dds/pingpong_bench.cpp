// Cross-process round-trip figures for the lockstep path: this process writes LowState_ for
// tick k, a child (this executable with --echo) answers with LowCmd_ for tick k, both with the
// lockstep QoS over the loopback profile. Prints round-trip percentiles and the implied upper
// bound on the lockstep tick rate (one bridge <-> controller exchange per tick, no compute).
//   tvmpc_dds_pingpong [--iterations N]
// Figures only; nothing is asserted.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "common/dds/dds.hpp"
#include "common/dds/domain_id.hpp"

extern char** environ;

namespace tvmpc::dds {
namespace {

constexpr uint64_t kStopTick = ~0ull;

int64_t NowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

struct Endpoints {
  explicit Endpoints(uint32_t domain)
      : participant(domain),
        state_topic(participant, msg::TopicName("pingpong", msg::topic::kLowState)),
        cmd_topic(participant, msg::TopicName("pingpong", msg::topic::kLowCmd)) {}
  Participant participant;
  Topic<msg::LowState> state_topic;
  Topic<msg::LowCmd> cmd_topic;
};

int Echo(uint32_t domain) {
  Endpoints e(domain);
  Reader<msg::LowState> states(e.participant, e.state_topic, TopicQos("low_state", true, false));
  Writer<msg::LowCmd> cmds(e.participant, e.cmd_topic, TopicQos("low_cmd", true, true));
  msg::LowState state{};
  msg::LowCmd cmd{};
  while (true) {
    if (!states.WaitForData(DDS_SECS(10))) return 1;  // parent gone
    while (states.TakeLatest(&state)) {
      if (state.tick == kStopTick) return 0;
      cmd.tick = state.tick;
      cmd.motors[0].q = state.motors[0].q;
      msg::SetChecksum(&cmd);
      cmds.Write(cmd);
    }
  }
}

int Ping(const char* self, uint32_t domain, int iterations) {
  const std::string domain_text = std::to_string(domain);
  std::vector<char*> argv{const_cast<char*>(self), const_cast<char*>("--echo"),
                          const_cast<char*>(domain_text.c_str()), nullptr};
  pid_t child = -1;
  if (posix_spawn(&child, self, nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "pingpong: cannot start the echo process\n");
    return 1;
  }
  int rc = 0;
  {
    Endpoints e(domain);
    Writer<msg::LowState> states(e.participant, e.state_topic, TopicQos("low_state", true, true));
    Reader<msg::LowCmd> cmds(e.participant, e.cmd_topic, TopicQos("low_cmd", true, false));
    if (!states.WaitForReaders(1, DDS_SECS(10)) || !cmds.WaitForWriters(1, DDS_SECS(10))) {
      std::fprintf(stderr, "pingpong: echo process not discovered within 10 s\n");
      rc = 1;
    } else {
      msg::LowState state{};
      msg::LowCmd cmd{};
      std::vector<double> rtt_us;
      rtt_us.reserve(static_cast<size_t>(iterations));
      const int warmup = 200;
      int lost = 0;
      for (int i = 0; i < warmup + iterations; ++i) {
        state.tick = static_cast<uint64_t>(i);
        const int64_t start = NowNs();
        states.Write(state);
        bool answered = false;
        while (!answered && cmds.WaitForData(DDS_SECS(1))) {
          while (cmds.TakeLatest(&cmd)) answered = answered || cmd.tick == state.tick;
        }
        if (!answered) {
          ++lost;
          continue;
        }
        if (i >= warmup) rtt_us.push_back(static_cast<double>(NowNs() - start) * 1e-3);
      }
      state.tick = kStopTick;
      states.Write(state);
      states.WaitForAcks(DDS_SECS(2));
      std::sort(rtt_us.begin(), rtt_us.end());
      auto pct = [&](double p) {
        return rtt_us.empty() ? 0.0 : rtt_us[static_cast<size_t>(p * (rtt_us.size() - 1))];
      };
      std::printf("LowState_ -> LowCmd_ round trip across processes (lockstep QoS, loopback)\n");
      std::printf("  samples %zu, unanswered %d\n", rtt_us.size(), lost);
      std::printf("  min %.1f us, median %.1f us, p90 %.1f us, p99 %.1f us, max %.1f us\n",
                  pct(0.0), pct(0.5), pct(0.9), pct(0.99), pct(1.0));
      if (pct(0.5) > 0) {
        std::printf("  lockstep tick rate bound from the median: %.0f Hz\n", 1e6 / pct(0.5));
      }
    }
  }
  for (int i = 0; i < 300; ++i) {  // up to 3 s for a clean exit, then kill
    if (waitpid(child, nullptr, WNOHANG) == child) return rc;
    usleep(10'000);
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  return rc;
}

}  // namespace
}  // namespace tvmpc::dds

int main(int argc, char** argv) {
  setenv("CYCLONEDDS_URI", "file://" TVMPC_SOURCE_DIR "/configs/dds/loopback.xml", 0);
  if (argc == 3 && std::strcmp(argv[1], "--echo") == 0) {
    return tvmpc::dds::Echo(static_cast<uint32_t>(std::atoi(argv[2])));
  }
  int iterations = 2000;
  if (argc == 3 && std::strcmp(argv[1], "--iterations") == 0) iterations = std::atoi(argv[2]);
  else if (argc != 1) {
    std::fprintf(stderr, "usage: %s [--iterations N]\n", argv[0]);
    return 2;
  }
  return tvmpc::dds::Ping("/proc/self/exe", tvmpc::dds::UniqueDomainId("pingpong"), iterations);
}
