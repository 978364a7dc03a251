#pragma once
// Domain ids for tests and harnesses that must not disturb each other on one machine.

#include <fcntl.h>
#include <netinet/in.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <functional>
#include <string>
#include <string_view>

#include "common/dds/participant.hpp"

namespace tvmpc::dds {

// The lease protocol of deploy/lib/tvmpc_launch/domains.py, so C++ tests and launcher runs never
// share a domain: an exclusive flock on <lock dir>/domain-<id>.lock (lock dir
// $TVMPC_DOMAIN_LOCK_DIR, else $TMPDIR/tvmpc-domains, else /tmp/tvmpc-domains), taken only when
// Cyclone's discovery port of participant index 0 on that domain is free. The lock is held until
// the process exits (the kernel releases it, also after a crash).
namespace domain_lease_detail {

inline std::string LockDir() {
  if (const char* dir = std::getenv("TVMPC_DOMAIN_LOCK_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/tvmpc-domains";
}

// Cyclone's default port mapping: 7400 + 250 × domain + 10 (unicast discovery, participant 0).
inline bool DiscoveryPortInUse(uint32_t domain) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = htons(static_cast<uint16_t>(7400 + 250 * domain + 10));
  const bool in_use = bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0;
  close(fd);
  return in_use;
}

// True (and the lock kept open for the process's lifetime) if `domain` was free and is now ours.
inline bool TryLease(const std::string& dir, uint32_t domain) {
  const std::string path = dir + "/domain-" + std::to_string(domain) + ".lock";
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) return false;
  if (flock(fd, LOCK_EX | LOCK_NB) != 0 || DiscoveryPortInUse(domain)) {
    close(fd);
    return false;
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  if (ftruncate(fd, 0) == 0) {
    const ssize_t written = write(fd, pid.data(), pid.size());
    (void)written;
  }
  return true;  // fd stays open on purpose: it is the lease
}

}  // namespace domain_lease_detail

// A domain id in 1..kMaxDomainId leased for this process (see above), searched from a position
// derived from `key` (e.g. the test's name) and the pid. Each call leases another domain. If every
// domain is taken (or the lock folder cannot be made), falls back to the derived id unleased.
// Domain 0 is never returned; it is the default of interactive runs.
inline uint32_t UniqueDomainId(std::string_view key) {
  const size_t h = std::hash<std::string_view>{}(key);
  const size_t mixed = h ^ (static_cast<size_t>(getpid()) * 2654435761u);
  const uint32_t start = static_cast<uint32_t>(mixed % kMaxDomainId);
  const std::string dir = domain_lease_detail::LockDir();
  mkdir(dir.c_str(), 0777);  // may exist already
  chmod(dir.c_str(), 0777);  // shared with other users' runs, as the launcher makes it
  for (uint32_t step = 0; step < kMaxDomainId; ++step) {
    const uint32_t domain = 1 + (start + step) % kMaxDomainId;
    if (domain_lease_detail::TryLease(dir, domain)) return domain;
  }
  return 1 + start;
}

}  // namespace tvmpc::dds
