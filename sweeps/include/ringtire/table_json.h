#pragma once
// The JSON form of an output::Table (<ringtire/table.h>), for programs that use nlohmann::json
// (Debian nlohmann-json3-dev; header only, so the library itself does not depend on it).
//
//   nlohmann::json j = {{"units", output::units_json(t)}, {"rows", output::rows_json(t)}};

#include <nlohmann/json.hpp>
#include <variant>

#include <ringtire/table.h>

namespace ringtire::output {

/// The rows as an array of objects keyed by column name; numbers at full precision.
inline nlohmann::json rows_json(const Table& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : t.rows) {
    nlohmann::json obj = nlohmann::json::object();
    for (std::size_t i = 0; i < row.size() && i < t.columns.size(); ++i) {
      std::visit([&](const auto& v) { obj[t.columns[i].name] = v; }, row[i]);
    }
    rows.push_back(std::move(obj));
  }
  return rows;
}

/// {column name: unit} for every column that has a unit.
inline nlohmann::json units_json(const Table& t) {
  nlohmann::json units = nlohmann::json::object();
  for (const auto& c : t.columns) {
    if (!c.unit.empty()) units[c.name] = c.unit;
  }
  return units;
}

}  // namespace ringtire::output
