#include "common/dds/error.hpp"

namespace tvmpc::dds {

dds_return_t Check(dds_return_t rc, std::string_view what) {
  if (rc >= 0) return rc;
  std::string message = "dds: ";
  message.append(what).append(": ").append(dds_strretcode(rc));
  message.append(" (rc=").append(std::to_string(rc)).append(")");
  throw DdsError(std::move(message), rc);
}

}  // namespace tvmpc::dds
