#include "common/config/yaml_config.hpp"

#include <gtest/gtest.h>

namespace tvmpc::config {
namespace {

enum class Gait { kStand, kTrot };

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlConfig, ReadsTypedValuesAndNestedMaps) {
  auto n = Node::FromString(
      "rate_hz: 500\nname: wbc\nenabled: true\ngait: trot\nkp: [1, 2.5, 3]\n"
      "limits: {tau_max_nm: 17.0}\nlegs: [{name: FR}, {name: FL}]\n",
      "cfg.yaml");
  EXPECT_DOUBLE_EQ(n.Get<double>("rate_hz"), 500.0);
  EXPECT_EQ(n.Get<std::string>("name"), "wbc");
  EXPECT_TRUE(n.Get<bool>("enabled"));
  EXPECT_EQ(n.GetEnum<Gait>("gait", {{"stand", Gait::kStand}, {"trot", Gait::kTrot}}), Gait::kTrot);
  Eigen::VectorXd kp = n.GetVector("kp", 3);
  EXPECT_DOUBLE_EQ(kp(1), 2.5);
  EXPECT_DOUBLE_EQ(n.Child("limits").Get<double>("tau_max_nm"), 17.0);
  auto legs = n.ChildList("legs");
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_EQ(legs[0].Get<std::string>("name"), "FR");
  EXPECT_EQ(legs[1].Get<std::string>("name"), "FL");
  EXPECT_EQ(n.GetOr<int>("absent", 7), 7);
  EXPECT_NO_THROW(n.Finish());
}

TEST(YamlConfig, UnknownKeyNamesFileAndPath) {
  auto n = Node::FromString("a: 1\nsub: {b: 2, typo_key: 3}\n", "x.yaml");
  n.Get<int>("a");
  n.Child("sub").Get<int>("b");
  const std::string msg = ErrorOf([&] { n.Finish(); });
  EXPECT_NE(msg.find("x.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sub.typo_key"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
}

TEST(YamlConfig, MissingWrongTypeAndBadEnumAreClearErrors) {
  auto n = Node::FromString("rate_hz: fast\ngait: gallopp\nkp: [1, 2]\nx: .nan\n", "y.yaml");
  EXPECT_NE(ErrorOf([&] { n.Get<double>("missing_key"); }).find("'missing_key': missing"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { n.Get<double>("rate_hz"); }).find("expected a number, got 'fast'"), std::string::npos);
  const std::string e = ErrorOf([&] { n.GetEnum<Gait>("gait", {{"stand", Gait::kStand}, {"trot", Gait::kTrot}}); });
  EXPECT_NE(e.find("one of {stand, trot}"), std::string::npos) << e;
  EXPECT_NE(ErrorOf([&] { n.GetVector("kp", 3); }).find("list of 3 numbers, got 2"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { n.Get<double>("x"); }).find("finite"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { n.Check(false, "rate_hz", "a positive number"); }).find("y.yaml: key 'rate_hz'"),
            std::string::npos);
}

TEST(YamlConfig, DuplicateKeysAreErrorsNamingFileLineAndPath) {
  const std::string top = ErrorOf([] { Node::FromString("rate_hz: 500\nkp: 1\nrate_hz: 1000\n", "dup.yaml"); });
  EXPECT_NE(top.find("dup.yaml:3: duplicate key 'rate_hz'"), std::string::npos) << top;
  const std::string nested =
      ErrorOf([] { Node::FromString("gains:\n  kp: 1\n  kd: 2\n  kp: 3\n", "nested.yaml"); });
  EXPECT_NE(nested.find("nested.yaml:4: duplicate key 'gains.kp'"), std::string::npos) << nested;
  const std::string in_list = ErrorOf(
      [] { Node::FromString("phases:\n  - {name: a, duration_s: 1}\n  - {name: b, name: c}\n", "list.yaml"); });
  EXPECT_NE(in_list.find("duplicate key 'phases[1].name'"), std::string::npos) << in_list;
  // The same key in different mappings is fine.
  const Node ok = Node::FromString("a: {kp: 1}\nb: {kp: 2}\n", "ok.yaml");
  EXPECT_EQ(ok.Child("b").Get<int>("kp"), 2);
}

TEST(YamlConfig, SetOverridesAreValidatedLikeTheFile) {
  const std::string text = "rate_hz: 500\ngains:\n  kp: 1.0\n  kd: 2.0\nmode: walk\n";
  // Scalars, nested keys, lists and a key the file leaves out (an optional one) are set before anything is read.
  const Node n = Node::FromString(text, "s.yaml", {"rate_hz=1000", "gains.kd=0.5", "offset=[1, 0, 0]"});
  EXPECT_EQ(n.Get<int>("rate_hz"), 1000);
  const Node gains = n.Child("gains");
  EXPECT_DOUBLE_EQ(gains.Get<double>("kd"), 0.5);
  EXPECT_DOUBLE_EQ(gains.Get<double>("kp"), 1.0);
  EXPECT_EQ(n.GetVector("offset", 3), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(n.Get<std::string>("mode"), "walk");
  n.Finish();
  // Wrong type and out-of-range values fail where the file's would, saying where the value came from.
  const Node bad = Node::FromString(text, "s.yaml", {"gains.kp=fast"});
  const std::string type = ErrorOf([&] { bad.Child("gains").Get<double>("kp"); });
  EXPECT_NE(type.find("s.yaml: key 'gains.kp'"), std::string::npos) << type;
  EXPECT_NE(type.find("(given with --set)"), std::string::npos) << type;
  const Node range = Node::FromString(text, "s.yaml", {"rate_hz=-1"});
  const std::string check = ErrorOf([&] { range.Check(range.Get<int>("rate_hz") > 0, "rate_hz", "> 0"); });
  EXPECT_NE(check.find("(given with --set)"), std::string::npos) << check;
  // A misspelt key is an unknown key (Finish), also below a mapping the override created.
  for (const char* misspelt : {"gains.kq=1", "gain.kp=1"}) {
    const Node u = Node::FromString(text, "s.yaml", {misspelt});
    const std::string unknown = ErrorOf([&] {
      u.Get<int>("rate_hz");
      const Node g = u.Child("gains");
      g.Get<double>("kp");
      g.Get<double>("kd");
      u.Get<std::string>("mode");
      u.Finish();
    });
    EXPECT_NE(unknown.find("unknown key"), std::string::npos) << misspelt << ": " << unknown;
    EXPECT_NE(unknown.find("(given with --set)"), std::string::npos) << misspelt << ": " << unknown;
  }
  // Malformed overrides.
  for (const char* malformed : {"rate_hz", "=5", "gains..kp=1", "rate_hz=", "rate_hz=[1, 2", "rate_hz.x=1"}) {
    const std::string e = ErrorOf([&] { Node::FromString(text, "s.yaml", {malformed}); });
    EXPECT_NE(e.find("--set"), std::string::npos) << malformed << ": " << e;
  }
}

TEST(YamlConfig, SyntaxErrorsAndMissingFiles) {
  const std::string syntax = ErrorOf([] { Node::FromString("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_NE(syntax.find("bad.yaml:"), std::string::npos) << syntax;
  EXPECT_NE(syntax.find("syntax error"), std::string::npos) << syntax;
  EXPECT_NE(ErrorOf([] { Node::LoadFile("/nonexistent/file.yaml"); }).find("cannot open"), std::string::npos);
  EXPECT_NE(ErrorOf([] { Node::FromString("- 1\n- 2\n", "list.yaml"); }).find("mapping"), std::string::npos);
}

}  // namespace
}  // namespace tvmpc::config
