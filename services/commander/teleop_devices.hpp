#pragma once
// The commander's interactive input devices (Linux): the controlling terminal in raw mode and a
// joystick (/dev/input/js*, struct js_event). Both are optional: constructors do not throw; ok()
// says whether the device is usable.
#include <optional>
#include <string>

#include <termios.h>

#include "services/commander/teleop.hpp"

namespace tvmpc::commander {

// Puts stdin (if it is a terminal) into non-canonical, no-echo mode; restores it on destruction.
class RawTerminal {
 public:
  RawTerminal();
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;
  bool ok() const { return ok_; }
  // A key if one arrives within timeout_ms; nullopt otherwise (or at end of input).
  std::optional<char> ReadKey(int timeout_ms);

 private:
  bool ok_ = false;
  termios saved_{};
};

// A joystick opened non-blocking; Read() returns the next pending event.
class Joystick {
 public:
  explicit Joystick(const std::string& device);
  ~Joystick();
  Joystick(const Joystick&) = delete;
  Joystick& operator=(const Joystick&) = delete;
  bool ok() const { return fd_ >= 0; }
  std::optional<JoystickEvent> Read();

 private:
  int fd_ = -1;
};

}  // namespace tvmpc::commander
