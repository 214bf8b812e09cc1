// Reduced blind set (label `fidelity`): concealed-effect recordings made by fidelity::make_case with a fixed seed,
// scored against the criteria. The tool (run_fidelity) sees only the recordings; the test alone reads the
// truth file. CI variant of a case: hover, one 3211 per axis (6 s), recordings at 25 Hz, 10 evaluations
// per candidate, every candidate in the library, light turbulence as in the full scoreboard.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "rotorsim/fidelity/fidelity.hpp"

using namespace rotorsim;

namespace {

struct Truth {
  std::string effect, parameter;
  double value = 0, delay_s = 0;
};

// Reads the few fields of the truth file (written by make_case) that the scoring needs.
Truth read_truth(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string s = ss.str();
  Truth t;
  std::smatch m;
  if (std::regex_search(s, m, std::regex("\"effect\": \"([a-z_]+)\""))) t.effect = m[1];
  if (std::regex_search(s, m, std::regex("\"parameter\": \\{\"([a-z_]+)\": ([-0-9.eE+]+)\\}")))
    t.parameter = m[1], t.value = std::stod(m[2]);
  if (std::regex_search(s, m, std::regex("\"delay_s\": ([-0-9.eE+]+)"))) t.delay_s = std::stod(m[1]);
  return t;
}

struct Scored {
  Truth truth;
  fidelity::Verdict verdict;
  double seconds = 0;
  const fidelity::CandidateFit* fit(const std::string& name) const {
    for (const auto& f : verdict.fits)
      if (f.candidate.name == name) return &f;
    return nullptr;
  }
};

fidelity::CaseOptions ci_case(const std::string& effect, unsigned seed) {
  fidelity::CaseOptions o;
  o.effect = effect;
  o.seed = seed;
  o.speeds_kt = {0.0};
  o.manoeuvres = {"3211"};
  o.sample_hz = 25.0;  // the rate the BIC margin was calibrated at (docs/fidelity.md: at 50 Hz it does not hold)
  o.amplitude_scale = 2.0;  // the scoreboard's design of record (docs/fidelity.md, "Control amplitude x2")
  // Each input starts a random fraction of a sample interval late, as a pilot's inputs fall against a data system's
  // clock; with every step on a sample instant the control reconstruction errs alike in every manoeuvre and fresh
  // null cases named blade flex (docs/fidelity.md, "The input's phase against the sample clock").
  o.start_jitter = true;
  if (effect == "ground_effect") {
    // The tool is given a model without ground effect, and the case is flown in it (hub about 0.6 R above the ground).
    o.overrides = {{"main_rotor.effects.ground_effect", "false"}};
    o.height_agl_m = 4.0;
  }
  return o;
}

Scored run_blind(const fidelity::CaseOptions& co, int threads = 1, std::vector<std::string> candidates = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto root = std::filesystem::temp_directory_path() /
                    ("rotorsim_fidelity_blind_" + co.aircraft + "_" + co.effect + "_" + std::to_string(co.seed) + "_" + std::to_string(threads));
  std::filesystem::remove_all(root);
  const std::string truth_path = (root / "truth.json").string();
  const auto files = fidelity::make_case((root / "rec").string(), truth_path, co);
  std::vector<fidelity::Manoeuvre> ms;
  for (const auto& f : files) ms.push_back(fidelity::prepare_manoeuvre(fidelity::import_recording(f), -1.0));
  fidelity::FidelityOptions opt;
  opt.aircraft_path = flight::resolve_aircraft_path(co.aircraft);
  opt.overrides = co.overrides;  // the model the user gives the tool (its --set values), not the truth
  opt.max_evaluations = 10;
  opt.threads = threads;
  opt.candidates = candidates;
  Scored s;
  s.verdict = fidelity::run_fidelity(ms, opt);
  s.truth = read_truth(truth_path);  // read only after the tool has given its verdict
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("case %s %s seed %u: %.1f s; truth %s %s = %.4g, delay %.1f ms\n", co.aircraft.c_str(), co.effect.c_str(), co.seed, s.seconds,
              s.truth.effect.c_str(), s.truth.parameter.c_str(), s.truth.value, s.truth.delay_s * 1e3);
  std::printf("  named: %s; delay %.1f ms; cost %.4g -> %.4g\n",
              s.verdict.named.empty() ? "(no new physics)" : s.verdict.named.front().c_str(), s.verdict.delay_s * 1e3,
              s.verdict.cost_before, s.verdict.cost_after);
  // "Below the margin" is reported exactly when nothing is named and the best physical candidate still lowers the
  // BIC below the null model's (the baseline or its best nuisance fit), by its gain, which is short of the margin.
  // Such a candidate, and only such, gets the confirmation (refitted with the body-state reset errors dropped); it
  // is named exactly when the confirmation's gain beats the margin, and then below_margin is empty.
  double null_bic = s.verdict.baseline.bic, best_bic = INFINITY;
  std::string best_name;
  for (const auto& f : s.verdict.fits)
    if (f.fitted && f.candidate.nuisance) null_bic = std::min(null_bic, f.bic);
    else if (f.fitted && f.bic < best_bic) best_bic = f.bic, best_name = f.candidate.name;
  if (s.verdict.confirmation.named) EXPECT_TRUE(std::isfinite(s.verdict.null_bic));  // the confirmation's null model
  else EXPECT_EQ(s.verdict.null_bic, null_bic);  // the null model is the lowest-BIC of the baseline and the nuisance fits
  const auto& conf = s.verdict.confirmation;
  if (best_bic < null_bic - opt.bic_margin || !(best_bic < null_bic)) {  // named at once, or no gain at all
    EXPECT_TRUE(s.verdict.below_margin.empty()) << s.verdict.below_margin;
    EXPECT_TRUE(conf.candidate.empty()) << conf.candidate;
  } else {
    EXPECT_EQ(conf.candidate, best_name);
    EXPECT_NEAR(conf.first_bic_gain, null_bic - best_bic, 1e-6);
    EXPECT_LT(conf.first_bic_gain, opt.bic_margin);
    EXPECT_EQ(conf.reset_error_groups, opt.reset_error_groups & ~1);
    EXPECT_EQ(conf.named, conf.bic_gain > opt.bic_margin) << conf.bic_gain;
    std::printf("  below the margin: %s, BIC gain %.1f; confirmation gain %.1f: %s\n", best_name.c_str(),
                conf.first_bic_gain, conf.bic_gain, conf.named ? "named" : "not named");
    if (conf.named) {
      EXPECT_EQ(s.verdict.named, std::vector<std::string>{best_name});
      EXPECT_TRUE(s.verdict.below_margin.empty()) << s.verdict.below_margin;
    } else {
      EXPECT_TRUE(s.verdict.named.empty());
      EXPECT_EQ(s.verdict.below_margin, best_name);
      EXPECT_NEAR(s.verdict.below_margin_gain, null_bic - best_bic, 1e-6);
    }
  }
  for (const auto& f : s.verdict.fits)
    if (f.fitted)
      std::printf("  %-16s %s = %-8.4g cost %.5g (%+.2f %%) BIC %.1f (baseline %.1f)\n", f.candidate.name.c_str(),
                  f.candidate.params.empty() ? "switch" : f.candidate.params[0].name.c_str(),
                  f.values.empty() ? 0.0 : f.values[0], f.cost, f.cost_reduction_pct, f.bic, s.verdict.baseline.bic);
  return s;
}

// The bound on the main parameter: aero lag 3 deg, k_re 0.2, otherwise 15 % of the true value.
double bound_for(const Truth& t) {
  if (t.effect == "aero_lag") return 3.0;
  if (t.effect == "wake_distortion") return 0.2;
  return 0.15 * std::abs(t.value);
}

// The two criteria for an effect case. `named_holds` / `parameter_holds` say which of them this build
// meets on this seed (measured, docs/fidelity.md "Blind set"): a criterion that holds is asserted; one that does
// not is printed as KNOWN FAILING with its numbers and must not be loosened. Every effect case also asserts what
// the tool does show: every available candidate was fitted, and the concealed effect's own fit lowers the cost
// (the effect is visible in the data). A criterion that starts to hold is reported too, so the flags get updated.
void score_effect_case(const Scored& s, bool named_holds, bool parameter_holds, bool visible_holds = true) {
  ASSERT_FALSE(s.truth.effect.empty());
  for (const auto& f : s.verdict.fits)
    if (f.candidate.available) {
      EXPECT_TRUE(f.fitted) << f.candidate.name << ": " << f.note;
    }
  const auto* f = s.fit(s.truth.effect);
  ASSERT_NE(f, nullptr);
  ASSERT_TRUE(f->fitted);
  const bool visible = f->cost_reduction_pct > 0.0;
  if (visible_holds) {
    EXPECT_TRUE(visible) << "the concealed " << s.truth.effect << " does not lower the cost";
  } else {
    std::printf("KNOWN FAILING (visible): the concealed %s's own fit changes the cost by %+.2f %%%s\n",
                s.truth.effect.c_str(), f->cost_reduction_pct, visible ? " -- now holds: set visible_holds" : "");
  }
  const bool named = s.verdict.named.size() == 1 && s.verdict.named.front() == s.truth.effect;
  if (s.truth.parameter.empty()) {  // a switch (blade_flex): no parameter to estimate
    EXPECT_FALSE(parameter_holds) << "a switch has no parameter criterion";
    EXPECT_TRUE(f->values.empty());
  }
  // A named effect with a parameter that the defaults refine (refine_effects: aero lag) is refitted alone with the
  // cyclic flap and inflow reset errors added to the naming's, and the verdict reports that estimate; any other
  // named effect keeps the naming's estimate.
  const auto& ref = s.verdict.refinement;
  const std::vector<std::string> refined_effects = fidelity::FidelityOptions{}.refine_effects;
  const bool refined_by_default =
      std::find(refined_effects.begin(), refined_effects.end(), s.truth.effect) != refined_effects.end();
  if (named && !s.truth.parameter.empty() && refined_by_default) {
    EXPECT_EQ(ref.candidate, s.truth.effect);
    EXPECT_EQ(ref.reset_error_groups, ref.naming_reset_error_groups | fidelity::FidelityOptions{}.refine_reset_error_groups);
    EXPECT_EQ(ref.naming_reset_error_groups,
              s.verdict.confirmation.named ? s.verdict.confirmation.reset_error_groups : fidelity::FidelityOptions{}.reset_error_groups);
    EXPECT_TRUE(ref.fit.fitted);
    EXPECT_EQ(fidelity::reported_fit(s.verdict, s.truth.effect), &ref.fit);
    std::printf("  refined: %s %.4g (naming %.4g), groups %d -> %d\n", s.truth.parameter.c_str(),
                ref.fit.values.empty() ? NAN : ref.fit.values[0], ref.naming_fit.values.empty() ? NAN : ref.naming_fit.values[0],
                ref.naming_reset_error_groups, ref.reset_error_groups);
  } else if (s.verdict.named.empty() || s.truth.parameter.empty() || !refined_by_default) {
    EXPECT_NE(ref.candidate, s.truth.effect);  // nothing named, a switch, or not refined by default
  }
  // The estimate the verdict reports (the refinement's, the confirmation's, or the ranked fit's).
  if (named) f = fidelity::reported_fit(s.verdict, s.truth.effect);
  ASSERT_NE(f, nullptr);
  const bool parameter = f->values.size() == 1 && std::abs(f->values[0] - s.truth.value) <= bound_for(s.truth);
  // A named effect's joint Cramer-Rao sigma (delay and nuisances free too) is finite and never below the
  // parameter-alone sigma (a diagonal element of an inverse Fisher matrix bounds 1 / the Fisher diagonal).
  if (named && !f->values.empty()) {
    ASSERT_EQ(f->sigma_joint.size(), 1u);
    ASSERT_EQ(f->sigma.size(), 1u);
    EXPECT_TRUE(std::isfinite(f->sigma_joint[0]));
    EXPECT_GE(f->sigma_joint[0], f->sigma[0] * (1 - 1e-9));
    EXPECT_TRUE(f->correlation_joint.count("delay_s"));
    for (const auto& [who, r] : f->correlation_joint) EXPECT_LE(std::abs(r), 1.0 + 1e-9) << who;
    std::printf("  %s sigma %.4g alone, %.4g with the delay and nuisances free; correlation with the delay %.2f\n",
                s.truth.parameter.c_str(), f->sigma[0], f->sigma_joint[0], f->correlation_joint.at("delay_s"));
  }
  const std::string who = s.verdict.named.empty() ? "no new physics" : s.verdict.named.front();
  if (named_holds) {
    EXPECT_TRUE(named) << "concealed " << s.truth.effect << ", named " << who;
  }
  if (parameter_holds) {
    EXPECT_TRUE(parameter) << s.truth.parameter << " " << (f->values.empty() ? NAN : f->values[0]) << " vs true "
                           << s.truth.value << ", bound " << bound_for(s.truth);
  }
  if (!named_holds)
    std::printf("KNOWN FAILING (named): concealed %s, named %s%s\n", s.truth.effect.c_str(), who.c_str(),
                named ? " -- now holds: set named_holds" : "");
  if (!parameter_holds && !s.truth.parameter.empty())
    std::printf("KNOWN FAILING (parameter): %s %.4g vs true %.4g, bound %.3g%s\n", s.truth.parameter.c_str(),
                f->values.empty() ? NAN : f->values[0], s.truth.value, bound_for(s.truth),
                parameter ? " -- now holds: set parameter_holds" : "");
}

}  // namespace

TEST(FidelityBlind, NullCaseClaimsNoNewPhysics) {
  const Scored s = run_blind(ci_case("none", 101));
  EXPECT_EQ(s.truth.effect, "none");
  EXPECT_TRUE(s.verdict.named.empty()) << "false physics: " << s.verdict.named.front();
  EXPECT_NEAR(s.verdict.delay_s, s.truth.delay_s, 0.010);
}

TEST(FidelityBlind, PureDelayIsAttributedToDelay) {
  const Scored s = run_blind(ci_case("delay", 102));
  EXPECT_EQ(s.truth.effect, "delay");
  EXPECT_TRUE(s.verdict.named.empty()) << "delay blamed on physics: " << s.verdict.named.front();
  EXPECT_NEAR(s.verdict.delay_s, s.truth.delay_s, 0.010);
}

// Measured at control amplitude x2 with start jitter (docs/fidelity.md, "Blind set in ctest"): wake distortion
// named, k_re 1.151 vs true 1.193; aero lag named, 38.80 vs 40.00 deg; lag damper named, 0.500 vs 0.532; engine
// named, 22.97 vs 23.49 rad/s; rigging named, -7.70 vs -8.40 deg; ground effect (flown at 4 m, the tool's model
// without it) named, a BIC gain of 287 over the mass nuisance. Blade flex: not named and not visible: its own fit
// changes the cost by -0.14 % and its BIC gain is 3.6 (confirmed 3.1), short of the margin of 20 (flexible blades
// of the stiff CH-124 barely show in hover 3211s).
TEST(FidelityBlind, WakeDistortion) { score_effect_case(run_blind(ci_case("wake_distortion", 103)), true, true); }
TEST(FidelityBlind, AeroLag) { score_effect_case(run_blind(ci_case("aero_lag", 104)), true, true); }
TEST(FidelityBlind, LagDamper) { score_effect_case(run_blind(ci_case("lag_damper", 105)), true, true); }
TEST(FidelityBlind, Engine) { score_effect_case(run_blind(ci_case("engine", 106)), true, true); }
TEST(FidelityBlind, Rigging) { score_effect_case(run_blind(ci_case("rigging", 107)), true, true); }
TEST(FidelityBlind, BladeFlex) { score_effect_case(run_blind(ci_case("blade_flex", 108)), false, false, false); }
// The same concealed switch on the Bell 206, whose softer blades (first elastic flap mode 1.72/rev, symmetric,
// against the CH-124's 6.37/rev) show in the attitudes: measured on this seed, named with a BIC gain of 1534 at x2
// with start jitter (1581 without, 1452 at x1, 217 there with the accelerometer columns removed). Hover and 60 kt: in hover alone the flexible model fits the
// accelerometers worse than the rigid one (docs/fidelity.md, "Hover alone on the Bell 206").
TEST(FidelityBlind, BladeFlexBell206) {
  auto co = ci_case("blade_flex", 108);
  co.aircraft = "bell206";
  co.speeds_kt = {0.0, 60.0};
  score_effect_case(run_blind(co), true, false);
}
TEST(FidelityBlind, GroundEffect) { score_effect_case(run_blind(ci_case("ground_effect", 109)), true, false); }

// Worker threads (each its own FlightModel) reproduce the single-threaded fit exactly.
TEST(FidelityThreads, TwoThreadsGiveTheSameVerdict) {
  auto co = ci_case("rigging", 7);
  co.axes = {"lateral", "longitudinal"};
  const Scored a = run_blind(co, 1, {"ground_effect", "rigging"});
  const Scored b = run_blind(co, 2, {"ground_effect", "rigging"});
  EXPECT_EQ(a.verdict.cost_before, b.verdict.cost_before);
  EXPECT_EQ(a.verdict.cost_after, b.verdict.cost_after);
  EXPECT_EQ(a.verdict.named, b.verdict.named);
  ASSERT_EQ(a.verdict.fits.size(), b.verdict.fits.size());
  for (std::size_t i = 0; i < a.verdict.fits.size(); ++i) EXPECT_EQ(a.verdict.fits[i].values, b.verdict.fits[i].values);
}
