#include "services/hw_bridge/serial_port.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tvmpc::hw {

namespace {

speed_t BaudConstant(int baud, const std::string& path) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      throw std::runtime_error("imu: unsupported baud rate " + std::to_string(baud) + " for '" +
                               path + "'");
  }
}

void Raw(int fd, speed_t speed, const std::string& what) {
  termios tio;
  if (::tcgetattr(fd, &tio) < 0) {
    throw std::runtime_error("imu: tcgetattr failed on " + what + ": " + std::strerror(errno));
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (speed != B0) {
    ::cfsetispeed(&tio, speed);
    ::cfsetospeed(&tio, speed);
  }
  if (::tcsetattr(fd, TCSANOW, &tio) < 0) {
    throw std::runtime_error("imu: tcsetattr failed on " + what + ": " + std::strerror(errno));
  }
}

}  // namespace

int OpenRawSerialPort(const std::string& path, int baud) {
  const speed_t speed = BaudConstant(baud, path);
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    throw std::runtime_error("imu: cannot open serial port '" + path +
                             "': " + std::strerror(errno));
  try {
    Raw(fd, speed, "'" + path + "'");
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::tcflush(fd, TCIFLUSH);
  return fd;
}

void MakeTerminalRaw(int fd, const std::string& what) { Raw(fd, B0, what); }

}  // namespace tvmpc::hw
