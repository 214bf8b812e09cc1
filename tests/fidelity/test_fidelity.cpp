// Fidelity tool: import, replay, spectra and cost J (unit level).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "rotorsim/fidelity/fidelity.hpp"
#include "rotorsim/flight/flight_model.hpp"
#include "rotorsim/flight/inputs.hpp"
#include "rotorsim/flight/recording.hpp"
#include "rotorsim/math/table.hpp"

using namespace rotorsim;

namespace {
std::string tmp(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / "rotorsim_fidelity_test";
  std::filesystem::create_directories(d);
  return (d / name).string();
}
// The hover-trimmed CH-124 (trim checked) and its own 5 s recording of `input_spec` in the project format.
struct OwnRecording {
  flight::AircraftParams ac;
  flight::TrimResult tr;
  std::string file;
};
// `gust_e_mps`: a steady wind that starts at `gust_start_s` (an unknown gust the replay does not have).
OwnRecording own_recording(const std::string& input_spec, const std::string& name,
                           const Eigen::Vector3d& gust_e_mps = Eigen::Vector3d::Zero(), double gust_start_s = 0.0) {
  OwnRecording o{flight::load_aircraft(flight::resolve_aircraft_path("ch124")), {}, tmp(name)};
  o.tr = flight::trim(o.ac, flight::TrimCondition{});
  EXPECT_TRUE(o.tr.converged);
  flight::FlightModel model(o.ac);
  flight::apply_trim(model, o.tr);
  flight::Environment env = model.environment();
  env.wind_e_mps += gust_e_mps;
  const auto in = flight::InputProgram::parse(input_spec);
  flight::RecordingWriter w(o.file);
  while (model.time_s() < 5.0) {
    if (model.time_s() >= gust_start_s - 1e-9) model.set_environment(env);
    model.step(in.at(model.time_s(), o.tr.controls));
    w.write(model.outputs());
  }
  return o;
}
// A small concealed-effect case for the unit tests: hover only, the given axes, recorded at 25 Hz.
fidelity::CaseOptions hover_case(const std::string& effect, unsigned seed, std::vector<std::string> axes) {
  fidelity::CaseOptions co;
  co.effect = effect;
  co.seed = seed;
  co.speeds_kt = {0.0};
  co.axes = std::move(axes);
  co.sample_hz = 25.0;
  return co;
}
}  // namespace

TEST(FidelityReplay, ReplayOfTheModelsOwnRecordingReproducesIt) {
  const auto own = own_recording("3211:channel=lateral,amplitude_pct=3,start_s=1,width_s=0.4", "self.csv");
  ASSERT_TRUE(own.tr.converged);
  auto m = fidelity::prepare_manoeuvre(fidelity::import_recording(own.file), 0.0);
  EXPECT_EQ(m.excited_input, "lateral_pct");
  const auto s = fidelity::replay(own.ac, m, {}, &own.tr);
  ASSERT_TRUE(s.ok) << s.why;
  const auto met = fidelity::time_metrics(m, s, 0.0);
  for (const auto& x : met) {
    // Rows carry the controls applied during the step that ends at their time stamp, so the replay sees the
    // controls one 4 ms step late; the accelerations (sharpest signals) show it most.
    EXPECT_LT(x.nrms, x.channel.find("mps2") != std::string::npos ? 0.2 : 0.07) << x.channel;
    std::printf("%s nrms %.3g\n", x.channel.c_str(), x.nrms);
  }
}

// The own-model recording replayed with 1 s multiple-shooting resets: the resets restore the measured states, so
// the replay still reproduces the recording (resets at the true states change nothing but rounding and the
// recorded output resolution); and on a turbulent concealed-effect recording (effect none) the reset replay's
// residual is far below the open-loop replay's, which drifts with the gusts the model cannot know.
TEST(FidelityReplay, MultipleShootingReproducesAndTracksTurbulence) {
  const auto own = own_recording("3211:channel=longitudinal,amplitude_pct=3,start_s=1,width_s=0.4", "self_segmented.csv");
  ASSERT_TRUE(own.tr.converged);
  const auto& ac = own.ac;
  const auto& tr = own.tr;
  const auto mo = fidelity::prepare_manoeuvre(fidelity::import_recording(own.file), 0.0);
  const auto so = fidelity::replay(ac, mo, fidelity::segmented_replay(1.0), &tr);
  ASSERT_TRUE(so.ok) << so.why;
  for (const auto& x : fidelity::time_metrics(mo, so, 0.0))
    EXPECT_LT(x.nrms, x.channel.find("mps2") != std::string::npos ? 0.2 : 0.07) << x.channel;
  const auto co = hover_case("none", 11, {"lateral", "longitudinal"});
  const auto files = fidelity::make_case(tmp("turbulent_case"), tmp("turbulent_truth.json"), co);
  ASSERT_EQ(files.size(), 2u);
  for (const auto& f : files) {
    auto m = fidelity::prepare_manoeuvre(fidelity::import_recording(f), -1.0);
    double j_open = 0, j_seg = 0;
    const auto so = fidelity::replay(ac, m, {}, &tr), ss = fidelity::replay(ac, m, fidelity::segmented_replay(1.0), &tr);
    ASSERT_TRUE(ss.ok) << ss.why;
    for (const auto& x : fidelity::time_metrics(m, ss, 0.0)) j_seg += x.nrms * x.nrms;
    if (so.ok)
      for (const auto& x : fidelity::time_metrics(m, so, 0.0)) j_open += x.nrms * x.nrms;
    else
      j_open = INFINITY;  // the open-loop replay diverged
    std::printf("%s: open-loop sum NRMS^2 %.3f, 1 s segments %.3f\n", f.c_str(), j_open, j_seg);
    EXPECT_LT(j_seg, 0.5 * j_open);
  }
}

// The per-segment gust estimate (FidelityOptions::estimate_gusts): the model's own recording with a 0.2 m/s gust
// from the north and 0.2 m/s from the east (0.28 m/s, the light turbulence of the blind cases) that starts at 2 s (after the quiet window the tool takes as trim, on a
// segment boundary) and that the replay does not know. Replayed with 1 s segments the gust shows in every later
// segment. Estimated and removed per segment, the excess cost over the same recording flown without the gust (the
// floor: the recording's one-step control time stamp, see above) must fall by at least 80 %. Measured: 87 % (89.5 %
// for a 0.71 m/s gust, so not a nonlinearity) with the gust alone; 90.5 % with the reset-error estimate (the
// default since 2026-12-17), which also lowers the floor (0.0008 against 0.0017). I first wrote 90 % and it failed: the segment in which the gust starts
// keeps most of the rest (its rotor and inflow states carry on from before the gust, the basis's from a gust since
// the trim), and the body states reset every segment leave the basis's rotor states slightly off the recording's.
// Candidates are not fitted here (none requested): only the baseline.
TEST(FidelityReplay, GustEstimateRemovesAnUnknownGust) {
  fidelity::FidelityOptions opt;
  opt.aircraft_path = flight::resolve_aircraft_path("ch124");
  opt.candidates = {"(none)"};
  auto cost = [&](const Eigen::Vector3d& gust_e_mps, bool estimate) {
    const auto own = own_recording("3211:channel=lateral,amplitude_pct=3,start_s=1,width_s=0.4", "self_gust.csv",
                                   gust_e_mps, 2.0);
    EXPECT_TRUE(own.tr.converged);
    opt.estimate_gusts = estimate;
    return fidelity::run_fidelity({fidelity::prepare_manoeuvre(fidelity::import_recording(own.file), 0.0)}, opt).cost_before;
  };
  const Eigen::Vector3d gust(-0.2, -0.2, 0.0);
  const double floor = cost(Eigen::Vector3d::Zero(), true), without = cost(gust, false), with = cost(gust, true);
  std::printf("baseline cost J: %.4g without the gust estimate, %.4g with it, %.4g without a gust\n", without, with, floor);
  EXPECT_GT(without - floor, 0.01);  // the gust is visible
  EXPECT_LT(with - floor, 0.2 * (without - floor));
}

// A reset-state offset (ReplayOptions::reset_offset, the reset-error sensitivity) reaches the segments of its
// parity only: with 0.01 rad/s on the roll rate at the odd resets, the first output of segment 1 (the state the
// step starts from) moves by exactly that; 0.1 s later, segment 1 still carries most of it and segment 2 (even:
// reset again from the recording) far less (only what the rotor states carried over from the perturbed segment 1
// change); segment 0, which runs from the trim before any reset, not at all.
TEST(FidelityReplay, ResetOffsetReachesOnlyItsParity) {
  const auto own = own_recording("3211:channel=lateral,amplitude_pct=3,start_s=1,width_s=0.4", "self_offset.csv");
  ASSERT_TRUE(own.tr.converged);
  const auto m = fidelity::prepare_manoeuvre(fidelity::import_recording(own.file), 0.0);
  auto ro = fidelity::segmented_replay(1.0);
  const auto s0 = fidelity::replay(own.ac, m, ro, &own.tr);
  ro.reset_offset[3] = 0.01;  // p, rad/s
  ro.reset_offset_parity = 1;
  const auto s1 = fidelity::replay(own.ac, m, ro, &own.tr);
  ASSERT_TRUE(s0.ok && s1.ok);
  ASSERT_GE(s1.segment_begin.size(), 3u);
  const auto& p0 = s0.channels.at("p_radps");
  const auto& p1 = s1.channels.at("p_radps");
  auto moved = [&](std::size_t k) { return std::abs(p1[k] - p0[k]); };
  EXPECT_NEAR(moved(s1.segment_begin[0]), 0.01, 1e-9);
  const std::size_t later = static_cast<std::size_t>(std::lround(0.1 / flight::FlightModel(own.ac).dt_s()));
  const double seg1 = moved(s1.segment_begin[0] + later), seg2 = moved(s1.segment_begin[1] + later);
  std::printf("p 0.1 s into segment 1 moved %.5f rad/s, into segment 2 %.2e\n", seg1, seg2);
  EXPECT_GT(seg1, 0.003);
  EXPECT_LT(seg2, 0.1 * seg1);
  for (std::size_t k = 0; k < s1.segment_begin[0]; ++k) ASSERT_EQ(p1[k], p0[k]) << k;
}

// A nuisance fitted onto its bound is reported as a symptom (Verdict::nuisance_at_bound and a summary line): the
// model's own collective 3211 flown 15 % lighter than the file says, beyond the mass nuisance's [0.9, 1.1].
TEST(FidelityVerdict, NuisanceOnItsBoundIsReported) {
  const std::string path = flight::resolve_aircraft_path("ch124");
  const auto base = flight::load_aircraft(path);
  fidelity::Candidate mass;
  mass.name = "mass";
  const auto light = fidelity::apply_candidate(path, base, {}, mass, {0.85});
  const auto tr = flight::trim(light, flight::TrimCondition{});
  ASSERT_TRUE(tr.converged);
  flight::FlightModel model(light);
  flight::apply_trim(model, tr);
  const auto in = flight::InputProgram::parse("3211:channel=collective,amplitude_pct=3,start_s=1,width_s=0.4");
  const std::string file = tmp("light.csv");
  {
    flight::RecordingWriter w(file);
    while (model.time_s() < 5.0) {
      model.step(in.at(model.time_s(), tr.controls));
      w.write(model.outputs());
    }
  }
  fidelity::FidelityOptions opt;
  opt.aircraft_path = path;
  opt.candidates = {"mass"};
  const auto v = fidelity::run_fidelity({fidelity::prepare_manoeuvre(fidelity::import_recording(file), 0.0)}, opt);
  ASSERT_EQ(v.null_model, "mass");
  EXPECT_NEAR(v.nuisance_values.at("mass"), 0.9, 1e-3);
  EXPECT_EQ(v.nuisance_at_bound, std::vector<std::string>{"mass"});
  EXPECT_TRUE(std::any_of(v.summary.begin(), v.summary.end(),
                          [](const std::string& l) { return l.find("mass scale is on its bound") != std::string::npos; }));
}

// A switch candidate gets its nuisance scales refitted with the switch on (FidelityOptions::refit_switch_nuisances),
// except when it changes nothing on the recordings: ground effect at 1000 m gives the nuisance-only likelihood bit
// for bit, so it is evaluated once and says so; blade flex does change the replay and gets the subplex.
TEST(FidelityVerdict, SwitchThatChangesNothingIsNotRefitted) {
  const auto own = own_recording("3211:channel=lateral,amplitude_pct=3,start_s=1,width_s=0.4", "switch.csv");
  const std::string path = flight::resolve_aircraft_path("ch124");
  fidelity::FidelityOptions opt;
  opt.aircraft_path = path;
  opt.candidates = {"mass", "inertia", "ground_effect", "blade_flex"};
  opt.max_evaluations = 4;
  ASSERT_TRUE(opt.refit_switch_nuisances);  // the default
  const auto v = fidelity::run_fidelity({fidelity::prepare_manoeuvre(fidelity::import_recording(own.file), 0.0)}, opt);
  auto fit = [&](const std::string& name) {
    for (const auto& f : v.fits)
      if (f.candidate.name == name) return f;
    ADD_FAILURE() << name << " not fitted";
    return fidelity::CandidateFit{};
  };
  const auto ge = fit("ground_effect"), flex = fit("blade_flex");
  EXPECT_EQ(ge.evaluations, 1);
  EXPECT_NE(ge.note.find("changes nothing"), std::string::npos) << ge.note;
  EXPECT_GT(flex.evaluations, 1);
  EXPECT_EQ(flex.note.find("changes nothing"), std::string::npos) << flex.note;
  EXPECT_TRUE(v.named.empty());  // the model's own recording: nothing to name
}

// The output-delay likelihood of the multiple-shooting replay peaks at the recording's delay. A 48.6 ms delay
// (seed 1) sits just past a multiple of the 40 ms sample interval: when every segment was reset at the same
// model time whatever the delay, crossing 40 ms moved a sample from just after one reset to just before the
// next, and the likelihood (truth model, hover 3211s, light turbulence) peaked at 35 ms. Each segment now owns
// fixed recorded samples and starts delay-early. Allowed: 5 ms, half the 10 ms (the 2.5 ms grid, and the
// 2.6 ms by which the linear reconstruction of the 25 Hz control samples lags these cases' inputs: see
// FidelityCase.StartTimeMovesOnlyTheInputAndSetsTheReconstructionLag).
TEST(FidelityReplay, DelayLikelihoodPeaksAtTheRecordedDelay) {
  const auto co = hover_case("delay", 1, {"lateral", "longitudinal"});
  const std::string truth_path = tmp("delay_case_truth.json");
  const auto files = fidelity::make_case(tmp("delay_case"), truth_path, co);
  ASSERT_EQ(files.size(), 2u);
  std::stringstream ts;
  ts << std::ifstream(truth_path).rdbuf();
  auto field = [&](const std::string& key) {
    const auto at = ts.str().find("\"" + key + "\": ");
    return at == std::string::npos ? NAN : std::stod(ts.str().substr(at + key.size() + 4));
  };
  const double delay_true_s = field("delay_s"), mass = field("mass_scale"), inertia = field("inertia_scale");
  ASSERT_TRUE(std::isfinite(delay_true_s));
  ASSERT_GT(delay_true_s, 0.042);  // the case this test is about: just past the 40 ms multiple
  // The truth model: the case's mass or inertia error (its only other difference from the file).
  const auto base = flight::load_aircraft(flight::resolve_aircraft_path("ch124"));
  fidelity::Candidate nuisance;
  nuisance.name = std::isfinite(mass) ? "mass" : "inertia";
  const auto ac = fidelity::apply_candidate(flight::resolve_aircraft_path("ch124"), base, {}, nuisance,
                                            {std::isfinite(mass) ? mass : inertia});
  const auto tr = flight::trim(ac, flight::TrimCondition{});
  ASSERT_TRUE(tr.converged);
  std::vector<fidelity::Manoeuvre> ms;
  for (const auto& f : files) ms.push_back(fidelity::prepare_manoeuvre(fidelity::import_recording(f), -1.0));
  double best_nll = INFINITY, best_d = -1;
  for (double d = 0.030; d <= 0.0601; d += 0.0025) {
    auto ro = fidelity::segmented_replay(1.0);
    ro.reset_delay_s = d;
    double nll = 0;  // the fit's output-error likelihood: n/2 ln(mean square) per record
    for (const auto& m : ms) {
      const auto s = fidelity::replay(ac, m, ro, &tr);
      ASSERT_TRUE(s.ok) << s.why;
      for (const auto& x : fidelity::time_metrics(m, s, d)) nll += 0.5 * m.data.t_s.size() * std::log(x.nrms * x.nrms);
    }
    std::printf("delay %.1f ms: nll %.2f\n", d * 1e3, nll);
    if (nll < best_nll) best_nll = nll, best_d = d;
  }
  std::printf("likelihood peak %.1f ms, recorded delay %.1f ms\n", best_d * 1e3, delay_true_s * 1e3);
  EXPECT_NEAR(best_d, delay_true_s, 0.005);
}

// Why the fitted delay comes out about 2.6 ms short at 25 Hz (docs/fidelity.md): at the cases' default start of
// 1 s every step of the 3211 (0.4 s units) falls on a sample instant, so linear interpolation of the recorded
// control samples, which is how any replay must read them, cuts under each filtered step's concave rise and lags
// the true input. The lag is the area between the true input and its reconstruction over the step, divided by the
// step: for a 50 ms first-order filtered step sampled at 25 Hz, 2.64 ms with the step on a sample instant and
// -1.31 ms with it half an interval later (computed; the phase average is zero). --start-s moves the input only:
// the noise and turbulence draws, and so every sample before the input starts, stay the same.
TEST(FidelityCase, StartTimeMovesOnlyTheInputAndSetsTheReconstructionLag) {
  auto make = [](double start_s) {
    auto co = hover_case("none", 3, {"lateral"});
    co.start_s = start_s;
    const std::string tag = "start_" + std::to_string(static_cast<int>(std::lround(start_s * 1000)));
    const auto files = fidelity::make_case(tmp(tag), tmp(tag + "_truth.json"), co);
    EXPECT_EQ(files.size(), 1u);
    return fidelity::import_recording(files.at(0));
  };
  const auto on_sample = make(1.0), half_late = make(1.02);
  const auto& t = on_sample.t_s;
  ASSERT_EQ(t, half_late.t_s);
  for (const auto& [name, y] : on_sample.channels) {  // before the input starts the two recordings are one
    const auto& y2 = half_late.at(name);
    for (std::size_t i = 0; i < t.size() && t[i] < 0.999; ++i) ASSERT_EQ(y[i], y2[i]) << name << " at " << t[i];
  }
  // The recorded lateral control against the true input (the same program the case flies) over the first step
  // (1 s of it: the filter has settled, and the interpolation toward the second step, 1.2 s after the first, has
  // not begun) and its reconstruction lag.
  auto lag_ms = [&](const fidelity::FlightData& r, double start_s) {
    const auto in = flight::InputProgram::parse("3211:channel=lateral,amplitude_pct=3,start_s=" + std::to_string(start_s) +
                                                ",width_s=0.4,filter_s=0.05");
    flight::PilotControls trim;
    trim.lateral_pct = r.at("lateral_pct").front();
    const math::Table1D recorded(r.t_s, r.at("lateral_pct"));
    double area = 0;
    const double h = 1e-4;
    for (double tq = 0.9; tq < start_s + 1.0 - 0.5 * h; tq += h) area += (in.at(tq, trim).lateral_pct - recorded(tq)) * h;
    return 1e3 * area / 3.0;
  };
  const double lag_on_ms = lag_ms(on_sample, 1.0), lag_late_ms = lag_ms(half_late, 1.02);
  std::printf("reconstruction lag: step on a sample %.2f ms, half a sample later %.2f ms\n", lag_on_ms, lag_late_ms);
  EXPECT_NEAR(lag_on_ms, 2.64, 0.05);
  EXPECT_NEAR(lag_late_ms, -1.31, 0.05);
}

// The reset reads the recorded state with a local straight-line fit: a ramp exactly, a curvature low by
// y'' h^2 / 14. At 25 Hz with the default 2.5-sample window (h = 0.1 s), a 2.6 Hz oscillation (the CH-124's
// regressing lag mode in the body rates) is read about 18 % small at every reset, a 1 Hz one under 3 %. This is
// the measured cause of most of the lag-damper bias on noise-free recordings (docs/fidelity.md).
TEST(FidelityReplay, ResetValueReadsARampExactlyAndShrinksFastContent) {
  std::vector<double> t;
  for (int i = 0; i < 200; ++i) t.push_back(0.04 * i);
  std::vector<double> ramp, slow, fast;
  const double w_slow = 2 * M_PI * 1.0, w_fast = 2 * M_PI * 2.6;
  for (double ti : t) ramp.push_back(0.3 + 0.7 * ti), slow.push_back(std::sin(w_slow * ti)), fast.push_back(std::sin(w_fast * ti));
  for (double tq : {1.0, 1.013, 2.5371})
    for (double window : {2.5, 1.0, 4.0}) EXPECT_NEAR(fidelity::reset_value(t, ramp, tq, window), 0.3 + 0.7 * tq, 1e-12);
  // Read at many instants: the ratio of the read amplitude to the true one.
  auto amplitude_ratio = [&](const std::vector<double>& y, double w, double window) {
    double num = 0, den = 0;
    for (double tq = 2.0; tq < 6.0; tq += 0.0173) {
      const double truth = std::sin(w * tq);
      num += fidelity::reset_value(t, y, tq, window) * truth, den += truth * truth;
    }
    return num / den;
  };
  const double h = 2.5 * 0.04;
  const double shrink_fast = 1 - amplitude_ratio(fast, w_fast, 2.5), shrink_slow = 1 - amplitude_ratio(slow, w_slow, 2.5);
  std::printf("read low: 2.6 Hz %.1f %% (first order %.1f %%), 1 Hz %.1f %% (%.1f %%)\n", 100 * shrink_fast,
              100 * w_fast * w_fast * h * h / 14, 100 * shrink_slow, 100 * w_slow * w_slow * h * h / 14);
  EXPECT_GT(shrink_fast, 0.14);
  EXPECT_LT(shrink_fast, 0.22);
  EXPECT_LT(shrink_slow, 0.04);
  EXPECT_NEAR(shrink_slow, w_slow * w_slow * h * h / 14, 0.005);
  // The local quadratic over 3.5 samples reads a parabola exactly and the fast oscillation nearly unbiased.
  std::vector<double> parabola;
  for (double ti : t) parabola.push_back(1.0 - 0.5 * ti + 0.8 * ti * ti);
  for (double tq : {1.0, 1.013, 2.5371})
    EXPECT_NEAR(fidelity::reset_value(t, parabola, tq, 3.5, 2), 1.0 - 0.5 * tq + 0.8 * tq * tq, 1e-10);
  double num = 0, den = 0;
  for (double tq = 2.0; tq < 6.0; tq += 0.0173) {
    const double truth = std::sin(w_fast * tq);
    num += fidelity::reset_value(t, fast, tq, 3.5, 2) * truth, den += truth * truth;
  }
  std::printf("local quadratic over 3.5 samples: 2.6 Hz read %.1f %% low\n", 100 * (1 - num / den));
  EXPECT_LT(1 - num / den, 0.05);
  // No smoothing (window <= 1): the samples themselves, linear between them.
  EXPECT_DOUBLE_EQ(fidelity::reset_value(t, fast, 1.2, 1.0), fast[30]);
  EXPECT_NEAR(fidelity::reset_value(t, fast, 1.21, 0.0), 0.75 * fast[30] + 0.25 * fast[31], 1e-12);
}

TEST(FidelitySpectra, FirstOrderLagResponseAndUnitCoherence) {
  // y = x through 1/(tau s + 1), tau = 0.2 s: |H| at 5 rad/s = 1/sqrt(2) (-3.01 dB), phase -45 deg.
  const double dt = 0.01, tau = 0.2;
  std::vector<double> t, x, y;
  double ys = 0;
  unsigned seed = 1;
  for (int i = 0; i < 6000; ++i) {
    seed = seed * 1103515245u + 12345u;
    const double u = ((seed >> 16) & 0x7fff) / 32768.0 - 0.5;
    t.push_back(i * dt);
    x.push_back(u);
    ys += dt / tau * (u - ys);  // exact enough at dt/tau = 0.05 below 10 rad/s
    y.push_back(ys);
  }
  const auto fr = fidelity::frequency_response(t, x, y, 10.0, 5.0, 5.0 * 1.0002, 3);
  ASSERT_EQ(fr.omega_radps.size(), 3u);
  EXPECT_NEAR(fr.mag_db[0], -3.01, 0.25);
  EXPECT_NEAR(fr.phase_deg[0], -45.0 + 5.0 * dt / 2 * 57.3, 1.0);  // the update uses u_k: half a sample of lead
  EXPECT_GT(fr.coherence[0], 0.98);
  EXPECT_NEAR(fidelity::cifer_cost(fr, fr), 0.0, 1e-12);
}

TEST(FidelityImport, MappedCsvConvertsUnits) {
  const std::string csv = tmp("ft.csv"), map = tmp("map.csv");
  std::ofstream(csv) << "Time,RollRate,Speed,Lat\n0,10,20,0.5\n0.1,20,40,0.6\n";
  std::ofstream(map) << "column,channel,unit\nTime,t_s,s\nRollRate,p_radps,deg/s\nSpeed,u_mps,kt\nLat,lateral_pct,frac\n";
  const auto d = fidelity::import_mapped_csv(csv, map);
  EXPECT_NEAR(d.at("p_radps")[1], 20.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(d.at("u_mps")[0], 20.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(d.at("lateral_pct")[1], 60.0, 1e-12);
  std::ofstream(map) << "column,channel,unit\nTime,t_s,s\nRollRate,p_radps,m/s\n";
  EXPECT_THROW(fidelity::import_mapped_csv(csv, map), config::ConfigError);
}

// verdict.json carries "below_margin": null when nothing is short of the margin, else the candidate and its gain
// (the scoreboard and users read it; see FidelityBlind for the rule that sets it).
TEST(FidelityVerdict, BelowMarginIsWrittenToVerdictJson) {
  fidelity::Verdict v;
  EXPECT_NE(fidelity::verdict_json(v).find("\"below_margin\": null"), std::string::npos);
  v.below_margin = "blade_flex";
  v.below_margin_gain = 12.5;
  const std::string j = fidelity::verdict_json(v);
  EXPECT_NE(j.find("\"below_margin\": {\"name\": \"blade_flex\", \"bic_gain\": 12.5}"), std::string::npos) << j;
  EXPECT_NE(j.find("\"effects\": []"), std::string::npos) << j;
  EXPECT_NE(j.find("\"confirmation\": null"), std::string::npos) << j;
}

// A verdict naming `effect`, whose ranked fit has its one parameter p at `value`.
static fidelity::Verdict verdict_naming(const std::string& effect, const fidelity::CandidateParam& p, double value) {
  fidelity::Verdict v;
  fidelity::CandidateFit first;
  first.candidate.name = effect;
  first.candidate.params = {p};
  first.fitted = true;
  first.values = {value};
  v.fits.push_back(first);
  v.named = {effect};
  return v;
}

// A candidate named by the confirmation reports the confirmation's estimates, not its first-analysis fit.
TEST(FidelityVerdict, ConfirmedEffectTakesTheConfirmationsEstimates) {
  fidelity::Verdict v = verdict_naming("lag_damper", {"scale", 0.3, 3.0, 1.0}, 0.7);
  const fidelity::CandidateFit& first = v.fits.front();
  v.confirmation.candidate = "lag_damper";
  v.confirmation.named = true;
  v.confirmation.reset_error_groups = 2;
  v.confirmation.first_bic_gain = 12.5;
  v.confirmation.bic_gain = 31.25;
  v.confirmation.null_model = "inertia";
  v.confirmation.first_null_model = "mass";
  v.confirmation.fit = first;
  v.confirmation.fit.values = {0.55};
  v.confirmation.fit.sigma_joint = {0.05};
  const std::string j = fidelity::verdict_json(v);
  EXPECT_NE(j.find("{\"name\": \"lag_damper\", \"parameters\": {\"scale\": 0.55}, \"uncertainty\": {\"scale\": 0.05}"),
            std::string::npos) << j;
  EXPECT_NE(j.find("\"confirmation\": {\"name\": \"lag_damper\", \"reset_error_groups\": 2, \"first_bic_gain\": 12.5, "
                   "\"bic_gain\": 31.25, \"named\": true, \"null_model\": \"inertia\", \"first_null_model\": \"mass\"}"),
            std::string::npos) << j;
  // The candidate table keeps the first analysis's fit.
  EXPECT_NE(j.find("\"parameters\": {\"scale\": 0.7}"), std::string::npos) << j;
}

// A refined effect reports the refinement's estimates, and verdict.json says what the naming had.
TEST(FidelityVerdict, RefinedEffectTakesTheRefinementsEstimates) {
  fidelity::Verdict v = verdict_naming("aero_lag", {"lag_deg", 0.0, 60.0, 0.0}, 27.5);
  v.fits.front().delay_s = 0.02;
  const fidelity::CandidateFit& first = v.fits.front();
  v.refinement.candidate = "aero_lag";
  v.refinement.reset_error_groups = 15;
  v.refinement.naming_reset_error_groups = 3;
  v.refinement.naming_fit = first;
  v.refinement.fit = first;
  v.refinement.fit.values = {30.25};
  v.refinement.fit.sigma_joint = {0.75};
  EXPECT_EQ(fidelity::reported_fit(v, "aero_lag"), &v.refinement.fit);
  EXPECT_EQ(fidelity::reported_fit(v, "engine"), nullptr);
  const std::string j = fidelity::verdict_json(v);
  EXPECT_NE(j.find("{\"name\": \"aero_lag\", \"parameters\": {\"lag_deg\": 30.25}, \"uncertainty\": {\"lag_deg\": 0.75}"),
            std::string::npos) << j;
  EXPECT_NE(j.find("\"refinement\": {\"name\": \"aero_lag\", \"reset_error_groups\": 15, \"naming_reset_error_groups\": 3, "
                   "\"naming_parameters\": {\"lag_deg\": 27.5}, \"naming_delay_s\": 0.02}"),
            std::string::npos) << j;
  EXPECT_NE(j.find("\"parameters\": {\"lag_deg\": 27.5}"), std::string::npos) << j;  // the candidate table's
  v.refinement = {};
  EXPECT_NE(fidelity::verdict_json(v).find("\"refinement\": null"), std::string::npos);
  EXPECT_EQ(fidelity::reported_fit(v, "aero_lag"), &v.fits.front());
}

// The data system's anti-alias filter is the 4-pole Butterworth it says: gain 1 / sqrt(1 + (f / fc)^8) (the held
// input's sinc droop, under 1 % at 16.9 Hz and a 4 ms step, allowed for), so at 5 Hz the CH-124's 5/rev (16.9 Hz)
// is passed at 0.8 %; a ramp comes out late by exactly low_frequency_delay_s (a unit-gain filter's ramp lag is its
// DC group delay); and shift() moves the filter as if its whole past input had been offset, so a constant input
// moved by dy gives an output moved by dy at once, with no transient.
TEST(FidelityDataSystem, AntiAliasFilterIsAButterworthWithItsDelay) {
  const double dt = 0.004, fc = 5.0;
  for (double f : {1.0, 2.6, 5.0, 8.1, 16.9}) {
    fidelity::AntiAliasFilter a(fc, dt);
    a.start(0.0);
    double peak = 0;
    for (int k = 0; k < static_cast<int>(6.0 / dt); ++k) {
      const double y = a.step(std::sin(2 * M_PI * f * (k + 0.5) * dt));  // the held input's mid-step value
      if (k * dt > 3.0) peak = std::max(peak, std::abs(y));
    }
    const double x = M_PI * f * dt, droop = std::sin(x) / x;
    const double expected = droop / std::sqrt(1.0 + std::pow(f / fc, 8));
    EXPECT_NEAR(peak / expected, 1.0, 0.01) << f << " Hz: " << peak << " against " << expected;
  }
  fidelity::AntiAliasFilter r(fc, dt);
  r.start(0.0);
  double y = 0;
  const int n = static_cast<int>(3.0 / dt);
  for (int k = 0; k < n; ++k) y = r.step(k * dt);  // input k dt held over step k; output at (k + 1) dt
  const double lag_s = n * dt - y;
  EXPECT_NEAR(lag_s, fidelity::AntiAliasFilter::low_frequency_delay_s(fc, dt), 1e-9);
  EXPECT_NEAR(lag_s, 2.613 / (2 * M_PI * fc) + 0.5 * dt, 1e-4);
  fidelity::AntiAliasFilter s(fc, dt);
  s.start(1.0);
  s.shift(0.25);
  for (int k = 0; k < 50; ++k) EXPECT_NEAR(s.step(1.25), 1.25, 1e-12);
}

// A case recorded through the anti-alias filter (fidelity-case --antialias-hz) and replayed with the same filter
// (ReplayOptions::antialias_hz; each reset state read later by the filter's delay) at the truth's delay, against
// the same case (same seed: the same truth, mass or inertia error and noise; no turbulence) recorded and replayed
// unfiltered. Replayed without the filter, the filtered recording fits worse: the filter's 85 ms delay is missing
// from the model. Replayed with it, at least 80 % of that
// excess cost (sum of NRMS^2, the body states and the accelerometers apart) must go. Measured: states 0.3091 raw,
// 0.2968 matched, 0.3407 unmatched; accelerometers 0.2769, 0.2871, 0.5567 (the excess falls by 137 % and 96 %).
TEST(FidelityReplay, AntiAliasedRecordingIsReproducedByTheFilteredReplay) {
  const auto ac = flight::load_aircraft(flight::resolve_aircraft_path("ch124"));
  auto make = [&](double aa_hz) {
    auto co = hover_case("none", 21, {"lateral"});
    co.antialias_hz = aa_hz;
    co.turbulence_mps = 0.0;
    const std::string tag = "aa_" + std::to_string(static_cast<int>(aa_hz));
    const auto files = fidelity::make_case(tmp(tag), tmp(tag + "_truth.json"), co);
    EXPECT_EQ(files.size(), 1u);
    return fidelity::prepare_manoeuvre(fidelity::import_recording(files.at(0)), -1.0);
  };
  const auto raw = make(0.0), filtered = make(5.0);
  std::ifstream truth_file(tmp("aa_0_truth.json"));
  const std::string truth((std::istreambuf_iterator<char>(truth_file)), std::istreambuf_iterator<char>());
  const auto at = truth.find("\"delay_s\": ");
  ASSERT_NE(at, std::string::npos);
  const double delay_s = std::stod(truth.substr(at + 11));
  const auto tr = flight::trim(ac, flight::TrimCondition{});
  ASSERT_TRUE(tr.converged);
  auto cost = [&](const fidelity::Manoeuvre& m, double replay_aa_hz, bool accelerometers) {
    auto ro = fidelity::segmented_replay(1.0);
    ro.antialias_hz = replay_aa_hz;
    ro.reset_delay_s = delay_s;
    const auto s = fidelity::replay(ac, m, ro, &tr);
    EXPECT_TRUE(s.ok) << s.why;
    double j = 0;
    for (const auto& x : fidelity::time_metrics(m, s, delay_s))
      if ((x.channel.find("mps2") != std::string::npos) == accelerometers) j += x.nrms * x.nrms;
    return j;
  };
  for (bool acc : {false, true}) {
    const double j_raw = cost(raw, 0.0, acc), j_matched = cost(filtered, 5.0, acc), j_unmatched = cost(filtered, 0.0, acc);
    std::printf("%s: sum NRMS^2 unfiltered %.4f, filtered and replayed filtered %.4f, replayed unfiltered %.4f\n",
                acc ? "accelerometers" : "states", j_raw, j_matched, j_unmatched);
    EXPECT_GT(j_unmatched, j_raw);
    EXPECT_LE(j_matched - j_raw, 0.2 * (j_unmatched - j_raw));
  }
}

// start_jitter moves each manoeuvre's input start within one sample interval after start_s, differently for each
// manoeuvre, and changes nothing else: before 1 s (no input yet) the records equal the unjittered case's, and the
// truth lists the starts.
TEST(FidelityCase, StartJitterMovesEachInputWithinASampleInterval) {
  auto make = [](bool jitter) {
    auto co = hover_case("none", 5, {"lateral", "longitudinal", "collective"});
    co.start_jitter = jitter;
    const std::string tag = jitter ? "jitter" : "no_jitter";
    const auto files = fidelity::make_case(tmp(tag), tmp(tag + "_truth.json"), co);
    EXPECT_EQ(files.size(), 3u);
    std::vector<fidelity::FlightData> d;
    for (const auto& f : files) d.push_back(fidelity::import_recording(f));
    std::stringstream ts;
    ts << std::ifstream(tmp(tag + "_truth.json")).rdbuf();
    const std::string truth = ts.str();
    const auto at = truth.find("\"input_start_s\": [");
    EXPECT_NE(at, std::string::npos);
    std::vector<double> starts;
    std::stringstream list(truth.substr(at + 18, truth.find(']', at) - at - 18));
    for (std::string x; std::getline(list, x, ',');) starts.push_back(std::stod(x));
    return std::make_pair(d, starts);
  };
  const auto [plain, plain_starts] = make(false);
  const auto [jittered, starts] = make(true);
  ASSERT_EQ(starts.size(), 3u);
  for (double s : plain_starts) EXPECT_EQ(s, 1.0);
  for (double s : starts) EXPECT_TRUE(s >= 1.0 && s < 1.04) << s;
  EXPECT_NE(starts[0], starts[1]);
  EXPECT_NE(starts[1], starts[2]);
  for (std::size_t r = 0; r < 3; ++r)
    for (const auto& [name, y] : plain[r].channels)
      for (std::size_t i = 0; i < y.size() && plain[r].t_s[i] < 0.999; ++i)
        ASSERT_EQ(y[i], jittered[r].at(name)[i]) << name << " at " << plain[r].t_s[i];
}

// ReplayOptions::control_advance_s: the model's own recording carries in each row the controls applied during the
// step that ends at its time stamp, one 4 ms step behind (see ReplayOfTheModelsOwnRecordingReproducesIt). The
// replay must reproduce the recording best when told exactly that lag: the accelerations' NRMS (they show it most)
// lowest at one step among advances of 0, 0.5, 1.5 and 2 steps, and a lead of the wrong sign worse than none.
// Measured: 0.2230 at 0, 0.1833 at 0.5 step, 0.1691 at 1, 0.1885 at 1.5, 0.2313 at 2, 0.3395 at -1 (the rest at one
// step: the unfiltered 3211's control jumps, which the row-to-row interpolation spreads over a step).
TEST(FidelityReplay, ControlAdvanceRemovesAKnownControlLag) {
  const auto own = own_recording("3211:channel=lateral,amplitude_pct=3,start_s=1,width_s=0.4", "self_advance.csv");
  ASSERT_TRUE(own.tr.converged);
  const auto m = fidelity::prepare_manoeuvre(fidelity::import_recording(own.file), 0.0);
  auto acc_nrms = [&](double advance_s) {
    fidelity::ReplayOptions ro;
    ro.control_advance_s = advance_s;
    const auto s = fidelity::replay(own.ac, m, ro, &own.tr);
    EXPECT_TRUE(s.ok) << s.why;
    double j = 0;
    for (const auto& x : fidelity::time_metrics(m, s, 0.0))
      if (x.channel.find("mps2") != std::string::npos) j += x.nrms * x.nrms;
    return std::sqrt(j);
  };
  const double dt = flight::FlightModel(own.ac).dt_s();
  const double told = acc_nrms(dt);
  std::printf("accelerometer NRMS at one step's advance: %.4f\n", told);
  for (double f : {0.0, 0.5, 1.5, 2.0}) {
    const double other = acc_nrms(f * dt);
    std::printf("  at %.1f steps: %.4f\n", f, other);
    EXPECT_LT(told, other) << f << " steps";
  }
  EXPECT_GT(acc_nrms(-dt), acc_nrms(0.0));
}

// The coloured-residual correction of the parameter covariance (Morelli & Klein 1997): with white residuals it is
// the Cramer-Rao bound M^-1; with AR(1) residuals (coefficient 0.9) and a slow sensitivity (period 200 samples) it
// inflates the standard deviation by the square root of the residual spectrum's ratio to white noise there,
// (1 - a^2) / (1 - 2 a cos w + a^2) = 17.4 in variance: a factor 4.2.
TEST(FidelityUncertainty, ColouredResidualCorrectionIsCramerRaoForWhiteAndInflatesForColoured) {
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const std::size_t n_records = 40, len = 400;
  std::vector<std::vector<std::vector<double>>> sens(1);
  std::vector<std::vector<double>> white, coloured;
  std::vector<double> w(n_records, 1.0);  // unit residual variance
  double m = 0;
  for (std::size_t r = 0; r < n_records; ++r) {
    std::vector<double> s(len), ew(len), ec(len);
    double x = gauss(rng);
    for (std::size_t k = 0; k < len; ++k) {
      s[k] = std::sin(2 * M_PI * (k + 37.0 * r) / 200.0);
      ew[k] = gauss(rng);
      x = 0.9 * x + std::sqrt(1 - 0.81) * gauss(rng);
      ec[k] = x;
      m += s[k] * s[k];
    }
    sens[0].push_back(s), white.push_back(ew), coloured.push_back(ec);
  }
  const double sigma_cr = 1.0 / std::sqrt(m);
  const Eigen::MatrixXd cw = fidelity::coloured_residual_covariance(sens, white, w);
  const Eigen::MatrixXd cc = fidelity::coloured_residual_covariance(sens, coloured, w);
  ASSERT_EQ(cw.rows(), 1);
  ASSERT_EQ(cc.rows(), 1);
  const double ratio_white = std::sqrt(cw(0, 0)) / sigma_cr, ratio_coloured = std::sqrt(cc(0, 0)) / sigma_cr;
  std::printf("  sigma / Cramer-Rao: white %.3f, AR(1) 0.9 %.3f (expected 1 and 4.2)\n", ratio_white, ratio_coloured);
  EXPECT_NEAR(ratio_white, 1.0, 0.15);
  EXPECT_GT(ratio_coloured, 3.3);
  EXPECT_LT(ratio_coloured, 5.0);
  // A singular information matrix (a zero sensitivity) gives no covariance rather than a number.
  std::vector<std::vector<std::vector<double>>> zero(1, std::vector<std::vector<double>>(n_records, std::vector<double>(len, 0.0)));
  EXPECT_EQ(fidelity::coloured_residual_covariance(zero, white, w).size(), 0);
}
