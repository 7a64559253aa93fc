#include "dynamics/forced_oscillation.hpp"

#include "dynamics/rigid_body.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>

namespace redyn::dynamics {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
/// Source of the body-axis yaw coefficients.
constexpr const char* kBodyAxes = "CX, CY, CZ, Cl, Cm, Cn, phi_deg, theta_deg, psi_deg";

/// Phasor X = a1 - i b1 of the first harmonic (x = Re(X e^{i theta})).
std::complex<double> phasor(const HarmonicResult& r) {
  const Harmonic& h = r.coefficients.harmonics[0];
  return {h.cosine, -h.sine};
}

/// The attitude alpha(t), radians, for the CN/CA conversion.
std::vector<double> attitude(const HistoryTable& history, const ForcedMotion& motion,
                             std::span<const double> time) {
  std::vector<double> alpha(time.size());
  if (history.has("alpha_deg")) {
    const auto column = history.column("alpha_deg");
    for (std::size_t i = 0; i < alpha.size(); ++i) alpha[i] = column[i] * kDegree;
    return alpha;
  }
  const double phase = motion.phase_deg * kDegree;
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    alpha[i] = motion.mean_alpha_deg * kDegree;
    if (motion.kind == ForcedMotion::Kind::Pitch) {
      alpha[i] += motion.amplitude_deg * kDegree * std::sin(motion.omega * time[i] + phase);
    }
  }
  return alpha;
}

/// Yaw: the body-axis Cn, Cl and CY (flight-mechanics signs) of every sample, from the
/// flow-frame force and moment coefficients and the body's attitude R (body to flow frame):
/// F_b = R^T F, M_b = R^T M, with the mesh-axis moment M = -(Cl, Cn, Cm) (dynamics/flow_run.hpp).
struct BodyAxisSignals {
  std::vector<double> cn, cl, cy;
};

BodyAxisSignals body_axis_signals(const HistoryTable& history) {
  static constexpr std::array<const char*, 9> kNeeded{"CX", "CY",      "CZ",        "Cl",     "Cm",
                                                      "Cn", "phi_deg", "theta_deg", "psi_deg"};
  std::string missing;
  for (const char* name : kNeeded) {
    if (!history.has(name)) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", name);
  }
  if (!missing.empty()) {
    throw std::runtime_error(fmt::format(
        "{}: a yaw analysis needs the 3-D flow-frame coefficients CX, CY, CZ, Cl, Cm, Cn and the "
        "attitude phi_deg, theta_deg, psi_deg (history.csv of a 3-D moving-body run); missing: {}",
        history.source(), missing));
  }
  std::array<std::span<const double>, 9> c;
  for (std::size_t k = 0; k < kNeeded.size(); ++k) c[k] = history.column(kNeeded[k]);
  BodyAxisSignals out;
  const std::size_t n = history.rows();
  out.cn.resize(n);
  out.cl.resize(n);
  out.cy.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix3d r =
        rotation_from_euler(Eigen::Vector3d(c[6][i], c[7][i], c[8][i]) * kDegree);
    const Eigen::Vector3d force = r.transpose() * Eigen::Vector3d(c[0][i], c[1][i], c[2][i]);
    const Eigen::Vector3d moment = r.transpose() * -Eigen::Vector3d(c[3][i], c[5][i], c[4][i]);
    out.cn[i] = -moment.y();
    out.cl[i] = -moment.x();
    out.cy[i] = -force.z();
  }
  return out;
}

void check_motion(const ForcedMotion& m, const std::string& source) {
  const auto positive = [&](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::runtime_error(fmt::format("{}: {} = {} must be positive", source, what, v));
    }
  };
  positive(m.omega, "motion frequency omega");
  positive(m.reference_length, "reference length");
  positive(m.speed, "speed");
  if (m.amplitude_deg < 0.0 || m.plunge_amplitude < 0.0) {
    throw std::runtime_error(fmt::format("{}: motion amplitudes must not be negative", source));
  }
}

void add_pitch_values(Derivatives& d, const ForcedOscillationRun& run) {
  for (const auto& c : run.coefficients) {
    d.values.emplace_back(c.name + "_alpha", c.in_phase);
    d.values.emplace_back(fmt::format("{}_q_plus_{}_alphadot", c.name, c.name), c.out_of_phase);
  }
}

void add_plunge_values(Derivatives& d, const ForcedOscillationRun& run) {
  for (const auto& c : run.coefficients) {
    d.values.emplace_back(c.name + "_alpha", c.in_phase);
    d.values.emplace_back(c.name + "_alphadot", c.out_of_phase);
  }
}

void add_yaw_values(Derivatives& d, const ForcedOscillationRun& run) {
  for (const auto& c : run.coefficients) {
    d.values.emplace_back(c.name + "_beta_cos_alpha", c.in_phase);
    d.values.emplace_back(fmt::format("{}_r_minus_{}_betadot_cos_alpha", c.name, c.name),
                          c.out_of_phase);
  }
}

void summarise(Derivatives& d) {
  d.periods_used = d.runs.front().periods_used;
  d.periodic = true;
  for (const auto& run : d.runs) {
    d.periods_used = std::min(d.periods_used, run.periods_used);
    d.periodic = d.periodic && run.periodic;
    if (run.periodic_change) {
      d.periodic_change = std::max(d.periodic_change.value_or(0.0), *run.periodic_change);
    }
  }
  d.normalisation = normalisation_text(d.motion);
}

}  // namespace

const char* motion_name(ForcedMotion::Kind kind) {
  switch (kind) {
    case ForcedMotion::Kind::Pitch:
      return "pitch";
    case ForcedMotion::Kind::Plunge:
      return "plunge";
    case ForcedMotion::Kind::Yaw:
      return "yaw";
  }
  return "?";
}

const CoefficientResponse* ForcedOscillationRun::find(const std::string& name) const {
  for (const auto& c : coefficients) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

double Derivatives::value(const std::string& name) const {
  for (const auto& [n, v] : values) {
    if (n == name) return v;
  }
  throw std::out_of_range(fmt::format("no derivative '{}' in the {} results", name, motion));
}

bool Derivatives::has(const std::string& name) const {
  return std::any_of(values.begin(), values.end(), [&](const auto& p) { return p.first == name; });
}

ForcedOscillationRun analyse_forced_run(const HistoryTable& history, const ForcedMotion& motion,
                                        const HarmonicSettings& settings) {
  const std::string& source = history.source();
  check_motion(motion, source);
  ForcedOscillationRun run;
  run.motion = motion;
  run.source = source;
  run.k = motion.reduced_frequency();
  const auto time = history.column("time");
  HarmonicSettings s = settings;
  s.phase = motion.phase_deg * kDegree;
  const auto analyse = [&](std::span<const double> signal, const std::string& what) {
    try {
      return analyse_harmonics(time, signal, motion.omega, s);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(fmt::format("{}: {}: {}", source, what, e.what()));
    }
  };

  // The aerodynamic angle-of-attack change (yaw: the yaw angle), prescribed or measured: pitch
  // from alpha_deg, yaw from theta_deg (psi = -theta).
  if (motion.kind != ForcedMotion::Kind::Plunge) {
    const bool yaw = motion.kind == ForcedMotion::Kind::Yaw;
    const char* column = yaw ? "theta_deg" : "alpha_deg";
    if (motion.amplitude_deg > 0.0) {
      run.reference = "prescribed";
      run.dalpha = {0.0, -motion.amplitude_deg * kDegree};
    } else if (history.has(column)) {
      run.reference = column;
      run.dalpha = (yaw ? -1.0 : 1.0) * phasor(analyse(history.column(column), column)) * kDegree;
    } else {
      throw std::runtime_error(
          fmt::format("{}: no {} amplitude given and no {} column to measure "
                      "it from",
                      source, yaw ? "yaw" : "pitch", column));
    }
  } else {
    const double induced = motion.omega / motion.speed;  // dalpha = -hdot / V
    if (motion.plunge_amplitude > 0.0) {
      run.reference = "prescribed";
      run.dalpha = {-motion.plunge_amplitude * induced, 0.0};
    } else if (history.has("y")) {
      run.reference = "y";
      run.dalpha = std::complex<double>(0.0, -induced) * phasor(analyse(history.column("y"), "y"));
    } else {
      throw std::runtime_error(
          fmt::format("{}: no plunge amplitude given and no y column to measure it from", source));
    }
  }
  if (!(std::abs(run.dalpha) > 1e-300)) {
    throw std::runtime_error(fmt::format("{}: the {} column does not oscillate at omega = {}",
                                         source, run.reference, motion.omega));
  }

  // Coefficient signals.
  std::vector<std::pair<std::string, std::string>> wanted;  // name, column
  std::vector<double> cn, ca;
  BodyAxisSignals yaw;
  const bool yawing = motion.kind == ForcedMotion::Kind::Yaw;
  const std::string moment = yawing ? std::string() : history.first_of({"Cm", "CM"});
  if (!moment.empty()) wanted.emplace_back("Cm", moment);
  const bool wind = !yawing && history.has("CL") && history.has("CD");
  if (yawing) {
    yaw = body_axis_signals(history);
    for (const char* name : {"Cn", "Cl", "CY"}) wanted.emplace_back(name, kBodyAxes);
  } else if (history.has("CN") && history.has("CA")) {
    wanted.emplace_back("CN", "CN");
    wanted.emplace_back("CA", "CA");
  } else if (wind) {
    const auto cl = history.column("CL");
    const auto cd = history.column("CD");
    const std::vector<double> alpha = attitude(history, motion, time);
    cn.resize(time.size());
    ca.resize(time.size());
    for (std::size_t i = 0; i < time.size(); ++i) {
      cn[i] = cl[i] * std::cos(alpha[i]) + cd[i] * std::sin(alpha[i]);
      ca[i] = cd[i] * std::cos(alpha[i]) - cl[i] * std::sin(alpha[i]);
    }
    wanted.emplace_back("CN", "CL, CD, alpha");
    wanted.emplace_back("CA", "CL, CD, alpha");
  }
  if (!yawing && history.has("CL")) wanted.emplace_back("CL", "CL");
  if (!yawing && history.has("CD")) wanted.emplace_back("CD", "CD");
  if (wanted.empty()) {
    throw std::runtime_error(fmt::format(
        "{}: no coefficient column to analyse (looked for Cm or CM, CN and CA, CL, CD)", source));
  }

  run.periodic = true;
  for (const auto& [name, column] : wanted) {
    std::span<const double> signal;
    if (column == "CL, CD, alpha") {
      signal = name == "CN" ? std::span<const double>(cn) : std::span<const double>(ca);
    } else if (column == kBodyAxes) {
      signal = name == "Cn"   ? std::span<const double>(yaw.cn)
               : name == "Cl" ? std::span<const double>(yaw.cl)
                              : std::span<const double>(yaw.cy);
    } else {
      signal = history.column(column);
    }
    CoefficientResponse c;
    c.name = name;
    c.source = column;
    c.harmonics = analyse(signal, name);
    c.transfer = phasor(c.harmonics) / run.dalpha;
    // Yaw: R = -C_beta cos(alpha0) + i k (C_r - C_betadot cos(alpha0)).
    c.in_phase = yawing ? -c.transfer.real() : c.transfer.real();
    c.out_of_phase = c.transfer.imag() / run.k;
    run.periods_used = c.harmonics.periods_used;
    run.coefficients.push_back(std::move(c));
  }
  // The run is periodic when every coefficient that responds to the motion is. A coefficient
  // whose first harmonic is below 1% of the largest one (the axial force of a pitching airfoil)
  // carries no derivative worth the name, and its period-to-period change, relative to its own
  // tiny response, would otherwise decide the verdict.
  double largest = 0.0;
  for (const auto& c : run.coefficients) {
    largest = std::max(largest, c.harmonics.coefficients.harmonics[0].amplitude);
  }
  for (const auto& c : run.coefficients) {
    if (c.harmonics.coefficients.harmonics[0].amplitude < 1e-2 * largest) continue;
    run.periodic = run.periodic && c.harmonics.periodic;
    if (c.harmonics.periodic_change) {
      run.periodic_change =
          std::max(run.periodic_change.value_or(0.0), *c.harmonics.periodic_change);
    }
  }
  return run;
}

Derivatives extract_derivatives(const HistoryTable& history, const ForcedMotion& motion,
                                const HarmonicSettings& settings) {
  Derivatives d;
  d.motion = motion_name(motion.kind);
  d.runs.push_back(analyse_forced_run(history, motion, settings));
  d.k = d.runs[0].k;
  d.omega = motion.omega;
  if (motion.kind == ForcedMotion::Kind::Pitch) {
    add_pitch_values(d, d.runs[0]);
  } else if (motion.kind == ForcedMotion::Kind::Yaw) {
    add_yaw_values(d, d.runs[0]);
  } else {
    add_plunge_values(d, d.runs[0]);
  }
  summarise(d);
  return d;
}

Derivatives extract_derivatives(const HistoryTable& pitch, const ForcedMotion& pitch_motion,
                                const HistoryTable& plunge, const ForcedMotion& plunge_motion,
                                const HarmonicSettings& settings) {
  if (pitch_motion.kind != ForcedMotion::Kind::Pitch ||
      plunge_motion.kind != ForcedMotion::Kind::Plunge) {
    throw std::invalid_argument("pitch + plunge derivatives need a pitch run and a plunge run");
  }
  Derivatives d;
  d.motion = "pitch_plunge";
  d.runs.push_back(analyse_forced_run(pitch, pitch_motion, settings));
  d.runs.push_back(analyse_forced_run(plunge, plunge_motion, settings));
  const ForcedOscillationRun& p = d.runs[0];
  const ForcedOscillationRun& h = d.runs[1];
  if (std::abs(p.k - h.k) > 1e-6 * std::max(p.k, h.k)) {
    throw std::runtime_error(fmt::format(
        "{} (pitch, k = {:.8g}) and {} (plunge, k = {:.8g}): C_q and C_alphadot separate only "
        "at the same reduced frequency",
        p.source, p.k, h.source, h.k));
  }
  d.k = p.k;
  d.omega = pitch_motion.omega;
  for (const auto& c : p.coefficients) {
    const CoefficientResponse* other = h.find(c.name);
    d.values.emplace_back(c.name + "_alpha", c.in_phase);
    d.values.emplace_back(fmt::format("{}_q_plus_{}_alphadot", c.name, c.name), c.out_of_phase);
    if (!other) continue;
    d.values.emplace_back(c.name + "_alphadot", other->out_of_phase);
    d.values.emplace_back(c.name + "_q", c.out_of_phase - other->out_of_phase);
    d.values.emplace_back(c.name + "_alpha_plunge", other->in_phase);
  }
  summarise(d);
  return d;
}

std::string normalisation_text(const std::string& motion) {
  std::string text =
      "Derivatives per radian; rates non-dimensional: q_hat = q L_ref/(2 V), alphadot_hat = "
      "(dalpha/dt) L_ref/(2 V); k = omega L_ref/(2 V). Signals analysed in the motion phase "
      "theta = omega t + phi: C = C0 + sum_n a_n cos(n theta) + b_n sin(n theta); phasor "
      "X = a1 - i b1; transfer R = X_C / X_dalpha = C_alpha + i k (rate derivative). Moments "
      "nose-up positive; a negative Cm_q + Cm_alphadot is damped.";
  const std::string pitch =
      " Pitch about a fixed axis: alpha = alpha0 + A sin(theta), q = dalpha/dt; C_alpha = "
      "b1/A, C_q + C_alphadot = a1/(A k).";
  const std::string plunge =
      " Plunge: h = H sin(theta) along +y (normal to the free stream), attitude fixed; "
      "dalpha = -hdot/V = -(H omega/V) cos(theta); C_alpha = -a1/(H omega/V), C_alphadot = "
      "b1/(k H omega/V).";
  if (motion == "pitch") return text + pitch;
  if (motion == "plunge") return text + plunge;
  if (motion == "yaw") {
    return "Derivatives per radian; rates non-dimensional: r_hat = r L_ref/(2 V), betadot_hat = "
           "(dbeta/dt) L_ref/(2 V); k = omega L_ref/(2 V). Yaw about the body's vertical axis at "
           "the mean angle of attack alpha0: psi = A sin(theta), theta = omega t + phi, nose "
           "right positive; beta = -psi cos(alpha0), r = dpsi/dt. Signals analysed in the motion "
           "phase: C = C0 + sum_n a_n cos(n theta) + b_n sin(n theta); phasor X = a1 - i b1; "
           "transfer R = X_C / X_psi = -C_beta cos(alpha0) + i k (C_r - C_betadot cos(alpha0)); "
           "C_beta cos(alpha0) = -b1/A, C_r - C_betadot cos(alpha0) = a1/(A k). Cn, Cl, CY in the "
           "body's flight-mechanics axes (forward, right, down = the body's -x, -z, -y): yawing "
           "nose right, rolling right wing down and side force to the right positive; Cn_beta > 0 "
           "is weathercock stable, a negative Cn_r - Cn_betadot cos(alpha0) is damped.";
  }
  return text + pitch + plunge +
         " Pair at the same k: C_q = (C_q + C_alphadot)_pitch - C_alphadot_plunge.";
}

}  // namespace redyn::dynamics
