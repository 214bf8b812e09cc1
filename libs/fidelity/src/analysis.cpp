// Output-error fitting of the candidates, Cramer-Rao bounds, correlation, BIC ranking and the verdict.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <Eigen/Dense>
#include <nlopt.hpp>
#include <thread>

#include "rotorsim/fidelity/fidelity.hpp"

namespace rotorsim::fidelity {

namespace {

// Residuals of one evaluation, one record per (manoeuvre, channel), normalised by the channel's recorded RMS.
using Records = std::vector<std::vector<double>>;

// Successive parabolic interpolation on a smooth 1-D function: `iterations` times, the vertex of the parabola
// through the best three points sampled so far (pts, extended here), kept within [lo, hi] and within `reach` of
// those three. A concave or degenerate fit steps to the midpoint of the best two instead. A point closer than
// `min_sep` to one already sampled is not evaluated again.
template <class F>
void refine_parabolic(std::vector<std::pair<double, double>>& pts, F&& f, double lo, double hi, double reach,
                      double min_sep, int iterations) {
  auto sample = [&](double x) {
    x = std::clamp(x, lo, hi);
    for (const auto& [xs, ys] : pts)
      if (std::abs(xs - x) < min_sep) return;
    pts.push_back({x, f(x)});
  };
  for (int it = 0; it < iterations && pts.size() >= 3; ++it) {
    std::sort(pts.begin(), pts.end(), [](auto& p, auto& q) { return p.second < q.second; });
    const auto [x0, f0] = pts[0];
    const auto [x1, f1] = pts[1];
    const auto [x2, f2] = pts[2];
    const double num = (x1 - x0) * (x1 - x0) * (f1 - f2) - (x1 - x2) * (x1 - x2) * (f1 - f0);
    const double den = (x1 - x0) * (f1 - f2) - (x1 - x2) * (f1 - f0);
    // Curvature of the parabola through the three points: the vertex is a minimum only when it is positive.
    const double curv = ((f2 - f0) / (x2 - x0) - (f1 - f0) / (x1 - x0)) / (x2 - x1);
    double xv = 0.5 * (x0 + x1);
    if (std::abs(den) > 1e-15 && curv > 0) xv = x1 - 0.5 * num / den;
    const double a = std::min({x0, x1, x2}) - reach, b = std::max({x0, x1, x2}) + reach;
    sample(std::isfinite(xv) ? std::clamp(xv, a, b) : x0);
  }
}

constexpr int kParabolicSteps = 3;  // candidate parameter refinement after its grid
using Condition = std::pair<double, double>;  // trim speed (kt), CG height above ground (m)

struct Evaluator {
  const std::vector<Manoeuvre>& ms;
  const FidelityOptions& opt;
  ReplayOptions replay;                       // segment length and heights (each replay call sets its reset delay)
  std::vector<double> n_eff;                  // per record: effective independent samples (baseline residuals)
  std::map<Condition, flight::TrimResult> warm;  // baseline trims: warm starts for the candidates' trims

  // The trim condition of a manoeuvre: its speed and its height above ground (recorded, or the replay's).
  Condition condition_of(const Manoeuvre& m) const {
    return {m.trim_speed_kt, m.height_agl_m >= 0 ? m.height_agl_m : replay.height_agl_m};
  }
  // Trims once per distinct condition (warm-started from the baseline's trims: a few ms when nothing changed).
  std::vector<flight::TrimResult> trims_for(const flight::AircraftParams& ac, std::vector<Condition>& conds) {
    conds.clear();
    for (const auto& m : ms)
      if (std::find(conds.begin(), conds.end(), condition_of(m)) == conds.end()) conds.push_back(condition_of(m));
    std::vector<flight::TrimResult> trims(conds.size());
    par(conds.size(), [&](std::size_t i) {
      flight::TrimCondition c;
      c.speed_kt = conds[i].first;
      c.altitude_m = replay.altitude_m;
      c.height_agl_m = conds[i].second;
      auto w = warm.find(conds[i]);
      const auto t0 = std::chrono::steady_clock::now();
      trims[i] = flight::trim(ac, c, {}, w == warm.end() ? nullptr : &w->second);
      if (std::getenv("ROTORSIM_FIDELITY_TRACE"))
        std::fprintf(stderr, "trim %.3f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    });
    if (warm.empty())
      for (std::size_t i = 0; i < conds.size(); ++i)
        if (trims[i].converged) warm[conds[i]] = trims[i];
    return trims;
  }
  template <class F>
  void par(std::size_t n, F&& f) const {
    const std::size_t nt = std::max(1, std::min<int>(opt.threads, static_cast<int>(n)));
    if (nt == 1) {
      for (std::size_t i = 0; i < n; ++i) f(i);
      return;
    }
    std::vector<std::thread> th;
    for (std::size_t w = 0; w < nt; ++w)
      th.emplace_back([&, w] {
        for (std::size_t i = w; i < n; i += nt) f(i);
      });
    for (auto& t : th) t.join();
  }
  // Replays every manoeuvre with the resets read at reset_delay_s.
  std::vector<SimRun> replays(const flight::AircraftParams& ac, const std::vector<flight::TrimResult>& trims,
                              const std::vector<Condition>& conds, double reset_delay_s) const {
    return replays_with(ac, trims, conds, reset_delay_s, replay);
  }
  std::vector<SimRun> replays_with(const flight::AircraftParams& ac, const std::vector<flight::TrimResult>& trims,
                                   const std::vector<Condition>& conds, double reset_delay_s, ReplayOptions ro) const {
    ro.reset_delay_s = reset_delay_s;
    std::vector<SimRun> runs(ms.size());
    par(ms.size(), [&](std::size_t i) {
      const auto k = std::find(conds.begin(), conds.end(), condition_of(ms[i])) - conds.begin();
      runs[i] = fidelity::replay(ac, ms[i], ro, &trims[k]);
    });
    return runs;
  }
  struct Fit {
    std::vector<SimRun> runs;
    double delay_s = 0, nll = 1e300;
  };
  // The model's best fit over the output delay. With multiple shooting the delay enters twice, consistently:
  // the states for a reset at t are read at t + delay, and the simulated outputs are compared delayed by it, so
  // every delay tried is a new set of replays: a 25 ms grid over the whole range on the first call (no centre),
  // then successive parabolic interpolation about the centre.
  Fit fit_delay(const flight::AircraftParams& ac, double d_centre = -1) {
    std::vector<Condition> conds;
    const auto trims = trims_for(ac, conds);
    Fit best;
    if (replay.segment_s <= 0) {  // open loop: the delay only shifts the comparison
      best.runs = replays(ac, trims, conds, 0.0);
      std::tie(best.delay_s, best.nll) = best_compare_delay(best.runs, 0.0, opt.max_delay_s);
      return best;
    }
    auto f = [&](double d) {
      auto runs = replays(ac, trims, conds, d);
      const double j = nll(residuals(runs, d));
      if (std::getenv("ROTORSIM_FIDELITY_TRACE_DELAY")) std::fprintf(stderr, "  delay %.2f ms nll %.2f\n", d * 1e3, j);
      if (j < best.nll) best.nll = j, best.delay_s = d, best.runs = std::move(runs);
      return j;
    };
    double centre = d_centre;
    if (centre < 0) {
      // Coarse grid over the whole range first (the likelihood need not be unimodal over 150 ms).
      double bj = 1e300;
      for (double d = 0; d <= opt.max_delay_s + 1e-9; d += 0.025) {
        const double j = f(d);
        if (j < bj) bj = j, centre = d;
      }
    }
    // Successive parabolic interpolation (the likelihood is smooth in the delay near its minimum): 3 points
    // about the centre, then the vertex of the parabola through the best three points so far, twice on the first
    // call and once about a given centre (a candidate's delay stays within a few ms of the baseline's; each
    // step is a set of replays).
    std::vector<std::pair<double, double>> pts;
    const double h = d_centre < 0 ? 0.0125 : 0.01;
    for (double d : {centre - h, centre, centre + h}) {
      d = std::clamp(d, 0.0, opt.max_delay_s);
      if (std::none_of(pts.begin(), pts.end(), [&](auto& p) { return std::abs(p.first - d) < 5e-4; }))
        pts.push_back({d, f(d)});
    }
    refine_parabolic(pts, f, 0.0, opt.max_delay_s, h, 5e-4, d_centre < 0 ? 2 : 1);
    return best;
  }
  // Turbulence as process noise (the filter-error idea, Jategaonkar ch. 5, reduced to what multiple shooting
  // needs): within each segment the unknown gust is taken as constant, three earth-axis components per segment
  // and manoeuvre, entering linearly through the baseline's sensitivity to a gust. They are estimated by weighted
  // linear least squares on each segment's residuals (all channels of the manoeuvre together) and removed before
  // the likelihood (variable projection: the same basis for every candidate, so the comparison stays fair). An
  // unmodelled gust otherwise biases the nuisances and the physics: on a pure-delay case (seed 2000) the baseline
  // preferred inertia 1.073 to the truth's 1.037 by 58 in log-likelihood; with the gusts estimated the truth wins
  // by 27.
  // Reset errors (estimate_reset_errors): the states each reset reads from the recording carry its noise, the
  // turbulence's state and the reader's curvature bias, and a fit can trade any of them against the physics (the
  // lag damper's scale shrank toward 1 by a median 16 % in log on the board). Estimated per segment with the gust,
  // one more column per reset state, the same way: what stays is the response to the controls and the model.
  struct GustBasis {
    std::vector<Records> s;     // per column (3 gust axes, then reset states): d(sim record)/d(column unit), normalised units
    std::vector<double> weight; // per record: 1 / RMS of the baseline residual (the per-record noise level)
    bool empty() const { return weight.empty(); }
  };
  GustBasis gust;
  static constexpr double kGustStep_mps = 0.3;
  // Reset-state steps (u v w m/s, p q r rad/s, phi theta rad, rotor speed rad/s): about the sensor noise, small
  // enough for the response to be linear.
  // Then the cyclic lag (rad) and its rate (rad/s), the cyclic flap likewise, the inflow (m/s).
  static constexpr std::array<double, 20> kResetStep = {0.1,    0.1,  0.1,   0.0035, 0.0035, 0.0035, 0.0017,
                                                         0.0017, 0.05, 0.002, 0.002,  0.01,   0.01,   0.002,
                                                         0.002,  0.02, 0.02,  0.05,   0.05,   0.05};
  static int reset_group(std::size_t slot) { return slot < 9 ? 1 : slot < 13 ? 2 : slot < 17 ? 4 : 8; }
  void build_gust_basis(const flight::AircraftParams& ac, const std::vector<SimRun>& runs, double delay_s) {
    GustBasis g;
    std::vector<Condition> conds;
    const auto trims = trims_for(ac, conds);
    const Records e0 = raw_residuals(runs, delay_s);
    auto column = [&](const Records& ep, const Records* ep_odd, double step) {
      Records col;
      for (std::size_t r = 0; r < e0.size(); ++r) {
        std::vector<double> d(e0[r].size());
        for (std::size_t k = 0; k < d.size(); ++k) {
          // A reset-state column takes each sample from the run that perturbed the reset of the sample's segment.
          const Records& e = ep_odd && segment_of(r, k) % 2 == 1 ? *ep_odd : ep;
          d[k] = -(e[r][k] - e0[r][k]) / step;  // d(sim)/d(column): e = rec - sim
        }
        col.push_back(std::move(d));
      }
      g.s.push_back(std::move(col));
    };
    for (int a = 0; a < 3; ++a) {
      ReplayOptions ro = replay;
      ro.gust_e_mps[a] = kGustStep_mps;
      column(raw_residuals(replays_with(ac, trims, conds, delay_s, ro), delay_s), nullptr, kGustStep_mps);
    }
    if (opt.estimate_reset_errors)
      for (std::size_t k = 0; k < kResetStep.size(); ++k) {
        if (!(opt.reset_error_groups & reset_group(k))) continue;
        Records ep[2];
        for (int parity = 0; parity < 2; ++parity) {
          ReplayOptions ro = replay;
          ro.reset_offset[k] = kResetStep[k];
          ro.reset_offset_parity = parity;
          ep[parity] = raw_residuals(replays_with(ac, trims, conds, delay_s, ro), delay_s);
        }
        column(ep[0], &ep[1], kResetStep[k]);
      }
    for (const auto& r : e0) g.weight.push_back(1.0 / std::sqrt(mean_square(r) + 1e-12));
    gust = std::move(g);
  }
  // The multiple-shooting segment of sample k of record r (its manoeuvre's time from its start / segment_s).
  long segment_of(std::size_t r, std::size_t k) const {
    std::size_t r0 = 0;
    for (const auto& m : ms) {
      if (r < r0 + m.outputs.size())
        return static_cast<long>(std::floor((m.data.t_s[k] - m.data.t_s.front()) / replay.segment_s + 1e-9));
      r0 += m.outputs.size();
    }
    return 0;
  }
  // Removes each segment's least-squares gust (and reset-error) response from the residuals (no-op without a
  // basis or segments).
  void project_gusts(Records& e) const {
    if (gust.empty() || replay.segment_s <= 0) return;
    const std::size_t nb = gust.s.size();
    std::size_t r0 = 0;
    for (const auto& m : ms) {
      const std::size_t nc = m.outputs.size();
      const auto& t = m.data.t_s;
      std::size_t k0 = 0;
      while (k0 < t.size()) {  // the samples one segment owns: [T_j, T_j+1), T_j = t0 + j segment_s
        const double seg = std::floor((t[k0] - t.front()) / replay.segment_s + 1e-9);
        std::size_t k1 = k0;
        while (k1 < t.size() && std::floor((t[k1] - t.front()) / replay.segment_s + 1e-9) == seg) ++k1;
        const std::size_t len = k1 - k0;
        Eigen::MatrixXd A(len * nc, nb);
        Eigen::VectorXd b(len * nc);
        for (std::size_t c = 0; c < nc; ++c)
          for (std::size_t k = 0; k < len; ++k) {
            const double w = gust.weight[r0 + c];
            for (std::size_t a = 0; a < nb; ++a) A(c * len + k, a) = w * gust.s[a][r0 + c][k0 + k];
            b(c * len + k) = w * e[r0 + c][k0 + k];
          }
        const Eigen::VectorXd g = A.colPivHouseholderQr().solve(b);
        if (std::getenv("ROTORSIM_FIDELITY_TRACE_GUST"))
          std::fprintf(stderr, "gust seg %g: %.3f %.3f %.3f (|b| %.3g -> %.3g)\n", seg, g[0], g[1], g[2], b.norm(), (b - A * g).norm());
        if (g.allFinite())
          for (std::size_t c = 0; c < nc; ++c)
            for (std::size_t k = 0; k < len; ++k)
              for (std::size_t a = 0; a < nb; ++a) e[r0 + c][k0 + k] -= g[a] * gust.s[a][r0 + c][k0 + k];
        k0 = k1;
      }
      r0 += nc;
    }
  }
  Records residuals(const std::vector<SimRun>& runs, double delay_s) const {
    Records e = raw_residuals(runs, delay_s);
    project_gusts(e);
    return e;
  }
  Records raw_residuals(const std::vector<SimRun>& runs, double delay_s) const {
    Records e;
    for (std::size_t i = 0; i < ms.size(); ++i)
      for (const auto& c : ms[i].outputs) {
        const auto yr = rec_perturbation(ms[i], c);
        const double sc = ms[i].scale.at(c);
        std::vector<double> r(yr.size());
        if (!runs[i].ok) {
          for (std::size_t k = 0; k < yr.size(); ++k) r[k] = std::max(10.0, std::abs(yr[k] / sc));  // diverged: a poor fit
        } else {
          const auto ys = sim_perturbation(runs[i], ms[i], c, delay_s);
          for (std::size_t k = 0; k < yr.size(); ++k) r[k] = (yr[k] - ys[k]) / sc;
        }
        e.push_back(std::move(r));
      }
    return e;
  }
  static double mean_square(const std::vector<double>& r) {
    double s = 0;
    for (double v : r) s += v * v;
    return r.empty() ? 0 : s / r.size();
  }
  // Mean squared normalised residual over every sample (the reported cost J).
  static double cost_j(const Records& e) {
    double s = 0;
    std::size_t n = 0;
    for (const auto& r : e) s += mean_square(r) * r.size(), n += r.size();
    return n ? s / n : 0;
  }
  // Output-error negative log-likelihood with an unknown noise variance per record (minus constants):
  // sum_r n_r/2 ln(mean square_r). Invariant to channel scaling, so a quiet, noise-only channel cannot swamp the
  // channels where the physics shows. The residuals are coloured (turbulence, model error), which the estimate
  // ignores (as output-error practice does) and the significance corrects: see bic_scale.
  double nll(const Records& e) const {
    double s = 0;
    for (const auto& r : e) s += 0.5 * static_cast<double>(r.size()) * std::log(mean_square(r) + 1e-12);
    return s;
  }
  // Open loop: the delay only shifts the comparison (grid then golden section, no re-simulation).
  std::pair<double, double> best_compare_delay(const std::vector<SimRun>& runs, double lo, double hi) const {
    double bd = lo, bj = 1e300;
    const double step = 0.01;
    auto f = [&](double d) { return nll(residuals(runs, d)); };
    for (double d = lo; d <= hi + 1e-9; d += step) {
      const double j = f(d);
      if (j < bj) bj = j, bd = d;
    }
    double a = std::max(lo, bd - step), b = std::min(hi, bd + step);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 14; ++it) {
      if (f1 < f2) b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = f(x1);
      else a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = f(x2);
    }
    const double d = f1 < f2 ? x1 : x2;
    const double j = std::min(f1, f2);
    return j < bj ? std::make_pair(d, j) : std::make_pair(bd, bj);
  }
};

// Effective number of independent samples of a residual record: n / (integrated autocorrelation time).
double effective_samples(const std::vector<double>& x) {
  const std::size_t n = x.size();
  double mean = 0, var = 0;
  for (double v : x) mean += v;
  mean /= n;
  for (double v : x) var += (v - mean) * (v - mean);
  if (var <= 0) return 1.0;
  double tau = 1;
  for (std::size_t lag = 1; lag < n / 2; ++lag) {
    double r = 0;
    for (std::size_t i = 0; i + lag < n; ++i) r += (x[i] - mean) * (x[i + lag] - mean);
    r /= var;
    if (r <= 0) break;
    tau += 2 * r;
  }
  return std::max(1.0, n / tau);
}

std::vector<double> flatten(const Records& e) {
  std::vector<double> v;
  for (const auto& r : e) v.insert(v.end(), r.begin(), r.end());
  return v;
}

double corr(const std::vector<double>& a, const std::vector<double>& b) {
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) ab += a[i] * b[i], aa += a[i] * a[i], bb += b[i] * b[i];
  return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0.0;
}

// One analysis: baseline, nuisances, every requested candidate, ranking and words (run_fidelity adds the
// confirmation of a below-margin candidate and the refinement of a named one).
// refine_from (the refinement): the one requested candidate is fitted from these nuisance values (name -> scale)
// and named whatever its gain; no nuisance-only fit and no null model (nothing is being decided).
Verdict analyse(const std::vector<Manoeuvre>& ms, const FidelityOptions& opt,
                const std::map<std::string, double>* refine_from = nullptr) {
  Verdict v;
  const flight::AircraftParams base = flight::load_aircraft(opt.aircraft_path, opt.overrides);
  Evaluator ev{ms, opt, opt.replay, {}, {}, {}};

  // 1. Nuisances first: the output delay (see fit_delay) and the biases (the quiet-window means, removed).
  Evaluator::Fit fb = ev.fit_delay(base);
  if (opt.estimate_gusts && opt.replay.segment_s > 0) {  // the gust basis at the baseline's delay, then the delay again
    ev.build_gust_basis(base, fb.runs, fb.delay_s);
    fb = ev.fit_delay(base);
  }
  // Effective samples per record from the baseline residuals: the likelihood differences are scaled by
  // n_effective / n before the information criterion (coloured residuals carry fewer independent samples).
  double n_total = 0;
  for (const auto& r : ev.residuals(fb.runs, fb.delay_s)) ev.n_eff.push_back(effective_samples(r)), n_total += r.size();
  v.n_effective = 0;
  for (double w : ev.n_eff) v.n_effective += w;
  const double bic_scale = v.n_effective / std::max(1.0, n_total);
  v.baseline_runs = fb.runs;
  const double d0 = fb.delay_s;
  for (std::size_t i = 0; i < ms.size(); ++i)
    if (v.baseline_runs[i].ok)
      for (const auto& c : ms[i].outputs) {
        const double b = ms[i].quiet_mean.at(c) - v.baseline_runs[i].trim_value.at(c);
        v.bias[c] += b / ms.size();
      }
  const Records e0d = ev.residuals(v.baseline_runs, d0);
  const double nll0 = ev.nll(e0d), j0 = Evaluator::cost_j(e0d);
  const double neff = std::max(2.0, v.n_effective);
  auto bic = [&](double nll, int k) { return 2.0 * bic_scale * nll + k * std::log(neff); };
  v.baseline.candidate = {"none", "baseline model, delay fitted", true, "", false, {}, ""};
  v.baseline.fitted = true;
  v.baseline.delay_s = d0;
  v.baseline.cost = j0;
  v.baseline.nll = nll0;
  v.baseline.bic = bic(nll0, 1);
  v.cost_before = j0;
  v.delay_s = d0;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    auto tm = time_metrics(ms[i], v.baseline_runs[i], d0);
    v.metrics_before.insert(v.metrics_before.end(), tm.begin(), tm.end());
    auto pr = pair_responses(ms[i], v.baseline_runs[i], d0);
    v.pairs_before.insert(v.pairs_before.end(), pr.begin(), pr.end());
  }

  // 2. Each candidate: bounded output-error fit (grid, then NLopt subplex), delay refitted inside. Nuisances
  // (mass, inertia) first, on the baseline; the physical candidates then on top of the best nuisance model, so a
  // weighing error is not blamed on physics.
  std::map<std::string, std::vector<double>> effect_vec;
  std::map<std::string, std::vector<SimRun>> best_runs;
  const std::vector<Candidate> library = candidate_library(opt.aircraft_path, base);
  // Fits one candidate together with the null model's nuisances (mass and/or inertia scale), so a nuisance
  // cannot keep the part of the effect it absorbed on the baseline: a grid over the candidate's parameter at the
  // null model's nuisance values, then a bounded subplex over (parameter, nuisances). A switch (no parameter) is
  // evaluated at the null model's nuisances, unless `refit_switch`: then the nuisances get the subplex the joint
  // nuisance fit gets, except when the switch changes nothing here (its likelihood equals, bit for bit, the
  // nuisance-only model's at the same nuisance values: ground effect flown out of ground effect).
  // The nuisance-only likelihood at each nuisance point evaluated so far (name -> value), for that test.
  std::map<std::map<std::string, double>, double> nll_nuisances_only;
  struct Nuisances {
    std::vector<const Candidate*> c;
    std::vector<double> x;
  };
  // The aircraft with candidate c at x and the nuisances nu.c at xn.
  auto model_of = [&](const Candidate& c, const Nuisances& nu, const std::vector<double>& x,
                      const std::vector<double>& xn) {
    std::vector<config::Override> o = opt.overrides;
    for (std::size_t k = 0; k < nu.c.size(); ++k)
      for (auto& e : candidate_overrides(base, *nu.c[k], {xn[k]})) o.push_back(e);
    return apply_candidate(opt.aircraft_path, base, o, c, x);
  };
  // The gust-projected residuals of candidate c at (x, xn) with the output delay d.
  auto residuals_at = [&](const Candidate& c, const Nuisances& nu, const std::vector<double>& x,
                          const std::vector<double>& xn, double d) {
    std::vector<Condition> conds;
    const flight::AircraftParams ac = model_of(c, nu, x, xn);
    const auto trims = ev.trims_for(ac, conds);
    return ev.residuals(ev.replays(ac, trims, conds, d), d);
  };
  auto fit_one = [&](const Candidate& c, const Nuisances& nu, const Records& e_ref, bool refit_switch = false) {
    CandidateFit f;
    f.candidate = c;
    double best_nll = 1e300, best_d = 0;
    std::vector<SimRun> runs_best;
    auto model = [&](const std::vector<double>& x, const std::vector<double>& xn) { return model_of(c, nu, x, xn); };
    std::map<std::vector<double>, double> seen;  // (parameter, nuisances) -> nll: the subplex restarts on its start
    auto eval = [&](const std::vector<double>& x, const std::vector<double>& xn) {
      std::vector<double> key = x;
      key.insert(key.end(), xn.begin(), xn.end());
      if (auto it = seen.find(key); it != seen.end()) return it->second;
      ++f.evaluations;
      Evaluator::Fit fx = ev.fit_delay(model(x, xn), d0);
      const double d = fx.delay_s, j = fx.nll;
      if (std::getenv("ROTORSIM_FIDELITY_TRACE_RECORDS")) {
        // Each record's share of the likelihood at this point (manoeuvre index:channel=n/2 ln mean square), to see
        // which records pull an estimate.
        const Records e = ev.residuals(fx.runs, d);
        std::fprintf(stderr, "records %s x=%g", c.name.c_str(), x.empty() ? 0.0 : x[0]);
        std::size_t r = 0;
        for (std::size_t i = 0; i < ms.size(); ++i)
          for (const auto& ch : ms[i].outputs) {
            std::fprintf(stderr, " %zu:%s=%.3f", i, ch.c_str(), 0.5 * e[r].size() * std::log(Evaluator::mean_square(e[r]) + 1e-12));
            ++r;
          }
        std::fprintf(stderr, "\n");
      }
      if (j < best_nll) best_nll = j, best_d = d, f.values = x, f.nuisance_values = xn, runs_best = std::move(fx.runs);
      if (std::getenv("ROTORSIM_FIDELITY_TRACE")) {
        std::fprintf(stderr, "trace %s x=%g", c.name.c_str(), x.empty() ? 0.0 : x[0]);
        for (double v : xn) std::fprintf(stderr, " n=%g", v);
        std::fprintf(stderr, " nll=%.2f d=%.1f ms\n", j, d * 1e3);
      }
      seen[key] = j;
      if (c.nuisance) {
        std::map<std::string, double> at;
        if (!x.empty()) at[c.name] = x[0];
        for (std::size_t k = 0; k < nu.c.size(); ++k) at[nu.c[k]->name] = xn[k];
        nll_nuisances_only[at] = j;
      }
      return j;
    };
    // True when the switch c, evaluated at the nuisances nu.x, gave the nuisance-only likelihood exactly.
    auto switch_changes_nothing = [&] {
      std::map<std::string, double> at;
      for (std::size_t k = 0; k < nu.c.size(); ++k) at[nu.c[k]->name] = nu.x[k];
      const auto it = nll_nuisances_only.find(at);
      return !c.nuisance && it != nll_nuisances_only.end() && it->second == best_nll;
    };
    const std::size_t np = c.params.size();
    std::size_t dim = (np || refit_switch) ? np + nu.c.size() : 0;
    double gx = 0;  // the grid's best point, in the search coordinate
    if (np == 0) {
      eval({}, nu.x);
      if (dim > 0 && switch_changes_nothing()) {
        dim = 0;
        f.note = "changes nothing on these recordings (the nuisance-only likelihood exactly): not refitted";
      }
    } else {
      // A 5-point grid over the bounds (the profile need not be unimodal), then 3 steps of successive parabolic
      // interpolation on the parameter alone: a subplex started on a grid point with a few evaluations in 3-D
      // mostly stayed there (scoreboard of 31cc05b: 11 of 25 estimates on grid points).
      // All in the parameter's search coordinate (ln for a log-scale parameter).
      const CandidateParam& p = c.params[0];
      const double ulo = p.to_search(p.lo), uhi = p.to_search(p.hi);
      const int grid = 5;
      const double spacing = (uhi - ulo) / (grid - 1.0);
      auto eval_u = [&](double u) { return eval({p.from_search(u)}, nu.x); };
      std::vector<std::pair<double, double>> pts;
      for (int i = 0; i < grid; ++i) {
        const double u = ulo + spacing * i;
        pts.push_back({u, eval_u(u)});
      }
      refine_parabolic(pts, eval_u, ulo, uhi, 0.5 * spacing, 1e-3 * (uhi - ulo), kParabolicSteps);
      gx = std::min_element(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
    }
    if (dim > 0) {
      auto objective = [&](const std::vector<double>& x) {  // x[0]: the candidate's search coordinate
        std::vector<double> xc(x.begin(), x.begin() + np);
        if (np) xc[0] = c.params[0].from_search(xc[0]);
        return eval(xc, std::vector<double>(x.begin() + np, x.end()));
      };
      try {
        nlopt::opt o(nlopt::LN_SBPLX, static_cast<unsigned>(dim));
        std::vector<double> lo, hi, step, x, tol;
        if (np) {
          const CandidateParam& p = c.params[0];
          const double ulo = p.to_search(p.lo), uhi = p.to_search(p.hi);
          lo.push_back(ulo), hi.push_back(uhi), step.push_back((uhi - ulo) / 32.0), x.push_back(gx);
          tol.push_back(1e-3 * (uhi - ulo));
        }
        for (std::size_t k = 0; k < nu.c.size(); ++k) {
          const CandidateParam& pn = nu.c[k]->params[0];
          lo.push_back(pn.lo), hi.push_back(pn.hi), step.push_back((pn.hi - pn.lo) / 16.0), x.push_back(nu.x[k]);
          tol.push_back(1e-3 * (pn.hi - pn.lo));
        }
        o.set_lower_bounds(lo);
        o.set_upper_bounds(hi);
        o.set_initial_step(step);
        o.set_maxeval(std::max(4, opt.max_evaluations - (np ? 5 + kParabolicSteps : 0) + 3 * static_cast<int>(dim - np)));
        o.set_xtol_abs(tol);
        o.set_min_objective(
            [](const std::vector<double>& x, std::vector<double>&, void* data) {
              return (*static_cast<decltype(objective)*>(data))(x);
            },
            &objective);
        double jmin;
        o.optimize(x, jmin);
      } catch (const std::exception& e) {
        f.note = std::string("optimiser stopped: ") + e.what();
      }
    }
    f.fitted = true;
    const Records ef = ev.residuals(runs_best, best_d);
    f.nll = best_nll;
    f.cost = Evaluator::cost_j(ef);
    f.delay_s = best_d;
    f.cost_reduction_pct = 100.0 * (1.0 - f.cost / j0);
    const std::vector<double> flat = flatten(ef), flat_ref = flatten(e_ref);
    std::vector<double> d(flat.size());
    for (std::size_t i = 0; i < flat.size() && i < flat_ref.size(); ++i) d[i] = flat[i] - flat_ref[i];
    effect_vec[c.name] = d;
    // Cramer-Rao: the Fisher information of the per-record Gaussian likelihood, sum_r (w_r / n_r) sum_k g_k^2 / s_r^2,
    // g the central-difference sensitivity of the residual, s_r^2 the record's residual variance, w_r / n_r the
    // correction for time-correlated residuals.
    if (!c.params.empty()) {
      const CandidateParam& p = c.params[0];
      const double u = p.to_search(f.values[0]), h = 0.02 * (p.to_search(p.hi) - p.to_search(p.lo));
      const double xp = p.from_search(std::min(p.to_search(p.hi), u + h)), xm = p.from_search(std::max(p.to_search(p.lo), u - h));
      auto at = [&](double x) { return residuals_at(c, nu, {x}, f.nuisance_values, best_d); };
      const Records ep = at(xp), em = at(xm);
      double info = 0;
      for (std::size_t r = 0; r < ef.size(); ++r) {
        const double s2 = std::max(1e-12, Evaluator::mean_square(ef[r]));
        double gg = 0;
        for (std::size_t k = 0; k < ef[r].size(); ++k) {
          const double g = (ep[r][k] - em[r][k]) / (xp - xm);
          gg += g * g;
        }
        info += ev.n_eff[r] / ef[r].size() * gg / s2;
      }
      f.sigma = {info > 0 ? 1.0 / std::sqrt(info) : INFINITY};
    }
    best_runs[c.name] = runs_best;
    return f;
  };
  auto requested = [&](const Candidate& c) {
    return opt.candidates.empty() || std::find(opt.candidates.begin(), opt.candidates.end(), c.name) != opt.candidates.end();
  };
  auto skipped = [&](const Candidate& c) -> bool {
    if (!requested(c)) {
      CandidateFit f;
      f.candidate = c;
      f.note = "not requested";
      v.fits.push_back(f);
      return true;
    }
    if (!c.available) {
      CandidateFit f;
      f.candidate = c;
      f.note = c.why_unavailable;
      v.fits.push_back(f);
      return true;
    }
    return false;
  };
  std::vector<const Candidate*> nuisance_lib;
  for (const Candidate& c : library) {
    if (!c.nuisance || skipped(c)) continue;
    if (refine_from) {
      if (!c.params.empty()) nuisance_lib.push_back(&c);
      continue;
    }
    CandidateFit f = fit_one(c, {}, e0d);
    f.bic = bic(f.nll, 1 + static_cast<int>(c.params.size()));
    v.fits.push_back(f);
    if (!c.params.empty()) nuisance_lib.push_back(&c);
  }
  // The null model: the baseline, the best single nuisance, or the nuisances together (each from its own fit,
  // then refitted jointly), whichever has the lowest BIC.
  Nuisances null_nu;
  double null_bic = v.baseline.bic, null_delay = d0, null_cost = j0;
  std::string null_name = "none";
  std::vector<SimRun> null_runs = v.baseline_runs;
  for (const auto& f : v.fits)
    if (f.fitted && f.candidate.nuisance && f.bic < null_bic) {
      for (const Candidate* c : nuisance_lib)
        if (c->name == f.candidate.name) null_nu = {{c}, f.values};
      null_bic = f.bic, null_delay = f.delay_s, null_cost = f.cost, null_name = f.candidate.name;
      null_runs = best_runs[f.candidate.name];
    }
  if (refine_from)
    for (const Candidate* c : nuisance_lib)
      if (auto it = refine_from->find(c->name); it != refine_from->end()) null_nu.c.push_back(c), null_nu.x.push_back(it->second);
  Nuisances joint_nu;  // the joint mass+inertia fit, when there is one
  if (nuisance_lib.size() >= 2 && !refine_from) {
    Nuisances all;
    for (const Candidate* c : nuisance_lib)
      for (const auto& f : v.fits)
        if (f.candidate.name == c->name && f.fitted) all.c.push_back(c), all.x.push_back(f.values[0]);
    const Candidate both{"nuisances", "mass and inertia scales together", true, "", true, {}, ""};
    CandidateFit f = fit_one(both, all, e0d, true);
    const int k = 1 + static_cast<int>(all.c.size());
    f.bic = bic(f.nll, k);
    f.note = "mass " + std::to_string(f.nuisance_values.at(0)) + ", inertia " + std::to_string(f.nuisance_values.at(1));
    joint_nu = {all.c, f.nuisance_values};
    v.fits.push_back(f);
    if (f.bic < null_bic) {
      null_nu = {all.c, f.nuisance_values};
      null_bic = f.bic, null_delay = f.delay_s, null_cost = f.cost;
      null_name = "mass+inertia";
      null_runs = best_runs[both.name];
    }
  }
  // Each physical candidate is fitted with every nuisance (the recording's mass and inertia errors are unknown;
  // which nuisance the null model kept says little about which one a candidate's fit needs), starting from the
  // nuisances' own estimates; its BIC counts them all.
  // Or (opt.nuisances_from_joint_fit) from the joint fit: a single-nuisance null model plus the other nuisance at
  // its own estimate is a point no fit chose, and worse than the null model on some cases (rigging seed 7006).
  Nuisances cand_nu = opt.nuisances_from_joint_fit && !joint_nu.c.empty() ? joint_nu : null_nu;
  for (const Candidate* c : nuisance_lib)
    if (std::find(cand_nu.c.begin(), cand_nu.c.end(), c) == cand_nu.c.end())
      for (const auto& f : v.fits)
        if (f.candidate.name == c->name && f.fitted) cand_nu.c.push_back(c), cand_nu.x.push_back(f.values[0]);
  const Records e_null_rec = ev.residuals(null_runs, null_delay);
  for (const Candidate& c : library) {
    if (c.nuisance || skipped(c)) continue;
    CandidateFit f = fit_one(c, cand_nu, e_null_rec, opt.refit_switch_nuisances && c.params.empty());
    f.bic = bic(f.nll, 1 + static_cast<int>(cand_nu.c.size() + c.params.size()));
    if (!cand_nu.c.empty() && f.note.empty()) {
      f.note = "fitted together with the nuisances";
      for (std::size_t k = 0; k < cand_nu.c.size(); ++k)
        f.note += " " + cand_nu.c[k]->name + " " + std::to_string(f.nuisance_values.at(k));
    }
    v.fits.push_back(f);
  }

  // 3. Rank by BIC; a physical candidate must beat the null model (delay and the best nuisance) by the margin.
  std::vector<const CandidateFit*> ranked;
  for (const auto& f : v.fits)
    if (f.fitted) ranked.push_back(&f);
  std::sort(ranked.begin(), ranked.end(), [](auto* a, auto* b) { return a->bic < b->bic; });
  for (const auto& [a, va] : effect_vec)
    for (const auto& [b, vb] : effect_vec) v.correlation[a][b] = corr(va, vb);
  const CandidateFit* best = nullptr;
  for (const auto* f : ranked)
    if (!f->candidate.nuisance) {
      best = f;
      break;
    }
  v.cost_after = null_cost;
  v.delay_s = null_delay;
  v.improved_runs = null_runs;
  std::vector<double> final_nuisance = null_nu.x;
  if (best && (refine_from || best->bic < null_bic - opt.bic_margin)) {
    v.named.push_back(best->candidate.name);
    v.delay_s = best->delay_s;
    v.cost_after = best->cost;
    v.improved_runs = best_runs[best->candidate.name];
    final_nuisance = best->nuisance_values;
    // Not separable: another physical candidate explains nearly as much and its effect is highly correlated.
    for (const auto* f : ranked) {
      if (f == best || f->candidate.nuisance) continue;
      const double gain_best = null_bic - best->bic, gain_f = null_bic - f->bic;
      if (gain_f > 0.8 * gain_best && std::abs(v.correlation[best->candidate.name][f->candidate.name]) > 0.9) {
        v.not_separable.push_back({best->candidate.name, f->candidate.name});
        v.separating_manoeuvre = best->candidate.name + ": " + best->candidate.separating_manoeuvre + "; " +
                                 f->candidate.name + ": " + f->candidate.separating_manoeuvre;
      }
    }
  }
  // The named effect's Cramer-Rao bound with everything fitted alongside it free: its parameter, the output delay
  // and the nuisance scales (central differences, one-sided on a bound). The parameter-alone sigma ignores that
  // the delay and the nuisances can take up part of the effect. Measured: 5-10 % wider only, so it does not explain
  // the aero-lag scatter of about twice that sigma on the scoreboard (mostly turbulence: docs/fidelity.md).
  for (auto& f : v.fits) {
    if (v.named.empty() || f.candidate.name != v.named.front() || f.candidate.params.empty()) continue;
    const Candidate& c = f.candidate;
    const Records ef = ev.residuals(best_runs[c.name], f.delay_s);
    std::vector<Records> g;  // per free quantity: d(residual)/d(quantity)
    std::vector<std::string> names;
    auto column = [&](const Records& ep, const Records& em, double h) {
      Records d = ep;
      for (std::size_t r = 0; r < d.size(); ++r)
        for (std::size_t k = 0; k < d[r].size(); ++k) d[r][k] = (ep[r][k] - em[r][k]) / h;
      g.push_back(std::move(d));
    };
    {
      const CandidateParam& p = c.params[0];
      const double u = p.to_search(f.values[0]), h = 0.02 * (p.to_search(p.hi) - p.to_search(p.lo));
      const double xp = p.from_search(std::min(p.to_search(p.hi), u + h)), xm = p.from_search(std::max(p.to_search(p.lo), u - h));
      column(residuals_at(c, cand_nu, {xp}, f.nuisance_values, f.delay_s),
             residuals_at(c, cand_nu, {xm}, f.nuisance_values, f.delay_s), xp - xm);
      names.push_back(p.name);
    }
    {
      const double hd = 0.0025, dp = std::min(opt.max_delay_s, f.delay_s + hd), dm = std::max(0.0, f.delay_s - hd);
      column(residuals_at(c, cand_nu, f.values, f.nuisance_values, dp),
             residuals_at(c, cand_nu, f.values, f.nuisance_values, dm), dp - dm);
      names.push_back("delay_s");
    }
    for (std::size_t k = 0; k < cand_nu.c.size() && k < f.nuisance_values.size(); ++k) {
      const CandidateParam& pn = cand_nu.c[k]->params[0];
      std::vector<double> xp = f.nuisance_values, xm = f.nuisance_values;
      xp[k] = std::min(pn.hi, xp[k] + 0.01), xm[k] = std::max(pn.lo, xm[k] - 0.01);
      column(residuals_at(c, cand_nu, f.values, xp, f.delay_s), residuals_at(c, cand_nu, f.values, xm, f.delay_s),
             xp[k] - xm[k]);
      names.push_back(cand_nu.c[k]->name);
    }
    // Fisher information, weighted per record as the parameter-alone sigma (1 / s_r^2, n_eff,r / n_r).
    const int n = static_cast<int>(g.size());
    Eigen::MatrixXd fisher = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t r = 0; r < ef.size(); ++r) {
      const double w = ev.n_eff[r] / ef[r].size() / std::max(1e-12, Evaluator::mean_square(ef[r]));
      for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) {
          double s_ij = 0;
          for (std::size_t k = 0; k < ef[r].size(); ++k) s_ij += g[i][r][k] * g[j][r][k];
          fisher(i, j) += w * s_ij;
        }
    }
    fisher = fisher.selfadjointView<Eigen::Lower>();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(fisher);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) {
      f.sigma_joint = {INFINITY};
      continue;
    }
    const Eigen::MatrixXd cov = ldlt.solve(Eigen::MatrixXd::Identity(n, n));
    f.sigma_joint = {std::sqrt(cov(0, 0))};
    for (int i = 1; i < n; ++i) f.correlation_joint[names[i]] = cov(0, i) / std::sqrt(cov(0, 0) * cov(i, i));
    // The same columns with the residuals' own autocorrelation instead of the effective-sample scaling.
    std::vector<double> w_record;
    for (const auto& r : ef) w_record.push_back(1.0 / std::max(1e-12, Evaluator::mean_square(r)));
    const Eigen::MatrixXd cov_c = coloured_residual_covariance(g, ef, w_record);
    f.sigma_coloured = {cov_c.size() && cov_c(0, 0) >= 0 ? std::sqrt(cov_c(0, 0)) : INFINITY};
  }
  const Nuisances& final_nu = v.named.empty() ? null_nu : cand_nu;
  for (std::size_t k = 0; k < final_nu.c.size() && k < final_nuisance.size(); ++k)
    v.nuisance_values[final_nu.c[k]->name] = final_nuisance[k];
  v.null_model = null_name;
  v.null_bic = null_bic;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    auto tm = time_metrics(ms[i], v.improved_runs[i], v.delay_s);
    v.metrics_after.insert(v.metrics_after.end(), tm.begin(), tm.end());
    auto pr = pair_responses(ms[i], v.improved_runs[i], v.delay_s);
    v.pairs_after.insert(v.pairs_after.end(), pr.begin(), pr.end());
  }

  // 4. Words.
  char buf[512];
  const ChannelMetrics* worst = nullptr;
  double on = 0, offx = 0;
  int non = 0, noff = 0;
  for (const auto& m : v.metrics_before) {
    if (!worst || m.nrms > worst->nrms) worst = &m;
    (m.on_axis ? on : offx) += m.nrms;
    (m.on_axis ? non : noff) += 1;
  }
  if (worst) {
    std::snprintf(buf, sizeof buf,
                  "Largest mismatch: %s (%s) in %s, normalised RMS %.2f, Theil %.2f; it departs from the noise floor at "
                  "t = %.2f s and is worst in %.1f-%.1f s.",
                  worst->channel.c_str(), worst->on_axis ? "on-axis" : "off-axis", worst->manoeuvre.c_str(), worst->nrms,
                  worst->theil, worst->departs_s, worst->worst_from_s, worst->worst_to_s);
    v.summary.push_back(buf);
  }
  std::snprintf(buf, sizeof buf, "Mean normalised RMS error: on-axis %.2f, off-axis %.2f (baseline, delay %.0f ms fitted).",
                non ? on / non : 0.0, noff ? offx / noff : 0.0, d0 * 1000);
  v.summary.push_back(buf);
  const PairResponse* wp = nullptr;
  for (const auto& p : v.pairs_before)
    if (p.cost_j > 0 && (!wp || p.cost_j > wp->cost_j)) wp = &p;
  if (wp) {
    std::snprintf(buf, sizeof buf, "Worst frequency response: %s/%s (%s), J = %.0f; coherent error beyond 1 dB or 10 deg in %.1f-%.1f rad/s.",
                  wp->output.c_str(), wp->input.c_str(), wp->on_axis ? "on-axis" : "off-axis", wp->cost_j,
                  wp->band_lo_radps, wp->band_hi_radps);
    v.summary.push_back(buf);
  }
  // A nuisance on its bound is a symptom, not an estimate: it may be standing in for physics (in a steady hover
  // near the ground, ground effect looks like a lighter aircraft: the mass scale went to 0.9 in the ctest case 109).
  for (std::size_t k = 0; k < final_nu.c.size() && k < final_nuisance.size(); ++k) {
    const CandidateParam& p = final_nu.c[k]->params[0];
    const double x = final_nuisance[k], tol = 1e-3 * (p.hi - p.lo);
    if (x <= p.lo + tol || x >= p.hi - tol) {
      v.nuisance_at_bound.push_back(final_nu.c[k]->name);
      std::snprintf(buf, sizeof buf,
                    "The %s scale is on its bound (%.3g, allowed %.3g-%.3g): a weighing or loading error that large is "
                    "unlikely, so it may be standing in for missing physics; a manoeuvre the nuisance cannot mimic "
                    "(a change of height or speed, a sweep) would tell.",
                    final_nu.c[k]->name.c_str(), x, p.lo, p.hi);
      v.summary.push_back(buf);
    }
  }
  if (v.named.empty()) {
    v.summary.push_back("No new physics: no candidate lowers the information criterion by the margin over the nuisance model (delay, bias, mass or inertia scale).");
    if (best && best->bic < null_bic) {
      v.below_margin = best->candidate.name;
      v.below_margin_gain = null_bic - best->bic;
      std::snprintf(buf, sizeof buf,
                    "Below the margin: %s lowers the information criterion by %.1f, short of the margin of %.0f, so "
                    "it is neither named nor ruled out (null cases reach such gains: these recordings cannot tell "
                    "it from the noise and the turbulence). To decide, fly: %s.",
                    best->candidate.name.c_str(), v.below_margin_gain, opt.bic_margin,
                    best->candidate.separating_manoeuvre.c_str());
      v.summary.push_back(buf);
    }
  } else {
    std::snprintf(buf, sizeof buf, "Named effect: %s, cost %.4g -> %.4g (%.0f %% lower).", best->candidate.name.c_str(),
                  v.cost_before, v.cost_after, best->cost_reduction_pct);
    v.summary.push_back(buf);
  }
  return v;
}

}  // namespace

Eigen::MatrixXd coloured_residual_covariance(const std::vector<Records>& sens, const Records& e,
                                             const std::vector<double>& w) {
  const auto n = static_cast<Eigen::Index>(sens.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n), b = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t r = 0; r < e.size() && r < w.size(); ++r) {
    const std::size_t len = e[r].size();
    std::vector<double> acf(len, 0.0);  // biased autocorrelation, every lag
    for (std::size_t lag = 0; lag < len; ++lag) {
      double s = 0;
      for (std::size_t k = 0; k + lag < len; ++k) s += e[r][k] * e[r][k + lag];
      acf[lag] = s / static_cast<double>(len);
    }
    Eigen::MatrixXd sr(len, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (std::size_t k = 0; k < len; ++k) sr(static_cast<Eigen::Index>(k), i) = sens[i][r][k];
    Eigen::MatrixXd rs(len, n);  // R_r S_r, R_r(k, l) = acf[|k - l|]
    for (std::size_t k = 0; k < len; ++k)
      for (Eigen::Index i = 0; i < n; ++i) {
        double s = 0;
        for (std::size_t l = 0; l < len; ++l) s += acf[k > l ? k - l : l - k] * sr(static_cast<Eigen::Index>(l), i);
        rs(static_cast<Eigen::Index>(k), i) = s;
      }
    m += w[r] * sr.transpose() * sr;
    b += w[r] * w[r] * sr.transpose() * rs;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
  if (n == 0 || !lu.isInvertible()) return {};
  const Eigen::MatrixXd mi = lu.inverse();
  return mi * (0.5 * (b + b.transpose())) * mi;
}

namespace {
bool is_bound_line(const std::string& s) { return s.find("on its bound") != std::string::npos; }
// The words of a verdict that takes a second analysis's numbers: the first's lines except those starting with one
// of `drop` and the nuisance-bound lines (the second's nuisances are the verdict's), the sentence saying what the
// second analysis did, then the second's "Named effect" and bound lines.
std::vector<std::string> second_analysis_summary(const std::vector<std::string>& first, std::initializer_list<const char*> drop,
                                                 const std::string& sentence, const std::vector<std::string>& second) {
  std::vector<std::string> words;
  for (const auto& s : first)
    if (!is_bound_line(s) && std::none_of(drop.begin(), drop.end(), [&](const char* d) { return s.rfind(d, 0) == 0; }))
      words.push_back(s);
  words.push_back(sentence);
  for (const auto& s : second)
    if (s.rfind("Named effect", 0) == 0 || is_bound_line(s)) words.push_back(s);
  return words;
}

// The naming: the analysis, and the confirmation of a below-margin candidate.
Verdict name_effect(const std::vector<Manoeuvre>& ms, const FidelityOptions& opt) {
  Verdict v = analyse(ms, opt);
  if (v.below_margin.empty() || !opt.confirm_below_margin || !opt.estimate_reset_errors ||
      !(opt.reset_error_groups & 1))
    return v;
  // The confirmation: the below-margin candidate and the nuisances only, with the body-state reset errors
  // dropped (their freedom can take a slow signature away; see confirm_below_margin). The whole analysis again
  // (delay, gust basis, effective samples, null model), so the candidate and its null model share one residual
  // definition and the BIC gain means what it means in the first analysis.
  FidelityOptions o2 = opt;
  o2.reset_error_groups = opt.reset_error_groups & ~1;
  o2.confirm_below_margin = false;
  o2.candidates = {v.below_margin};
  for (const auto& f : v.fits)
    if (f.candidate.nuisance && f.fitted && !f.candidate.params.empty()) o2.candidates.push_back(f.candidate.name);
  Verdict v2 = analyse(ms, o2);
  Verdict::Confirmation c;
  c.candidate = v.below_margin;
  c.first_bic_gain = v.below_margin_gain;
  c.reset_error_groups = o2.reset_error_groups;
  c.named = !v2.named.empty();
  c.null_model = v2.null_model;
  c.first_null_model = v.null_model;
  for (const auto& f : v2.fits)
    if (f.candidate.name == c.candidate) c.fit = f;
  c.bic_gain = c.fit.fitted ? v2.null_bic - c.fit.bic : NAN;
  char buf[512];
  if (!c.named) {
    std::snprintf(buf, sizeof buf,
                  "Confirmation: refitted with the body-state reset errors dropped, %s lowers the information "
                  "criterion by %.1f over the null model refitted the same way, short of the margin of %.0f: not "
                  "named.",
                  c.candidate.c_str(), c.bic_gain, opt.bic_margin);
    v.summary.push_back(buf);
    v.confirmation = std::move(c);
    return v;
  }
  // Named by the confirmation: its numbers throughout, the first analysis's ranking and correlations kept.
  std::snprintf(buf, sizeof buf,
                "Confirmed: %s lowered the information criterion by only %.1f (margin %.0f); refitted with the "
                "body-state reset errors dropped (free per segment, they can take up a slow signature), it lowers it "
                "by %.1f over the null model (%s) refitted the same way: named.",
                c.candidate.c_str(), c.first_bic_gain, opt.bic_margin, c.bic_gain, c.null_model.c_str());
  v2.summary = second_analysis_summary(v.summary, {"No new physics", "Below the margin"}, buf, v2.summary);
  // The plotted and tabulated baseline stays the first analysis's (its replays do not depend on the reset errors).
  v2.baseline = v.baseline;
  v2.baseline_runs = std::move(v.baseline_runs);
  v2.metrics_before = std::move(v.metrics_before);
  v2.pairs_before = std::move(v.pairs_before);
  v2.fits = std::move(v.fits);
  v2.correlation = std::move(v.correlation);
  v2.confirmation = std::move(c);
  return v2;
}
}  // namespace

Verdict run_fidelity(const std::vector<Manoeuvre>& ms, const FidelityOptions& opt) {
  Verdict v = name_effect(ms, opt);
  if (v.named.empty() || !opt.estimate_reset_errors) return v;
  const std::string name = v.named.front();
  const auto& re = opt.refine_effects;
  if (std::find(re.begin(), re.end(), name) == re.end() && std::find(re.begin(), re.end(), "all") == re.end()) return v;
  const int naming_groups = v.confirmation.named ? v.confirmation.reset_error_groups : opt.reset_error_groups;
  const int groups = naming_groups | opt.refine_reset_error_groups;
  const CandidateFit* named = reported_fit(v, name);  // the naming's (not refined yet)
  if (groups == naming_groups || !named || named->candidate.params.empty()) return v;
  // The refinement: the named effect alone, from the naming's nuisances, with the added reset errors (see
  // refine_reset_error_groups). The whole baseline again (delay, gust and reset basis, effective samples), so the
  // cost before and after share its residual definition.
  FidelityOptions o3 = opt;
  o3.reset_error_groups = groups;
  o3.confirm_below_margin = false;
  o3.candidates = {name};
  for (const auto& [nu, x] : v.nuisance_values) o3.candidates.push_back(nu);
  Verdict v3 = analyse(ms, o3, &v.nuisance_values);
  Verdict::Refinement r;
  r.candidate = name;
  r.reset_error_groups = groups;
  r.naming_reset_error_groups = naming_groups;
  r.naming_fit = *named;
  for (const auto& f : v3.fits)
    if (f.candidate.name == name) r.fit = f;
  if (!r.fit.fitted) return v;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "Refined: %s's estimate refitted alone with more initial-state errors estimated (reset-error groups "
                "%d, the naming used %d; 4 the cyclic flap, 8 the inflow): %s %.4g (the naming's %.4g); the costs, "
                "delay and nuisances below are the refinement's.",
                name.c_str(), groups, naming_groups, r.fit.candidate.params[0].name.c_str(), r.fit.values[0],
                r.naming_fit.values[0]);
  v.summary = second_analysis_summary(v.summary, {"Named effect"}, buf, v3.summary);
  v.cost_before = v3.cost_before;
  v.cost_after = v3.cost_after;
  v.delay_s = v3.delay_s;
  v.improved_runs = std::move(v3.improved_runs);
  v.metrics_after = std::move(v3.metrics_after);
  v.pairs_after = std::move(v3.pairs_after);
  v.nuisance_values = std::move(v3.nuisance_values);
  v.nuisance_at_bound = std::move(v3.nuisance_at_bound);
  v.refinement = std::move(r);
  return v;
}

}  // namespace rotorsim::fidelity
