#pragma once
// Byte transports for one SPIne board: a full-duplex transfer of n bytes out and n bytes in.
//
//  - SpidevTransport: the real Linux spidev device (ioctl SPI_IOC_MESSAGE(1), SPI mode 0, 8
//  bits/word).
//  - SocketTransport: EMULATED hardware. A connected AF_UNIX SOCK_SEQPACKET socket (a listening
//  emulator at a
//    path, or one end of a socketpair in unit tests). A full-duplex transfer is emulated as one
//    datagram out (exactly the n bytes that would be clocked onto MOSI) and one datagram back
//    (exactly the n bytes the board would clock onto MISO). The emulator prepares its reply BEFORE
//    it decodes the command, as a real SPI slave must (MISO bytes leave while MOSI bytes arrive),
//    so the reply never depends on the same transfer's command.
#include <cstddef>
#include <cstdint>
#include <string>

namespace tvmpc::hw {

enum class TransferStatus {
  kOk,
  kIoError,  // the syscall failed (device gone, peer closed)
  kTimeout,  // (socket only) no reply within the timeout
  kShort,    // fewer bytes than requested came back
};

const char* TransferStatusName(TransferStatus status);

// Interface: a full-duplex transfer. Implementations never throw or allocate in Transfer().
class SpiTransport {
 public:
  virtual ~SpiTransport() = default;
  virtual TransferStatus Transfer(const uint8_t* tx, uint8_t* rx, std::size_t n) = 0;
};

// A spidev character device, configured at construction (throws std::runtime_error naming the
// path).
class SpidevTransport final : public SpiTransport {
 public:
  SpidevTransport(const std::string& path, uint32_t speed_hz);
  ~SpidevTransport() override;
  SpidevTransport(const SpidevTransport&) = delete;
  SpidevTransport& operator=(const SpidevTransport&) = delete;
  TransferStatus Transfer(const uint8_t* tx, uint8_t* rx, std::size_t n) override;

 private:
  int fd_ = -1;
  uint32_t speed_hz_;
};

// A connected SOCK_SEQPACKET socket to an emulated board (owns the fd).
class SocketTransport final : public SpiTransport {
 public:
  // Connect to an emulator listening at `path`, retrying for up to connect_wait_ms while the socket
  // does not exist yet or refuses (emulator still starting). Throws std::runtime_error naming the
  // path. timeout_ms: reply deadline of each Transfer().
  static SocketTransport Connect(const std::string& path, int timeout_ms, int connect_wait_ms);
  // Adopt an already connected fd (e.g. one end of socketpair(AF_UNIX, SOCK_SEQPACKET)).
  SocketTransport(int fd, int timeout_ms);
  ~SocketTransport() override;
  SocketTransport(SocketTransport&& other) noexcept;
  SocketTransport& operator=(SocketTransport&&) = delete;
  SocketTransport(const SocketTransport&) = delete;
  SocketTransport& operator=(const SocketTransport&) = delete;
  TransferStatus Transfer(const uint8_t* tx, uint8_t* rx, std::size_t n) override;

 private:
  int fd_ = -1;
  int timeout_ms_;
};

}  // namespace tvmpc::hw
