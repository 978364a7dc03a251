#pragma once
// Command line shared by every tvmpc executable:
//   --help             print every flag and exit 0
//   --config FILE      the service's YAML config (required or not is up to the service)
//   --robot NAME       robot name used in topic names rt/<robot>/... (default "mc")
//   --domain N         DDS domain id 0..230 (default: $TVMPC_DOMAIN, else 0)
//   --log-level L      debug | info | warn | error (default info)
//   --rt-priority N    SCHED_FIFO priority 1..99 (default 0: the normal scheduler)
//   --cpus LIST        CPU affinity, e.g. 1 or 0,1 (default: any CPU)
//   --lock-memory      mlockall: no page faults from swapping
// The last three are applied by ParseOptions (common/service/realtime.hpp); a refusal by the OS is one
// warning line and the process goes on.
// A service adds its own flags to a CLI::App and passes it as `extra`.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/service/log.hpp"
#include "common/service/realtime.hpp"

namespace tvmpc::service {

struct Options {
  std::string service_name;
  std::string config_path;       // empty if --config was not given
  std::vector<std::string> sets;  // --set KEY.PATH=VALUE overrides of the config file (config::Node::LoadFile)
  bool check_config = false;     // --check-config: load and validate the config files, then exit (CheckedConfig)
  std::string robot = "mc";
  uint32_t domain = 0;
  LogLevel log_level = LogLevel::kInfo;
  std::string dds_config_uri;    // CYCLONEDDS_URI in effect (empty = Cyclone's defaults)
  RealtimeSettings realtime;     // --rt-priority, --cpus, --lock-memory
  RealtimeResult realtime_result;  // what the OS granted
  // Set when main() should return immediately with this code: 0 after --help, 2 after a
  // command-line error (one line "<service>: error: ..." already printed on stderr).
  std::optional<int> exit_code;
};

// For --check-config: prints "<service>: config ok: <what>" on stdout and returns 0, the exit status main()
// returns once every file the service would load has loaded without error (errors exit 1 as at start-up).
int CheckedConfig(const Options& options, const std::string& what);

// Parses the shared flags (plus those already declared on *extra) and applies the default DDS
// configuration (SetDefaultDdsConfig). Never exits the process and never throws for user
// errors: check `exit_code`. Usage in main():
//   auto options = tvmpc::service::ParseOptions(argc, argv, "wbc", "Whole-body controller");
//   if (options.exit_code) return *options.exit_code;
Options ParseOptions(int argc, char** argv, const std::string& service_name,
                     const std::string& description, CLI::App* extra = nullptr);

// If CYCLONEDDS_URI is unset, points it at configs/dds/loopback.xml, searched in order at
// $TVMPC_SOURCE_DIR/configs/dds/, in <dir>/configs/dds/ for the executable's directory and each
// of its parents (so build trees inside the repo find it), and in the source tree the binary was
// built from. Returns the URI in effect ("" if none found: Cyclone then uses its defaults).
// Must run before the first Participant is created.
std::string SetDefaultDdsConfig();

// A logger for the service named in options, at its log level.
Logger MakeLogger(const Options& options);

}  // namespace tvmpc::service
