// JSON codec and field reflection: every field of every message type round-trips exactly,
// reflection covers every member of the generated structs, and malformed input is rejected
// with the field path in the message.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "common/dds/json_codec.hpp"
#include "common/dds/message_fields.hpp"
#include "common/dds/topic_dispatch.hpp"

namespace tvmpc::msg {
namespace {

template <typename M>
class JsonCodecTyped : public ::testing::Test {};

using AllMessages = ::testing::Types<LowState, LowCmd, BodyState, MpcPlan, HighCmd, Terrain,
                                     GroundTruth, Diagnostics, SimControl, Estop>;
TYPED_TEST_SUITE(JsonCodecTyped, AllMessages);

// Reflection must visit every byte that is not padding: each leaf must start where the previous
// one ended, rounded up to the leaf's alignment or (at the start of a nested struct) to 8 bytes;
// anything else means a member was skipped.
TYPED_TEST(JsonCodecTyped, ReflectionCoversEveryMember) {
  TypeParam message{};
  struct Span { size_t offset, size, align; std::string path; };
  std::vector<Span> spans;
  const auto* base = reinterpret_cast<const char*>(&message);
  ForEachLeaf(message, [&](const std::string& path, const auto& leaf) {
    using L = std::remove_cv_t<std::remove_reference_t<decltype(leaf)>>;
    spans.push_back({static_cast<size_t>(reinterpret_cast<const char*>(&leaf) - base), sizeof(L),
                     alignof(L), path});
  });
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.offset < b.offset; });
  size_t end = 0;
  for (const Span& span : spans) {
    ASSERT_GE(span.offset, end) << "overlapping leaves at " << span.path;
    const auto round_up = [](size_t x, size_t a) { return (x + a - 1) / a * a; };
    EXPECT_TRUE(span.offset == round_up(end, span.align) || span.offset == round_up(end, 8))
        << "unvisited bytes before " << span.path << " (" << end << " .. " << span.offset << ")";
    end = span.offset + span.size;
  }
  EXPECT_LT(sizeof(TypeParam) - end, alignof(TypeParam)) << "unvisited bytes at the end";
}

TYPED_TEST(JsonCodecTyped, EveryFieldRoundTripsExactly) {
  TypeParam original{};
  FillDistinct(&original, 7);
  const auto flat = FlattenFields(original);
  const TypeParam zero{};
  const auto flat_zero = FlattenFields(zero);
  ASSERT_EQ(flat.size(), flat_zero.size());
  for (size_t i = 0; i < flat.size(); ++i) {
    EXPECT_NE(flat[i].second, flat_zero[i].second) << "FillDistinct left " << flat[i].first << " zero";
  }
  TypeParam decoded{};
  FromJsonText(ToJsonLine(original), &decoded);
  const auto flat_decoded = FlattenFields(decoded);
  ASSERT_EQ(flat_decoded.size(), flat.size());
  for (size_t i = 0; i < flat.size(); ++i) {
    EXPECT_EQ(flat_decoded[i], flat[i]);
  }
}

TYPED_TEST(JsonCodecTyped, MissingFieldsAreZeroAndUnknownFieldsRejected) {
  TypeParam decoded{};
  FillDistinct(&decoded, 3);
  FromJson(nlohmann::ordered_json::object(), &decoded);
  EXPECT_EQ(FlattenFields(decoded), FlattenFields(TypeParam{}));
  try {
    FromJson(nlohmann::ordered_json{{"stamp_ns", 5}, {"no_such_field", 1}}, &decoded);
    FAIL() << "expected JsonCodecError";
  } catch (const JsonCodecError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_field: unknown field"), std::string::npos) << e.what();
  }
}

TEST(JsonCodecTest, NestedPathsInErrors) {
  LowCmd cmd{};
  nlohmann::ordered_json j = ToJson(cmd);
  j["motors"][2]["kp"] = "stiff";
  try {
    FromJson(j, &cmd);
    FAIL();
  } catch (const JsonCodecError& e) {
    EXPECT_STREQ(e.what(), "motors[2].kp: expected a number, got string");
  }
  j = ToJson(cmd);
  j["motors"][0]["mode"] = 256;
  EXPECT_THROW(FromJson(j, &cmd), JsonCodecError);  // uint8 out of range
  j["motors"][0]["mode"] = -1;
  EXPECT_THROW(FromJson(j, &cmd), JsonCodecError);
  j["motors"][0]["mode"] = 1.5;
  EXPECT_THROW(FromJson(j, &cmd), JsonCodecError);
  j = ToJson(cmd);
  j["motors"].erase(11);
  try {
    FromJson(j, &cmd);
    FAIL();
  } catch (const JsonCodecError& e) {
    EXPECT_STREQ(e.what(), "motors: expected an array of 12 elements, got 11 elements");
  }
  EXPECT_THROW(FromJsonText("{\"tick\": ", &cmd), JsonCodecError);
}

TEST(JsonCodecTest, PartialInputSetsOnlyGivenFields) {
  HighCmd cmd{};
  FromJsonText(R"({"sequence": 18446744073709551615, "gait": 1, "velocity_body": [0.5, 0, 0],
                   "leap": {"trigger": 1}})", &cmd);
  EXPECT_EQ(cmd.sequence, UINT64_MAX);
  EXPECT_EQ(cmd.gait, ToU8(Gait::kTrot));
  EXPECT_EQ(cmd.velocity_body[0], 0.5);
  EXPECT_EQ(cmd.leap.trigger, 1);
  EXPECT_EQ(cmd.leap.t_land_s, 0.0);
  EXPECT_EQ(cmd.body_height, 0.0);
}

TEST(JsonCodecTest, NanIsNullAndBack) {
  BodyState state{};
  state.position[1] = std::nan("");
  state.velocity[0] = -0.0;
  state.terrain.quality = 1e-310;  // subnormal survives
  const nlohmann::ordered_json j = ToJson(state);
  EXPECT_TRUE(j["position"][1].is_null());
  BodyState back{};
  FromJson(j, &back);
  EXPECT_TRUE(std::isnan(back.position[1]));
  EXPECT_TRUE(std::signbit(back.velocity[0]));
  EXPECT_EQ(back.terrain.quality, 1e-310);
}

TEST(JsonCodecTest, BoundedStrings) {
  Diagnostics diag{};
  FromJsonText(R"({"service_name": "wbc", "last_error": "plan stale"})", &diag);
  EXPECT_STREQ(diag.service_name, "wbc");
  EXPECT_STREQ(diag.last_error, "plan stale");
  const std::string too_long = "{\"service_name\": \"" + std::string(65, 'a') + "\"}";
  EXPECT_THROW(FromJsonText(too_long, &diag), JsonCodecError);
  const std::string at_bound = "{\"service_name\": \"" + std::string(64, 'a') + "\"}";
  FromJsonText(at_bound, &diag);
  EXPECT_EQ(std::string(diag.service_name), std::string(64, 'a'));
}

TEST(TopicDispatchTest, EveryTopicMapsToItsType) {
  int found = 0;
  for (const char* topic : kAllTopics) {
    EXPECT_TRUE(DispatchTopic(topic, [&](auto tag) {
      using T = typename decltype(tag)::type;
      EXPECT_STREQ(MessageTraits<T>::kTopic, topic);
      ++found;
    }));
  }
  EXPECT_EQ(found, 10);
  EXPECT_FALSE(DispatchTopic("low_states", [](auto) {}));
}

}  // namespace
}  // namespace tvmpc::msg
