// A component's parameters, declared once: YAML key, flag, type, check (range or set), default, one line of doc.
// The table binds each to a field of the component's config struct, reads the YAML section, registers the flags
// and prints them in --help (with the value in force). A YAML value goes through the same check as the flag, so a
// file cannot set what the command line would refuse.
//
// Order of precedence (common_options.hpp): built-in default < YAML file < POINSOT_TRANSPORT (transport only) < flag.
// Keys in a declared section that the table does not know are listed by unknown_keys() and refused by
// check_known_keys() (a misspelt key would otherwise be silently ignored).
//
// Contract: set-up code only (allocates, not thread-safe). The bound fields must outlive the table and the CLI::App.
#pragma once

#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace poinsot::component {

class ParameterTable {
 public:
  /// `section`: the YAML mapping the keys live in ("planner", "common", ...).
  explicit ParameterTable(std::string section) : section_(std::move(section)) {}

  /// Declares `field`; its value now is the built-in default. `flag` is CLI11's spelling ("--queue-capacity";
  /// "--feedback,!--open-loop" for a bool), empty = YAML only. `check` (CLI11 validator: CLI::Range, IsMember, ...)
  /// applies to flag and YAML values alike (each element for a list). Supported T: bool, int, std::uint32_t,
  /// std::size_t, double, std::string, std::vector<std::string>, std::vector<double>.
  template <class T>
  ParameterTable& add(std::string key, std::string flag, T& field, std::string doc,
                      std::optional<CLI::Validator> check = std::nullopt, int expected = 0);

  /// Sets the fields from root[section]. Throws std::runtime_error("<section>.<key>: <why>") when a value does not
  /// convert or fails its check.
  void read_yaml(const YAML::Node& root) const;
  /// Registers the flags on `app` (call after read_yaml: --help then shows the values in force).
  void add_flags(CLI::App& app) const;
  /// Keys under root[section] that are not declared here.
  [[nodiscard]] std::vector<std::string> unknown_keys(const YAML::Node& root) const;
  [[nodiscard]] const std::string& section() const noexcept { return section_; }
  /// One Markdown row per parameter: | key | flag | type | default | doc |.
  [[nodiscard]] std::string markdown() const;
  /// The values in force, one line: "<section>: key=value, key=value, ..." (the configuration event at start).
  [[nodiscard]] std::string effective() const;
  /// Every key for --help: "  <section>.<key> (<flag> | YAML only) <type>, default <default>: <doc>", one per line.
  [[nodiscard]] std::string help_text() const;

 private:
  struct Entry {
    std::string key, flag, doc, type, default_text;
    std::optional<CLI::Validator> check;
    int expected = 0;  ///< for lists: how many values the flag takes (0 = any)
    std::function<void(const YAML::Node&)> from_yaml;
    std::function<std::string()> value_text;  ///< the bound field's value now
    std::function<CLI::Option*(CLI::App&, const Entry&)> to_flag;
  };
  std::string section_;
  std::vector<Entry> entries_;
};

/// Refuses keys no table declares: top-level sections other than the tables' and, inside each, undeclared keys;
/// also a file that is not a mapping of sections, or a section that is not a mapping of keys (their keys would
/// otherwise be ignored). Throws std::runtime_error naming them.
void check_known_keys(const YAML::Node& root, const std::vector<const ParameterTable*>& tables);

namespace detail {
template <class T>
struct ParamType;
template <>
struct ParamType<bool> {
  static constexpr const char* name = "bool";
};
template <>
struct ParamType<int> {
  static constexpr const char* name = "int";
};
template <>
struct ParamType<std::uint32_t> {
  static constexpr const char* name = "uint32";
};
template <>
struct ParamType<std::size_t> {
  static constexpr const char* name = "size";
};
template <>
struct ParamType<double> {
  static constexpr const char* name = "double";
};
template <>
struct ParamType<std::string> {
  static constexpr const char* name = "string";
};
template <>
struct ParamType<std::vector<std::string>> {
  static constexpr const char* name = "list of string";
};
template <>
struct ParamType<std::vector<double>> {
  static constexpr const char* name = "list of double";
};

template <class T>
std::string to_text(const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return v;
  } else if constexpr (std::is_arithmetic_v<T>) {
    std::ostringstream s;
    s << v;
    return s.str();
  } else {
    std::string out = "[";
    for (const auto& e : v) out += (out.size() > 1 ? ", " : "") + to_text(e);
    return out + "]";
  }
}

/// Runs `check` on a YAML scalar's text (CLI11 validators take strings); "" when it passes.
std::string check_scalar(const CLI::Validator& check, const YAML::Node& node);
[[noreturn]] void fail(const std::string& section, const std::string& key, const std::string& why);
}  // namespace detail

template <class T>
ParameterTable& ParameterTable::add(std::string key, std::string flag, T& field, std::string doc,
                                    std::optional<CLI::Validator> check, int expected) {
  Entry e;
  e.key = std::move(key);
  e.flag = std::move(flag);
  e.doc = std::move(doc);
  e.type = detail::ParamType<T>::name;
  e.default_text = detail::to_text(field);
  e.check = std::move(check);
  e.expected = expected;
  e.from_yaml = [&field, section = section_, key = e.key, check = e.check, expected](const YAML::Node& node) {
    if (check) {
      if (node.IsSequence()) {
        for (const auto& item : node) {
          if (auto why = detail::check_scalar(*check, item); !why.empty()) detail::fail(section, key, why);
        }
      } else if (auto why = detail::check_scalar(*check, node); !why.empty()) {
        detail::fail(section, key, why);
      }
    }
    try {
      T value = node.as<T>();
      if constexpr (!std::is_arithmetic_v<T> && !std::is_same_v<T, std::string>) {
        if (expected > 0 && value.size() != static_cast<std::size_t>(expected)) {
          detail::fail(section, key, "expected " + std::to_string(expected) + " values");
        }
      }
      field = std::move(value);
    } catch (const YAML::Exception& ex) {
      detail::fail(section, key, "not a " + std::string(detail::ParamType<T>::name) + " (" + ex.what() + ")");
    }
  };
  e.value_text = [&field] { return detail::to_text(field); };
  e.to_flag = [&field](CLI::App& app, const Entry& self) -> CLI::Option* {
    if constexpr (std::is_same_v<T, bool>) {
      return app.add_flag(self.flag, field, self.doc);
    } else {
      CLI::Option* o = app.add_option(self.flag, field, self.doc);
      if (self.expected > 0) o->expected(self.expected);
      return o;
    }
  };
  entries_.push_back(std::move(e));
  return *this;
}

}  // namespace poinsot::component
