#pragma once
// Fidelity tool (docs/fidelity.md): import a recording, align it and estimate sensor biases, replay the
// recorded controls through the model from its trim, measure the mismatch in time and frequency (CIFER-style
// frequency responses with coherence and the cost J), then fit candidate effects by output error and name the
// one that earns its place (BIC), with Cramer-Rao uncertainty and the correlation between candidates.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "rotorsim/flight/aircraft.hpp"
#include "rotorsim/math/lti.hpp"
#include "rotorsim/flight/trim.hpp"

namespace rotorsim::fidelity {

// ---------------------------------------------------------------- import
/// A recording in memory, channels named as in docs/recording-format.md (unit in the suffix).
struct FlightData {
  std::string file;
  std::vector<double> t_s;
  std::map<std::string, std::vector<double>> channels;
  bool has(const std::string& name) const { return channels.count(name) != 0; }
  const std::vector<double>& at(const std::string& name) const;  // throws std::out_of_range naming the channel
};
/// Reads the project's recording format (any subset of channels, any sample rate).
FlightData import_recording(const std::string& path);
/// Reads a plain CSV through a mapping file: header `column,channel,unit`, one row per imported column, e.g.
/// `RollRate,p_radps,deg/s`. Units: s ms rad deg rad/s deg/s m/s kt ft/s m/s2 g ft/s2 m ft pct frac rpm.
/// Values are converted to the unit of the channel's suffix. Throws config::ConfigError.
FlightData import_mapped_csv(const std::string& csv_path, const std::string& mapping_path);
/// Factor and offset taking `unit` to the unit implied by `channel`'s suffix (throws std::invalid_argument).
std::pair<double, double> unit_conversion(const std::string& unit, const std::string& channel);

// ---------------------------------------------------------------- spectra
struct FrequencyResponse {
  std::vector<double> omega_radps, mag_db, phase_deg, coherence;
};
/// Welch estimate on a log grid: Hann windows of `window_s`, 50 % overlap, direct DFT at each frequency.
FrequencyResponse frequency_response(const std::vector<double>& t_s, const std::vector<double>& x,
                                     const std::vector<double>& y, double window_s, double omega_min_radps,
                                     double omega_max_radps, int points);
/// Tischler's cost J (Wg = 1, Wp = 0.01745, W_gamma = [1.58(1-exp(-g^2))]^2, scaled 20/n) between a reference
/// (recording) and a model response over the points where the reference coherence >= min_coherence.
/// Returns -1 if fewer than 3 points are coherent.
double cifer_cost(const FrequencyResponse& ref, const FrequencyResponse& model, double min_coherence = 0.6);

// ---------------------------------------------------------------- replay
/// One recorded manoeuvre prepared for replay.
struct Manoeuvre {
  FlightData data;
  double trim_speed_kt = 0.0;
  double height_agl_m = -1.0;              ///< quiet-window mean of a recorded h_agl_m to 0.5 m (< 0: not recorded)
  std::vector<std::string> outputs;        ///< compared channels present in the recording
  std::vector<std::string> inputs;         ///< control channels present
  std::string excited_input;               ///< the control with the largest increment ("" if none)
  double quiet_end_s = 0.0;                ///< end of the pre-manoeuvre window (bias estimate)
  std::map<std::string, double> quiet_mean; ///< recorded mean over the quiet window
  std::map<std::string, double> noise_sd;  ///< noise floor from first differences
  std::map<std::string, double> scale;     ///< RMS of the recorded perturbation (residual normalisation)
};
Manoeuvre prepare_manoeuvre(FlightData data, double trim_speed_kt /* < 0: from the recording */);

// ---------------------------------------------------------------- data system
/// The flight-test data system's anti-alias filter on one response channel: a 4-pole Butterworth low-pass (two
/// second-order sections, damping cos(3 pi / 8) and cos(pi / 8)), run at the model's step before the channel is
/// sampled. fidelity-case applies it to the truth and the replay applies the same filter to the model, so the
/// rotor's N/rev vibration is removed before it can fold into the recorded band (the Bell 206's 2/rev, 13.13 Hz,
/// folds to 11.87 Hz at 25 Hz; the CH-124's model hardly vibrates: docs/fidelity.md). States [y1, y1'/wc, y2, y2'/wc], so a constant input c is the state [c 0 c 0].
class AntiAliasFilter {
 public:
  AntiAliasFilter() = default;
  AntiAliasFilter(double cutoff_hz, double dt_s);
  /// Steady state at input y (as if y had been held for ever).
  void start(double y) { f_.set_state(math::DiscreteLti<4>::Vec(y, 0.0, y, 0.0)); }
  /// As if the whole input history had been dy higher (linearity and unit DC gain): a multiple-shooting reset
  /// moves the model's output by dy without the data system having seen a step.
  void shift(double dy) { f_.set_state(f_.state() + math::DiscreteLti<4>::Vec(dy, 0.0, dy, 0.0)); }
  /// One step with input y held over it; the filtered output at the step's end.
  double step(double y) {
    f_.step(y);
    return f_.state()[2];
  }
  /// The filter's low-frequency delay: its group delay at DC, 2 (zeta_1 + zeta_2) / wc, plus the half step of
  /// the held input. Well inside the pass band the filter is this delay to within a few per cent.
  static double low_frequency_delay_s(double cutoff_hz, double dt_s);

 private:
  math::DiscreteLti<4> f_;
};

/// Simulated outputs at the model's own steps (for interpolation with a delay).
struct SimRun {
  bool ok = false;
  std::string why;
  std::vector<double> t_s;
  std::map<std::string, std::vector<double>> channels;
  std::map<std::string, double> trim_value;
  /// Multiple shooting: segment j >= 1 owns the recorded samples from segment_rec_start_s[j-1] (recording time)
  /// and its outputs start at index segment_begin[j-1] of t_s. Empty for one open-loop run.
  std::vector<std::size_t> segment_begin;
  std::vector<double> segment_rec_start_s;
};
struct ReplayOptions {
  double height_agl_m = 1000.0;  ///< used where the recording has no h_agl_m (radar altimeter)
  double altitude_m = 0.0;
  /// Multiple shooting: every segment_s the body states that the recording measures (u v w, p q r, phi theta,
  /// rotor speed) are reset to the recorded values, so turbulence and an unstable hover cannot accumulate a
  /// drift the model has no way to reproduce; the residual then measures the response within each segment.
  /// 0: one open-loop replay from the trim.
  double segment_s = 0.0;
  /// The output delay: the segment owning the samples from T is reset at model time T - reset_delay_s to the
  /// state recorded at T (compare with sim_perturbation at the same delay).
  double reset_delay_s = 0.0;
  /// Half-width, in sample intervals, of the local straight-line fit that reads each reset state from the
  /// recording (see reset_value). Wider averages the sensor noise down, but the fit's intercept is biased by the
  /// signal's curvature, h^2 y'' / 14: at 25 Hz and 2.5 samples a 2.6 Hz oscillation (the CH-124's regressing lag
  /// mode) is read about 18 % small at every reset. <= 1: the recorded value interpolated, no smoothing.
  double reset_window_samples = 2.5;
  /// 1: straight line (the default); 2: local quadratic, which reads a curvature unbiased (over 3.5 samples it
  /// reads the 2.6 Hz oscillation 3 % low with 20 % more noise than the straight line over 2.5).
  int reset_fit_degree = 1;
  /// A steady wind added to the trim's (earth frame, NED, m/s) after the trim, so the trim is unchanged: the
  /// replay's sensitivity to a gust (see the gust projection in run_fidelity).
  Eigen::Vector3d gust_e_mps = Eigen::Vector3d::Zero();
  /// Added to the reset states (u v w in m/s, p q r in rad/s, phi theta in rad, rotor speed in rad/s; then, on an
  /// articulated rotor, the cyclic lag gamma_1c, gamma_1s in rad and their rates in rad/s, as gamma_i +=
  /// c cos(psi_i) + s sin(psi_i) on the model's own lag states) at the resets of the segments whose index has
  /// parity reset_offset_parity (segment 0 runs from the trim; -1: every reset): the replay's sensitivity to an
  /// error in a reset state (see the reset-error projection in run_fidelity). Alternate segments, so that a
  /// segment's sensitivity is not mixed with the rotor states its predecessor's perturbed run hands over.
  /// Slots 13-16: the cyclic flap beta_1c, beta_1s (rad) and rates likewise; 17-19: the Pitt-Peters V0, V1, V2 (m/s).
  std::array<double, 20> reset_offset{};
  int reset_offset_parity = -1;
  /// The recording's anti-alias filter (AntiAliasFilter, -3 dB at this frequency; 0: the recording was sampled
  /// unfiltered). The replay filters the model's outputs the same way, and reads each reset state from the
  /// recording later by the filter's low-frequency delay.
  double antialias_hz = 0.0;
  /// A known lag of the recorded controls behind the responses' time base (s): the replay applies at recording
  /// time t the controls recorded at t + control_advance_s. E.g. 2.64 ms for fidelity-case's 3211s, whose steps
  /// all fall on 25 Hz sample instants, so the linear reconstruction of the sampled controls lags the true input
  /// (docs/fidelity.md, "The short delay").
  double control_advance_s = 0.0;
};
/// The fidelity fit's default: 1 s multiple-shooting segments (long enough for the initial on- and off-axis
/// response to a control input to develop, short enough that 0.3 m/s turbulence does not dominate it).
inline ReplayOptions segmented_replay(double segment_s = 1.0) {
  ReplayOptions r;
  r.segment_s = segment_s;
  return r;
}
/// Replays the recorded control increments (from the quiet-window mean) on the model's trim controls.
SimRun replay(const flight::AircraftParams& aircraft, const Manoeuvre& m, const ReplayOptions& opt,
              const flight::TrimResult* trim_result = nullptr);
/// A recorded state at time tq for a reset: the intercept of a straight line (degree 1) or a parabola (degree 2)
/// fitted to (t, y) with biweight weights (1 - (dt/h)^2)^2 over |dt| < h, h = window_samples sample intervals
/// (continuous in tq, so a delay search sees a smooth likelihood). The line reads a ramp unbiased and a curvature
/// y'' low by y'' h^2 / 14; the parabola reads a curvature unbiased. window_samples <= 1, or fewer than 3 samples
/// in the window: linear interpolation; a parabola with fewer than 4: the straight line.
double reset_value(const std::vector<double>& t, const std::vector<double>& y, double tq, double window_samples,
                   int degree = 1);
/// Simulated perturbation at the recording's times shifted by delay_s (sim value at t - delay).
std::vector<double> sim_perturbation(const SimRun& s, const Manoeuvre& m, const std::string& ch, double delay_s);
/// Recorded perturbation (recording minus its quiet-window mean: the bias and trim offset removed).
std::vector<double> rec_perturbation(const Manoeuvre& m, const std::string& ch);

// ---------------------------------------------------------------- metrics
struct ChannelMetrics {
  std::string manoeuvre, channel;
  bool on_axis = false;
  double rms = 0, nrms = 0, theil = 0, noise_floor = 0;
  double departs_s = -1;             ///< first time the smoothed error exceeds 3x the noise floor (-1: never)
  double worst_from_s = 0, worst_to_s = 0;  ///< 2 s window with the largest error energy
};
struct PairResponse {
  std::string manoeuvre, input, output;
  bool on_axis = false;
  FrequencyResponse rec, sim;
  double cost_j = -1;
  double band_lo_radps = 0, band_hi_radps = 0;  ///< coherent band where |error| > 1 dB or 10 deg (0: none)
};
bool on_axis(const std::string& input, const std::string& output);
std::vector<ChannelMetrics> time_metrics(const Manoeuvre& m, const SimRun& s, double delay_s);
std::vector<PairResponse> pair_responses(const Manoeuvre& m, const SimRun& s, double delay_s);

// ---------------------------------------------------------------- candidates and fit
struct CandidateParam {
  std::string name;       ///< e.g. "k_re", "phase_deg", "scale"
  double lo, hi, off;     ///< bounds and the value equivalent to "effect absent"
  /// Searched in ln(value): a positive scale or rate whose bounds span a large ratio (the grid, refinement and
  /// subplex steps are then ratios, as fine at 0.3 as at 3).
  bool log_scale = false;
  double to_search(double x) const;    ///< value -> search coordinate
  double from_search(double u) const;  ///< search coordinate -> value
};
struct Candidate {
  std::string name;
  std::string description;
  bool available = true;
  std::string why_unavailable;
  bool nuisance = false;  ///< non-physical (inertia scale): never named as physics
  std::vector<CandidateParam> params;
  std::string separating_manoeuvre;
};
/// The candidate library, with availability probed from the aircraft's config keys.
std::vector<Candidate> candidate_library(const std::string& aircraft_path, const flight::AircraftParams& base);
/// The --set overrides that switch a candidate on at `values` (scales relative to `base`).
std::vector<config::Override> candidate_overrides(const flight::AircraftParams& base, const Candidate& c,
                                                  const std::vector<double>& values);
/// The aircraft with a candidate switched on at `values`.
flight::AircraftParams apply_candidate(const std::string& aircraft_path, const flight::AircraftParams& base,
                                       const std::vector<config::Override>& base_overrides, const Candidate& c,
                                       const std::vector<double>& values);

struct CandidateFit {
  Candidate candidate;
  bool fitted = false;
  std::string note;
  std::vector<double> values, sigma;  ///< estimates and Cramer-Rao standard deviations (the parameter alone free)
  /// Named effects only: the Cramer-Rao standard deviations with the output delay and the nuisance scales free too
  /// (the square roots of the diagonal of the inverse Fisher matrix; never below `sigma`), and the parameter's
  /// correlation with each of them ("delay_s", "mass", "inertia") from the same matrix.
  std::vector<double> sigma_joint;
  /// Named effects only: the same joint standard deviations corrected for coloured residuals (Morelli & Klein 1997,
  /// see coloured_residual_covariance) instead of the effective-sample scaling `sigma_joint` uses. Neither covers
  /// what turbulence does to an estimate through the model's own states: on the aero-lag board cases both are
  /// 2-6 times smaller than the errors (docs/fidelity.md, "Session 22").
  std::vector<double> sigma_coloured;
  std::map<std::string, double> correlation_joint;
  std::vector<double> nuisance_values;  ///< the null model's nuisance scales, refitted with it
  double delay_s = 0;
  double cost = 0;                ///< mean squared normalised residual J (every sample of every compared channel)
  double cost_reduction_pct = 0;  ///< of J against the baseline
  double nll = 0;                 ///< output-error negative log-likelihood (per-record noise variance, effective samples)
  double bic = 0;                 ///< nll + k ln(n_effective)
  int evaluations = 0;
};
struct FidelityOptions {
  std::string aircraft_path;
  std::vector<config::Override> overrides;  ///< the baseline model's --set values
  std::vector<std::string> candidates;      ///< empty: all
  ReplayOptions replay = segmented_replay(); ///< multiple shooting, 1 s segments
  int max_evaluations = 14;                 ///< per candidate
  double max_delay_s = 0.15;
  /// BIC drop a physical candidate must earn over the null (delay + nuisance) model. 20: above the largest
  /// spurious gain on the calibration null and pure-delay cases (seeds 501-502, 510-512: 17.9), which are
  /// distinct from the scoreboard's and the ctest set's seeds (docs/fidelity.md).
  double bic_margin = 20.0;
  /// Estimate a constant gust per multiple-shooting segment (3 components, linear least squares on the baseline's
  /// gust sensitivity) and remove its response before the likelihood (docs/fidelity.md, Method 6).
  bool estimate_gusts = true;
  /// Estimate, with the gust, an error in each segment's initial state: the measured body states and rotor speed
  /// (read from noisy, turbulent records) and the cyclic lag the reset carries over from the model's own run
  /// (the slow, lightly damped regressing lag mode, which in the recording the turbulence has moved). Linear least
  /// squares on the baseline's sensitivity to each, removed before the likelihood like the gust (docs/fidelity.md,
  /// Method 6). Needs estimate_gusts.
  bool estimate_reset_errors = true;
  /// Which initial states (bits): 1 the measured body states and rotor speed, 2 the cyclic lag, 4 the cyclic flap,
  /// 8 the inflow. Default 1 | 2: the fast flap and inflow states forget their initial error within a few tenths of
  /// a second, and their freedom absorbed the aero lag's signature (ctest case 104: 35.4 deg for 40.0 with them, an
  /// earlier design). On the board's jittered aero-lag recordings 4030-4039 freeing them (15) gave 10 of 10 within
  /// 3 deg against 8 of 10, nulls still clean, but CH-124 blade flex named on 1 of its 3 weakest seeds
  /// (docs/fidelity.md, "Session 23").
  int reset_error_groups = 1 | 2;
  /// The refinement: once an effect with parameters is named, its parameters (with the delay and the nuisances)
  /// are refitted, that candidate alone, with these reset-error groups added to the ones the naming used
  /// (default 4 | 8: the cyclic flap and the inflow). The naming cannot afford that freedom (it takes up CH-124
  /// blade flex), the estimate can: on the fresh aero-lag seeds 4050-4059 10 of 10 within 3 deg (RMS 0.86 deg,
  /// the naming's 1.06), and the naming's misses 4039 and 4049 came within it (docs/fidelity.md, "Session 24").
  /// 0: no refinement. Only the effects in refine_effects are refined.
  int refine_reset_error_groups = 4 | 8;
  /// The named effects the refinement applies to ("all": every effect with a parameter). Default aero lag alone,
  /// the effect it was made for: run on every parameter row of the board, it did not earn its place elsewhere
  /// (rigging 7031: -4.77 deg for a truth of -6.16, 3.8 sigma off, where the naming had -5.97; the flap
  /// initial-state errors take up part of a phasing error's flap response; lag damper RMS 2.9 % against the
  /// naming's 4.3 %, both 10 of 10 within 15 %; docs/fidelity.md, "Session 25").
  std::vector<std::string> refine_effects = {"aero_lag"};
  /// Where each physical candidate's nuisances (mass and inertia scales) start: false (default) each nuisance at
  /// its own single fit; true: at the joint mass+inertia fit (the best point of the candidate's nuisance space, so
  /// the candidate's grid at its neutral value is that fit; docs/fidelity.md, "Rigging seed 7006 and where a candidate's nuisances start").
  bool nuisances_from_joint_fit = false;
  /// A below-the-margin candidate (see Verdict::below_margin) gets a second look: the null model and that
  /// candidate alone refitted with the body-state reset errors dropped (reset_error_groups without bit 1), and
  /// named if it then beats the margin. Those errors are free per segment and uncounted by the BIC, and within a
  /// 1 s segment a slow signature (CH-124 blade flex in roll) looks like a noise-sized reset error, so they can
  /// take it away; with them dropped, null cases stay far below the margin (docs/fidelity.md, "The confirmation").
  bool confirm_below_margin = true;
  /// Refit the nuisance scales with a switch candidate on (blade_flex, ground_effect: a subplex over them, as the
  /// parameter candidates get). Off: a switch is evaluated at the null model's nuisances, which on the baseline may
  /// already have taken up part of the effect (measured: docs/fidelity.md, "Blade flex on the CH-124: the
  /// initial-state estimate, the confirmation and the nuisances"; on the CH-124 flex seeds 8002-8015 the switch's
  /// BIC gain rose by 0.3-23.5). A switch that changes nothing on the recordings is not refitted.
  bool refit_switch_nuisances = true;
  int threads = 1;                          ///< 1 or 2 workers (trims per speed, replays per manoeuvre; each its own FlightModel)
};
struct Verdict {
  std::vector<ChannelMetrics> metrics_before, metrics_after;
  std::vector<PairResponse> pairs_before, pairs_after;
  std::vector<CandidateFit> fits;          ///< every candidate, fitted or not (with the reason)
  CandidateFit baseline;                   ///< delay only
  std::vector<std::string> named;          ///< named effects (empty: no new physics)
  std::vector<std::pair<std::string, std::string>> not_separable;
  std::string separating_manoeuvre;
  /// With no effect named: the best physical candidate if it lowers the BIC at all, but by less than the margin
  /// (empty name otherwise; empty too when the confirmation named it). Neither named nor ruled out: these recordings cannot tell it from the noise and the
  /// turbulence (null cases reach such gains), so the report names the manoeuvre that would show it.
  std::string below_margin;
  double below_margin_gain = 0;
  /// The second look at a below-margin candidate (FidelityOptions::confirm_below_margin); candidate empty when
  /// none was run. When it names the candidate, the verdict's costs, delay, nuisances and improved runs are the
  /// confirmation's (one residual definition for before and after) and `fits` stays the first analysis's ranking.
  struct Confirmation {
    std::string candidate;
    int reset_error_groups = 0;  ///< the reset errors it estimated
    double first_bic_gain = 0;   ///< its BIC gain in the first analysis (below the margin)
    double bic_gain = 0;         ///< its BIC gain over the null model refitted the same way
    bool named = false;
    std::string null_model;        ///< the confirmation's null model (the verdict's null_model when it names)
    std::string first_null_model;  ///< the first analysis's (the candidate table's)
    CandidateFit fit;  ///< the candidate's fit in the confirmation (the named effect's estimates when named)
  } confirmation;
  /// The refinement of the named effect's estimate (FidelityOptions::refine_reset_error_groups); candidate empty
  /// when none was run. When run, the named effect's estimates are its fit, and the costs, delay, nuisances and
  /// improved runs are its analysis's (one residual definition for before and after); the naming and `fits` stay
  /// the naming analysis's.
  struct Refinement {
    std::string candidate;
    int reset_error_groups = 0;  ///< the reset errors it estimated (the naming's plus the refinement's)
    int naming_reset_error_groups = 0;
    CandidateFit naming_fit;     ///< the named effect's fit in the naming analysis (first or confirmation)
    CandidateFit fit;            ///< the refitted estimate
  } refinement;
  std::map<std::string, double> nuisance_values;  ///< fitted nuisance scales (mass, inertia) in the final model
  std::vector<std::string> nuisance_at_bound;     ///< nuisances of the final model fitted onto a bound (a symptom)
  std::string null_model = "none";         ///< the no-new-physics model: "none" (delay only), "mass", "inertia" or "mass+inertia"
  double null_bic = 0;                     ///< its BIC: a physical candidate's gain is null_bic - its BIC
  std::map<std::string, double> bias;      ///< channel -> recorded quiet mean minus the model's trim value
  double cost_before = 0, cost_after = 0, delay_s = 0, n_effective = 0;
  std::map<std::string, std::map<std::string, double>> correlation;  ///< sensitivity-vector correlation
  std::vector<std::string> summary;        ///< sentences in a flight-test engineer's words
  std::vector<SimRun> baseline_runs, improved_runs;
};
Verdict run_fidelity(const std::vector<Manoeuvre>& manoeuvres, const FidelityOptions& opt);
/// The fit whose estimates the verdict reports for candidate `name`: the refinement's when it was refined, else
/// the confirmation's when the confirmation named it, else its ranked fit (nullptr when it was not in the analysis).
const CandidateFit* reported_fit(const Verdict& v, const std::string& name);

/// Parameter covariance of a weighted least-squares (output-error) fit whose residuals are coloured, after Morelli &
/// Klein ("Accuracy of aerodynamic model parameters estimated from flight test data", J. Guidance, Control, and
/// Dynamics 20(1), 1997; SIDPAC m_colores): M^-1 B M^-1 with M = sum_r w_r S_r^T S_r and
/// B = sum_r w_r^2 S_r^T R_r S_r, R_r the Toeplitz matrix of record r's residual autocorrelation (the biased estimate
/// over every lag, so R_r is positive semi-definite). For white residuals of variance 1 / w_r it is M^-1, the
/// Cramer-Rao bound. sens[i][r][k]: d(residual k of record r)/d(parameter i); e[r][k]: the residuals; w[r]: each
/// record's weight (1 / its residual variance). An empty matrix when M is singular.
Eigen::MatrixXd coloured_residual_covariance(const std::vector<std::vector<std::vector<double>>>& sens,
                                             const std::vector<std::vector<double>>& e, const std::vector<double>& w);

/// verdict.json as the issue specifies (plus informative extras).
std::string verdict_json(const Verdict& v);
/// DIR/report.md, DIR/verdict.json, DIR/*.csv for the figures and (if python3 is present) DIR/*.png.
void write_report(const std::string& dir, const std::vector<Manoeuvre>& manoeuvres, const Verdict& v,
                  const FidelityOptions& opt);

// ---------------------------------------------------------------- concealed-effect cases
struct CaseOptions {
  std::string aircraft = "ch124";
  std::string effect = "random";   ///< none, delay, wake_distortion, aero_lag, lag_damper, engine, rigging, blade_flex, random
  unsigned seed = 1;
  std::vector<double> speeds_kt = {0.0, 60.0};
  std::vector<std::string> manoeuvres = {"3211"};  ///< of doublet, 3211, sweep
  std::vector<std::string> axes = {"lateral", "longitudinal", "collective", "pedal"};
  double sample_hz = 50.0;
  double turbulence_mps = 0.3;
  double amplitude_scale = 1.0;    ///< input amplitudes: 3 % cyclic and collective, 4 % pedal, times this
  /// Manoeuvre start time. At 1 s every 3211 and doublet step falls on a 25 Hz sample instant, which makes the
  /// linear reconstruction of the sampled controls lag the true input (docs/fidelity.md, "The short delay").
  double start_s = 1.0;
  /// Each manoeuvre's input starts at start_s plus a uniform draw within one sample interval (its own random
  /// stream: the other draws are unchanged), so the controls' reconstruction lag differs from manoeuvre to
  /// manoeuvre (-1.3..+2.6 ms at 25 Hz, mean about 0) instead of being 2.64 ms in every one.
  bool start_jitter = false;
  double height_agl_m = 1000.0;    ///< CG height above the ground of the truth's trim (recorded as h_agl_m)
  /// The data system's anti-alias filter on every response channel before sampling (AntiAliasFilter, -3 dB at
  /// this frequency); 0: sampled unfiltered, so the rotor's N/rev vibration folds into the recorded band.
  double antialias_hz = 0.0;
  /// The model the tool will be given (its --set values): the truth is this model with the effect switched on.
  /// ground_effect needs one without ground effect (main_rotor.effects.ground_effect=false) and a low height.
  std::vector<config::Override> overrides;
};
/// Writes DIR/rec_*.csv (the recordings) and DIR/../truth_NAME.json via truth_path (never read by the tool).
/// Returns the recording paths.
std::vector<std::string> make_case(const std::string& dir, const std::string& truth_path, const CaseOptions& opt);

}  // namespace rotorsim::fidelity
