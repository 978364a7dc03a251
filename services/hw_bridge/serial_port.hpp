#pragma once
// Raw termios serial port (8N1, no flow control, no line discipline), opened non-blocking.
#include <string>

namespace tvmpc::hw {

// Open `path` raw at `baud` (one of 9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600).
// Returns the fd; throws std::runtime_error naming the path and the failing step. Works on
// pseudo-terminals (the emulated IMU), where the baud rate is accepted and ignored by the kernel.
int OpenRawSerialPort(const std::string& path, int baud);

// Put an already open terminal fd (e.g. a pty master) in raw mode; throws naming `what`.
void MakeTerminalRaw(int fd, const std::string& what);

}  // namespace tvmpc::hw
