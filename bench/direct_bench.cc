// Benchmark (not a test): cost per frequency point of the direct solver against the modal n-series
// of the extensible ring, both computing all point-contact functions (free H, Cases I/II/III), and
// the accuracy each reaches, measured against the exact Fourier solution in the same run. Prints
// the time per point and the ratio direct / modal.
//
//   direct_bench [OMEGA_RAD_S [LAMBDA]]   (default 100 rad/s rotating speed, bohm preset,
//                                          lambda = 0.05; both solvers with the local damping
//                                          model, lambda = 0: undamped)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include <ringtire/direct.h>
#include <ringtire/synthesis.h>
#include <ringtire/transfer.h>

using namespace ringtire;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const double Omega = argc > 1 ? std::atof(argv[1]) : 100.0;
  TireParams p = preset("bohm");
  // the same local dashpots in both solvers (modal DampingModel::local, direct relative_damping)
  p.lambda = argc > 2 ? std::atof(argv[2]) : 0.05;
  std::vector<double> omegas;
  for (int k = 0; k < 200; ++k) omegas.push_back(50.0 + 4.5 * k + 0.123);  // 50 .. 950 rad/s

  // modal: extensible ring, N = 100 orders + tail (the frf default), free T and generic synthesis
  FrfOptions fo;
  fo.ring = RingType::extensible;
  fo.damping = DampingModel::local;
  fo.Omega_rad_s = Omega;
  const FrfModel modal(p, fo);
  FrfWorkspace mws(modal);
  std::vector<Matrix5c> modal_T(omegas.size());
  std::vector<CaseValues> modal_c(omegas.size());
  // the modal pass takes milliseconds: the fastest of 20 passes, so that a shared machine's
  // scheduling does not dominate the baseline of the ratio
  auto t0 = std::chrono::steady_clock::now();
  double t_modal = 1e30;
  for (int rep = 0; rep < 20; ++rep) {
    t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      TransferMatrix T;
      evaluate_transfer(modal, mws, omegas[i], T);
      modal_T[i] = T.T;
      modal_c[i] = case_functions_generic(T.T);
    }
    t_modal = std::min(t_modal, seconds_since(t0) / static_cast<double>(omegas.size()));
  }

  // reference for the accuracy: modal with N = 4000 orders + tail
  FrfOptions fr = fo;
  fr.modes = 4000;
  const FrfModel ref_model(p, fr);
  FrfWorkspace rws(ref_model);
  std::vector<double> h22_ref(omegas.size()), hb1_ref(omegas.size());
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    TransferMatrix T;
    evaluate_transfer(ref_model, rws, omegas[i], T);
    h22_ref[i] = std::abs(T.T(1, 1));
    hb1_ref[i] = std::abs(case_functions_generic(T.T).Hb1);
  }
  const auto median_error = [&](const std::vector<double>& e) {
    std::vector<double> s = e;
    std::sort(s.begin(), s.end());
    return s[s.size() / 2];
  };
  std::vector<double> e_modal;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    e_modal.push_back(std::abs(std::abs(modal_T[i](1, 1)) - h22_ref[i]) / h22_ref[i]);
  }

  std::printf("bohm, Omega = %g rad/s, local damping lambda = %g, %zu frequencies 50..950 rad/s\n",
              Omega, p.lambda, omegas.size());
  std::printf("%-34s %14s %12s %18s\n", "solver", "us/point", "ratio", "median |H22| err");
  std::printf("%-34s %14.1f %12s %18.2e\n", "modal extensible N=100 + tail", 1e6 * t_modal, "1",
              median_error(e_modal));

  for (int M : {360, 720, 1440}) {
    DirectOptions opt;
    opt.Omega_rad_s = Omega;
    opt.grid = M;
    opt.damping = relative_damping(p);
    DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
    std::vector<DirectPoint> pts(omegas.size());
    t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < omegas.size(); ++i) pts[i] = evaluate_point_contact(ws, omegas[i]);
    const double t = seconds_since(t0) / static_cast<double>(omegas.size());
    std::vector<double> e;
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      e.push_back(std::abs(std::abs(pts[i].H[1][1]) - h22_ref[i]) / h22_ref[i]);
    }
    char label[64];
    std::snprintf(label, sizeof label, "direct order 2, M = %d", M);
    std::printf("%-34s %14.1f %12.1f %18.2e\n", label, 1e6 * t, t / t_modal, median_error(e));
    if (M == 1440) {
      // Richardson from 720 and 1440: the cost of both grids
      DirectOptions oc = opt;
      oc.grid = 720;
      DirectWorkspace wc(std::make_shared<const DirectModel>(p, oc));
      t0 = std::chrono::steady_clock::now();
      std::vector<double> er;
      for (std::size_t i = 0; i < omegas.size(); ++i) {
        const DirectPoint r = richardson(evaluate_point_contact(wc, omegas[i]), pts[i]);
        er.push_back(std::abs(std::abs(r.H[1][1]) - h22_ref[i]) / h22_ref[i]);
      }
      const double tr = t + seconds_since(t0) / static_cast<double>(omegas.size());
      std::printf("%-34s %14.1f %12.1f %18.2e\n", "direct Richardson 720/1440", 1e6 * tr,
                  tr / t_modal, median_error(er));
    }
  }
  return 0;
}
