#pragma once
// Options structs loaded from YAML with every key declared once.
//
// An options struct lists its fields in one `visit` function:
//   template <class V> void visit(V& v) {
//     v("speed_mps", speed_mps, "walking speed (m/s)", 0.0, 10.0);
//     v("hold", hold, "how the board is held: flat");
//   }
// load_options() fills it from a YAML mapping, rejects unknown keys and out-of-range or
// mistyped values with "file:line: key 'a.b': reason", and leaves absent keys at their
// defaults. The same visit function prints documentation (describe_options).
#include <cmath>
#include <concepts>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/error.h"
#include "common/frames.h"

namespace navbench {

// An enum in an options struct: `constexpr auto enum_names(E)` (found by argument-dependent
// lookup) returns its {name, value} pairs; the file gives the name.
template <class T>
concept NamedEnum = std::is_enum_v<T> && requires(T e) { enum_names(e); };

template <NamedEnum T>
const char* enum_name(T value) {
  for (const auto& [name, v] : enum_names(value))
    if (v == value) return name;
  return "?";
}

// The value a name stands for; none when it names none of them.
template <NamedEnum T>
std::optional<T> enum_from_name(T any, const std::string& text) {
  for (const auto& [name, v] : enum_names(any))
    if (text == name) return v;
  return std::nullopt;
}

template <NamedEnum T>
std::string enum_name_list(T any) {
  std::string list;
  for (const auto& [name, v] : enum_names(any)) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

[[noreturn]] void throw_yaml_error(const std::string& file, const YAML::Node& node, const std::string& key,
                                   const std::string& what);

// Loads and parses a YAML file; syntax errors name the file and line.
YAML::Node load_yaml_file(const std::filesystem::path& path);

class YamlLoader {
 public:
  YamlLoader(const YAML::Node& node, std::string file, std::string prefix)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
    present_ = node_ && !node_.IsNull();
    if (present_ && !node_.IsMap()) throw_yaml_error(file_, node_, prefix_, "expected a mapping of keys");
  }

  template <class T>
  void operator()(const char* key, T& value, const char* /*doc*/,
                  double min = -std::numeric_limits<double>::infinity(),
                  double max = std::numeric_limits<double>::infinity()) {
    seen_.insert(key);
    if (!present_) return;
    const YAML::Node child = node_[key];
    if (!child) return;
    read(child, full(key), value, min, max);
  }

  // Rejects every key that no field declared, and keys given twice (YAML would keep one).
  void finish() const {
    if (!present_) return;
    std::set<std::string> given;
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (!given.insert(key).second) throw_yaml_error(file_, entry.first, full(key.c_str()), "key given twice");
      if (!seen_.count(key)) {
        std::string known;
        for (const auto& k : seen_) known += (known.empty() ? "" : ", ") + k;
        throw_yaml_error(file_, entry.first, full(key.c_str()), "unknown key (known: " + known + ")");
      }
    }
  }

 private:
  std::string full(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

  template <class T>
  void read(const YAML::Node& node, const std::string& key, T& value, double min, double max) const {
    try {
      if constexpr (NamedEnum<T>) {
        const auto text = node.as<std::string>();
        if (const auto v = enum_from_name(value, text)) {
          value = *v;
          return;
        }
        throw_yaml_error(file_, node, key, "unknown value '" + text + "' (known: " + enum_name_list(value) + ")");
      } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>) {
        value = node.as<T>();
      } else if constexpr (std::is_arithmetic_v<T>) {
        value = node.as<T>();
        const double x = static_cast<double>(value);
        if (!std::isfinite(x)) throw_yaml_error(file_, node, key, fmt::format("value {} is not a finite number", x));
        if (!(x >= min && x <= max)) throw_yaml_error(file_, node, key, fmt::format("value {} outside [{}, {}]", x, min, max));
      } else if constexpr (std::is_same_v<T, Vec3>) {
        if (!node.IsSequence() || node.size() != 3) throw_yaml_error(file_, node, key, "expected [x, y, z]");
        for (int i = 0; i < 3; ++i) {
          value[i] = node[static_cast<std::size_t>(i)].as<double>();
          if (!std::isfinite(value[i])) throw_yaml_error(file_, node, key, fmt::format("component {} is not a finite number", i));
        }
      } else if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>) {
        if (!node.IsSequence()) throw_yaml_error(file_, node, key, "expected a list");
        value = node.as<T>();
      } else if constexpr (requires { typename T::mapped_type; value.emplace(std::string(), typename T::mapped_type{}); }) {
        // a mapping with free keys (e.g. estimator name -> limits)
        if (!node.IsMap()) throw_yaml_error(file_, node, key, "expected a mapping");
        value.clear();
        for (const auto& entry : node) {
          const std::string name = entry.first.as<std::string>();
          typename T::mapped_type item{};
          read(entry.second, key + "." + name, item, min, max);
          value.emplace(name, std::move(item));
        }
      } else if constexpr (requires { typename T::value_type; value.push_back(typename T::value_type{}); }) {
        if (!node.IsSequence()) throw_yaml_error(file_, node, key, "expected a list");
        value.clear();
        for (std::size_t i = 0; i < node.size(); ++i) {
          typename T::value_type item{};
          read(node[i], fmt::format("{}[{}]", key, i), item, min, max);
          value.push_back(std::move(item));
        }
      } else if constexpr (requires { value.from_scalar(std::string()); }) {
        // a struct that a scalar may stand for (`board: thesis2006` for `board: {preset: thesis2006}`)
        if (node.IsScalar()) {
          try {
            value.from_scalar(node.as<std::string>());
          } catch (const std::invalid_argument& e) {
            throw_yaml_error(file_, node, key, e.what());
          }
          return;
        }
        YamlLoader nested(node, file_, key);
        value.visit(nested);
        nested.finish();
      } else {
        YamlLoader nested(node, file_, key);
        value.visit(nested);
        nested.finish();
      }
    } catch (const YAML::BadConversion&) {
      throw_yaml_error(file_, node, key, "value has the wrong type");
    }
  }

  YAML::Node node_;
  bool present_ = false;  // a mapping was given (absent or null: every default applies)
  std::string file_;
  std::string prefix_;
  std::set<std::string> seen_;
};

template <class Options>
void load_options(const YAML::Node& node, const std::string& file, const std::string& prefix, Options& options) {
  YamlLoader loader(node, file, prefix);
  options.visit(loader);
  loader.finish();
}

// One "key: doc" line per field (nested structs indented), for docs and --help.
class OptionDescriber {
 public:
  explicit OptionDescriber(std::string indent = "") : indent_(std::move(indent)) {}
  template <class T>
  void operator()(const char* key, T& value, const char* doc, double = 0, double = 0) {
    if constexpr (!std::is_same_v<T, Vec3> && requires { value.visit(*this); }) {
      text_ += indent_ + key + ":  # " + doc + "\n";
      OptionDescriber nested(indent_ + "  ");
      value.visit(nested);
      text_ += nested.text();
    } else {
      text_ += indent_ + key + ":  # " + doc + "\n";
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string indent_;
  std::string text_;
};

// A list whose elements are options structs (a Vec3 is not one, though Eigen gives it a visit()).
template <class T, class V>
concept ListOfVisitable = requires(T list, typename T::value_type item, V& visitor) {
  list.push_back(item);
  item.visit(visitor);
} && !std::is_same_v<typename T::value_type, Vec3>;

// A Markdown table row per field, `| key.path | doc |`, nested structs flattened with dots
// and lists of structs as `key[].field`; the scenario reference in docs/scenarios.md is this
// table (a test compares them), so no key is missing or repeated there.
class MarkdownDescriber {
 public:
  explicit MarkdownDescriber(std::string prefix = "") : prefix_(std::move(prefix)) {}
  template <class T>
  void operator()(const char* key, T& value, const char* doc, double = 0, double = 0) {
    const std::string path = prefix_ + key;
    std::string cell;
    for (const char* c = doc; *c; ++c) cell += *c == '|' ? std::string("\\|") : std::string(1, *c);
    if constexpr (NamedEnum<T>) cell += "; one of: " + enum_name_list(value);
    if constexpr (!std::is_same_v<T, Vec3> && requires { value.visit(*this); }) {
      text_ += "| `" + path + "` | " + cell + " |\n";
      MarkdownDescriber nested(path + ".");
      value.visit(nested);
      text_ += nested.text();
    } else if constexpr (ListOfVisitable<T, MarkdownDescriber>) {
      text_ += "| `" + path + "[]` | " + cell + " |\n";
      typename T::value_type item{};
      MarkdownDescriber nested(path + "[].");
      item.visit(nested);
      text_ += nested.text();
    } else {
      text_ += "| `" + path + "` | " + cell + " |\n";
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string prefix_;
  std::string text_;
};

template <class Options>
std::string describe_options_markdown(Options options) {
  MarkdownDescriber describer;
  options.visit(describer);
  return "| key | meaning (unit) |\n|---|---|\n" + describer.text();
}

template <class Options>
std::string describe_options(Options options) {
  OptionDescriber describer;
  options.visit(describer);
  return describer.text();
}

}  // namespace navbench
