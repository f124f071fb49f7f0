// Prints the free-wheel natural frequencies of order n = 1 of the preset `bohm` (Table 3.1) at
// Omega = 50 rad/s, in-extensible ring, twice: by the solver call and by a one-point sweep run in
// memory, through the installed headers and library only. tests/install/check.cmake compares the
// numbers with Table 3.2 and the two roads with each other. Last, one UFF 58b record of H22
// written and read back through <ringtire/uff58.h>.
#include <cstdio>
#include <sstream>

#include <ringtire/modes.h>
#include <ringtire/params.h>
#include <ringtire/sweep.h>
#include <ringtire/uff58.h>
#include <ringtire/version.h>

int main() {
  const ringtire::TireParams p = ringtire::preset("bohm");
  ringtire::ModeOptions opt;  // in-extensible ring, free wheel, follower pressure term
  for (const auto& f : ringtire::natural_frequencies(p, opt, 1, 50.0)) {
    if (f.set != ringtire::FrequencySet::low) continue;
    std::printf("solver %s %.17g\n", ringtire::to_string(f.branch), f.omega_rad_s);
  }
  const auto spec = ringtire::sweeps::parse_sweep_spec(
      "[model]\nOmega = 50\n"
      "[[axis]]\nparam = \"kw\"\nvalues = [7.63e5]\n"
      "[[quantity]]\nkind = \"natural_frequencies\"\nn = 1\n",
      "consumer.toml");
  const auto result = ringtire::sweeps::run_in_memory(spec, 1);
  const auto& d = result.datasets.at(0);
  for (std::size_t e = 0; e < d.columns.size(); ++e) {
    std::printf("sweep %s %.17g\n", d.columns[e].c_str(), d.at(0, e));
  }
  ringtire::uff::Record58 r;
  ringtire::uff::describe_function(r, *ringtire::find_function("H22"),
                                   ringtire::Quantity::receptance);
  r.even = true;
  r.abscissa_min = 10.0;
  r.abscissa_increment = 1.0;
  r.y = {{1.0 / 3.0, -2.0 / 3.0}};
  std::ostringstream os;
  ringtire::uff::write_record(os, r, ringtire::uff::Encoding::binary);
  const auto back = ringtire::uff::read_records(os.str(), "consumer.uff");
  std::printf("uff same bits %d\n", back.size() == 1 && back[0].y == r.y ? 1 : 0);
  std::printf("version %s\n", ringtire::kVersion);
  return 0;
}
