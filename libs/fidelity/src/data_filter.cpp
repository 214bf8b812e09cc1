// The data system's anti-alias filter (see AntiAliasFilter in fidelity.hpp).
#include <cmath>
#include <stdexcept>

#include "rotorsim/fidelity/fidelity.hpp"

namespace rotorsim::fidelity {

namespace {
// Damping of the 4-pole Butterworth's two pole pairs: the poles sit at 3 pi / 8 and pi / 8 off the real axis.
const double kZeta1 = std::cos(3.0 * M_PI / 8.0), kZeta2 = std::cos(M_PI / 8.0);
}  // namespace

AntiAliasFilter::AntiAliasFilter(double cutoff_hz, double dt_s) {
  if (!(cutoff_hz > 0) || !(dt_s > 0)) throw std::invalid_argument("anti-alias filter: cutoff and step must be > 0");
  const double wc = 2.0 * M_PI * cutoff_hz;
  // Each section y'' + 2 zeta wc y' + wc^2 y = wc^2 u in states (y, y' / wc): entries of order wc, well conditioned.
  math::DiscreteLti<4>::Mat a = math::DiscreteLti<4>::Mat::Zero();
  a(0, 1) = wc;
  a(1, 0) = -wc, a(1, 1) = -2.0 * kZeta1 * wc;
  a(2, 3) = wc;
  a(3, 0) = wc, a(3, 2) = -wc, a(3, 3) = -2.0 * kZeta2 * wc;  // the second section's input is the first's output
  f_ = math::DiscreteLti<4>(a, math::DiscreteLti<4>::Vec(0.0, wc, 0.0, 0.0), dt_s);
}

double AntiAliasFilter::low_frequency_delay_s(double cutoff_hz, double dt_s) {
  return 2.0 * (kZeta1 + kZeta2) / (2.0 * M_PI * cutoff_hz) + 0.5 * dt_s;
}

}  // namespace rotorsim::fidelity
