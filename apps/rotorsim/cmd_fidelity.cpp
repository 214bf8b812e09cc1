// rotorsim fidelity / fidelity-case: the fidelity tool's commands (docs/fidelity.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli.hpp"
#include "rotorsim/config/node.hpp"
#include "rotorsim/fidelity/fidelity.hpp"

using rotorsim::cli::Args;
using rotorsim::cli::UsageError;
namespace fid = rotorsim::fidelity;

namespace {
const char* kFidelityUsage = R"(usage: rotorsim fidelity --aircraft NAME|FILE --recording rec.csv[,more.csv...] --out DIR [options]
  Replays the recorded controls through the model from its trim, locates the mismatch (time and frequency),
  fits the candidate effects and names the one that earns its place. Writes DIR/report.md and DIR/verdict.json.
  --recording LIST     recordings (project format, or plain CSV with --mapping); a directory means all its rec_*.csv
  --mapping FILE       plain-CSV mapping: header column,channel,unit
  --trim-speed-kt V    trim airspeed of every recording (default: from each recording's initial velocity)
  --height-agl-m H     height above ground for the replay (default 1000: out of ground effect)
  --candidates LIST    e.g. wake_distortion,aero_lag (default: all available)
  --max-evals N        evaluations per candidate (default 14)
  --bic-margin X       BIC drop a candidate must earn over the null model (default 20)
  --segment-s S        multiple-shooting segment: the measured body states are reset every S s (default 1; 0: open loop)
  --reset-fit F        how each reset state is read from the recording: linear (default; a local straight line,
                       noise averaged, fast content read low by its curvature) or quadratic (curvature unbiased)
  --reset-window H     half-width of that fit in samples (default 2.5 linear, 3.5 quadratic; <= 1: interpolated)
  --nuisance-start S   where each physical candidate's mass and inertia scales start: own (default; each
                       nuisance's own fit) or joint (the joint mass+inertia fit)
  --threads N          1 or 2 worker threads (default 2 where the machine has two cores; results identical to 1;
                       test FidelityThreads)
  --no-gust-estimate   do not estimate a constant gust per segment (turbulence left in the residuals)
  --no-reset-error-estimate  do not estimate each segment's initial-state errors (body states, rotor speed, cyclic lag)
  --reset-error-groups N     which initial states to estimate (bits: 1 body states and rotor speed, 2 cyclic lag,
                       4 cyclic flap, 8 inflow; default 3)
  --refine-reset-error-groups N  once an effect with parameters is named, refit its estimate alone with these
                       groups added to the naming's (default 12: cyclic flap and inflow; 0: no refinement)
  --refine-effects LIST  the named effects that get the refinement (default aero_lag; all; none): measured on
                       the board, it helps aero lag and takes part of a rigging error (docs/fidelity.md, Session 25)
  --antialias-hz F     the recording's anti-alias filter: a 4-pole Butterworth low-pass, -3 dB at F Hz, on every
                       response channel before sampling (as fidelity-case --antialias-hz writes); the replay
                       filters the model the same way (default 0: recorded unfiltered)
  --control-advance-ms A  a known lag of the recorded controls behind the responses: the replay applies at t the
                       controls recorded at t + A (default 0)
  --no-refit-switch    evaluate a switch candidate (blade_flex, ground_effect) at the null model's mass and
                       inertia scales instead of refitting them with the switch on
  --no-confirm         no second look at a below-margin candidate (by default it and the null model are refitted
                       with the body-state reset errors dropped, and it is named if it then beats the margin)
  --set KEY=VALUE      baseline model override (repeatable)
)";
const char* kCaseUsage = R"(usage: rotorsim fidelity-case --out DIR --truth FILE [options]
  Makes concealed-effect recordings DIR/rec_*.csv; the truth goes to FILE (keep it outside DIR).
  --aircraft NAME      default ch124
  --effect E           none, delay, wake_distortion, aero_lag, lag_damper, engine, rigging, blade_flex,
                       ground_effect, random (default)
  --seed N             default 1
  --speeds-kt LIST     default 0,60
  --manoeuvres LIST    of doublet,3211,sweep (default 3211)
  --axes LIST          default lateral,longitudinal,collective,pedal
  --sample-hz F        recording rate (default 50)
  --turbulence-mps S   Gauss-Markov gust standard deviation (default 0.3: light turbulence)
  --amplitude-scale K  input amplitudes 3 % cyclic/collective, 4 % pedal, times K (default 1)
  --start-s S          manoeuvre start time, in [0.5, 1.5] s (default 1: every step on a 25 Hz sample instant)
  --height-agl-m H     CG height above the ground of the truth's trim (default 1000; recorded as h_agl_m)
  --start-jitter       each manoeuvre starts at --start-s plus a random fraction of a sample interval (the
                       input's phase against the sample clock: its control reconstruction lag varies)
  --antialias-hz F     data-system anti-alias filter on every response channel before sampling: 4-pole
                       Butterworth, -3 dB at F Hz (default 0: sampled unfiltered, N/rev vibration folds in)
  --set KEY=VALUE      the model the tool will be given (repeatable); the truth is it with the effect on.
                       ground_effect: --set main_rotor.effects.ground_effect=false --height-agl-m 4 (in ground effect)
)";
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, ','))
    if (!x.empty()) out.push_back(x);
  return out;
}
}  // namespace

int cmd_fidelity(int argc, char** argv) {
  Args a(argc, argv, 2,
         {"--aircraft", "--recording", "--mapping", "--trim-speed-kt", "--height-agl-m", "--candidates", "--out",
          "--max-evals", "--bic-margin", "--threads", "--segment-s", "--reset-window", "--reset-fit", "--nuisance-start", "--reset-error-groups", "--refine-reset-error-groups", "--refine-effects", "--antialias-hz", "--control-advance-ms", "--set"},
         {"--help", "--no-gust-estimate", "--no-reset-error-estimate", "--no-confirm", "--no-refit-switch"});
  if (a.flag("--help")) {
    std::cout << kFidelityUsage;
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  fid::FidelityOptions opt;
  opt.aircraft_path = rotorsim::flight::resolve_aircraft_path(a.str("--aircraft"));
  for (const auto& s : a.all("--set")) opt.overrides.push_back(rotorsim::config::parse_override(s));
  if (a.has("--candidates")) opt.candidates = split(a.str("--candidates"));
  opt.replay.height_agl_m = a.num_or("--height-agl-m", 1000.0);
  opt.replay.segment_s = a.num_or("--segment-s", 1.0);
  if (opt.replay.segment_s < 0) throw UsageError("--segment-s must be >= 0 (0: one open-loop replay)");
  opt.replay.antialias_hz = a.num_or("--antialias-hz", 0.0);
  if (!(opt.replay.antialias_hz == 0.0 || (opt.replay.antialias_hz >= 0.5 && opt.replay.antialias_hz <= 100.0)))
    throw UsageError("--antialias-hz must be 0 (none) or in [0.5, 100] Hz");
  opt.replay.control_advance_s = 1e-3 * a.num_or("--control-advance-ms", 0.0);
  if (!(std::abs(opt.replay.control_advance_s) <= 0.1)) throw UsageError("--control-advance-ms must be in [-100, 100]");
  if (a.has("--reset-fit")) {
    const std::string fit = a.str("--reset-fit");
    if (fit != "linear" && fit != "quadratic") throw UsageError("--reset-fit must be linear or quadratic, not '" + fit + "'");
    opt.replay.reset_fit_degree = fit == "linear" ? 1 : 2;
  }
  opt.replay.reset_window_samples =
      a.num_or("--reset-window", opt.replay.reset_fit_degree == 2 ? 3.5 : fid::ReplayOptions{}.reset_window_samples);
  if (!(opt.replay.reset_window_samples >= 0)) throw UsageError("--reset-window must be >= 0 (samples; <= 1: no smoothing)");
  if (a.has("--nuisance-start")) {
    const std::string st = a.str("--nuisance-start");
    if (st != "own" && st != "joint") throw UsageError("--nuisance-start must be own or joint, not '" + st + "'");
    opt.nuisances_from_joint_fit = st == "joint";
  }
  opt.max_evaluations = static_cast<int>(a.num_or("--max-evals", 14));
  opt.bic_margin = a.num_or("--bic-margin", fid::FidelityOptions{}.bic_margin);
  opt.estimate_gusts = !a.flag("--no-gust-estimate");
  opt.estimate_reset_errors = opt.estimate_gusts && !a.flag("--no-reset-error-estimate");
  if (a.has("--reset-error-groups")) {
    const double g = a.num("--reset-error-groups");
    if (!(g >= 0 && g <= 15 && g == std::floor(g))) throw UsageError("--reset-error-groups must be an integer 0..15 (bits: 1 body states and rotor speed, 2 cyclic lag, 4 cyclic flap, 8 inflow)");
    opt.reset_error_groups = static_cast<int>(g);
  }
  if (a.has("--refine-reset-error-groups")) {
    const double g = a.num("--refine-reset-error-groups");
    if (!(g >= 0 && g <= 15 && g == std::floor(g))) throw UsageError("--refine-reset-error-groups must be an integer 0..15 (0: no refinement; bits as --reset-error-groups)");
    opt.refine_reset_error_groups = static_cast<int>(g);
  }
  if (a.has("--refine-effects")) {
    const std::string list = a.str("--refine-effects");
    opt.refine_effects = list == "none" ? std::vector<std::string>{} : split(list);
    const auto lib = fid::candidate_library(opt.aircraft_path, rotorsim::flight::load_aircraft(opt.aircraft_path, opt.overrides));
    for (const auto& e : opt.refine_effects) {
      const bool known = e == "all" || std::any_of(lib.begin(), lib.end(), [&](const fid::Candidate& c) {
                           return c.name == e && !c.nuisance && !c.params.empty();
                         });
      if (!known)
        throw UsageError("--refine-effects: '" + e + "' is not an effect with a parameter (wake_distortion, aero_lag, "
                         "lag_damper, engine, rigging), 'all' or 'none'");
    }
  }
  opt.confirm_below_margin = !a.flag("--no-confirm");
  opt.refit_switch_nuisances = !a.flag("--no-refit-switch");
  // Both cores by default: one recording is how a user runs the tool, and the verdict does not depend on it.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.threads = std::clamp(static_cast<int>(a.num_or("--threads", std::min(cores, 2))), 1, 2);
  std::vector<std::string> files;
  for (const auto& r : split(a.str("--recording"))) {
    if (std::filesystem::is_directory(r)) {
      std::vector<std::string> in_dir;
      for (const auto& e : std::filesystem::directory_iterator(r))
        if (e.path().filename().string().rfind("rec_", 0) == 0 && e.path().extension() == ".csv") in_dir.push_back(e.path().string());
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else {
      files.push_back(r);
    }
  }
  if (files.empty()) throw UsageError("--recording names no recording");
  std::vector<fid::Manoeuvre> ms;
  const double speed = a.num_or("--trim-speed-kt", -1.0);
  for (const auto& f : files) {
    fid::FlightData d = a.has("--mapping") ? fid::import_mapped_csv(f, a.str("--mapping")) : fid::import_recording(f);
    try {
      ms.push_back(fid::prepare_manoeuvre(std::move(d), speed));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  const fid::Verdict v = fid::run_fidelity(ms, opt);
  const std::string out = a.str("--out");
  fid::write_report(out, ms, v, opt);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& s : v.summary) std::printf("%s\n", s.c_str());
  std::printf("%zu recording(s) in %.1f s -> %s/report.md, %s/verdict.json\n", ms.size(), secs, out.c_str(), out.c_str());
  return 0;
}

int cmd_fidelity_case(int argc, char** argv) {
  Args a(argc, argv, 2, {"--out", "--truth", "--aircraft", "--effect", "--seed", "--speeds-kt", "--manoeuvres", "--axes", "--sample-hz",
          "--turbulence-mps", "--amplitude-scale", "--start-s", "--height-agl-m", "--antialias-hz", "--set"}, {"--help", "--start-jitter"});
  if (a.flag("--help")) {
    std::cout << kCaseUsage;
    return 0;
  }
  fid::CaseOptions o;
  o.aircraft = a.str_or("--aircraft", o.aircraft);
  o.effect = a.str_or("--effect", o.effect);
  o.seed = static_cast<unsigned>(a.num_or("--seed", 1));
  if (a.has("--speeds-kt")) o.speeds_kt = a.num_list("--speeds-kt");
  if (a.has("--manoeuvres")) o.manoeuvres = split(a.str("--manoeuvres"));
  if (a.has("--axes")) o.axes = split(a.str("--axes"));
  o.sample_hz = a.num_or("--sample-hz", o.sample_hz);
  o.turbulence_mps = a.num_or("--turbulence-mps", o.turbulence_mps);
  o.amplitude_scale = a.num_or("--amplitude-scale", o.amplitude_scale);
  o.height_agl_m = a.num_or("--height-agl-m", o.height_agl_m);
  o.start_s = a.num_or("--start-s", o.start_s);
  o.antialias_hz = a.num_or("--antialias-hz", o.antialias_hz);
  o.start_jitter = a.flag("--start-jitter");
  if (!(o.antialias_hz == 0.0 || (o.antialias_hz >= 0.5 && o.antialias_hz <= 100.0)))
    throw UsageError("--antialias-hz must be 0 (none) or in [0.5, 100] Hz");
  for (const auto& s : a.all("--set")) o.overrides.push_back(rotorsim::config::parse_override(s));
  if (!(o.height_agl_m >= 0.0 && o.height_agl_m <= 20000.0)) throw UsageError("--height-agl-m must be in [0, 20000]");
  if (!(o.amplitude_scale > 0.0 && o.amplitude_scale <= 5.0)) throw UsageError("--amplitude-scale must be in (0, 5]");
  if (!(o.start_s >= 0.5 && o.start_s <= 1.5)) throw UsageError("--start-s must be in [0.5, 1.5]");
  if (!(o.sample_hz >= 5.0 && o.sample_hz <= 250.0)) throw UsageError("--sample-hz must be in [5, 250]");
  if (!(o.turbulence_mps >= 0.0 && o.turbulence_mps <= 3.0)) throw UsageError("--turbulence-mps must be in [0, 3]");
  const std::string out = a.str("--out"), truth = a.str("--truth");
  if (std::filesystem::weakly_canonical(truth).parent_path() == std::filesystem::weakly_canonical(out))
    throw UsageError("--truth must not be inside --out (the tool must never read it)");
  std::vector<std::string> files;
  try {
    files = fid::make_case(out, truth, o);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::printf("wrote %zu recordings to %s, truth to %s\n", files.size(), out.c_str(), truth.c_str());
  return 0;
}
