// Replay of recorded controls through the model from its trim, and the time-domain metrics.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include <Eigen/Dense>

#include "rotorsim/fidelity/fidelity.hpp"
#include "rotorsim/flight/airframe.hpp"
#include "rotorsim/flight/flight_model.hpp"
#include "rotorsim/flight/recording.hpp"

namespace rotorsim::fidelity {

namespace {
const std::vector<std::string> kOutputs = {"p_radps", "q_radps", "r_radps", "phi_deg", "theta_deg", "u_mps",
                                           "v_mps",   "w_mps",   "ax_mps2", "ay_mps2", "az_mps2", "rotor_speed_radps"};
const std::vector<std::string> kInputs = {"collective_pct", "lateral_pct", "longitudinal_pct", "pedal_pct"};

// Linear interpolation over the index range [b, e) of (t, y), held at its ends.
double interp_within(const std::vector<double>& t, const std::vector<double>& y, std::size_t b, std::size_t e, double tq) {
  if (e <= b) return y.empty() ? 0.0 : y[std::min(b, y.size() - 1)];
  if (tq <= t[b]) return y[b];
  if (tq >= t[e - 1]) return y[e - 1];
  const auto it = std::upper_bound(t.begin() + static_cast<long>(b), t.begin() + static_cast<long>(e), tq);
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  const double a = (tq - t[i - 1]) / (t[i] - t[i - 1]);
  return y[i - 1] + a * (y[i] - y[i - 1]);
}
double interp(const std::vector<double>& t, const std::vector<double>& y, double tq) {
  return interp_within(t, y, 0, t.size(), tq);
}
double mean_over(const std::vector<double>& t, const std::vector<double>& y, double t1) {
  double s = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size() && t[i] <= t1; ++i) s += y[i], ++n;
  return n ? s / n : y.front();
}
}  // namespace

double reset_value(const std::vector<double>& t, const std::vector<double>& y, double tq, double window_samples, int degree) {
  if (t.size() < 2 || window_samples <= 1.0) return interp(t, y, tq);
  const double h = window_samples * (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  const auto lo = std::lower_bound(t.begin(), t.end(), tq - h) - t.begin();
  const auto hi = std::upper_bound(t.begin(), t.end(), tq + h) - t.begin();
  if (degree == 2 && hi - lo >= 4) {  // local quadratic, in u = dt / h for conditioning
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (auto i = lo; i < hi; ++i) {
      const double u = (t[i] - tq) / h, k = (1.0 - u * u) * (1.0 - u * u);
      const Eigen::Vector3d x(1.0, u, u * u);
      a += k * x * x.transpose(), b += k * y[i] * x;
    }
    const Eigen::Vector3d c = a.ldlt().solve(b);
    if (c.allFinite()) return c[0];
  }
  double sw = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (auto i = lo; i < hi; ++i) {
    const double dt = t[i] - tq, a = 1.0 - (dt / h) * (dt / h);
    const double w = a * a;
    sw += w, st += w * dt, sy += w * y[i], stt += w * dt * dt, sty += w * dt * y[i];
  }
  const double den = sw * stt - st * st;
  if (hi - lo < 3 || den <= 1e-12 * sw * sw * h * h) return interp(t, y, tq);
  return (sy * stt - st * sty) / den;  // intercept at tq
}

bool on_axis(const std::string& input, const std::string& output) {
  static const std::map<std::string, std::vector<std::string>> axis = {
      {"lateral_pct", {"p_radps", "phi_deg", "v_mps", "ay_mps2"}},
      {"longitudinal_pct", {"q_radps", "theta_deg", "u_mps", "ax_mps2"}},
      {"collective_pct", {"w_mps", "az_mps2", "rotor_speed_radps"}},
      {"pedal_pct", {"r_radps"}}};
  auto it = axis.find(input);
  return it != axis.end() && std::find(it->second.begin(), it->second.end(), output) != it->second.end();
}

Manoeuvre prepare_manoeuvre(FlightData data, double trim_speed_kt) {
  Manoeuvre m;
  if (data.t_s.size() < 20) throw std::invalid_argument(data.file + ": fewer than 20 samples");
  for (const auto& c : kOutputs)
    if (data.has(c)) m.outputs.push_back(c);
  for (const auto& c : kInputs)
    if (data.has(c)) m.inputs.push_back(c);
  if (m.inputs.empty()) throw std::invalid_argument(data.file + ": no control channel (collective_pct, lateral_pct, ...)");
  if (m.outputs.empty()) throw std::invalid_argument(data.file + ": no response channel (p_radps, phi_deg, ...)");
  const auto& t = data.t_s;
  // Quiet window: before any control moves by more than 10 % of its largest excursion (at most 2 s).
  double quiet_end = std::min(t.front() + 2.0, t.back());
  double best = 0;
  for (const auto& c : m.inputs) {
    const auto& u = data.at(c);
    double u0 = u.front(), umax = 0;
    for (double v : u) umax = std::max(umax, std::abs(v - u0));
    if (umax > best) best = umax, m.excited_input = c;
    if (umax < 0.05) continue;
    for (std::size_t i = 0; i < u.size(); ++i)
      if (std::abs(u[i] - u0) > 0.1 * umax) {
        quiet_end = std::min(quiet_end, t[i]);
        break;
      }
  }
  if (best < 0.05) m.excited_input.clear();
  m.quiet_end_s = std::max(quiet_end, t.front() + 5 * (t[1] - t[0]));
  for (const auto& [name, y] : data.channels) m.quiet_mean[name] = mean_over(t, y, m.quiet_end_s);
  for (const auto& c : m.outputs) {
    const auto& y = data.at(c);
    double sd = 0;
    for (std::size_t i = 1; i < y.size(); ++i) sd += (y[i] - y[i - 1]) * (y[i] - y[i - 1]);
    m.noise_sd[c] = std::sqrt(sd / (2.0 * (y.size() - 1)));
    double rms = 0;
    for (double v : y) rms += (v - m.quiet_mean[c]) * (v - m.quiet_mean[c]);
    m.scale[c] = std::max(std::sqrt(rms / y.size()), 3.0 * m.noise_sd[c] + 1e-9);
  }
  if (trim_speed_kt < 0) {
    // From the recorded initial condition: horizontal body velocity over the quiet window (no wind assumed).
    if (data.has("airspeed_mps"))
      trim_speed_kt = m.quiet_mean["airspeed_mps"] * 3600.0 / 1852.0;
    else if (data.has("u_mps"))
      trim_speed_kt = std::hypot(m.quiet_mean["u_mps"], data.has("v_mps") ? m.quiet_mean["v_mps"] : 0.0) * 3600.0 / 1852.0;
    else
      trim_speed_kt = 0.0;
    if (trim_speed_kt < 2.0) trim_speed_kt = 0.0;  // hover: velocities are sensor noise and bias
  }
  m.trim_speed_kt = trim_speed_kt;
  // Rounded to 0.5 m, so that the altimeter's noise and bias do not split one flight condition into several trims.
  if (data.has("h_agl_m")) m.height_agl_m = std::max(0.0, 0.5 * std::round(2.0 * m.quiet_mean["h_agl_m"]));
  m.data = std::move(data);
  return m;
}

SimRun replay(const flight::AircraftParams& aircraft, const Manoeuvre& m, const ReplayOptions& opt,
              const flight::TrimResult* trim_result) {
  SimRun s;
  flight::TrimResult own;
  if (!trim_result) {
    flight::TrimCondition c;
    c.speed_kt = m.trim_speed_kt;
    c.altitude_m = opt.altitude_m;
    c.height_agl_m = m.height_agl_m >= 0 ? m.height_agl_m : opt.height_agl_m;
    own = flight::trim(aircraft, c);
    trim_result = &own;
  }
  if (!trim_result->converged) {
    s.why = "trim failed: " + trim_result->reason;
    return s;
  }
  flight::FlightModel model(aircraft);
  flight::apply_trim(model, *trim_result);
  if (!opt.gust_e_mps.isZero()) {
    flight::Environment env = model.environment();
    env.wind_e_mps += opt.gust_e_mps;
    model.set_environment(env);
  }
  const auto& all = flight::recording_channels();
  std::vector<const flight::Channel*> get;
  for (const auto& c : m.outputs)
    for (const auto& ch : all)
      if (c == ch.name) get.push_back(&ch);
  const auto& t = m.data.t_s;
  const double dur = t.back() - t.front();
  const auto steps = static_cast<long>(std::ceil(dur / model.dt_s())) + 1;
  s.t_s.reserve(steps + 1);
  std::vector<std::vector<double>*> col;
  for (const auto& c : m.outputs) col.push_back(&s.channels[c]);
  std::vector<const std::vector<double>*> urec(4, nullptr);
  std::vector<double> u0(4, 0.0);
  for (int i = 0; i < 4; ++i)
    if (m.data.has(kInputs[i])) urec[i] = &m.data.at(kInputs[i]), u0[i] = m.quiet_mean.at(kInputs[i]);
  // Multiple shooting: the measured body states and where they live in the model state.
  struct Reset {
    const std::vector<double>* rec;
    double rec_ref, scale;  // recorded quiet-window mean; recording unit -> state unit
    std::size_t index;      // state index (phi/theta: kEuler + 0/1)
    double trim;
    std::size_t slot;       // its place in ReplayOptions::reset_offset
  };
  constexpr std::size_t kEuler = static_cast<std::size_t>(-1);
  std::vector<Reset> resets;
  const Eigen::VectorXd x_trim = model.state();
  const Eigen::Vector3d euler_trim = flight::euler_from_quaternion(x_trim.data());
  if (opt.segment_s > 0) {
    using I = flight::BodyStateIndex;
    const std::tuple<const char*, std::size_t, std::size_t> states[] = {
        {"u_mps", I::u, 0}, {"v_mps", I::v, 1}, {"w_mps", I::w, 2}, {"p_radps", I::p, 3}, {"q_radps", I::q, 4},
        {"r_radps", I::r, 5}, {"rotor_speed_radps", model.powertrain_offset(), 8}};
    for (const auto& [name, idx, slot] : states)
      if (m.data.has(name)) resets.push_back({&m.data.at(name), m.quiet_mean.at(name), 1.0, idx, x_trim[idx], slot});
    if (m.data.has("phi_deg"))
      resets.push_back({&m.data.at("phi_deg"), m.quiet_mean.at("phi_deg"), M_PI / 180, kEuler, euler_trim.x(), 6});
    if (m.data.has("theta_deg"))
      resets.push_back({&m.data.at("theta_deg"), m.quiet_mean.at("theta_deg"), M_PI / 180, kEuler + 1, euler_trim.y(), 7});
  }
  // Segment j owns the recorded samples in [T_j, T_j+1), T_j = t0 + j segment_s, so every segment compares the
  // same samples at the same times after its reset whatever the delay. Its model run therefore starts at
  // T_j - delay, from the state recorded at T_j. (Resetting at T_j instead moves a sample from just after one
  // reset to just before the next each time the delay crosses a multiple of the sample interval: a sawtooth in
  // the likelihood that pulled the fitted delay below those multiples, e.g. 35 ms for a 40 ms truth.)
  // The recording's anti-alias filter on the model's outputs; each reset state is read from the recording later by
  // the filter's low-frequency delay, since the recorded value at T is the filtered state of about T - that delay.
  std::vector<AntiAliasFilter> aaf;
  double reset_read_lag_s = 0.0;
  std::vector<std::array<double, 3>> raw_prev(get.size());  // each channel's last three unfiltered outputs
  if (opt.antialias_hz > 0) {
    aaf.assign(get.size(), AntiAliasFilter(opt.antialias_hz, model.dt_s()));
    reset_read_lag_s = AntiAliasFilter::low_frequency_delay_s(opt.antialias_hz, model.dt_s());
  }
  bool reset_this_step = false;
  const bool articulated = aircraft.main_rotor.hub == flight::HubType::articulated;
  const int n_blades = aircraft.main_rotor.blade_count;
  double next_reset_s = t.front() + opt.segment_s;  // T_j, recording time
  Eigen::VectorXd x_reset;
  for (long k = 0; k < steps; ++k) {
    flight::PilotControls u = trim_result->controls;
    double* uc[4] = {&u.collective_pct, &u.lateral_pct, &u.longitudinal_pct, &u.pedal_pct};
    const double tr = t.front() + model.time_s();
    if (!resets.empty() && tr >= next_reset_s - opt.reset_delay_s - 0.5 * model.dt_s()) {
      s.segment_begin.push_back(s.t_s.size());
      s.segment_rec_start_s.push_back(next_reset_s);
      next_reset_s += opt.segment_s;
      const long segment = static_cast<long>(s.segment_begin.size());  // the segment this reset starts
      const bool offset = opt.reset_offset_parity < 0 || segment % 2 == opt.reset_offset_parity;
      x_reset = model.state();
      Eigen::Vector3d euler = flight::euler_from_quaternion(x_reset.data());
      for (const auto& r : resets) {
        const double v = r.trim + r.scale * (reset_value(t, *r.rec, tr + opt.reset_delay_s + reset_read_lag_s, opt.reset_window_samples, opt.reset_fit_degree) - r.rec_ref) +
                         (offset ? opt.reset_offset[r.slot] : 0.0);
        if (r.index == kEuler) euler.x() = v;
        else if (r.index == kEuler + 1) euler.y() = v;
        else x_reset[r.index] = v;
      }
      flight::set_attitude_from_euler(x_reset.data(), euler);
      if (offset && !resets.empty() && articulated) {  // cyclic lag (the regressing lag mode's blade coordinates)
        const double psi = x_reset[model.azimuth_index()];
        for (int i = 0; i < n_blades; ++i) {
          const double psi_i = psi + 2.0 * M_PI * i / n_blades;  // Eq. 11
          const std::size_t g = model.rotor_offset() + 4 * static_cast<std::size_t>(i) + 2;
          x_reset[g] += opt.reset_offset[9] * std::cos(psi_i) + opt.reset_offset[10] * std::sin(psi_i);
          x_reset[g + 1] += opt.reset_offset[11] * std::cos(psi_i) + opt.reset_offset[12] * std::sin(psi_i);
          x_reset[g - 2] += opt.reset_offset[13] * std::cos(psi_i) + opt.reset_offset[14] * std::sin(psi_i);
          x_reset[g - 1] += opt.reset_offset[15] * std::cos(psi_i) + opt.reset_offset[16] * std::sin(psi_i);
        }
      }
      if (offset && !resets.empty()) {
        const std::size_t v = model.rotor_offset() + model.main_rotor().inflow_offset();
        for (int k = 0; k < 3; ++k) x_reset[v + k] += opt.reset_offset[17 + k];
      }
      model.set_state(x_reset);
      reset_this_step = true;
    }
    for (int i = 0; i < 4; ++i)
      if (urec[i]) *uc[i] = std::clamp(*uc[i] + interp(t, *urec[i], tr + opt.control_advance_s) - u0[i], 0.0, 100.0);
    model.step(u);
    if (!model.state().allFinite()) {
      s.why = "model diverged at t = " + std::to_string(model.time_s()) + " s";
      return s;
    }
    s.t_s.push_back(t.front() + model.time_s());
    for (std::size_t j = 0; j < get.size(); ++j) {
      double y = get[j]->get(model.outputs());
      if (!aaf.empty()) {
        auto& h = raw_prev[j];
        if (k == 0) {
          aaf[j].start(y), h = {y, y, y};
        } else if (reset_this_step && k >= 3) {
          // The reset's jump in this output: its value against the quadratic extrapolation of the last three (the
          // model's trajectory without the reset), so the filter sees the corrected history, not a step.
          aaf[j].shift(y - (3.0 * h[0] - 3.0 * h[1] + h[2]));
        }
        h = {y, h[0], h[1]};
        y = aaf[j].step(y);
      }
      col[j]->push_back(y);
    }
    reset_this_step = false;
  }
  for (std::size_t j = 0; j < get.size(); ++j) s.trim_value[m.outputs[j]] = col[j]->front();
  s.ok = true;
  return s;
}

std::vector<double> sim_perturbation(const SimRun& s, const Manoeuvre& m, const std::string& ch, double delay_s) {
  const auto& t = m.data.t_s;
  std::vector<double> y(t.size());
  const auto& ys = s.channels.at(ch);
  const double y0 = s.trim_value.at(ch);
  // Each sample from the segment that owns it (see replay): the model's output is discontinuous at a reset.
  std::size_t seg = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    while (seg < s.segment_rec_start_s.size() && t[i] >= s.segment_rec_start_s[seg]) ++seg;
    const std::size_t b = seg ? s.segment_begin[seg - 1] : 0;
    const std::size_t e = seg < s.segment_begin.size() ? s.segment_begin[seg] : s.t_s.size();
    const double tq = t[i] - delay_s;
    if (seg == 0 || e - b < 2 || tq >= s.t_s[b]) {
      y[i] = interp_within(s.t_s, ys, b, e, tq) - y0;
    } else {  // less than a step before the segment's first output: extrapolate its first two
      const double a = (tq - s.t_s[b]) / (s.t_s[b + 1] - s.t_s[b]);
      y[i] = ys[b] + a * (ys[b + 1] - ys[b]) - y0;
    }
  }
  return y;
}

std::vector<double> rec_perturbation(const Manoeuvre& m, const std::string& ch) {
  std::vector<double> y = m.data.at(ch);
  const double b = m.quiet_mean.at(ch);
  for (double& v : y) v -= b;
  return y;
}

std::vector<ChannelMetrics> time_metrics(const Manoeuvre& m, const SimRun& s, double delay_s) {
  std::vector<ChannelMetrics> out;
  if (!s.ok) return out;
  const auto& t = m.data.t_s;
  const double dt = (t.back() - t.front()) / (t.size() - 1);
  for (const auto& c : m.outputs) {
    const auto yr = rec_perturbation(m, c), ys = sim_perturbation(s, m, c, delay_s);
    ChannelMetrics cm;
    cm.manoeuvre = m.data.file;
    cm.channel = c;
    cm.on_axis = on_axis(m.excited_input, c);
    double se = 0, sr = 0, ss = 0;
    std::vector<double> e(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      e[i] = yr[i] - ys[i];
      se += e[i] * e[i], sr += yr[i] * yr[i], ss += ys[i] * ys[i];
    }
    const double n = static_cast<double>(t.size());
    cm.rms = std::sqrt(se / n);
    cm.nrms = cm.rms / m.scale.at(c);
    cm.theil = cm.rms / (std::sqrt(sr / n) + std::sqrt(ss / n) + 1e-30);  // Theil's inequality coefficient
    // Noise floor: sensor noise (first differences) and the quiet-window scatter (turbulence).
    double q = 0;
    int nq = 0;
    for (std::size_t i = 0; i < t.size() && t[i] <= m.quiet_end_s; ++i) q += yr[i] * yr[i], ++nq;
    cm.noise_floor = std::max(m.noise_sd.at(c), nq ? std::sqrt(q / nq) : 0.0);
    const int half = std::max(1, static_cast<int>(0.125 / dt));
    for (std::size_t i = 0; i < t.size(); ++i) {
      double a = 0;
      int k = 0;
      for (int j = -half; j <= half; ++j) {
        const long ii = static_cast<long>(i) + j;
        if (ii >= 0 && ii < static_cast<long>(t.size())) a += e[ii], ++k;
      }
      if (std::abs(a / k) > 3.0 * cm.noise_floor) {
        cm.departs_s = t[i];
        break;
      }
    }
    const int w = std::max(2, static_cast<int>(2.0 / dt));
    double best = -1;
    for (std::size_t i0 = 0; i0 + 1 < t.size(); i0 += w / 4) {
      double en = 0;
      for (std::size_t i = i0; i < std::min(t.size(), i0 + w); ++i) en += e[i] * e[i];
      if (en > best) best = en, cm.worst_from_s = t[i0], cm.worst_to_s = t[std::min(t.size() - 1, i0 + w)];
    }
    out.push_back(cm);
  }
  return out;
}

std::vector<PairResponse> pair_responses(const Manoeuvre& m, const SimRun& s, double delay_s) {
  std::vector<PairResponse> out;
  if (!s.ok || m.excited_input.empty()) return out;
  const auto& t = m.data.t_s;
  const double dur = t.back() - t.front();
  const double window = std::min(dur / 2.0, 12.0);
  const double dt = dur / (t.size() - 1);
  const double omega_max = std::min(20.0, 0.4 * M_PI / dt);
  const auto x = rec_perturbation(m, m.excited_input);
  for (const auto& c : m.outputs) {
    PairResponse p;
    p.manoeuvre = m.data.file;
    p.input = m.excited_input;
    p.output = c;
    p.on_axis = on_axis(p.input, c);
    p.rec = frequency_response(t, x, rec_perturbation(m, c), window, 0.5, omega_max, 30);
    p.sim = frequency_response(t, x, sim_perturbation(s, m, c, delay_s), window, 0.5, omega_max, 30);
    p.cost_j = cifer_cost(p.rec, p.sim);
    for (std::size_t k = 0; k < p.rec.omega_radps.size() && k < p.sim.omega_radps.size(); ++k) {
      if (p.rec.coherence[k] < 0.6) continue;
      const double dm = std::abs(p.sim.mag_db[k] - p.rec.mag_db[k]);
      const double dp = std::abs(std::remainder(p.sim.phase_deg[k] - p.rec.phase_deg[k], 360.0));
      if (dm > 1.0 || dp > 10.0) {
        if (p.band_lo_radps == 0) p.band_lo_radps = p.rec.omega_radps[k];
        p.band_hi_radps = p.rec.omega_radps[k];
      }
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace rotorsim::fidelity
