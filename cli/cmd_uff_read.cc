// `ringtire uff-read FILE.uff`: the records of a Universal File Format file (datasets 58 and 58b,
// ASCII and binary, either byte order; <ringtire/uff58.h>), listed or extracted to CSV.
//
//   ringtire uff-read hb.uff                                   list the records
//   ringtire uff-read hb.uff --record 2 --output hb2.csv       record 2 as f_hz,omega_rad_s,re,im
//   ringtire uff-read hb.uff --record all --output hb.csv      every record, a column `record`
//   first ringtire uff-read measured.uff --format json               the list as JSON
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

#include "cli/command.h"
#include "cli/common.h"
#include "ringtire/version.h"
#include <ringtire/uff58.h>

namespace ringtire::cli {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Record 6 direction as text: scalar, +X, -Z, +RY, ...
std::string direction_text(int d) {
  static const char* const kNames[] = {"scalar", "X", "Y", "Z", "RX", "RY", "RZ"};
  if (d == 0) return kNames[0];
  return std::string(d < 0 ? "-" : "+") + kNames[d < 0 ? -d : d];
}

std::string node_text(int node, int direction) {
  return std::to_string(node) + ":" + direction_text(direction);
}

/// "m/N" from the units labels of records 9 and 10 (a label NONE or empty counts as 1).
std::string ordinate_units(const uff::Record58& r) {
  auto u = [](const std::string& s) { return s.empty() || s == "NONE" ? std::string() : s; };
  const std::string num = u(r.numerator.units), den = u(r.denominator.units);
  if (den.empty()) return num.empty() ? "-" : num;
  return uff::unit_ratio(num.empty() ? "1" : num, den);
}

/// The abscissa in Hz: a frequency axis (data type 18) labelled Hz, or a unit label that says so.
bool abscissa_in_hz(const uff::Record58& r) {
  return r.abscissa.units == "Hz" || r.abscissa.units == "HZ" || r.abscissa.units == "hz" ||
         (r.abscissa.data_type == uff::kDataFrequency &&
          (r.abscissa.units.empty() || r.abscissa.units == "NONE"));
}

void list_records(const CommonOptions& common, const std::vector<uff::Record58>& recs,
                  const std::string& path) {
  ResultTable t;
  for (const char* c : {"record", "dataset", "id1", "function_type", "response", "reference",
                        "ordinate", "points", "spacing", "x_min", "x_max", "x_units", "units"}) {
    t.columns.push_back({c});
  }
  for (std::size_t k = 0; k < recs.size(); ++k) {
    const uff::Record58& r = recs[k];
    std::string id1 = r.id[0];
    if (common.format == Format::csv) std::replace(id1.begin(), id1.end(), ',', ';');  // one cell
    t.add_row({static_cast<long long>(k + 1), static_cast<long long>(r.dataset_index), id1,
               static_cast<long long>(r.function_type),
               node_text(r.response_node, r.response_direction),
               node_text(r.reference_node, r.reference_direction),
               std::string(to_string(r.ordinate_type)) +
                   (r.encoding == uff::Encoding::binary ? " (58b)" : ""),
               static_cast<long long>(r.y.size()), std::string(r.even ? "even" : "uneven"),
               r.x.front(), r.x.back(), r.abscissa.units, ordinate_units(r)});
  }
  OutputFile out(common.output);
  std::ostream& os = out.stream();
  if (common.format == Format::json) {
    nlohmann::json j{{"source", path}, {"records", output::rows_json(t)}};
    os << j.dump(2) << "\n";
  } else if (common.format == Format::csv) {
    t.provenance = {std::string("ringtire ") + kVersion + " (" + kGitCommit + "): " + invocation(),
                    "source: " + path};
    output::write_csv(os, t);
  } else {
    output::write_text(os, t,
                       path + ": " + std::to_string(recs.size()) +
                           " dataset 58 record(s); response/reference as node:direction");
  }
  out.commit();
}

void extract(const CommonOptions& common, const std::vector<uff::Record58>& recs,
             const std::string& path, const std::string& which) {
  std::vector<std::size_t> chosen;
  if (which == "all") {
    for (std::size_t k = 0; k < recs.size(); ++k) chosen.push_back(k);
  } else {
    const std::vector<double> v = parse_number_list(which, "--record");
    const double k = v.front();
    if (v.size() != 1 || k != std::floor(k) || k < 1 || k > static_cast<double>(recs.size())) {
      throw InputError("--record '" + which + "' is not a record number in [1, " +
                       std::to_string(recs.size()) + "] of '" + path + "' (or all)");
    }
    chosen.push_back(static_cast<std::size_t>(k) - 1);
  }
  for (std::size_t k : chosen) {
    if (!abscissa_in_hz(recs[k])) {
      throw InputError("--record " + std::to_string(k + 1) + ": the abscissa of '" + path +
                       "' dataset " + std::to_string(recs[k].dataset_index) + " is in '" +
                       recs[k].abscissa.units + "' (record 8), not a frequency in Hz");
    }
  }
  ResultTable t;
  const bool all = which == "all";
  if (all) t.columns.push_back({"record"});
  t.columns.push_back({"f_hz", -1, "Hz"});
  t.columns.push_back({"omega_rad_s", -1, "rad/s"});
  t.columns.push_back({"re", -1, ordinate_units(recs[chosen.front()])});
  t.columns.push_back({"im", -1, ordinate_units(recs[chosen.front()])});
  t.provenance.push_back(std::string("ringtire ") + kVersion + " (" + kGitCommit +
                         "): " + invocation());
  for (std::size_t k : chosen) {
    const uff::Record58& r = recs[k];
    t.provenance.push_back("record " + std::to_string(k + 1) + " (dataset " +
                           std::to_string(r.dataset_index) + " of " + path + "): " + r.id[0]);
    t.provenance.push_back("  response " + node_text(r.response_node, r.response_direction) +
                           ", reference " + node_text(r.reference_node, r.reference_direction) +
                           ", function type " + std::to_string(r.function_type) +
                           "; units: f_hz Hz, omega_rad_s rad/s, re and im " + ordinate_units(r));
    for (std::size_t p = 0; p < r.y.size(); ++p) {
      std::vector<Cell> row;
      if (all) row.emplace_back(static_cast<long long>(k + 1));
      row.emplace_back(r.x[p]);
      row.emplace_back(kTwoPi * r.x[p]);
      row.emplace_back(r.y[p].real());
      row.emplace_back(r.y[p].imag());
      t.add_row(std::move(row));
    }
  }
  OutputFile out(common.output);
  output::write_csv(out.stream(), t, output::CsvStyle{.digits = 17});  // the values as read
  out.commit();
}

int run_uff_read(const std::vector<std::string>& args) {
  po::options_description desc("uff-read options");
  desc.add_options()("help,h", "show this help")(
      "file", po::value<std::string>(), "the UFF file (datasets 58 / 58b; others are skipped)")(
      "record", po::value<std::string>(),
      "extract record K (1 = the first dataset 58 of the file) or all to CSV: f_hz, omega_rad_s, "
      "re, im")("format", po::value<std::string>()->default_value("table"),
                "the list's format: table, csv, json (an extract is always CSV)")(
      "output,o", po::value<std::string>(), "output file (default: standard output)");
  po::positional_options_description pos;
  pos.add("file", 1);
  po::variables_map vm;
  if (!parse_command_line(args, desc, vm,
                          "usage: ringtire uff-read FILE.uff [--record K|all] "
                          "[--output FILE.csv]",
                          "Lists record number, ID line 1, function type, response and reference "
                          "node:direction, points, abscissa range and units of every dataset 58; "
                          "reads ASCII 58 and binary 58b in either byte order.",
                          &pos)) {
    return 0;
  }
  if (!vm.count("file")) throw InputError("the UFF file FILE.uff is missing");
  const std::string path = vm["file"].as<std::string>();
  CommonOptions common;
  const std::string fmt = vm["format"].as<std::string>();
  if (fmt == "table") {
    common.format = Format::table;
  } else if (fmt == "csv") {
    common.format = Format::csv;
  } else if (fmt == "json") {
    common.format = Format::json;
  } else {
    throw InputError("--format '" + fmt + "' is not one of: table, csv, json");
  }
  if (vm.count("output")) common.output = vm["output"].as<std::string>();
  // read as an input of the run: no output may replace it
  const std::vector<uff::Record58> recs =
      uff::read_records(read_text_file(path, "UFF file", uff::kMaxFileBytes), path);
  if (recs.empty()) throw InputError("'" + path + "' holds no dataset 58 or 58b");
  if (vm.count("record")) {
    extract(common, recs, path, vm["record"].as<std::string>());
  } else {
    list_records(common, recs, path);
  }
  return 0;
}

const CommandRegistrar reg{{"uff-read",
                            "list and extract the records of a Universal File Format 58/58b file",
                            &run_uff_read}};

}  // namespace
}  // namespace ringtire::cli
