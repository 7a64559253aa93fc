#include "apps/derivatives_output.hpp"

#include "apps/atomic_file.hpp"

#include <cmath>
#include <numbers>

namespace redyn::apps {
namespace {

constexpr double kDegree = 180.0 / std::numbers::pi;

/// A number, or null when it is not finite (JSON has no infinity or NaN).
nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json optional_number(const std::optional<double>& x) {
  return x ? number(*x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json harmonics_json(const dynamics::CoefficientResponse& c) {
  const dynamics::HarmonicResult& h = c.harmonics;
  nlohmann::ordered_json j;
  j["source"] = c.source;
  j["offset"] = h.coefficients.offset;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t n = 0; n < h.coefficients.harmonics.size(); ++n) {
    const dynamics::Harmonic& x = h.coefficients.harmonics[n];
    list.push_back({{"n", n + 1},
                    {"cosine", x.cosine},
                    {"sine", x.sine},
                    {"amplitude", x.amplitude},
                    {"phase_deg", x.phase * kDegree}});
  }
  j["harmonics"] = list;
  j["transfer"] = {{"re", c.transfer.real()}, {"im", c.transfer.imag()}};
  j["in_phase"] = c.in_phase;
  j["out_of_phase"] = c.out_of_phase;
  j["A2_over_A1"] = h.nonlinearity[0];
  j["A3_over_A1"] = h.nonlinearity[1];
  j["residual_rms"] = h.residual_rms;
  j["periodic_change"] = optional_number(h.periodic_change);
  j["periodic"] = h.periodic;
  return j;
}

nlohmann::ordered_json run_json(const dynamics::ForcedOscillationRun& run) {
  const dynamics::ForcedMotion& m = run.motion;
  nlohmann::ordered_json j;
  j["motion"] = dynamics::motion_name(m.kind);
  j["history"] = run.source;
  j["omega"] = m.omega;
  j["k"] = run.k;
  j["reference_length"] = m.reference_length;
  j["speed"] = m.speed;
  j["mean_alpha_deg"] = m.mean_alpha_deg;
  if (m.kind == dynamics::ForcedMotion::Kind::Plunge) {
    j["plunge_amplitude"] = std::abs(run.dalpha) * m.speed / m.omega;
  } else {
    j["amplitude_deg"] = std::abs(run.dalpha) * kDegree;
  }
  j["phase_deg"] = m.phase_deg;
  const bool yaw = m.kind == dynamics::ForcedMotion::Kind::Yaw;
  j[yaw ? "dpsi_reference" : "dalpha_reference"] = run.reference;
  j[yaw ? "dpsi" : "dalpha"] = {{"re", run.dalpha.real()}, {"im", run.dalpha.imag()}};
  j["periods_used"] = run.periods_used;
  if (!run.coefficients.empty()) {
    j["window"] = {run.coefficients[0].harmonics.start_time,
                   run.coefficients[0].harmonics.end_time};
  }
  j["periodic"] = run.periodic;
  j["periodic_change"] = optional_number(run.periodic_change);
  nlohmann::ordered_json h = nlohmann::ordered_json::object();
  for (const auto& c : run.coefficients) h[c.name] = harmonics_json(c);
  j["harmonics"] = h;
  return j;
}

}  // namespace

nlohmann::ordered_json derivatives_json(const dynamics::Derivatives& d, double tolerance) {
  nlohmann::ordered_json j;
  j["motion"] = d.motion;
  j["k"] = d.k;
  j["omega"] = d.omega;
  j["reference_length"] = d.runs.front().motion.reference_length;
  j["speed"] = d.runs.front().motion.speed;
  for (const auto& [name, value] : d.values) j[name] = number(value);
  j["units"] = "per radian; rates per q L_ref/(2 V)";
  j["periods_used"] = d.periods_used;
  j["periodic"] = d.periodic;
  j["periodic_change"] = optional_number(d.periodic_change);
  j["tolerance"] = tolerance;
  nlohmann::ordered_json nonlinearity = nlohmann::ordered_json::object();
  for (const auto& c : d.runs.front().coefficients) {
    nonlinearity[c.name] = {{"A2_over_A1", c.harmonics.nonlinearity[0]},
                            {"A3_over_A1", c.harmonics.nonlinearity[1]}};
  }
  j["nonlinearity"] = nonlinearity;
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const auto& run : d.runs) runs.push_back(run_json(run));
  j["harmonics"] = runs.front()["harmonics"];
  j["runs"] = runs;
  j["normalisation"] = d.normalisation;
  return j;
}

nlohmann::ordered_json free_oscillation_json(const FreeOscillationReport& r) {
  const dynamics::DampedFit& f = r.fit;
  nlohmann::ordered_json j;
  j["motion"] = "free";
  j["history"] = r.source;
  j["column"] = r.column;
  j["start_time"] = r.start_time;
  j["omega_d"] = f.omega_d;
  j["omega_n"] = f.omega_n;
  j["frequency"] = f.omega_d / (2.0 * std::numbers::pi);
  j["zeta"] = f.zeta;
  j["log_decrement"] = f.log_decrement;
  j["fit"] = {{"t0", f.t0},
              {"x_inf", f.x_inf},
              {"amplitude", f.amplitude},
              {"phase_deg", f.phase * kDegree},
              {"decay_rate", f.decay_rate},
              {"rms_residual", f.rms_residual},
              {"iterations", f.iterations},
              {"converged", f.converged}};
  std::optional<dynamics::PitchDerivatives> linear;
  if (r.model) {
    linear = dynamics::pitch_derivatives_from_response(f.omega_n, f.zeta, *r.model);
    j["k"] = f.omega_d * r.model->reference_length / (2.0 * r.model->speed);
    j["Cm_alpha"] = linear->Cm_alpha;
    j["Cm_q_plus_Cm_alphadot"] = linear->damping_sum;
    j["model"] = {{"inertia", r.model->inertia},
                  {"dynamic_pressure", r.model->dynamic_pressure},
                  {"reference_area", r.model->reference_area},
                  {"reference_length", r.model->reference_length},
                  {"speed", r.model->speed},
                  {"text", dynamics::pitch_model_text()}};
  } else {
    j["model"] = {{"text", dynamics::pitch_model_text()}};
  }
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& p : r.decrement) {
    nlohmann::ordered_json q = {{"time", p.time},
                                {"amplitude", p.amplitude},
                                {"log_decrement", p.log_decrement},
                                {"zeta", p.zeta},
                                {"omega_d", p.omega_d}};
    if (r.model) {
      const double omega_n = p.omega_d / std::sqrt(1.0 - p.zeta * p.zeta);
      q["Cm_q_plus_Cm_alphadot"] =
          dynamics::pitch_derivatives_from_response(omega_n, p.zeta, *r.model).damping_sum;
    }
    points.push_back(q);
  }
  j["amplitude_decrement"] = points;
  return j;
}

void write_json_atomically(const std::string& path, const nlohmann::ordered_json& j) {
  write_file_atomically(path, j.dump(2) + "\n");
}

}  // namespace redyn::apps
