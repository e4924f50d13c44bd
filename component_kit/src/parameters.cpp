#include "poinsot/component/parameters.hpp"

#include <set>
#include <stdexcept>

namespace poinsot::component {

namespace detail {

std::string check_scalar(const CLI::Validator& check, const YAML::Node& node) {
  if (!node.IsScalar()) return {};  // the conversion below reports the wrong shape
  std::string text = node.Scalar();
  return check(text);
}

void fail(const std::string& section, const std::string& key, const std::string& why) {
  throw std::runtime_error(section + "." + key + ": " + why);
}

}  // namespace detail

void ParameterTable::read_yaml(const YAML::Node& root) const {
  if (!root) return;
  const YAML::Node s = root[section_];
  if (!s) return;
  for (const Entry& e : entries_) {
    const YAML::Node v = s[e.key];
    if (v) e.from_yaml(v);
  }
}

void ParameterTable::add_flags(CLI::App& app) const {
  for (const Entry& e : entries_) {
    if (e.flag.empty()) continue;
    CLI::Option* o = e.to_flag(app, e);
    if (e.check) o->check(*e.check);
    o->capture_default_str();
  }
}

std::vector<std::string> ParameterTable::unknown_keys(const YAML::Node& root) const {
  std::vector<std::string> out;
  if (!root || !root[section_] || !root[section_].IsMap()) return out;
  for (const auto& kv : root[section_]) {
    const auto key = kv.first.as<std::string>();
    bool known = false;
    for (const Entry& e : entries_) known = known || e.key == key;
    if (!known) out.push_back(section_ + "." + key);
  }
  return out;
}

std::string ParameterTable::effective() const {
  std::string out = section_ + ":";
  for (const Entry& e : entries_) out += (out.back() == ':' ? " " : ", ") + e.key + "=" + e.value_text();
  return out;
}

std::string ParameterTable::help_text() const {
  std::string out;
  for (const Entry& e : entries_) {
    out += "  " + section_ + "." + e.key + " (" + (e.flag.empty() ? "YAML only" : e.flag) + ") " + e.type +
           ", default " + (e.default_text.empty() ? "\"\"" : e.default_text) + ": " + e.doc + "\n";
  }
  return out;
}

std::string ParameterTable::markdown() const {
  std::string out;
  for (const Entry& e : entries_) {
    out += "| `" + section_ + "." + e.key + "` | " + (e.flag.empty() ? "—" : "`" + e.flag + "`") + " | " + e.type +
           " | `" + e.default_text + "` | " + e.doc + " |\n";
  }
  return out;
}

void check_known_keys(const YAML::Node& root, const std::vector<const ParameterTable*>& tables) {
  if (!root || root.IsNull()) return;  // an empty file
  if (!root.IsMap()) throw std::runtime_error("the configuration is not a mapping of sections (common:, ...)");
  std::set<std::string> sections;
  std::vector<std::string> unknown;
  for (const ParameterTable* t : tables) {
    sections.insert(t->section());
    const YAML::Node s = root[t->section()];
    if (s && !s.IsNull() && !s.IsMap()) throw std::runtime_error(t->section() + ": not a mapping of keys");
    for (auto& k : t->unknown_keys(root)) unknown.push_back(std::move(k));
  }
  for (const auto& kv : root) {
    const auto key = kv.first.as<std::string>();
    if (!sections.contains(key)) unknown.push_back(key);
  }
  if (unknown.empty()) return;
  std::string list;
  for (const auto& k : unknown) list += (list.empty() ? "" : ", ") + k;
  throw std::runtime_error("unknown configuration key" + std::string(unknown.size() > 1 ? "s " : " ") + list);
}

}  // namespace poinsot::component
