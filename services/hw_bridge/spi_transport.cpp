#include "services/hw_bridge/spi_transport.hpp"

#include <fcntl.h>
#include <linux/spi/spidev.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tvmpc::hw {

const char* TransferStatusName(TransferStatus status) {
  switch (status) {
    case TransferStatus::kOk:
      return "ok";
    case TransferStatus::kIoError:
      return "io_error";
    case TransferStatus::kTimeout:
      return "timeout";
    case TransferStatus::kShort:
      return "short";
  }
  return "invalid";
}

namespace {
[[noreturn]] void ThrowErrno(const std::string& what, const std::string& path) {
  throw std::runtime_error(what + " '" + path + "': " + std::strerror(errno));
}
}  // namespace

SpidevTransport::SpidevTransport(const std::string& path, uint32_t speed_hz) : speed_hz_(speed_hz) {
  fd_ = ::open(path.c_str(), O_RDWR);
  if (fd_ < 0) ThrowErrno("spine: cannot open spidev device", path);
  uint8_t mode = SPI_MODE_0;
  uint8_t bits = 8;
  if (::ioctl(fd_, SPI_IOC_WR_MODE, &mode) < 0 || ::ioctl(fd_, SPI_IOC_RD_MODE, &mode) < 0) {
    ::close(fd_);
    ThrowErrno("spine: cannot set SPI mode 0 on", path);
  }
  if (::ioctl(fd_, SPI_IOC_WR_BITS_PER_WORD, &bits) < 0 ||
      ::ioctl(fd_, SPI_IOC_RD_BITS_PER_WORD, &bits) < 0) {
    ::close(fd_);
    ThrowErrno("spine: cannot set 8 bits per word on", path);
  }
  if (::ioctl(fd_, SPI_IOC_WR_MAX_SPEED_HZ, &speed_hz_) < 0 ||
      ::ioctl(fd_, SPI_IOC_RD_MAX_SPEED_HZ, &speed_hz_) < 0) {
    ::close(fd_);
    ThrowErrno("spine: cannot set SPI speed on", path);
  }
}

SpidevTransport::~SpidevTransport() {
  if (fd_ >= 0) ::close(fd_);
}

TransferStatus SpidevTransport::Transfer(const uint8_t* tx, uint8_t* rx, std::size_t n) {
  spi_ioc_transfer transfer;
  std::memset(&transfer, 0, sizeof(transfer));
  transfer.tx_buf = reinterpret_cast<uintptr_t>(tx);
  transfer.rx_buf = reinterpret_cast<uintptr_t>(rx);
  transfer.len = static_cast<uint32_t>(n);
  transfer.speed_hz = speed_hz_;
  transfer.bits_per_word = 8;
  transfer.cs_change = 0;  // release chip select after the frame (one frame = one message)
  const int rc = ::ioctl(fd_, SPI_IOC_MESSAGE(1), &transfer);
  if (rc < 0) return TransferStatus::kIoError;
  return static_cast<std::size_t>(rc) == n ? TransferStatus::kOk : TransferStatus::kShort;
}

SocketTransport SocketTransport::Connect(const std::string& path, int timeout_ms,
                                         int connect_wait_ms) {
  const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd < 0) ThrowErrno("spine: cannot create socket for emulated board", path);
  sockaddr_un addr;
  std::memset(&addr, 0, sizeof(addr));
  addr.sun_family = AF_UNIX;
  if (path.size() >= sizeof(addr.sun_path)) {
    ::close(fd);
    throw std::runtime_error("spine: emulator socket path too long: '" + path + "'");
  }
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  for (int waited_ms = 0;; waited_ms += 20) {
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) == 0) break;
    const bool starting = errno == ENOENT || errno == ECONNREFUSED;
    if (!starting || waited_ms >= connect_wait_ms) {
      ::close(fd);
      ThrowErrno("spine: cannot connect to emulated board at", path);
    }
    ::usleep(20000);
  }
  return SocketTransport(fd, timeout_ms);
}

SocketTransport::SocketTransport(int fd, int timeout_ms) : fd_(fd), timeout_ms_(timeout_ms) {}

SocketTransport::SocketTransport(SocketTransport&& other) noexcept
    : fd_(other.fd_), timeout_ms_(other.timeout_ms_) {
  other.fd_ = -1;
}

SocketTransport::~SocketTransport() {
  if (fd_ >= 0) ::close(fd_);
}

TransferStatus SocketTransport::Transfer(const uint8_t* tx, uint8_t* rx, std::size_t n) {
  // Drop stale replies (a reply that arrived after an earlier timeout) so replies stay paired with
  // requests.
  uint8_t scratch[512];
  while (::recv(fd_, scratch, sizeof(scratch), MSG_DONTWAIT) > 0) {
  }
  const ssize_t sent = ::send(fd_, tx, n, MSG_NOSIGNAL);
  if (sent < 0) return TransferStatus::kIoError;
  if (static_cast<std::size_t>(sent) != n) return TransferStatus::kShort;
  pollfd pfd{fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, timeout_ms_);
  if (ready == 0) return TransferStatus::kTimeout;
  if (ready < 0 || (pfd.revents & POLLIN) == 0) return TransferStatus::kIoError;
  const ssize_t got = ::recv(fd_, rx, n, 0);
  if (got <= 0) return TransferStatus::kIoError;
  return static_cast<std::size_t>(got) == n ? TransferStatus::kOk : TransferStatus::kShort;
}

}  // namespace tvmpc::hw
