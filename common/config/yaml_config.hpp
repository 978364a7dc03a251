#pragma once
// Strict, typed reading of YAML config files. Every service config is one struct per file, built by a loader
// function that reads each key through a Node and calls Finish(), so that a misspelt or unknown key, a missing
// key or a value of the wrong type is a ConfigError naming the file, the key path and what was expected.
//
//   auto root = config::Node::LoadFile("configs/wbc.yaml");
//   cfg.rate_hz = root.Get<double>("rate_hz");
//   cfg.gait = root.GetEnum<Gait>("gait", {{"trot", Gait::kTrot}, {"stand", Gait::kStand}});
//   root.Check(cfg.rate_hz > 0, "rate_hz", "a positive number");
//   root.Finish();  // throws on keys nobody read
//
// Setup-time only: everything here may allocate and throws ConfigError.
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include <yaml-cpp/node/node.h>

namespace tvmpc::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Node {
 public:
  // Parse a file; the root must be a mapping. Throws ConfigError (file missing, YAML syntax error with line).
  // `sets`: command-line overrides "key.path=value" (a service's repeatable --set), applied to the parsed file
  // before anything is read, so that each is validated exactly as the file's own value would be (unknown key,
  // type, range); VALUE is YAML ("0.5", "[1, 0, 0]", "true", "cpodes"). A missing intermediate mapping is
  // created (an unknown key is then reported by Finish()). Errors about a set key say "(given with --set)".
  static Node LoadFile(const std::string& path, const std::vector<std::string>& sets = {});
  // Parse text (tests, embedded defaults); `source` names it in messages.
  static Node FromString(const std::string& text, const std::string& source = "<string>",
                         const std::vector<std::string>& sets = {});

  // Required scalar of type T (double, int, unsigned, bool, std::string).
  template <class T>
  T Get(const std::string& key) const;
  // Optional scalar: `fallback` when the key is absent (a present key of the wrong type is still an error).
  template <class T>
  T GetOr(const std::string& key, const T& fallback) const;
  // Sequence of numbers; expected_size < 0 accepts any length.
  Eigen::VectorXd GetVector(const std::string& key, int expected_size = -1) const;
  std::vector<std::string> GetStringList(const std::string& key) const;
  // A string that must be one of the names in `choices`.
  template <class E>
  E GetEnum(const std::string& key, const std::vector<std::pair<std::string, E>>& choices) const;

  Node Child(const std::string& key) const;                  // required nested mapping
  std::vector<Node> ChildList(const std::string& key) const;  // required sequence of mappings
  bool Has(const std::string& key) const;
  std::vector<std::string> Keys() const;

  // Throw ConfigError for `key` unless `condition`; `expected` says what a valid value is.
  void Check(bool condition, const std::string& key, const std::string& expected) const;
  // Throw ConfigError naming `key` with an arbitrary message.
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  // Throws if this mapping (or any Child/ChildList taken from it, recursively) has keys nobody read.
  void Finish() const;

  const std::string& file() const;
  std::string KeyPath(const std::string& key) const;  // "planner.horizon"

  struct State;  // implementation detail (yaml_config.cpp)

 private:
  explicit Node(std::shared_ptr<State> state);
  YAML::Node Raw(const std::string& key) const;  // required key, marks it read
  std::string EnumNames(const std::vector<std::string>& names) const;
  std::string GetEnumName(const std::string& key, const std::vector<std::string>& names, int* index) const;
  std::shared_ptr<State> state_;
};

template <class E>
E Node::GetEnum(const std::string& key, const std::vector<std::pair<std::string, E>>& choices) const {
  std::vector<std::string> names;
  names.reserve(choices.size());
  for (const auto& c : choices) names.push_back(c.first);
  int index = 0;
  GetEnumName(key, names, &index);
  return choices[static_cast<size_t>(index)].second;
}

}  // namespace tvmpc::config
