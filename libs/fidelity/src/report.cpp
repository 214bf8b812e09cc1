// verdict.json and report.md with figures (recording, baseline, improved; time and frequency).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rotorsim/fidelity/fidelity.hpp"

namespace rotorsim::fidelity {

namespace {
std::string jnum(double x) {
  if (!std::isfinite(x)) return "null";
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}
std::string q(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}
}  // namespace

const CandidateFit* reported_fit(const Verdict& v, const std::string& name) {
  if (v.refinement.candidate == name) return &v.refinement.fit;
  if (v.confirmation.named && v.confirmation.candidate == name) return &v.confirmation.fit;
  for (const auto& f : v.fits)
    if (f.candidate.name == name) return &f;
  return nullptr;
}

std::string verdict_json(const Verdict& v) {
  std::ostringstream s;
  s << "{\n  \"effects\": [";
  for (std::size_t i = 0; i < v.named.size(); ++i) {
    const CandidateFit* f = reported_fit(v, v.named[i]);
    // One JSON object {parameter name: value(k)} per map below.
    const auto param_map = [&](auto value) {
      s << "{";
      for (std::size_t k = 0; k < f->candidate.params.size(); ++k)
        s << (k ? ", " : "") << q(f->candidate.params[k].name) << ": " << jnum(value(k));
      s << "}";
    };
    const auto at = [](const std::vector<double>& x, std::size_t k) { return k < x.size() ? x[k] : NAN; };
    s << (i ? ", " : "") << "{\"name\": " << q(v.named[i]) << ", \"parameters\": ";
    param_map([&](std::size_t k) { return f->values[k]; });
    // "uncertainty": the Cramer-Rao sd with the delay and the nuisances free too (the honest one); the
    // parameter-alone sd and the correlations with the delay and nuisances alongside.
    s << ", \"uncertainty\": ";
    param_map([&](std::size_t k) { return k < f->sigma_joint.size() ? f->sigma_joint[k] : at(f->sigma, k); });
    s << ", \"uncertainty_coloured_residuals\": ";
    param_map([&](std::size_t k) { return at(f->sigma_coloured, k); });
    s << ", \"uncertainty_parameter_alone\": ";
    param_map([&](std::size_t k) { return at(f->sigma, k); });
    s << ", \"correlation\": {";
    bool first_c = true;
    for (const auto& [who, r] : f->correlation_joint) s << (first_c ? "" : ", ") << q(who) << ": " << jnum(r), first_c = false;
    s << "}}";
  }
  s << "],\n  \"cost_before\": " << jnum(v.cost_before) << ",\n  \"cost_after\": " << jnum(v.cost_after)
    << ",\n  \"delay_s\": " << jnum(v.delay_s) << ",\n  \"bias\": {";
  bool first = true;
  for (const auto& [c, b] : v.bias) s << (first ? "" : ", ") << q(c) << ": " << jnum(b), first = false;
  s << "},\n  \"nuisance\": {";
  first = true;
  for (const auto& [c, x] : v.nuisance_values) s << (first ? "" : ", ") << q(c + "_scale") << ": " << jnum(x), first = false;
  s << "},\n  \"nuisance_at_bound\": [";
  for (std::size_t i = 0; i < v.nuisance_at_bound.size(); ++i) s << (i ? ", " : "") << q(v.nuisance_at_bound[i]);
  s << "],\n  \"not_separable\": [";
  for (std::size_t i = 0; i < v.not_separable.size(); ++i)
    s << (i ? ", " : "") << "[" << q(v.not_separable[i].first) << ", " << q(v.not_separable[i].second) << "]";
  s << "],\n  \"separating_manoeuvre\": " << q(v.separating_manoeuvre) << ",\n  \"below_margin\": ";
  if (v.below_margin.empty()) s << "null";
  else s << "{\"name\": " << q(v.below_margin) << ", \"bic_gain\": " << jnum(v.below_margin_gain) << "}";
  s << ",\n  \"confirmation\": ";
  if (v.confirmation.candidate.empty()) s << "null";
  else
    s << "{\"name\": " << q(v.confirmation.candidate) << ", \"reset_error_groups\": " << v.confirmation.reset_error_groups
      << ", \"first_bic_gain\": " << jnum(v.confirmation.first_bic_gain) << ", \"bic_gain\": " << jnum(v.confirmation.bic_gain)
      << ", \"named\": " << (v.confirmation.named ? "true" : "false") << ", \"null_model\": " << q(v.confirmation.null_model)
      << ", \"first_null_model\": " << q(v.confirmation.first_null_model) << "}";
  s << ",\n  \"refinement\": ";
  if (const auto& rf = v.refinement; rf.candidate.empty()) s << "null";
  else {
    s << "{\"name\": " << q(rf.candidate) << ", \"reset_error_groups\": " << rf.reset_error_groups
      << ", \"naming_reset_error_groups\": " << rf.naming_reset_error_groups << ", \"naming_parameters\": {";
    for (std::size_t k = 0; k < rf.naming_fit.candidate.params.size() && k < rf.naming_fit.values.size(); ++k)
      s << (k ? ", " : "") << q(rf.naming_fit.candidate.params[k].name) << ": " << jnum(rf.naming_fit.values[k]);
    s << "}, \"naming_delay_s\": " << jnum(rf.naming_fit.delay_s) << "}";
  }
  s << ",\n  \"n_effective\": " << jnum(v.n_effective)
    << ",\n  \"candidates\": [";
  for (std::size_t i = 0; i < v.fits.size(); ++i) {
    const auto& f = v.fits[i];
    s << (i ? ",\n    " : "\n    ") << "{\"name\": " << q(f.candidate.name) << ", \"available\": " << (f.candidate.available ? "true" : "false")
      << ", \"fitted\": " << (f.fitted ? "true" : "false") << ", \"note\": " << q(f.note);
    if (f.fitted) {
      s << ", \"cost\": " << jnum(f.cost) << ", \"cost_reduction_pct\": " << jnum(f.cost_reduction_pct) << ", \"nll\": " << jnum(f.nll)
        << ", \"bic\": " << jnum(f.bic)
        << ", \"delay_s\": " << jnum(f.delay_s) << ", \"parameters\": {";
      for (std::size_t k = 0; k < f.candidate.params.size(); ++k)
        s << (k ? ", " : "") << q(f.candidate.params[k].name) << ": " << jnum(f.values[k]);
      s << "}";
    }
    s << "}";
  }
  s << "],\n  \"baseline_bic\": " << jnum(v.baseline.bic) << ",\n  \"null_model\": " << q(v.null_model)
    << ",\n  \"null_bic\": " << jnum(v.null_bic) << "\n}\n";
  return s.str();
}

void write_report(const std::string& dir, const std::vector<Manoeuvre>& ms, const Verdict& v, const FidelityOptions& opt) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  std::ofstream(dir + "/verdict.json") << verdict_json(v);
  // Figure data: per manoeuvre, recording / baseline / improved perturbations in time.
  std::vector<std::string> figs;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const auto& m = ms[i];
    if (!v.baseline_runs[i].ok || !v.improved_runs[i].ok) continue;
    // Built by appending: GCC 12 warns falsely (-Wrestrict, GCC bug 105329) on "m" + std::to_string(i).
    std::string stem = "m";
    stem += std::to_string(i);
    std::ofstream f(dir + "/" + stem + "_time.csv");
    f << "t_s";
    for (const auto& c : m.outputs) f << "," << c << "_rec," << c << "_base," << c << "_improved";
    f << "\n";
    std::vector<std::vector<double>> cols;
    for (const auto& c : m.outputs) {
      cols.push_back(rec_perturbation(m, c));
      cols.push_back(sim_perturbation(v.baseline_runs[i], m, c, v.baseline.delay_s));
      cols.push_back(sim_perturbation(v.improved_runs[i], m, c, v.delay_s));
    }
    for (std::size_t k = 0; k < m.data.t_s.size(); ++k) {
      f << m.data.t_s[k];
      for (const auto& col : cols) f << "," << col[k];
      f << "\n";
    }
    figs.push_back(stem);
  }
  {
    std::ofstream f(dir + "/freq.csv");
    f << "manoeuvre,input,output,kind,omega_radps,mag_db,phase_deg,coherence\n";
    for (int which = 0; which < 2; ++which) {
      const auto& pairs = which ? v.pairs_after : v.pairs_before;
      for (const auto& p : pairs) {
        const std::string mi = fs::path(p.manoeuvre).filename().string();
        auto put = [&](const FrequencyResponse& r, const char* kind) {
          for (std::size_t k = 0; k < r.omega_radps.size(); ++k)
            f << mi << "," << p.input << "," << p.output << "," << kind << "," << r.omega_radps[k] << "," << r.mag_db[k] << ","
              << r.phase_deg[k] << "," << r.coherence[k] << "\n";
        };
        if (!which) put(p.rec, "rec"), put(p.sim, "base");
        else put(p.sim, "improved");
      }
    }
  }
  // Plots with matplotlib (the project's plotting stack), best effort.
  {
    std::ofstream py(dir + "/plot.py");
    py << R"PY(import csv, sys, collections
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
d = sys.argv[1]
for stem in sys.argv[2:]:
    rows = list(csv.DictReader(open(f"{d}/{stem}_time.csv")))
    t = [float(r["t_s"]) for r in rows]
    chans = [k[:-4] for k in rows[0] if k.endswith("_rec")]
    fig, axs = plt.subplots(len(chans), 1, figsize=(8, 1.6 * len(chans)), sharex=True)
    for ax, c in zip(axs, chans):
        for kind, st in (("rec", "k-"), ("base", "r--"), ("improved", "b-")):
            ax.plot(t, [float(r[f"{c}_{kind}"]) for r in rows], st, lw=0.9, label={"rec": "recording", "base": "baseline", "improved": "improved"}[kind])
        ax.set_ylabel(c, fontsize=7); ax.grid(alpha=0.3)
    axs[0].legend(fontsize=7); axs[-1].set_xlabel("t (s)")
    fig.tight_layout(); fig.savefig(f"{d}/{stem}_time.png", dpi=80); plt.close(fig)
fr = collections.defaultdict(lambda: collections.defaultdict(list))
for r in csv.DictReader(open(f"{d}/freq.csv")):
    fr[(r["manoeuvre"], r["input"], r["output"])][r["kind"]].append((float(r["omega_radps"]), float(r["mag_db"]), float(r["phase_deg"]), float(r["coherence"])))
keys = sorted(k for k in fr if fr[k]["rec"] and max(x[3] for x in fr[k]["rec"]) > 0.6)[:8]
if keys:
    fig, axs = plt.subplots(3, len(keys), figsize=(3 * len(keys), 7), squeeze=False)
    for j, k in enumerate(keys):
        for kind, st in (("rec", "k-"), ("base", "r--"), ("improved", "b-")):
            pts = fr[k][kind]
            if not pts: continue
            w = [p[0] for p in pts]
            axs[0][j].semilogx(w, [p[1] for p in pts], st, lw=0.9); axs[1][j].semilogx(w, [p[2] for p in pts], st, lw=0.9)
            if kind == "rec": axs[2][j].semilogx(w, [p[3] for p in pts], "k-", lw=0.9)
        axs[0][j].set_title(f"{k[2]}/{k[1]}\n{k[0]}", fontsize=6); axs[2][j].set_ylim(0, 1.05); axs[2][j].set_xlabel("rad/s")
    axs[0][0].set_ylabel("mag (dB)"); axs[1][0].set_ylabel("phase (deg)"); axs[2][0].set_ylabel("coherence")
    fig.tight_layout(); fig.savefig(f"{d}/freq.png", dpi=80); plt.close(fig)
)PY";
  }
  std::string cmd = "/usr/bin/python3 '" + dir + "/plot.py' '" + dir + "'";
  for (std::size_t i = 0; i < figs.size() && i < 4; ++i) cmd += " " + figs[i];
  cmd += " >/dev/null 2>&1";
  const bool plotted = std::system(cmd.c_str()) == 0;

  std::ofstream r(dir + "/report.md");
  r << "# Fidelity report\n\nAircraft `" << opt.aircraft_path << "`; " << ms.size() << " recording(s). Replay: ";
  if (opt.replay.segment_s > 0)
    r << "multiple shooting, the measured body states reset every " << jnum(opt.replay.segment_s)
      << " s (read at t + delay); residuals are the response within each segment.";
  else
    r << "one open-loop replay from the trim.";
  if (opt.replay.antialias_hz > 0)
    r << " The recording's anti-alias filter (4-pole Butterworth, -3 dB at " << jnum(opt.replay.antialias_hz)
      << " Hz) is applied to the model's outputs too.";
  if (opt.replay.control_advance_s != 0)
    r << " Controls applied " << jnum(1e3 * opt.replay.control_advance_s) << " ms ahead of their time stamps (a known control lag).";
  r << " Null model (no new physics): " << v.null_model;
  if (v.confirmation.named) r << " (the confirmation's; the first analysis's, in the candidate table: " << v.confirmation.first_null_model << ")";
  r << ".\n\n## Summary\n\n";
  for (const auto& s : v.summary) r << "- " << s << "\n";
  r << "\n## Verdict\n\n";
  if (v.named.empty()) r << "**No new physics.**";
  else r << "**Named effect: " << v.named[0] << "**";
  r << " Cost J_time (mean squared normalised residual) " << jnum(v.cost_before) << " -> " << jnum(v.cost_after)
    << "; delay " << jnum(v.delay_s * 1000) << " ms; effective independent samples " << jnum(v.n_effective) << ".\n\n";
  if (!v.refinement.candidate.empty())
    r << "Estimate, costs, delay and nuisances are the refinement's (residuals with the reset errors of groups "
      << v.refinement.reset_error_groups << " removed, before and after alike); the naming and the candidate table below are "
      << (v.confirmation.named ? "the confirmation's and the first analysis's" : "the first analysis's") << ".\n\n";
  else if (v.confirmation.named)
    r << "Costs, delay and nuisances are the confirmation's (residuals with only the cyclic-lag reset errors "
         "removed, before and after alike); the candidate table below is the first analysis's.\n\n";
  if (const CandidateFit* f = v.named.empty() ? nullptr : reported_fit(v, v.named[0]);
      f && !f->candidate.params.empty() && !f->sigma_joint.empty()) {
    r << "- " << f->candidate.params[0].name << " = " << jnum(f->values[0]) << ", Cramer-Rao sigma "
      << jnum(f->sigma_joint[0]) << " with the delay and the nuisances free (" << jnum(f->sigma.empty() ? NAN : f->sigma[0])
      << " with the parameter alone free; " << jnum(f->sigma_coloured.empty() ? NAN : f->sigma_coloured[0])
      << " corrected for the residuals' colour, Morelli & Klein 1997); correlation with";
    bool first = true;
    for (const auto& [who, c] : f->correlation_joint) r << (first ? " " : ", ") << who << " " << jnum(c), first = false;
    r << ".\n";
  }
  for (const auto& [a, b] : v.not_separable) r << "- Not separable: " << a << " and " << b << ". Separating manoeuvre: " << v.separating_manoeuvre << "\n";
  if (const auto& c = v.confirmation; !c.candidate.empty()) {
    r << "\n## Confirmation of the below-margin candidate\n\n" << c.candidate << " lowered the BIC by " << jnum(c.first_bic_gain)
      << " in the first analysis, below the margin of " << jnum(opt.bic_margin)
      << ". Refitted with the null model, both with the reset errors of groups " << c.reset_error_groups
      << " only (the body-state reset errors dropped): BIC gain " << jnum(c.bic_gain) << " over the null model ("
      << c.null_model << "), " << (c.named ? "above the margin: named." : "short of the margin: not named.")
      << " Candidate cost " << jnum(c.fit.cost) << ", delay " << jnum(c.fit.delay_s * 1000) << " ms.\n";
  }
  if (const auto& rf = v.refinement; !rf.candidate.empty() && !rf.naming_fit.values.empty() && !rf.fit.values.empty()) {
    r << "\n## Refinement of the named effect's estimate\n\n" << rf.candidate << " was named with the reset errors of groups "
      << rf.naming_reset_error_groups << " (bits: 1 body states and rotor speed, 2 cyclic lag, 4 cyclic flap, 8 inflow) at "
      << rf.naming_fit.candidate.params[0].name << " = " << jnum(rf.naming_fit.values[0]) << " (delay "
      << jnum(rf.naming_fit.delay_s * 1000) << " ms). Refitted alone, with its nuisances from that fit, with those of groups "
      << rf.reset_error_groups << ": " << jnum(rf.fit.values[0]) << " (delay " << jnum(rf.fit.delay_s * 1000)
      << " ms, cost " << jnum(rf.fit.cost) << "). The flap and inflow initial-state errors would take up part of a "
         "slow signature (blade flex) in the naming; in the estimate they take up the turbulence's imprint on the fast "
         "states, which otherwise biases it.\n";
  }
  r << "\n## Candidates\n\n| candidate | status | parameter | estimate | CR sigma (parameter alone) | cost | reduction % | BIC | delay ms |\n|---|---|---|---|---|---|---|---|---|\n";
  r << "| baseline (delay only) | fitted | | | | " << jnum(v.baseline.cost) << " | 0 | " << jnum(v.baseline.bic) << " | " << jnum(v.baseline.delay_s * 1000) << " |\n";
  for (const auto& f : v.fits) {
    r << "| " << f.candidate.name << (f.candidate.nuisance ? " (nuisance)" : "") << " | " << (f.fitted ? "fitted" : f.note) << " | ";
    if (f.fitted && !f.candidate.params.empty())
      r << f.candidate.params[0].name << " | " << jnum(f.values[0]) << " | " << jnum(f.sigma.empty() ? NAN : f.sigma[0]);
    else r << " | | ";
    r << " | " << (f.fitted ? jnum(f.cost) : "") << " | " << (f.fitted ? jnum(f.cost_reduction_pct) : "") << " | "
      << (f.fitted ? jnum(f.bic) : "") << " | " << (f.fitted ? jnum(f.delay_s * 1000) : "") << " |\n";
  }
  r << "\nCorrelation of the candidates' effects on the residual vector:\n\n|  |";
  for (const auto& [a, row] : v.correlation) r << " " << a << " |";
  r << "\n|---|";
  for (std::size_t i = 0; i < v.correlation.size(); ++i) r << "---|";
  r << "\n";
  for (const auto& [a, row] : v.correlation) {
    r << "| " << a << " |";
    for (const auto& [b, c] : row) r << " " << jnum(std::round(c * 100) / 100) << " |";
    r << "\n";
  }
  r << "\n## Before / after (time domain)\n\n| recording | channel | axis | RMS before | RMS after | NRMS before | NRMS after | Theil before | Theil after | departs (s) | worst window (s) |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < v.metrics_before.size() && i < v.metrics_after.size(); ++i) {
    const auto& b = v.metrics_before[i];
    const auto& a = v.metrics_after[i];
    r << "| " << fs::path(b.manoeuvre).filename().string() << " | " << b.channel << " | " << (b.on_axis ? "on" : "off") << " | "
      << jnum(b.rms) << " | " << jnum(a.rms) << " | " << jnum(b.nrms) << " | " << jnum(a.nrms) << " | " << jnum(b.theil) << " | "
      << jnum(a.theil) << " | " << jnum(b.departs_s) << " | " << jnum(b.worst_from_s) << "-" << jnum(b.worst_to_s) << " |\n";
  }
  r << "\n## Frequency responses (coherence >= 0.6 band; J by Tischler's weights)\n\n| recording | output/input | axis | J before | J after | error band (rad/s) |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < v.pairs_before.size() && i < v.pairs_after.size(); ++i) {
    const auto& b = v.pairs_before[i];
    if (b.cost_j < 0) continue;
    r << "| " << fs::path(b.manoeuvre).filename().string() << " | " << b.output << "/" << b.input << " | " << (b.on_axis ? "on" : "off")
      << " | " << jnum(b.cost_j) << " | " << jnum(v.pairs_after[i].cost_j) << " | " << jnum(b.band_lo_radps) << "-" << jnum(b.band_hi_radps) << " |\n";
  }
  r << "\n## Figures\n\n";
  if (!plotted) r << "(matplotlib not available: figure data are in *_time.csv and freq.csv)\n";
  for (std::size_t i = 0; i < figs.size() && i < 4; ++i) r << "![" << figs[i] << "](" << figs[i] << "_time.png)\n\n";
  r << "![frequency responses](freq.png)\n\nBlack: recording; red dashed: baseline; blue: improved. Responses are perturbations from trim (bias removed).\n";
}

}  // namespace rotorsim::fidelity
