#include "common/config/yaml_config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace tvmpc::config {

struct Node::State {
  std::string file;
  std::string prefix;  // key path of this mapping, "" at the root
  YAML::Node yaml;
  mutable std::set<std::string> read_keys;
  mutable std::vector<std::shared_ptr<State>> children;
  std::shared_ptr<const std::set<std::string>> overridden;  // key paths given with --set (shared by the tree)
};

namespace {

std::string Describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  return "a mapping";
}

// A key given twice in one mapping is an error (yaml-cpp keeps both and a lookup returns the first, so an
// appended "override" would be ignored without a word): names the file, the line of the second one and the path.
void RejectDuplicateKeys(const YAML::Node& node, const std::string& prefix, const std::string& file) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      RejectDuplicateKeys(node[i], prefix + "[" + std::to_string(i) + "]", file);
    }
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<complex key>");
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (!seen.insert(key).second) {
      throw ConfigError(file + ":" + std::to_string(kv.first.Mark().line + 1) + ": duplicate key '" + path +
                        "' (each key may appear once per mapping)");
    }
    RejectDuplicateKeys(kv.second, path, file);
  }
}

// Applies one "key.path=value" override to the parsed document (see Node::LoadFile); returns the key path.
std::string ApplyOverride(YAML::Node root, const std::string& text, const std::string& file) {
  const size_t eq = text.find('=');
  const std::string path = eq == std::string::npos ? std::string() : text.substr(0, eq);
  std::vector<std::string> keys;  // "a.b.c" -> a, b, c (an empty part, as in "a..b" or "a.", is an error)
  for (size_t start = 0, dot = 0; !path.empty() && dot != std::string::npos; start = dot + 1) {
    dot = path.find('.', start);
    keys.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
  }
  if (std::any_of(keys.begin(), keys.end(), [](const std::string& k) { return k.empty(); })) keys.clear();
  if (keys.empty()) throw ConfigError(file + ": --set '" + text + "': expected key.path=value");
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ": --set '" + text + "': the value is not YAML (" + e.msg + ")");
  }
  if (!value.IsDefined() || value.IsNull()) throw ConfigError(file + ": --set '" + text + "': no value after '='");
  YAML::Node node = root;
  std::string walked;
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + keys[i];
    YAML::Node child = node[keys[i]];
    if (!child.IsDefined()) {
      node[keys[i]] = YAML::Node(YAML::NodeType::Map);
      child = node[keys[i]];
    } else if (!child.IsMap()) {
      throw ConfigError(file + ": --set '" + text + "': '" + walked + "' is not a mapping");
    }
    node.reset(child);  // rebind (operator= would overwrite the referenced node's content)
  }
  node[keys.back()] = value;
  return path;
}

std::shared_ptr<Node::State> MakeRoot(const YAML::Node& yaml, const std::string& file) {
  if (!yaml.IsMap()) {
    throw ConfigError(file + ": expected a YAML mapping at the top level, got " + Describe(yaml));
  }
  auto s = std::make_shared<Node::State>();
  s->file = file;
  s->yaml = yaml;
  return s;
}

}  // namespace

Node::Node(std::shared_ptr<State> state) : state_(std::move(state)) {}

Node Node::LoadFile(const std::string& path, const std::vector<std::string>& sets) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open config file");
  std::stringstream text;
  text << in.rdbuf();
  return FromString(text.str(), path, sets);
}

Node Node::FromString(const std::string& text, const std::string& source, const std::vector<std::string>& sets) {
  YAML::Node yaml;
  try {
    yaml = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  RejectDuplicateKeys(yaml, "", source);
  auto overridden = std::make_shared<std::set<std::string>>();
  if (yaml.IsMap()) {
    for (const std::string& set : sets) overridden->insert(ApplyOverride(yaml, set, source));
  }
  auto root = MakeRoot(yaml, source);
  root->overridden = std::move(overridden);
  return Node(root);
}

const std::string& Node::file() const { return state_->file; }

std::string Node::KeyPath(const std::string& key) const {
  return state_->prefix.empty() ? key : state_->prefix + "." + key;
}

void Node::Fail(const std::string& key, const std::string& message) const {
  const std::string path = KeyPath(key);
  bool set = false;  // the key, or a mapping an override created on the way to its key
  if (state_->overridden != nullptr) {
    for (const std::string& o : *state_->overridden) set = set || o == path || o.rfind(path + ".", 0) == 0;
  }
  throw ConfigError(state_->file + ": key '" + path + "': " + message + (set ? " (given with --set)" : ""));
}

void Node::Check(bool condition, const std::string& key, const std::string& expected) const {
  if (!condition) Fail(key, "expected " + expected);
}

bool Node::Has(const std::string& key) const {
  const YAML::Node& map = state_->yaml;
  return map[key].IsDefined();
}

std::vector<std::string> Node::Keys() const {
  std::vector<std::string> keys;
  for (const auto& kv : state_->yaml) keys.push_back(kv.first.as<std::string>());
  return keys;
}

YAML::Node Node::Raw(const std::string& key) const {
  const YAML::Node& map = state_->yaml;
  YAML::Node n = map[key];
  if (!n.IsDefined()) Fail(key, "missing (required)");
  state_->read_keys.insert(key);
  return n;
}

namespace {

template <class T>
bool ConvertScalar(const YAML::Node& n, T* out) {
  if (!n.IsScalar()) return false;
  return YAML::convert<T>::decode(n, *out);
}

template <class T>
const char* TypeName();
template <>
const char* TypeName<double>() { return "a number"; }
template <>
const char* TypeName<int>() { return "an integer"; }
template <>
const char* TypeName<unsigned>() { return "a non-negative integer"; }
template <>
const char* TypeName<bool>() { return "true or false"; }
template <>
const char* TypeName<std::string>() { return "a string"; }

}  // namespace

template <class T>
T Node::Get(const std::string& key) const {
  const YAML::Node n = Raw(key);
  T value{};
  if (!ConvertScalar(n, &value)) Fail(key, std::string("expected ") + TypeName<T>() + ", got " + Describe(n));
  if constexpr (std::is_same_v<T, double>) {
    if (!std::isfinite(value)) Fail(key, "expected a finite number, got " + Describe(n));
  }
  return value;
}

template <class T>
T Node::GetOr(const std::string& key, const T& fallback) const {
  if (!Has(key)) return fallback;
  return Get<T>(key);
}

template double Node::Get<double>(const std::string&) const;
template int Node::Get<int>(const std::string&) const;
template unsigned Node::Get<unsigned>(const std::string&) const;
template bool Node::Get<bool>(const std::string&) const;
template std::string Node::Get<std::string>(const std::string&) const;
template double Node::GetOr<double>(const std::string&, const double&) const;
template int Node::GetOr<int>(const std::string&, const int&) const;
template unsigned Node::GetOr<unsigned>(const std::string&, const unsigned&) const;
template bool Node::GetOr<bool>(const std::string&, const bool&) const;
template std::string Node::GetOr<std::string>(const std::string&, const std::string&) const;

Eigen::VectorXd Node::GetVector(const std::string& key, int expected_size) const {
  const YAML::Node n = Raw(key);
  const std::string expected =
      expected_size < 0 ? "a list of numbers" : "a list of " + std::to_string(expected_size) + " numbers";
  if (!n.IsSequence()) Fail(key, "expected " + expected + ", got " + Describe(n));
  if (expected_size >= 0 && static_cast<int>(n.size()) != expected_size) {
    Fail(key, "expected " + expected + ", got " + std::to_string(n.size()));
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(n.size()));
  for (size_t i = 0; i < n.size(); ++i) {
    double x = 0;
    if (!ConvertScalar(n[i], &x) || !std::isfinite(x)) {
      Fail(key, "element " + std::to_string(i) + ": expected a finite number, got " + Describe(n[i]));
    }
    v(static_cast<Eigen::Index>(i)) = x;
  }
  return v;
}

std::vector<std::string> Node::GetStringList(const std::string& key) const {
  const YAML::Node n = Raw(key);
  if (!n.IsSequence()) Fail(key, "expected a list of strings, got " + Describe(n));
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) Fail(key, "element " + std::to_string(i) + ": expected a string");
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::string Node::EnumNames(const std::vector<std::string>& names) const {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s;
}

std::string Node::GetEnumName(const std::string& key, const std::vector<std::string>& names,
                              int* index) const {
  const YAML::Node n = Raw(key);
  if (!n.IsScalar()) Fail(key, "expected one of {" + EnumNames(names) + "}, got " + Describe(n));
  const std::string value = n.Scalar();
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == value) {
      *index = static_cast<int>(i);
      return value;
    }
  }
  Fail(key, "expected one of {" + EnumNames(names) + "}, got '" + value + "'");
}

Node Node::Child(const std::string& key) const {
  const YAML::Node n = Raw(key);
  if (!n.IsMap()) Fail(key, "expected a mapping, got " + Describe(n));
  auto s = std::make_shared<State>();
  s->file = state_->file;
  s->prefix = KeyPath(key);
  s->yaml = n;
  s->overridden = state_->overridden;
  state_->children.push_back(s);
  return Node(s);
}

std::vector<Node> Node::ChildList(const std::string& key) const {
  const YAML::Node n = Raw(key);
  if (!n.IsSequence()) Fail(key, "expected a list of mappings, got " + Describe(n));
  std::vector<Node> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string path = KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      throw ConfigError(state_->file + ": key '" + path + "': expected a mapping, got " + Describe(n[i]));
    }
    auto s = std::make_shared<State>();
    s->file = state_->file;
    s->prefix = path;
    s->yaml = n[i];
    s->overridden = state_->overridden;
    state_->children.push_back(s);
    out.push_back(Node(s));
  }
  return out;
}

void Node::Finish() const {
  for (const auto& kv : state_->yaml) {
    const std::string key = kv.first.as<std::string>();
    if (!state_->read_keys.count(key)) {
      Fail(key, "unknown key (misspelt, or not used by this program)");
    }
  }
  for (const auto& child : state_->children) Node(child).Finish();
}

}  // namespace tvmpc::config
