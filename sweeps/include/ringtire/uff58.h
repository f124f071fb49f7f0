#pragma once
// Universal File Format dataset 58 (function at nodal DOF) and 58b (its binary variant): the
// records of measured and computed frequency response functions that modal-analysis software
// exchanges. Layout of the SDRC/Siemens description "Universal Dataset Number 58":
//
//   record 1-5   ID lines 1-5                                                  (80A1 each)
//   record 6     function type, function id, version, load case,           (2(I5,I10),
//                response entity, node, direction, reference entity,        2(1X,10A1,I10,I4))
//                node, direction
//   record 7     ordinate data type (2 real single, 4 real double,          (3I10,3E13.5)
//                5 complex single, 6 complex double), number of points,
//                abscissa spacing (0 uneven, 1 even), abscissa minimum,
//                abscissa increment, z-axis value
//   record 8-11  abscissa, ordinate numerator, ordinate denominator and      (I10,3I5,2(1X,20A1))
//                z-axis data characteristics: specific data type, length,
//                force and temperature unit exponents, axis label, units label
//   record 12    the data: real single 6E13.5; real double even 4E20.12, uneven 2(E13.5,E20.12);
//                complex single 6E13.5; complex double even 4E20.12, uneven E13.5,2E20.12
//
// 58b: the dataset line reads "    58b" (fields 1, 2) followed by the byte ordering (field 3:
// 1 little endian, 2 big endian), the floating-point format (field 4: 2 IEEE 754), the number of
// ASCII lines that follow (field 5: 11) and the number of bytes of binary data after them
// (field 6; format I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12);
// record 12 is then the values as 4- or 8-byte IEEE numbers in that byte order, the closing
// "    -1" directly after the last byte (no line end in or after the binary data; a reader also
// accepts one line end there). Where field 6 disagrees with the size record 7 implies (some
// writers count 8 bytes a point whatever the layout), record 7 decides, if the delimiter follows
// the data it implies.
//
// Precision: the ASCII layout keeps 13 significant digits of a double ordinate (E20.12, relative
// error <= 5e-13) and 6 of the abscissa minimum, increment and an uneven abscissa (E13.5, relative
// error <= 5e-6); 58b keeps the ordinates and an uneven abscissa bit for bit, the even abscissa's
// minimum and increment (record 7, ASCII in both) to 6 digits.
//
// Pure functions over streams and byte strings; errors are InputError naming the source, the
// dataset's number in the file, the line, the record and the field.

#include <array>
#include <complex>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <ringtire/frf_functions.h>

namespace ringtire::uff {

enum class Encoding { ascii, binary };
/// 58b header field 1.
enum class ByteOrder { little = 1, big = 2 };

/// Record 7 field 1.
enum class OrdinateType {
  real_single = 2,
  real_double = 4,
  complex_single = 5,
  complex_double = 6
};
const char* to_string(OrdinateType t);

/// Record 6 field 1 (the values of the description; 0 general or unknown).
inline constexpr int kFunctionGeneral = 0;
inline constexpr int kFunctionFrf = 4;  ///< frequency response function

/// Records 8-11 field 1: specific data types of the description used here.
inline constexpr int kDataUnknown = 0;
inline constexpr int kDataGeneral = 1;
inline constexpr int kDataDisplacement = 8;
inline constexpr int kDataReactionForce = 9;
inline constexpr int kDataVelocity = 11;
inline constexpr int kDataAcceleration = 12;
inline constexpr int kDataExcitationForce = 13;
inline constexpr int kDataFrequency = 18;

/// Record 6 directions: 0 scalar, 1..3 +X +Y +Z, 4..6 +RX +RY +RZ (negative: the minus sense).
inline constexpr int kDirScalar = 0;
inline constexpr int kDirX = 1;
inline constexpr int kDirZ = 3;
inline constexpr int kDirRY = 5;

/// One of records 8-11.
struct AxisData {
  int data_type = kDataUnknown;  ///< specific data type (kData*)
  int length_exp = 0;            ///< exponent of length in the unit [-]
  int force_exp = 0;             ///< exponent of force in the unit [-]
  int temperature_exp = 0;       ///< exponent of temperature in the unit [-]
  std::string label = "NONE";    ///< axis label, at most 20 characters
  std::string units = "NONE";    ///< axis units label, at most 20 characters
};

/// One dataset 58 / 58b with every field of its records.
struct Record58 {
  std::array<std::string, 5> id{"NONE", "NONE", "NONE", "NONE", "NONE"};  ///< records 1-5
  // record 6
  int function_type = kFunctionGeneral;
  int function_id = 0;
  int version = 0;  ///< version or sequence number
  int load_case = 0;
  std::string response_entity = "NONE";  ///< at most 10 characters
  int response_node = 0;
  int response_direction = kDirScalar;
  std::string reference_entity = "NONE";  ///< at most 10 characters
  int reference_node = 0;
  int reference_direction = kDirScalar;
  // record 7
  OrdinateType ordinate_type = OrdinateType::complex_double;
  bool even = false;                ///< even abscissa: min + k increment, no abscissa stored
  double abscissa_min = 0.0;        ///< even: the first abscissa [abscissa unit, Hz for FRFs]
  double abscissa_increment = 0.0;  ///< even: the spacing [abscissa unit]
  double z_axis_value = 0.0;
  // records 8-11
  AxisData abscissa, numerator, denominator, z_axis;
  // record 12
  std::vector<double> x;  ///< the abscissa of every point (read: min + k increment when even);
                          ///< written only when uneven
  std::vector<std::complex<double>> y;  ///< the ordinates (real types: imaginary parts 0)

  // where it was read from (read_records only)
  std::size_t dataset_index = 0;  ///< the dataset's number in the file, from 1
  std::size_t line = 0;           ///< the line of its "-1" delimiter
  Encoding encoding = Encoding::ascii;
  ByteOrder byte_order = ByteOrder::little;
};

/// Writes one dataset ("    -1" ... "    -1") in the classic fixed-column layout. A real ordinate
/// type writes the real parts only; a single-precision type rounds to float. Uneven: x.size()
/// must equal y.size(). std::invalid_argument for a record that cannot be written (a text field
/// too long, unequal sizes, no points).
void write_record(std::ostream& os, const Record58& r, Encoding encoding,
                  ByteOrder byte_order = ByteOrder::little);

/// Every dataset 58 / 58b of a file's bytes, in file order (datasets of other numbers are
/// skipped). InputError "SOURCE: dataset N (line L): record R field F (NAME) ..." for a malformed
/// one.
std::vector<Record58> read_records(std::string_view bytes, std::string_view source_name);

/// Largest UFF file read into memory [bytes].
inline constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;
/// read_records of a file; InputError for a missing, unreadable or too large file.
std::vector<Record58> read_file(const std::string& path);

/// Whether a grid is evenly spaced: every step equal to (last - first) / (count - 1) within
/// 1e-9 of the span (a lin grid computed in floating point). One point counts as even.
bool is_even_grid(const std::vector<double>& x);

// ---- ringtire's transfer functions
// ----------------------------------------------------------------

/// Nodes of ringtire's records: the contact point G, the wheel centre O, and for T(phi, phi0) off
/// the contact point the response point phi and the force point phi0 on the treadband.
inline constexpr int kNodeContactPoint = 1;
inline constexpr int kNodeWheelCentre = 2;
inline constexpr int kNodeResponsePoint = 3;
inline constexpr int kNodeForcePoint = 4;

/// Fills record 6 (function type, nodes, directions) and records 8-11 (frequency in Hz on the
/// abscissa, the numerator's and denominator's data types, exponents and labels) of function f
/// as `quantity`; `at_contact_point`: T(phi, phi0) is taken at G (phi = phi0 = -90 deg). The
/// ordinate type is complex double.
void describe_function(Record58& r, const FunctionInfo& f, Quantity quantity,
                       bool at_contact_point = true);

/// "num/den" as function_unit() spells it: a part with a space or a slash in parentheses.
std::string unit_ratio(const std::string& numerator, const std::string& denominator);

}  // namespace ringtire::uff
