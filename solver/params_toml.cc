#include <ringtire/params.h>

#include <string>
#include <toml++/toml.h>

#include "solver/toml_number.h"

namespace ringtire {

TireParams parse_params_toml(std::string_view text, std::string_view source_name,
                             const TireParams& base) {
  const std::string src(source_name);
  toml::table table;
  try {
    table = toml::parse(text, src);
  } catch (const toml::parse_error& e) {
    throw InputError(src + ":" + std::to_string(e.source().begin.line) + ": TOML syntax error: " +
                     std::string(e.description()));
  }
  auto where = [&](const toml::node& node) {
    return src + ":" + std::to_string(node.source().begin.line) + ": ";
  };

  TireParams p = base;
  if (const toml::node* node = table.get("preset")) {
    const auto name = node->value<std::string>();
    if (!name) throw InputError(where(*node) + "'preset' must be a string");
    try {
      p = preset(*name);
    } catch (const InputError& e) {
      throw InputError(where(*node) + e.what());
    }
  }
  for (const auto& [key, node] : table) {
    const std::string k(key.str());
    if (k == "preset") continue;
    if (k == "name" || k == "description") {
      if (!node.is_string()) throw InputError(where(node) + "'" + k + "' must be a string");
      continue;
    }
    const ParamInfo* info = find_param(k);
    if (info == nullptr) {
      throw InputError(where(node) + "unknown parameter '" + k +
                       "'; valid keys: preset, name, description, " + param_keys_list());
    }
    std::string problem;
    const auto value = toml_double(node, problem);  // integers (exact) and floats
    if (!value) {
      throw InputError(where(node) + "parameter '" + k + "' must be a number in " + info->unit +
                       " (allowed " + param_range_text(*info) + "): " + problem);
    }
    try {
      set_param(p, k, *value);
    } catch (const InputError& e) {
      throw InputError(where(node) + e.what());
    }
  }
  try {
    p.validate();
  } catch (const InputError& e) {
    throw InputError(src + ": " + e.what());
  }
  return p;
}

TireFileInfo parse_tire_file_info(std::string_view text, std::string_view source_name) {
  const std::string src(source_name);
  toml::table table;
  try {
    table = toml::parse(text, src);
  } catch (const toml::parse_error& e) {
    throw InputError(src + ":" + std::to_string(e.source().begin.line) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
  TireFileInfo info;
  info.name = table["name"].value_or(std::string());
  info.description = table["description"].value_or(std::string());
  info.preset = table["preset"].value_or(std::string());
  return info;
}

}  // namespace ringtire
