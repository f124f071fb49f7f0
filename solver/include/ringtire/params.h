#pragma once
// Parameters of the flexible-ring tire model (Gong 1993, Ch. 2, Table 3.1, Tables 8.2/8.3) and the
// model switches shared by all solvers. SI units throughout; field names are the thesis symbols.
//
// Layers (as in Chrono's tire models): this header holds the parameter type and its validation,
// presets.cc the concrete tires, params_toml.cc the loader of parameter files. Every key that a parameter file, a
// --set override or a sweep axis may name is listed once in param_table().

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ringtire {

/// The base of every error that ringtire throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Misuse: an invalid parameter value, an unknown key, an impossible option. The message names the
/// parameter in the library's terms (`Omega (rotating speed) = 20000 rad/s is out of range:
/// allowed [-1e4, 1e4] rad/s`);
/// parameter() names it as a key ("Omega", "modes"), so that a front end can say which of its own
/// inputs set it (the CLI: "--speed"). Empty when the message is about no single parameter.
class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(what) {}
  InputError(std::string parameter, const std::string& what)
      : Error(what), parameter_(std::move(parameter)) {}
  [[nodiscard]] const std::string& parameter() const noexcept { return parameter_; }

 private:
  std::string parameter_;
};

// ---- the rotating speed -------------------------------------------------------------------------

/// The largest |Omega| any solver accepts [rad/s]: 1e4 rad/s is 2700 m/s at R = 0.273 m, far
/// beyond any tire, and keeps the prestress rhoA R^2 Omega^2 of Eq. (2.9) finite in every sum.
inline constexpr double kMaxAbsOmega_rad_s = 1e4;
/// Throws InputError (parameter "Omega") for a non-finite or too large rotating speed.
void check_Omega(double Omega_rad_s);

/// Tire-wheel parameters. Defaults are Table 3.1 (Bohm's tire, preset `bohm`).
struct TireParams {
  double R = 0.273;       ///< ring (treadband) mean radius [m]
  double b = 0.075;       ///< ring width [m]
  double rhoA = 1.59;     ///< ring mass per unit length [kg/m]
  double m = 10.0;        ///< wheel mass [kg]
  double Ir = 0.25;       ///< wheel moment of inertia about the axle [kg m^2]
  double EI = 0.706;      ///< bending stiffness of the ring [N m^2]
  double EA = 6e5;        ///< extensional stiffness of the ring [N]
  double kw = 7.63e5;     ///< radial foundation (sidewall) stiffness per unit length [N/m^2]
  double kv = 1.30e5;     ///< tangential foundation stiffness per unit length [N/m^2]
  double p0 = 1.25e5;     ///< inflation pressure [N/m^2]
  double lambda = 0.05;   ///< dimensionless damping coefficient, Eq. (4.9) [-]
  double k2 = 5e7;        ///< tread (secondary radial spring) stiffness per unit length [N/m^2]
  double tau = 0.01;      ///< tread thickness [m]
  double mt = 0.0;        ///< total tire mass for the sidewall correction, 0 = not given [kg]
  double Rr = 0.160;      ///< wheel (rim) radius for the sidewall correction, Eq. (8.4) [m]

  /// Throws InputError naming the first field that is non-finite or out of its range
  /// (param_table()) or inconsistent with another field.
  void validate() const;

  /// Ring prestress resultant sigma_theta^0 A at rotating speed Omega, Eq. (2.9) [N].
  [[nodiscard]] double prestress_N(double Omega_rad_s) const {
    return p0 * b * R + rhoA * R * R * Omega_rad_s * Omega_rad_s;
  }
  /// Mass of the ring, 2 pi R rhoA [kg].
  [[nodiscard]] double ring_mass_kg() const;
};

/// One settable parameter: its key (the thesis symbol), unit, help and allowed range.
struct ParamInfo {
  const char* key;
  double TireParams::*field;
  const char* unit;
  const char* help;
  double lo;         ///< lower bound [unit]
  bool lo_open;      ///< true: value must be > lo; false: >= lo
  double hi;         ///< upper bound (inclusive) [unit]
};

/// All settable parameters, in the order of TireParams.
std::span<const ParamInfo> param_table();
/// The entry for a key, or nullptr.
const ParamInfo* find_param(std::string_view key);
/// "R, b, rhoA, ..." for error messages.
std::string param_keys_list();
/// "[lo, hi] unit" or "(lo, hi] unit".
std::string param_range_text(const ParamInfo& info);

/// Sets one parameter by key. Throws InputError for an unknown key (listing the valid ones) or a
/// value outside the key's range. Cross-field checks happen in TireParams::validate().
void set_param(TireParams& p, std::string_view key, double value);
/// One override of a parameter: its key and its value in the key's SI unit.
using ParamOverride = std::pair<std::string, double>;
/// Parses "KEY=VALUE" (VALUE a number in the key's SI unit); InputError (parameter "set") for a
/// malformed text, an unknown key or a value that is not a number.
ParamOverride parse_param_assignment(std::string_view assignment);
/// Parses "KEY=VALUE" and sets it.
void set_param_assignment(TireParams& p, std::string_view assignment);
/// Reads one parameter by key (InputError for an unknown key).
double get_param(const TireParams& p, std::string_view key);

// ---- presets ------------------------------------------------------------------------------------

/// Named tires: "bohm" (Table 3.1, the default), "pirelli-heavy" and "pirelli-light" (Tables 8.2
/// and 8.3 with the heavy steel or the light alloy wheel).
TireParams preset(std::string_view name);
std::vector<std::string> preset_names();
/// Where a preset comes from, one line ("Table 3.1 of the thesis: ..."); InputError for an unknown
/// name.
std::string preset_description(std::string_view name);
inline constexpr const char* kDefaultPreset = "bohm";

/// The sidewall-mass correction of the wheel, Eqs. (8.4)/(8.5): the part of the tire that is not
/// the ring, mt - 2 pi R rhoA, moves with the wheel at the rim radius Rr. Needs mt > 2 pi R rhoA.
TireParams with_sidewall_correction(const TireParams& p);

// ---- the parameter builder ----------------------------------------------------------------------

/// Where a parameter set comes from, applied in this order by build_params(): a preset, then a
/// parameter file (its own `preset = "NAME"` replaces the first), then the overrides, one by one.
/// Every front end builds its tires with it: the CLI (--preset, --params, --set), sweep specs
/// ([base] preset, params, set), the report's figures and the Python module.
struct ParamSource {
  std::string preset = kDefaultPreset;
  std::string file_text;  ///< the parameter file's TOML text; empty: no file
  std::string file_name;  ///< its name, the "FILE" of "FILE:LINE:" in errors
  std::vector<ParamOverride> overrides;
};
/// The tire of a source, validated (TireParams::validate()); InputError naming the preset, the
/// file's line or the override that is wrong.
TireParams build_params(const ParamSource& source);

// ---- model switches -----------------------------------------------------------------------------

/// Extensible ring (finite EA, Eqs. 2.23/3.2) or the in-extensible limit EA -> inf (Eq. 2.25).
enum class RingType { inextensible, extensible };
/// Free wheel (three in-plane DOFs x, z, theta_r) or fixed wheel (x = z = theta_r = 0).
enum class WheelType { free, fixed };
/// The inflation-pressure follower term -p0 b/R (1 - n^2) in k_n (Eq. 2.17): kept (default) or
/// omitted. Table 3.2's rows n >= 2 are reproduced only with it omitted (docs/errata.md).
enum class PressureTerm { follower, omitted };
/// Definition of natural frequencies: rotating frame (thesis default) or non-rotating,
/// omega' = omega - n Omega (Eq. 3.24).
enum class Frame { rotating, nonrotating };

const char* to_string(RingType v);
const char* to_string(WheelType v);
const char* to_string(PressureTerm v);
const char* to_string(Frame v);
RingType parse_ring_type(std::string_view s);
WheelType parse_wheel_type(std::string_view s);
PressureTerm parse_pressure_term(std::string_view s);
Frame parse_frame(std::string_view s);

// ---- parameter files ----------------------------------------------------------------------------

/// Parses a parameter file's TOML text: flat `KEY = VALUE` pairs with the keys of param_table(),
/// optionally `preset = "NAME"` as the starting point instead of `base`.
///
///   # pirelli-light with a softer sidewall
///   preset = "pirelli-light"
///   kw = 1.0e6      # N/m^2
///   lambda = 0.03
///
/// A file may name itself with the string keys `name` (a short name, shown in legends) and
/// `description` (one line, shown in reports); they set no parameter.
///
/// Parsing only: the caller reads the file. `source_name` (a file path) prefixes every error with
/// "FILE:LINE:". Unknown keys, non-numeric values and out-of-range values throw InputError naming
/// key, value, unit and range.
TireParams parse_params_toml(std::string_view text, std::string_view source_name,
                             const TireParams& base);

/// What a parameter file says about itself: its `name`, `description` and `preset` keys (empty
/// when absent). InputError for a TOML syntax error; the values are checked by
/// parse_params_toml().
struct TireFileInfo {
  std::string name;
  std::string description;
  std::string preset;
};
TireFileInfo parse_tire_file_info(std::string_view text, std::string_view source_name);

}  // namespace ringtire
