#include "services/commander/teleop_devices.hpp"

#include <fcntl.h>
#include <linux/joystick.h>
#include <poll.h>
#include <unistd.h>

namespace tvmpc::commander {

RawTerminal::RawTerminal() {
  if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &saved_) != 0) return;
  termios raw = saved_;
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  ok_ = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
}

RawTerminal::~RawTerminal() {
  if (ok_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
}

std::optional<char> RawTerminal::ReadKey(int timeout_ms) {
  if (!ok_) return std::nullopt;
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0 || (p.revents & POLLIN) == 0) return std::nullopt;
  char c = 0;
  if (read(STDIN_FILENO, &c, 1) != 1) return std::nullopt;
  return c;
}

Joystick::Joystick(const std::string& device) {
  if (!device.empty()) fd_ = open(device.c_str(), O_RDONLY | O_NONBLOCK);
}

Joystick::~Joystick() {
  if (fd_ >= 0) close(fd_);
}

std::optional<JoystickEvent> Joystick::Read() {
  if (fd_ < 0) return std::nullopt;
  js_event e{};
  if (read(fd_, &e, sizeof(e)) != static_cast<ssize_t>(sizeof(e))) return std::nullopt;
  JoystickEvent out;
  out.type = e.type;
  out.number = e.number;
  out.value = e.value;
  return out;
}

}  // namespace tvmpc::commander
