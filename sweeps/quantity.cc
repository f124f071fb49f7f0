#include <ringtire/sweep/quantity.h>

#include <algorithm>
#include <charconv>

namespace ringtire::sweeps {

const char* to_string(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::singular: return "singular";
    case Status::failed: return "failed";
  }
  return "?";
}

std::string root_label(const RootKey& key) {
  std::string label =
      "n=" + std::to_string(key.n) + " " + to_string(key.set) + " " + to_string(key.branch);
  if (key.rank > 0) label += " #" + std::to_string(key.rank + 1);
  return label;
}

std::string status_legend() {
  return "0 = ok, 1 = singular (a non-finite value, e.g. an undamped pole on a grid frequency), "
         "2 = failed (the solver produced no value)";
}

void QuantityOptions::fail(const std::string& message) const {
  throw InputError(spec_.source_name + ":" + std::to_string(q_.line) + ": quantity '" + q_.name +
                   "' (kind " + q_.kind + "): " + message);
}

std::string QuantityOptions::text(const std::string& key, const std::string& fallback) {
  used_.push_back(key);
  const auto it = q_.options.find(key);
  return it == q_.options.end() ? fallback : it->second;
}

std::string QuantityOptions::choice(const std::string& key, const std::string& fallback,
                                    const std::vector<std::string>& allowed) {
  const std::string v = text(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) {
      if (!list.empty()) list += ", ";
      list += a;
    }
    fail(key + " = '" + v + "' is not one of: " + list);
  }
  return v;
}

std::vector<int> QuantityOptions::integer_list(const std::string& key,
                                               const std::vector<int>& fallback, int lo, int hi) {
  if (!has(key)) {
    used_.push_back(key);
    return fallback;
  }
  const std::string t = text(key, "");
  std::vector<int> out;
  std::size_t start = 0;
  while (start <= t.size()) {
    const std::size_t comma = t.find(',', start);
    const std::string item = t.substr(start, comma == std::string::npos ? std::string::npos
                                                                         : comma - start);
    int v = 0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size()) {
      fail(key + ": '" + item + "' is not an integer");
    }
    if (v < lo || v > hi) {
      fail(key + " = " + std::to_string(v) + " is out of range: allowed [" + std::to_string(lo) +
           ", " + std::to_string(hi) + "]");
    }
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

int QuantityOptions::integer(const std::string& key, int fallback, int lo, int hi) {
  const auto v = integer_list(key, {fallback}, lo, hi);
  if (v.size() != 1) fail(key + " must be a single integer");
  return v.front();
}

void QuantityOptions::check_all_used(const std::string& valid) const {
  for (const auto& [key, value] : q_.options) {
    if (std::find(used_.begin(), used_.end(), key) == used_.end()) {
      fail("unknown key '" + key + "'; valid keys: kind, name" + (valid.empty() ? "" : ", ") +
           valid);
    }
  }
}

std::vector<std::string> dataset_names(const Quantity& q) {
  if (q.parts.empty()) return {q.name};
  std::vector<std::string> out;
  for (const auto& p : q.parts) out.push_back(p.name);
  return out;
}

const std::vector<QuantityKind>& quantity_registry() {
  static const std::vector<QuantityKind> registry = [] {
    std::vector<QuantityKind> r;
    add_mode_quantities(r);
    add_frf_quantities(r);
    add_contact_quantities(r);
    add_patch_quantities(r);
    return r;
  }();
  return registry;
}

std::string quantity_kinds_list() {
  std::string list;
  for (const auto& k : quantity_registry()) {
    if (!list.empty()) list += ", ";
    list += k.kind;
  }
  return list;
}

QuantityList build_quantities(const SweepSpec& spec) {
  QuantityList out;
  for (const auto& q : spec.quantities) {
    const auto& reg = quantity_registry();
    const auto it = std::find_if(reg.begin(), reg.end(),
                                 [&](const QuantityKind& k) { return q.kind == k.kind; });
    QuantityOptions opts(q, spec);
    if (it == reg.end()) opts.fail("unknown kind; valid kinds: " + quantity_kinds_list());
    auto quantity = it->build(opts);
    opts.check_all_used(it->options);
    quantity->name = q.name;
    quantity->kind = q.kind;
    if (quantity->on_frequency_grid && spec.frequencies_rad_s.empty()) {
      opts.fail("needs a frequency grid: add a [frequency] table");
    }
    out.push_back(std::move(quantity));
  }
  // Every dataset name once.
  std::vector<std::string> names;
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (const auto& d : dataset_names(*out[i])) {
      if (std::find(names.begin(), names.end(), d) != names.end()) {
        QuantityOptions(spec.quantities[i], spec).fail("dataset '" + d +
                                                       "' is produced twice; give the quantity a "
                                                       "distinct name");
      }
      names.push_back(d);
    }
  }
  return out;
}

}  // namespace ringtire::sweeps
