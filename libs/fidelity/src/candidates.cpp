// Candidate library: each a model switch with bounded parameters, discovered from the config keys the build
// accepts (an effect the build lacks is reported "not available in this build", never faked).
#include <cmath>
#include <cstdio>
#include <sstream>

#include "rotorsim/config/node.hpp"
#include "rotorsim/fidelity/fidelity.hpp"

namespace rotorsim::fidelity {

namespace {
std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}
}  // namespace

double CandidateParam::to_search(double x) const { return log_scale ? std::log(x) : x; }
double CandidateParam::from_search(double u) const { return log_scale ? std::exp(u) : u; }

std::vector<config::Override> candidate_overrides(const flight::AircraftParams& base, const Candidate& c,
                                                  const std::vector<double>& x) {
  std::vector<config::Override> o;
  auto set = [&](const std::string& k, const std::string& v) { o.push_back({k, v}); };
  if (c.name == "wake_distortion") {
    set("main_rotor.effects.wake_distortion", "true");
    set("main_rotor.wake_distortion.k_re", num(x.at(0)));
  } else if (c.name == "aero_lag") {
    set("main_rotor.effects.aero_lag", "true");
    set("main_rotor.aero_lag.phase_deg", "{x: [0, 400], y: [" + num(x.at(0)) + ", " + num(x.at(0)) + "]}");
  } else if (c.name == "blade_flex") {
    set("main_rotor.effects.blade_flex", "true");
  } else if (c.name == "ground_effect") {
    set("main_rotor.effects.ground_effect", base.main_rotor.effects.ground_effect ? "false" : "true");
  } else if (c.name == "lag_damper") {
    set("main_rotor.lag_damper.coefficient_nspm", num(base.main_rotor.lag_damper.coefficient_nspm * x.at(0)));
  } else if (c.name == "engine") {
    set("powertrain.engine_natural_frequency_radps", num(x.at(0)));
  } else if (c.name == "rigging") {
    set("main_rotor.rigging_phase_deg", num(base.main_rotor.rigging_phase_rad * 180.0 / M_PI + x.at(0)));
  } else if (c.name == "mass") {
    set("body.mass_kg", num(base.body.mass_kg * x.at(0)));
  } else if (c.name == "inertia") {
    std::ostringstream s;
    s << "[";
    for (int i = 0; i < 3; ++i) {
      s << (i ? ", [" : "[");
      for (int j = 0; j < 3; ++j) s << (j ? ", " : "") << num(base.body.inertia_b_kgm2(i, j) * x.at(0));
      s << "]";
    }
    s << "]";
    set("body.inertia_b_kgm2", s.str());
  }
  return o;
}

std::vector<Candidate> candidate_library(const std::string& aircraft_path, const flight::AircraftParams& base) {
  std::vector<Candidate> lib;
  auto add = [&](Candidate c) { lib.push_back(std::move(c)); };
  add({"wake_distortion", "dynamic wake distortion (Zhao), pitch/roll-rate coupling into inflow", true, "", false,
       {{"k_re", 0.0, 3.0, 0.0}}, "cyclic 3211s in hover, where wake distortion is strongest and fades with speed"});
  // Lower bound 3 deg: the filter's time constant phi/Omega must stay above the RK4 stability limit at the
  // 5 deg azimuth step (dt / tau < 2.785, i.e. phi > 1.8 deg); at 1 deg the replay diverges.
  add({"aero_lag", "aerodynamic phase lag on element lift and drag (first-order filter)", true, "", false,
       {{"phase_deg", 3.0, 60.0, 0.0}}, "cyclic inputs at 60 kt and in hover: the aerodynamic lag persists with speed"});
  add({"blade_flex", "flexible blades (modal flap)", true, "", false, {}, "high-frequency cyclic sweeps"});
  add({"ground_effect", "ground effect switched the other way", true, "", false, {}, "collective steps near the ground"});
  // Lag damper and engine: bounds spanning ratios of 16 and 9, searched in ln(value) (a linear 5-point grid over
  // [0.25, 4] had no point between 0.25 and 1.19, and the lag-damper scale 0.53 of ctest case 105 fitted 0.72).
  add({"lag_damper", "lag-damper damping scale", true, "", false, {{"scale", 0.25, 4.0, 1.0, true}},
       "cyclic sweeps through the regressive lag frequency"});
  add({"engine", "engine/governor torque response (rotor-speed dynamics)", true, "", false,
       {{"natural_frequency_radps", 4.5, 40.0, base.powertrain.engine_natural_frequency_radps, true}},
       "collective steps with rotor speed recorded"});
  add({"rigging", "control rigging (swashplate) phase offset", true, "", false, {{"delta_deg", -20.0, 20.0, 0.0}},
       "a lateral cyclic step: control coupling appears at the first instant, rate coupling only as the rate builds"});
  // Mass is a nuisance too: a weighed-mass error of a few per cent is not missing physics, and left unfitted it
  // leaves a trim and heave residual that physical candidates would otherwise absorb.
  add({"mass", "body mass scale (nuisance: weighing or fuel-state error)", true, "", true, {{"scale", 0.9, 1.1, 1.0}},
       "collective steps of two amplitudes"});
  add({"inertia", "body inertia scale (non-physical nuisance)", true, "", true, {{"scale", 0.8, 1.25, 1.0}},
       "pedal and cyclic doublets of two amplitudes"});
  for (auto& c : lib) {
    if (c.name == "lag_damper" && base.main_rotor.lag_damper.model != flight::LagDamperParams::Model::constant) {
      c.available = false;
      c.why_unavailable = "not available in this build for this aircraft (no constant-coefficient lag damper)";
      continue;
    }
    std::vector<double> x;
    for (const auto& p : c.params) x.push_back(0.5 * (p.lo + p.hi));
    try {
      (void)flight::load_aircraft(aircraft_path, candidate_overrides(base, c, x));
    } catch (const config::ConfigError& e) {
      c.available = false;
      c.why_unavailable = std::string("not available in this build (") + e.what() + ")";
    }
  }
  return lib;
}

flight::AircraftParams apply_candidate(const std::string& aircraft_path, const flight::AircraftParams& base,
                                       const std::vector<config::Override>& base_overrides, const Candidate& c,
                                       const std::vector<double>& values) {
  std::vector<config::Override> o = base_overrides;
  for (auto& x : candidate_overrides(base, c, values)) o.push_back(x);
  return flight::load_aircraft(aircraft_path, o);
}

}  // namespace rotorsim::fidelity
