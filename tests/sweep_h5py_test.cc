// The HDF5 output read by h5py (python3-h5py, scripts/install-deps.sh), the reader most users
// have: complex transfer functions arrive as numpy complex128, units and provenance as str.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include <ringtire/sweep/output.h>
#include "tests/test_support.h"

namespace ringtire::sweeps {
namespace {

// Debian's interpreter, where python3-h5py installs (a python3 earlier in PATH may lack it).
constexpr const char* kPython = "/usr/bin/python3";

TEST(SweepH5py, H5pyReadsComplexValuesUnitsAndProvenanceAsWritten) {
  const std::string dir = test::temp_dir("sweep-h5py");
  const std::string spec = dir + "/spec.toml";
  std::ofstream(spec) << "[model]\nOmega = 20.0\n[[axis]]\nparam = \"kw\"\nvalues = [6e5, 9e5]\n"
                         "[frequency]\nunit = \"Hz\"\nvalues = [50.0, 120.0]\n"
                         "[[quantity]]\nkind = \"frf\"\nfunctions = [\"H22\", \"Hg1\"]\n";
  const std::string out = dir + "/o.h5";
  ASSERT_EQ(test::run_cli("sweep " + spec + " -o " + out + " -q").exit_code, 0);
  // h5py prints the values with repr (17 significant digits: exact for doubles).
  const std::string script = dir + "/read.py";
  std::ofstream(script) << "import h5py, sys\n"
                           "f = h5py.File(sys.argv[1], 'r')\n"
                           "d = f['quantities/H22']\n"
                           "print(d.dtype, d.shape, d.attrs['unit'], f['points/kw'].attrs['unit'])\n"
                           "print(repr(d[1, 0].real), repr(d[1, 0].imag))\n"
                           "print(f.attrs['complete'], f.attrs['spec'].count('[[quantity]]'))\n";
  const std::string result = dir + "/result.txt";
  const int rc = std::system((std::string(kPython) + " " + script + " " + out + " > " + result +
                              " 2>&1").c_str());
  std::stringstream text;
  text << std::ifstream(result).rdbuf();
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0)
      << "h5py could not read the file (is python3-h5py installed? scripts/install-deps.sh):\n"
      << text.str();
  std::string line1, re, im, complete, nq;
  std::getline(text, line1);
  EXPECT_EQ(line1, "complex128 (2, 2) m/N N/m^2");
  text >> re >> im >> complete >> nq;
  const DatasetValues v = read_dataset(out, "quantities/H22");
  EXPECT_EQ(std::stod(re), v.values[4]);  // point 1, frequency 0, re
  EXPECT_EQ(std::stod(im), v.values[5]);
  EXPECT_EQ(complete, "1");
  EXPECT_EQ(nq, "1");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ringtire::sweeps
