#pragma once
// The two SPIne boards as one device: Write() performs one full-duplex exchange per board (the
// command frame out, the board's data frame back) and Read() returns the joint state decoded from
// the last exchange. Loop order per tick: Read (data of the previous exchange) -> compute -> Write
// (next exchange).
//
// A board whose reply failed (transfer error, bad checksum) is marked invalid in JointMeasurements
// and its previous joint values are kept; failures are counted per board. Deactivate() sends one
// frame with all flags off to each board (motors off).
#include <array>
#include <cstdint>
#include <functional>
#include <memory>

#include "services/hw_bridge/device.hpp"
#include "services/hw_bridge/joint_conventions.hpp"
#include "services/hw_bridge/spi_transport.hpp"

namespace tvmpc::hw {

struct SpineCounters {
  std::array<uint64_t, kNumBoards> exchanges{};
  std::array<uint64_t, kNumBoards> bad_checksums{};
  std::array<uint64_t, kNumBoards> transfer_errors{};
  std::array<uint64_t, kNumBoards> consecutive_failures{};
};

class SpineDevice final : public Device {
 public:
  // Makes the transport of one board; called in Configure() (may throw, naming the device).
  using TransportFactory = std::function<std::unique_ptr<SpiTransport>(int board)>;

  SpineDevice(const JointConventions& conventions, TransportFactory factory);

  DeviceStatus Read(JointMeasurements* out) const;
  // kOk if both boards answered with a valid frame, kError otherwise (the valid board's data is
  // still used).
  DeviceStatus Write(const JointCommands& commands);

  const SpineCounters& counters() const { return counters_; }
  const JointConventions& conventions() const { return conventions_; }

 protected:
  void OnConfigure() override;
  void OnActivate() override;
  void OnDeactivate() noexcept override;

 private:
  DeviceStatus Exchange(const JointCommands& commands);

  JointConventions conventions_;
  TransportFactory factory_;
  std::array<std::unique_ptr<SpiTransport>, kNumBoards> transports_;
  JointMeasurements measurements_;
  SpineCounters counters_;
};

}  // namespace tvmpc::hw
