// Recorder log format: header and record lines round-trip, a recorded sample parses back into the
// exact message (via the dds JSON codec), malformed lines name their line number.
#include <string>

#include <gtest/gtest.h>

#include "common/dds/json_codec.hpp"
#include "services/recorder/log_format.hpp"

namespace tvmpc::recorder {
namespace {

TEST(LogFormat, HeaderRoundTrip) {
  LogHeader h;
  h.robot = "mc2";
  h.domain = 17;
  h.start_wall_ns = 1797000000123456789LL;
  h.topics = {"low_state", "sim/ground_truth"};
  const LogHeader back = ParseHeader(HeaderLine(h));
  EXPECT_EQ(back.robot, "mc2");
  EXPECT_EQ(back.domain, 17u);
  EXPECT_EQ(back.start_wall_ns, h.start_wall_ns);
  EXPECT_EQ(back.topics, h.topics);
}

TEST(LogFormat, RecordCarriesTheExactSample) {
  msg::GroundTruth truth{};
  truth.tick = 1234;
  truth.sim_time_s = 2.468;
  truth.position[2] = 0.2893821924219598;
  truth.quaternion[0] = 1.0;
  truth.contact_force_world[2] = -1.0 / 3.0;
  const std::string line = RecordLine(12.5, "sim/ground_truth", msg::ToJsonLine(truth));
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const LogRecord r = ParseRecord(line, 2);
  EXPECT_DOUBLE_EQ(r.t_s, 12.5);
  EXPECT_EQ(r.topic, "sim/ground_truth");
  msg::GroundTruth back{};
  msg::FromJson(r.data, &back);
  EXPECT_EQ(back.tick, 1234u);
  EXPECT_EQ(back.position[2], truth.position[2]);  // bit-exact
  EXPECT_EQ(back.contact_force_world[2], truth.contact_force_world[2]);
}

TEST(LogFormat, ErrorsNameTheLine) {
  auto message = [](const std::string& line, bool header) {
    try {
      if (header) {
        ParseHeader(line, 1);
      } else {
        ParseRecord(line, 7);
      }
    } catch (const LogFormatError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("{\"format\": \"other\"}", true).find("not a tvmpc log"), std::string::npos);
  EXPECT_NE(message("{\"format\": \"tvmpc-log\", \"version\": 9}", true).find("version"), std::string::npos);
  EXPECT_NE(message("not json", false).find("line 7"), std::string::npos);
  EXPECT_NE(message("{\"t\": 1, \"topic\": \"low_state\"}", false).find("data"), std::string::npos);
  EXPECT_NE(message("{\"t\": \"x\", \"topic\": \"low_state\", \"data\": {}}", false).find("\"t\""), std::string::npos);
}

}  // namespace
}  // namespace tvmpc::recorder
