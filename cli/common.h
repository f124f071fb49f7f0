#pragma once
// Options shared by every subcommand and the writers of its results:
//   --preset NAME  --params FILE.toml  --set KEY=VALUE (repeatable)
//   --format table|csv|json  --output FILE (default stdout)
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
#include "sweeps/files.h"

namespace ringtire::cli {

namespace po = boost::program_options;

enum class Format { table, csv, json };

struct CommonOptions {
  TireParams params;
  std::string preset_name = kDefaultPreset;
  std::string params_file;  ///< empty: none
  std::vector<std::string> overrides;
  Format format = Format::table;
  std::string output;  ///< empty or "-": stdout
};

/// Adds --preset, --params, --set, --format, --output and --help.
void add_common_options(po::options_description& desc);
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
CommonOptions read_common_options(const po::variables_map& vm);

/// An input error as the command line says it: the library names its parameters ("Omega", "modes"),
/// the CLI's user typed a flag, so "--speed: " goes before the message of parameter Omega.
std::string cli_error_text(const InputError& e);

/// Reads a whole file; InputError naming the file when it cannot be read.
std::string read_text_file(const std::string& path, const std::string& what);

/// "1,2.5,3" -> {1, 2.5, 3}; InputError naming the option for anything else.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

// ---- results ------------------------------------------------------------------------------------

/// A cell is a number (printed with `precision` significant digits in table/CSV, full precision in
/// JSON), an integer or a string.
using Cell = std::variant<double, long long, std::string>;

struct Column {
  std::string name;  ///< CSV/JSON name, unit in the name where it has one (omega_rad_s)
  int decimals = -1; ///< text table: fixed decimals; -1: general format
};

struct ResultTable {
  std::vector<Column> columns;
  std::vector<std::vector<Cell>> rows;
  void add_row(std::vector<Cell> row) { rows.push_back(std::move(row)); }
};

/// Provenance of an output: version, commit, command line, parameters and model settings.
nlohmann::json provenance_json(const CommonOptions& common,
                               const std::vector<std::pair<std::string, std::string>>& settings);
/// The rows as an array of objects keyed by column name.
nlohmann::json table_json(const ResultTable& table);
/// CSV with '#' provenance comment lines above the header.
void write_csv(std::ostream& os, const ResultTable& table, const nlohmann::json& provenance);
/// Aligned text table with a title line.
void write_text_table(std::ostream& os, const ResultTable& table, const std::string& title = "");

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
