#include "common/service/options.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <system_error>

namespace tvmpc::service {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kMaxDomain = 230;  // Cyclone's default port mapping

bool IsFile(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::optional<fs::path> FindLoopbackXml() {
  const fs::path relative = fs::path("configs") / "dds" / "loopback.xml";
  if (const char* source = std::getenv("TVMPC_SOURCE_DIR"); source != nullptr && *source != '\0') {
    if (IsFile(fs::path(source) / relative)) return fs::path(source) / relative;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
      if (IsFile(dir / relative)) return dir / relative;
      if (dir == dir.root_path()) break;
    }
  }
#ifdef TVMPC_SERVICE_SOURCE_DIR
  if (IsFile(fs::path(TVMPC_SERVICE_SOURCE_DIR) / relative)) {
    return fs::path(TVMPC_SERVICE_SOURCE_DIR) / relative;
  }
#endif
  return std::nullopt;
}

// Default --domain: $TVMPC_DOMAIN if it holds a valid id, else 0.
uint32_t DefaultDomain(std::string* problem) {
  const char* env = std::getenv("TVMPC_DOMAIN");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const long value = std::strtol(env, &end, 10);
  if (*end != '\0' || value < 0 || value > static_cast<long>(kMaxDomain)) {
    *problem = std::string("TVMPC_DOMAIN='") + env + "' is not a domain id in 0..230";
    return 0;
  }
  return static_cast<uint32_t>(value);
}

}  // namespace

std::string SetDefaultDdsConfig() {
  if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri != nullptr && *uri != '\0') return uri;
  const std::optional<fs::path> xml = FindLoopbackXml();
  if (!xml) return "";
  const std::string uri = "file://" + fs::absolute(*xml).lexically_normal().string();
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  return uri;
}

int CheckedConfig(const Options& options, const std::string& what) {
  std::printf("%s: config ok: %s%s\n", options.service_name.c_str(), what.c_str(),
              options.sets.empty() ? "" : (" (" + std::to_string(options.sets.size()) + " --set)").c_str());
  std::fflush(stdout);
  return 0;
}

Options ParseOptions(int argc, char** argv, const std::string& service_name,
                     const std::string& description, CLI::App* extra) {
  Options options;
  options.service_name = service_name;
  CLI::App local(description, service_name);
  CLI::App& app = extra != nullptr ? *extra : local;
  if (extra != nullptr) {
    app.description(description);
    app.name(service_name);
  }

  std::string env_problem;
  options.domain = DefaultDomain(&env_problem);
  std::string log_level = "info";
  app.add_option("--config", options.config_path, "YAML configuration file of this service")
      ->check(CLI::ExistingFile);
  app.add_option("--set", options.sets,
                 "override one key of the config file: KEY.PATH=VALUE (repeatable; VALUE is YAML, e.g. "
                 "horizon=16 or integrator.fixed_step_s=1e-4; checked exactly like the file's value)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--check-config", options.check_config,
               "load and validate the config file(s) with every --set, print one line, exit (0 = valid); "
               "deploy/launch --check runs this for each process");
  app.add_option("--robot", options.robot, "Robot name used in topic names rt/<robot>/<topic>")
      ->capture_default_str();
  app.add_option("--domain", options.domain,
                 "DDS domain id (0..230); default $TVMPC_DOMAIN if set, else 0")
      ->check(CLI::Range(0u, kMaxDomain))
      ->capture_default_str();
  app.add_option("--log-level", log_level, "Minimum log level: debug, info, warn, error")
      ->check(CLI::IsMember({"debug", "info", "warn", "warning", "error"}))
      ->capture_default_str();
  std::string cpus;
  app.add_option("--rt-priority", options.realtime.priority,
                 "SCHED_FIFO priority 1..99 (0 = the normal scheduler); refused by the OS = one warning")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();
  app.add_option("--cpus", cpus, "CPU affinity, e.g. 1 or 0,1 (default: any CPU)");
  app.add_flag("--lock-memory", options.realtime.lock_memory, "lock all pages in memory (mlockall)");
  app.footer(
      "Environment: CYCLONEDDS_URI selects the DDS XML (default: configs/dds/loopback.xml of the "
      "source tree); TVMPC_DOMAIN sets the default --domain.");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    options.exit_code = 0;
    return options;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    options.exit_code = 0;
    return options;
  } catch (const CLI::ParseError& e) {
    std::cerr << service_name << ": error: " << e.what() << " (see --help)\n";
    options.exit_code = 2;
    return options;
  }
  if (!env_problem.empty() && app.count("--domain") == 0) {
    std::cerr << service_name << ": error: " << env_problem << " (see --help)\n";
    options.exit_code = 2;
    return options;
  }
  ParseLogLevel(log_level, &options.log_level);
  if (options.robot.empty() || options.robot.find_first_of("/ ") != std::string::npos) {
    std::cerr << service_name << ": error: --robot '" << options.robot
              << "' must be a non-empty name without '/' or spaces (see --help)\n";
    options.exit_code = 2;
    return options;
  }
  if (!cpus.empty()) {
    std::string problem;
    if (!ParseCpuList(cpus, &options.realtime.cpus, &problem)) {
      std::cerr << service_name << ": error: --cpus: " << problem << " (see --help)\n";
      options.exit_code = 2;
      return options;
    }
  }
  options.dds_config_uri = SetDefaultDdsConfig();
  options.realtime_result = ApplyRealtimeSettings(options.realtime, MakeLogger(options));
  return options;
}

Logger MakeLogger(const Options& options) { return Logger(options.service_name, options.log_level); }

}  // namespace tvmpc::service
