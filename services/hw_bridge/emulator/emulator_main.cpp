// tvmpc_hw_emulator: EMULATED Mini Cheetah hardware for tests and rehearsals — two SPIne boards on
// AF_UNIX SOCK_SEQPACKET sockets (paths = spine.devices of the bridge config, which must select
// `transport: emulator-socket`) and a MIP IMU on a pseudo-terminal (imu.device of the config
// becomes a symlink to the pty slave). The bridge under test is the real tvmpc_hw_bridge with the
// same config.
//
// --record PATH appends every command transfer received: 1 byte board index + 132 raw bytes per
// record.
// --ready-file PATH is written once all devices exist. SIGINT/SIGTERM: remove the sockets and link,
// exit 0.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <sys/timerfd.h>
#include <sys/un.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "services/hw_bridge/emulator/mip_imu_emulator.hpp"
#include "services/hw_bridge/emulator/spine_board_emulator.hpp"
#include "services/hw_bridge/hw_bridge_config.hpp"

namespace tvmpc::hw::emulator {
namespace {

struct Options {
  std::string config_path;
  std::string record_path;
  std::string ready_file;
  std::string initial_pose = "folded";
  double imu_rate_hz = 500.0;
  int imu_garbage_bytes = 0;
  double imu_roll_rad = 0.0;
  uint32_t seed = 1;
};

int Listen(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error("emulator: socket(): " + std::string(std::strerror(errno)));
  sockaddr_un addr;
  std::memset(&addr, 0, sizeof(addr));
  addr.sun_family = AF_UNIX;
  if (path.size() >= sizeof(addr.sun_path))
    throw std::runtime_error("emulator: socket path too long: " + path);
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  ::unlink(path.c_str());
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) < 0 ||
      ::listen(fd, 1) < 0) {
    throw std::runtime_error("emulator: cannot listen on '" + path + "': " + std::strerror(errno));
  }
  return fd;
}

int Run(const Options& opt) {
  const HwBridgeConfig cfg = LoadHwBridgeConfig(opt.config_path);
  if (cfg.spine.transport != SpineTransportKind::kEmulatorSocket) {
    throw std::runtime_error(
        "emulator: " + opt.config_path +
        ": spine.transport must be emulator-socket (refusing to shadow real devices)");
  }
  JointVector q0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (opt.initial_pose == "folded") {
      q0.segment<3>(3 * leg) << 0.0, -1.4, 2.7;
    } else if (opt.initial_pose == "stand") {
      q0.segment<3>(3 * leg) << 0.0, -0.8, 1.6;
    } else {
      throw std::runtime_error("emulator: --initial-pose must be folded or stand");
    }
  }
  // Rehearsal configs put the devices under a fresh /tmp folder: create the folders.
  for (const std::string& path : {cfg.spine.devices[0], cfg.spine.devices[1], cfg.imu.device}) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
  }
  MotorModelConfig model;
  model.period_s = 1.0 / cfg.rate_hz;
  // The IMU link first: once the board sockets exist, a connecting bridge finds every device.
  PtyImuEmulator imu(cfg.imu.device, opt.seed);
  std::array<std::unique_ptr<SpineBoardEmulator>, kNumBoards> boards;
  std::array<int, kNumBoards> listen_fds{-1, -1};
  std::array<int, kNumBoards> client_fds{-1, -1};
  for (int b = 0; b < kNumBoards; ++b) {
    boards[static_cast<size_t>(b)] =
        std::make_unique<SpineBoardEmulator>(b, cfg.conventions, model, q0);
    boards[static_cast<size_t>(b)]->set_keep_frames(false);
    listen_fds[static_cast<size_t>(b)] = Listen(cfg.spine.devices[static_cast<size_t>(b)]);
  }
  std::ofstream record;
  if (!opt.record_path.empty()) {
    record.open(opt.record_path, std::ios::binary | std::ios::trunc);
    if (!record)
      throw std::runtime_error("emulator: cannot write --record file " + opt.record_path);
  }

  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigprocmask(SIG_BLOCK, &mask, nullptr);
  const int sig_fd = ::signalfd(-1, &mask, SFD_CLOEXEC);
  const int timer_fd = ::timerfd_create(CLOCK_MONOTONIC, TFD_CLOEXEC);
  const long period_ns = static_cast<long>(1e9 / opt.imu_rate_hz);
  itimerspec spec{{period_ns / 1000000000L, period_ns % 1000000000L}, {0, 1000000}};
  ::timerfd_settime(timer_fd, 0, &spec, nullptr);

  if (!opt.ready_file.empty()) {
    std::ofstream ready(opt.ready_file);
    ready << imu.slave_path() << "\n";
  }
  std::cerr << "tvmpc_hw_emulator: boards on " << cfg.spine.devices[0] << ", "
            << cfg.spine.devices[1] << "; IMU " << cfg.imu.device << " -> " << imu.slave_path()
            << "\n";

  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(opt.imu_roll_rad, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d accel_B =
      q_WB.conjugate() * Eigen::Vector3d(0.0, 0.0, cfg.imu.gravity_m_s2);
  const MipImuSample sample = MipSampleFromBody(cfg.imu, q_WB, Eigen::Vector3d::Zero(), accel_B);
  uint64_t imu_ticks = 0;
  // On SIGINT/SIGTERM keep serving connected bridges for up to kDrainS so that a bridge stopped at
  // the same time (launcher teardown) can still send its damping and motors-off frames.
  constexpr double kDrainS = 2.0;
  bool stopping = false;
  auto stop_deadline = std::chrono::steady_clock::now();
  while (true) {
    if (stopping && ((client_fds[0] < 0 && client_fds[1] < 0) ||
                     std::chrono::steady_clock::now() > stop_deadline)) {
      break;
    }
    std::array<pollfd, 6> fds{};
    fds[0] = {sig_fd, POLLIN, 0};
    fds[1] = {timer_fd, POLLIN, 0};
    for (int b = 0; b < kNumBoards; ++b) {
      const auto bi = static_cast<size_t>(b);
      fds[2 + bi] = {stopping ? -1 : listen_fds[bi], POLLIN, 0};
      fds[4 + bi] = {client_fds[bi], POLLIN, 0};  // fd -1 is ignored by poll
    }
    if (::poll(fds.data(), fds.size(), 100) < 0 && errno != EINTR) break;
    if (fds[0].revents & POLLIN) {
      signalfd_siginfo info;
      if (::read(sig_fd, &info, sizeof(info)) < 0 || stopping) break;  // a second signal: exit now
      stopping = true;
      stop_deadline = std::chrono::steady_clock::now() +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(kDrainS));
    }
    if (fds[1].revents & POLLIN) {
      uint64_t expirations = 0;
      if (::read(timer_fd, &expirations, sizeof(expirations)) == sizeof(expirations)) {
        const int garbage =
            (opt.imu_garbage_bytes > 0 && imu_ticks % 10 == 5) ? opt.imu_garbage_bytes : 0;
        imu.Send(sample, garbage);
        ++imu_ticks;
      }
    }
    for (int b = 0; b < kNumBoards; ++b) {
      const auto bi = static_cast<size_t>(b);
      if (fds[2 + bi].revents & POLLIN) {
        const int fd = ::accept4(listen_fds[bi], nullptr, nullptr, SOCK_CLOEXEC);
        if (fd >= 0) {
          if (client_fds[bi] >= 0) ::close(client_fds[bi]);
          client_fds[bi] = fd;
        }
      }
      if (client_fds[bi] >= 0 && (fds[4 + bi].revents & (POLLIN | POLLHUP | POLLERR))) {
        if (!ServeOneTransfer(client_fds[bi], boards[bi].get())) {
          ::close(client_fds[bi]);
          client_fds[bi] = -1;
        } else if (record.is_open()) {
          const char index = static_cast<char>(b);
          record.write(&index, 1);
          record.write(reinterpret_cast<const char*>(boards[bi]->last_frame().bytes.data()),
                       static_cast<std::streamsize>(kSpineTransferBytes));
          record.flush();
        }
      }
    }
  }
  for (int b = 0; b < kNumBoards; ++b) {
    const auto bi = static_cast<size_t>(b);
    if (client_fds[bi] >= 0) ::close(client_fds[bi]);
    ::close(listen_fds[bi]);
    ::unlink(cfg.spine.devices[bi].c_str());
  }
  std::cerr << "tvmpc_hw_emulator: stopped after " << boards[0]->frames_received() << " + "
            << boards[1]->frames_received() << " frames, " << imu.packets_sent()
            << " IMU packets\n";
  return 0;
}

}  // namespace
}  // namespace tvmpc::hw::emulator

int main(int argc, char** argv) {
  tvmpc::hw::emulator::Options opt;
  CLI::App app{"Emulated SPIne boards and MIP IMU for tvmpc_hw_bridge (no real hardware)"};
  app.add_option("--config", opt.config_path, "bridge config (spine.transport: emulator-socket)")
      ->required();
  app.add_option("--record", opt.record_path,
                 "append every received command transfer to this file");
  app.add_option("--ready-file", opt.ready_file, "written when the devices exist");
  app.add_option("--initial-pose", opt.initial_pose, "folded | stand");
  app.add_option("--imu-rate-hz", opt.imu_rate_hz, "MIP packet rate");
  app.add_option("--imu-garbage-bytes", opt.imu_garbage_bytes,
                 "random bytes before every 10th packet");
  app.add_option("--imu-roll-rad", opt.imu_roll_rad, "static body roll reported by the IMU");
  app.add_option("--seed", opt.seed, "seed of the garbage bytes");
  std::string ignored_robot;
  unsigned ignored_domain = 0;
  app.add_option("--robot", ignored_robot,
                 "accepted for the launcher; the emulator is not on the bus");
  app.add_option("--domain", ignored_domain,
                 "accepted for the launcher; the emulator is not on the bus");
  CLI11_PARSE(app, argc, argv);
  try {
    return tvmpc::hw::emulator::Run(opt);
  } catch (const std::exception& e) {
    std::cerr << "tvmpc_hw_emulator: " << e.what() << "\n";
    return 1;
  }
}
