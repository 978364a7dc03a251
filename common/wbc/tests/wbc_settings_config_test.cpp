// Loader of the `wbc:` section: the project's configs/wbc.yaml loads; bad values are rejected
// with the key named.
#include <gtest/gtest.h>

#include "common/wbc/wbc_settings_config.hpp"

namespace tvmpc::wbc {
namespace {

const char* kValid = R"(
wbc:
  body_position: {kp_per_s2: [100, 100, 100], kd_per_s: [10, 10, 10]}
  body_orientation: {kp_per_s2: [100, 100, 100], kd_per_s: [10, 10, 10]}
  swing_foot: {kp_per_s2: [500, 500, 500], kd_per_s: [10, 10, 10]}
  weight_floating_base: 0.1
  weight_force: 1.0
  fz_min_n: 0.0
  fz_max_n: 150.0
)";

TEST(WbcSettingsConfig, ReadsEveryKey) {
  const auto root = config::Node::FromString(kValid, "test.yaml");
  const WbcSettings s = ReadWbcSettings(root.Child("wbc"));
  root.Finish();
  EXPECT_EQ(s.foot.kp, Eigen::Vector3d::Constant(500));
  EXPECT_EQ(s.body_orientation.kd, Eigen::Vector3d::Constant(10));
  EXPECT_DOUBLE_EQ(s.weight_floating_base, 0.1);
  EXPECT_DOUBLE_EQ(s.fz_max_n, 150.0);
}

TEST(WbcSettingsConfig, RejectsNegativeGainAndBadForceBounds) {
  std::string text = kValid;
  text.replace(text.find("[500, 500, 500]"), 15, "[500, -1, 500]");
  try {
    ReadWbcSettings(config::Node::FromString(text, "test.yaml").Child("wbc"));
    FAIL() << "expected ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("swing_foot.kp_per_s2"), std::string::npos) << e.what();
  }
  text = kValid;
  text.replace(text.find("fz_max_n: 150.0"), 15, "fz_max_n: -5.00");
  EXPECT_THROW(ReadWbcSettings(config::Node::FromString(text, "test.yaml").Child("wbc")), config::ConfigError);
}

}  // namespace
}  // namespace tvmpc::wbc
