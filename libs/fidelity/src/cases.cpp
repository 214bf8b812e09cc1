// Concealed-effect recordings: a truth run with one effect (or none) at a random parameter, sensor noise and
// bias, an output delay, light turbulence and a +-5 % mass or inertia error; the truth goes to its own file.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "rotorsim/fidelity/fidelity.hpp"
#include "rotorsim/flight/flight_model.hpp"
#include "rotorsim/flight/inputs.hpp"
#include "rotorsim/flight/recording.hpp"

namespace rotorsim::fidelity {

namespace {
struct Sensor {
  const char* channel;
  double noise_sd, bias_sd;
  bool own_stream = false;  // bias and noise from a separate random stream: adding this instrument left the other
                            // channels' draws (and every earlier case's recordings) unchanged
};
// Representative flight-test instrumentation: AHRS rates and attitudes, INS velocities, accelerometers, rotor tach,
// radar altimeter.
const Sensor kSensors[] = {{"p_radps", 0.002, 0.004},  {"q_radps", 0.002, 0.004},  {"r_radps", 0.002, 0.004},
                           {"phi_deg", 0.05, 0.3},     {"theta_deg", 0.05, 0.3},   {"u_mps", 0.05, 0.1},
                           {"v_mps", 0.05, 0.1},       {"w_mps", 0.05, 0.1},       {"ax_mps2", 0.05, 0.05},
                           {"ay_mps2", 0.05, 0.05},    {"az_mps2", 0.05, 0.05},    {"rotor_speed_radps", 0.01, 0.02},
                           {"h_agl_m", 0.05, 0.1, true}};
std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}
}  // namespace

std::vector<std::string> make_case(const std::string& dir, const std::string& truth_path, const CaseOptions& opt) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  std::mt19937_64 rng(opt.seed * 7919ULL + 17);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto gauss = [&]() { return std::normal_distribution<double>(0.0, 1.0)(rng); };
  std::mt19937_64 rng_own(opt.seed * 104729ULL + 3);
  auto gauss_for = [&](const Sensor& sn) {
    return sn.own_stream ? std::normal_distribution<double>(0.0, 1.0)(rng_own) : gauss();
  };
  static const char* kEffects[] = {"none", "delay", "wake_distortion", "aero_lag", "lag_damper", "engine", "rigging",
                                   "blade_flex", "ground_effect"};
  std::string effect = opt.effect;
  if (effect == "random") effect = kEffects[rng() % std::size(kEffects)];
  const std::string path = flight::resolve_aircraft_path(opt.aircraft);
  const flight::AircraftParams base = flight::load_aircraft(path, opt.overrides);
  // The truth model is switched exactly as the tool would switch the candidate (one set of override strings).
  std::vector<config::Override> o = opt.overrides;
  auto conceal = [&](const std::string& name, const std::vector<double>& x) {
    Candidate c;
    c.name = name;
    for (auto& e : candidate_overrides(base, c, x)) o.push_back(e);
  };
  std::string pname;
  double pvalue = 0;
  if (effect == "wake_distortion") {
    pname = "k_re", pvalue = uni(0.8, 2.5);
  } else if (effect == "aero_lag") {
    pname = "phase_deg", pvalue = uni(15.0, 45.0);
  } else if (effect == "lag_damper") {
    pname = "scale", pvalue = (rng() % 2) ? uni(0.3, 0.6) : uni(2.0, 3.5);
  } else if (effect == "engine") {
    pname = "natural_frequency_radps", pvalue = (rng() % 2) ? uni(5.0, 6.5) : uni(16.0, 30.0);
  } else if (effect == "rigging") {
    pname = "delta_deg", pvalue = ((rng() % 2) ? 1 : -1) * uni(4.0, 10.0);
  } else if (effect == "blade_flex") {
    conceal(effect, {});  // a switch: the flexible blades (modal flap) of the aircraft's own data
  } else if (effect == "ground_effect") {
    // A switch, relative to the tool's model (opt.overrides): meaningful only in ground effect.
    if (opt.height_agl_m > 2.0 * base.main_rotor.radius_m)
      throw std::invalid_argument("ground_effect: the case must be flown in ground effect (height_agl_m <= 2 R = " +
                                  num(2.0 * base.main_rotor.radius_m) + " m)");
    conceal(effect, {});
  } else if (effect != "none" && effect != "delay") {
    throw std::invalid_argument("unknown effect '" + effect +
                                "' (none, delay, wake_distortion, aero_lag, lag_damper, engine, rigging, blade_flex, ground_effect, random)");
  }
  if (!pname.empty()) conceal(effect, {pvalue});
  // The unrelated parameter error: mass or inertia, +-5 %.
  const bool mass_error = rng() % 2;
  const double err = ((rng() % 2) ? 1 : -1) * uni(0.02, 0.05);
  conceal(mass_error ? "mass" : "inertia", {1 + err});
  const double delay_s = effect == "delay" ? uni(0.02, 0.05) : uni(0.0, 0.05);
  std::map<std::string, double> bias;
  for (const auto& sn : kSensors) bias[sn.channel] = sn.bias_sd * gauss_for(sn);
  const flight::AircraftParams truth = flight::load_aircraft(path, o);

  std::vector<std::string> files;
  std::vector<double> starts;  // each manoeuvre's input start time (s), for the truth file
  std::mt19937_64 rng_start(opt.seed * 15485863ULL + 5);
  const auto& all = flight::recording_channels();
  for (double v_kt : opt.speeds_kt) {
    flight::TrimCondition c;
    c.speed_kt = v_kt;
    c.height_agl_m = opt.height_agl_m;
    const flight::TrimResult tr = flight::trim(truth, c);
    if (!tr.converged) throw std::runtime_error("truth trim failed at " + num(v_kt) + " kt: " + tr.reason);
    for (const auto& axis : opt.axes)
      for (const auto& man : opt.manoeuvres) {
        std::string spec;
        double dur;
        // Where the input starts against the data system's sample clock: on a sample instant (start_s), or, with
        // start_jitter, anywhere within the sample interval after it, as a pilot's input is (its own stream).
        const double start_s = opt.start_s + (opt.start_jitter ? std::uniform_real_distribution<double>(0.0, 1.0 / opt.sample_hz)(rng_start) : 0.0);
        starts.push_back(start_s);
        const double amp = opt.amplitude_scale * (axis == "pedal" ? 4.0 : 3.0);
        if (man == "doublet")
          spec = "doublet:channel=" + axis + ",amplitude_pct=" + num(amp) + ",start_s=" + num(start_s) + ",width_s=0.7,filter_s=0.05", dur = 5.5;
        else if (man == "3211")
          spec = "3211:channel=" + axis + ",amplitude_pct=" + num(amp) + ",start_s=" + num(start_s) + ",width_s=0.4,filter_s=0.05", dur = 6.0;
        else if (man == "sweep")
          spec = "sweep:channel=" + axis + ",amplitude_pct=" + num(0.7 * amp) + ",start_s=" + num(start_s) + ",f0_hz=0.25,f1_hz=1.5,duration_s=10", dur = 11.5;
        else
          throw std::invalid_argument("unknown manoeuvre '" + man + "' (doublet, 3211, sweep)");
        const flight::InputProgram in = flight::InputProgram::parse(spec);
        flight::FlightModel model(truth);
        flight::apply_trim(model, tr);
        flight::Environment env = model.environment();
        Eigen::Vector3d gust = Eigen::Vector3d::Zero();
        const double tau_s = 2.0, dt = model.dt_s();
        const double a = std::exp(-dt / tau_s), bq = opt.turbulence_mps * std::sqrt(1 - a * a);
        std::vector<double> ts;
        std::vector<std::vector<double>> ys(std::size(kSensors));
        std::vector<const flight::Channel*> get;
        for (const auto& sn : kSensors)
          for (const auto& ch : all)
            if (std::string(sn.channel) == ch.name) get.push_back(&ch);
        // The data system's anti-alias filter on every response channel, at the model's step, before sampling.
        std::vector<AntiAliasFilter> aaf;
        if (opt.antialias_hz > 0) aaf.assign(get.size(), AntiAliasFilter(opt.antialias_hz, dt));
        while (model.time_s() < dur + 0.1) {
          const flight::PilotControls u = in.at(model.time_s(), tr.controls);
          for (int i = 0; i < 3; ++i) gust[i] = a * gust[i] + bq * gauss();  // Gauss-Markov gusts (light turbulence)
          env.wind_e_mps = tr.condition.wind_e_mps + gust;
          model.set_environment(env);
          ts.push_back(model.time_s());
          model.step(u);
          if (!model.state().allFinite()) throw std::runtime_error("truth run diverged: " + spec);
          for (std::size_t j = 0; j < get.size(); ++j) {
            double y = get[j]->get(model.outputs());
            if (!aaf.empty()) {
              if (ys[j].empty()) aaf[j].start(y);
              y = aaf[j].step(y);
            }
            ys[j].push_back(y);
          }
        }
        char name[128];
        std::snprintf(name, sizeof name, "rec_%03.0fkt_%s_%s.csv", v_kt, axis.c_str(), man.c_str());
        const std::string file = dir + "/" + name;
        std::ofstream f(file);
        f << "# concealed-effect case (rotorsim fidelity-case); truth in a separate file\n";
        if (opt.antialias_hz > 0)
          f << "# data system: every response channel through a 4-pole Butterworth anti-alias low-pass, -3 dB at "
            << num(opt.antialias_hz) << " Hz, before sampling (rotorsim fidelity --antialias-hz " << num(opt.antialias_hz) << ")\n";
        f << "t_s,collective_pct,lateral_pct,longitudinal_pct,pedal_pct";
        for (const auto& sn : kSensors) f << "," << sn.channel;
        f << "\n";
        auto interp = [&](const std::vector<double>& y, double t) {
          if (t <= ts.front()) return y.front();
          const auto it = std::upper_bound(ts.begin(), ts.end(), t);
          if (it == ts.end()) return y.back();
          const std::size_t i = static_cast<std::size_t>(it - ts.begin());
          const double w = (t - ts[i - 1]) / (ts[i] - ts[i - 1]);
          return y[i - 1] + w * (y[i] - y[i - 1]);
        };
        for (double t = 0; t <= dur; t += 1.0 / opt.sample_hz) {
          // Controls as a data system samples them: the pilot's input at the sample instant (the truth model holds
          // each step's control over its 4 ms step, as the replay does). Outputs one step behind in ts, delayed,
          // with noise and bias.
          const flight::PilotControls u = in.at(t, tr.controls);
          char row[256];
          std::snprintf(row, sizeof row, "%.4f,%.5f,%.5f,%.5f,%.5f", t, u.collective_pct, u.lateral_pct, u.longitudinal_pct, u.pedal_pct);
          f << row;
          for (std::size_t j = 0; j < std::size(kSensors); ++j) {
            const double y = interp(ys[j], t - delay_s - dt) + bias[kSensors[j].channel] + kSensors[j].noise_sd * gauss_for(kSensors[j]);
            f << "," << num(y);
          }
          f << "\n";
        }
        files.push_back(file);
      }
  }
  std::ofstream t(truth_path);
  t << "{\"effect\": \"" << effect << "\", \"parameter\": {";
  if (!pname.empty()) t << "\"" << pname << "\": " << num(pvalue);
  t << "}, \"delay_s\": " << num(delay_s) << ", \"" << (mass_error ? "mass_scale" : "inertia_scale") << "\": " << num(1 + err)
    << ", \"height_agl_m\": " << num(opt.height_agl_m) << ", \"aircraft\": \"" << opt.aircraft << "\", \"seed\": " << opt.seed << ", \"bias\": {";
  bool first = true;
  for (const auto& [k, b] : bias) t << (first ? "" : ", ") << "\"" << k << "\": " << num(b), first = false;
  t << "}, \"input_start_s\": [";
  for (std::size_t i = 0; i < starts.size(); ++i) t << (i ? ", " : "") << num(starts[i]);
  t << "]}\n";
  return files;
}

}  // namespace rotorsim::fidelity
