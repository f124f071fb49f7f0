#pragma once
// Options shared by every subcommand and the writers of its results:
//   --preset NAME  --params FILE.toml  --set KEY=VALUE (repeatable)
//   --format table|csv|json (frf also uff58)  --output FILE (default stdout)
// Parameters are applied in that order: preset, then the file, then each --set.

#include <boost/program_options.hpp>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <ringtire/params.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::sweeps {
class Plan;
}
#include <ringtire/table.h>
#include <ringtire/table_json.h>
#include "sweeps/files.h"

namespace ringtire::cli {

namespace po = boost::program_options;

/// uff58: Universal File Format dataset 58 / 58b (<ringtire/uff58.h>), written by `ringtire frf`.
enum class Format { table, csv, json, uff58 };

struct CommonOptions {
  TireParams params;
  std::string preset_name = kDefaultPreset;
  std::string params_file;  ///< empty: none
  std::vector<std::string> overrides;
  Format format = Format::table;
  std::string output;  ///< empty or "-": stdout
};

/// Adds --preset, --params, --set, --format, --output and --help. A command with formats of its
/// own names them and its default (and reads --format itself, read_common_options(vm, false)).
void add_common_options(po::options_description& desc,
                        const std::string& formats = "table, csv, json",
                        const std::string& default_format = "table");
/// Parses args against desc (positional options allowed), prints help and returns false when
/// --help was given. `usage` is the first help line, `details` printed after the options.
bool parse_command_line(const std::vector<std::string>& args, const po::options_description& desc,
                        po::variables_map& vm, const std::string& usage,
                        const std::string& details = "",
                        const po::positional_options_description* positional = nullptr);
/// Adds --pressure-term follower|omitted (the follower term -p0 b/R (1 - n^2) of k_n).
void add_pressure_term_option(po::options_description& desc);
/// The value of --pressure-term.
PressureTerm read_pressure_term(const po::variables_map& vm);
/// Builds the parameters (preset, file, --set) and the output settings; validates everything.
/// The --format values a command takes: table, csv, json; those and uff58 (InputError for uff58
/// elsewhere); or its own, left to the command (CommonOptions::format untouched).
enum class FormatSet { tables, tables_and_uff58, own };
CommonOptions read_common_options(const po::variables_map& vm,
                                  FormatSet formats = FormatSet::tables);

/// An input error as the command line says it: the library names its parameters ("Omega", "modes"),
/// the CLI's user typed a flag, so "--speed: " goes before the message of parameter Omega.
std::string cli_error_text(const InputError& e);

/// The spec of a one-point run of the command's tire through the sweep engine: source name,
/// preset, parameter file and base point (preset, file, --set) filled in; the command adds its
/// model settings and quantities.
sweeps::SweepSpec one_point_spec(const CommonOptions& common, const std::string& source_name);

/// Reads a whole file (at most max_bytes); InputError naming the file when it cannot be read.
std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes = files::kMaxInputBytes);

/// "1,2.5,3" -> {1, 2.5, 3}; InputError naming the option for anything else.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

// ---- sweeps -------------------------------------------------------------------------------------

/// "3.2 MB": a size in bytes with a decimal prefix.
std::string human_bytes(double bytes);
/// "1:02:03" or "2:03": a duration in seconds as h:mm:ss or m:ss ("?" when not finite).
std::string human_seconds(double seconds);
/// Seconds per point of a plan, measured on its first chunk with one thread.
double measure_seconds_per_point(const sweeps::Plan& plan);

// ---- results ------------------------------------------------------------------------------------

// The results of a command are output::Table (<ringtire/table.h>): the same table and writers as
// the sweep files and the report's data.
using Cell = output::Cell;
using Column = output::Column;
using ResultTable = output::Table;

/// Provenance of an output: version, commit, command line, parameters and model settings.
nlohmann::json provenance_json(const CommonOptions& common,
                               const std::vector<std::pair<std::string, std::string>>& settings);
/// The provenance as the comment lines of a CSV file: the program and command line, the
/// parameters with their units, the settings.
std::vector<std::string> provenance_lines(const nlohmann::json& provenance);
/// CSV (12 significant digits) with the provenance as '#' comment lines above the header.
void write_csv(std::ostream& os, const ResultTable& table, const nlohmann::json& provenance);

/// An output destination: stdout, or a file written under a temporary name and renamed into place
/// only by commit(), so an interrupted or failed run never leaves a file that looks complete. An
/// existing character device or FIFO (/dev/null, a named pipe) is written through, a folder is
/// refused; write errors (a full disk) are reported by commit() with their reason.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path, const std::string& option = "--output");
  std::ostream& stream();
  void commit();

 private:
  files::AtomicFile file_;
};

}  // namespace ringtire::cli
