#include "dynamics/free_flight_identification.hpp"

#include "dynamics/eigen_dense.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace redyn::dynamics {
namespace {

constexpr double kPi = std::numbers::pi;

/// Parameters of the fit: x_inf, c1, c2, sigma, omega with
/// x = x_inf + e^{-sigma tau} (c1 cos(omega tau) + c2 sin(omega tau)).
using Parameters = Eigen::Matrix<double, 5, 1>;

double model(const Parameters& p, double tau) {
  const double e = std::exp(-p[3] * tau);
  return p[0] + e * (p[1] * std::cos(p[4] * tau) + p[2] * std::sin(p[4] * tau));
}

/// Offset and amplitudes for fixed sigma, omega (linear least squares).
void linear_part(Parameters& p, std::span<const double> time, std::span<const double> x) {
  Eigen::MatrixXd a(time.size(), 3);
  Eigen::VectorXd b(time.size());
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double tau = time[i] - time[0];
    const double e = std::exp(-p[3] * tau);
    a(i, 0) = 1.0;
    a(i, 1) = e * std::cos(p[4] * tau);
    a(i, 2) = e * std::sin(p[4] * tau);
    b[i] = x[i];
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
}

double cost(const Parameters& p, std::span<const double> time, std::span<const double> x) {
  double s = 0.0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double r = model(p, time[i] - time[0]) - x[i];
    s += r * r;
  }
  return s;
}

}  // namespace

double noise_level(std::span<const double> x) {
  if (x.size() < 3) return 0.0;
  std::vector<double> d(x.size() - 2);
  for (std::size_t i = 0; i + 2 < x.size(); ++i) d[i] = std::abs(x[i + 2] - 2.0 * x[i + 1] + x[i]);
  const auto middle = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), middle, d.end());
  // Median of |N(0, 6 sigma^2)| is 0.6745 sqrt(6) sigma.
  return *middle / (0.6744897501960817 * std::sqrt(6.0));
}

double DampedFit::evaluate(double t) const {
  const double tau = t - t0;
  return x_inf + amplitude * std::exp(-decay_rate * tau) * std::cos(omega_d * tau + phase);
}

std::vector<Extremum> find_extrema(std::span<const double> time, std::span<const double> x,
                                   double min_swing) {
  std::vector<Extremum> out;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const bool maximum = x[i] >= x[i - 1] && x[i] > x[i + 1];
    const bool minimum = x[i] <= x[i - 1] && x[i] < x[i + 1];
    if (!maximum && !minimum) continue;
    // Parabola through the three samples (any spacing): vertex time and value.
    const double t0 = time[i - 1], t1 = time[i], t2 = time[i + 1];
    const double d1 = (x[i] - x[i - 1]) / (t1 - t0);
    const double d2 = (x[i + 1] - x[i]) / (t2 - t1);
    const double curvature = (d2 - d1) / (t2 - t0);  // half the second derivative
    Extremum e{t1, x[i], maximum};
    if (curvature != 0.0) {
      // x(t) = x[i] + slope (t - t1) + curvature (t - t1)^2, slope at t1 of the parabola.
      const double slope = d1 + curvature * (t1 - t0);
      const double shift = std::clamp(-slope / (2.0 * curvature), t0 - t1, t2 - t1);
      e.time = t1 + shift;
      e.value = x[i] + slope * shift + curvature * shift * shift;
    }
    if (!out.empty() && out.back().maximum == e.maximum) {
      const bool more = e.maximum ? e.value > out.back().value : e.value < out.back().value;
      if (more) out.back() = e;
      continue;
    }
    if (!out.empty() && std::abs(e.value - out.back().value) < min_swing) continue;
    out.push_back(e);
  }
  return out;
}

std::vector<DecrementPoint> amplitude_decrement(std::span<const double> time,
                                                std::span<const double> x) {
  const std::vector<Extremum> e = find_extrema(time, x);
  std::vector<DecrementPoint> out;
  for (std::size_t i = 0; i + 2 < e.size(); ++i) {
    const double h0 = std::abs(e[i + 1].value - e[i].value);
    const double h1 = std::abs(e[i + 2].value - e[i + 1].value);
    if (!(h0 > 0.0) || !(h1 > 0.0)) continue;
    DecrementPoint p;
    p.time = e[i + 1].time;
    p.amplitude = 0.5 * std::sqrt(h0 * h1);
    p.log_decrement = 2.0 * std::log(h0 / h1);
    p.zeta = p.log_decrement / std::hypot(2.0 * kPi, p.log_decrement);
    p.omega_d = 2.0 * kPi / (e[i + 2].time - e[i].time);
    out.push_back(p);
  }
  return out;
}

DampedFit fit_damped_oscillation(std::span<const double> time, std::span<const double> x,
                                 const DampedFitSettings& settings) {
  if (time.size() != x.size()) {
    throw std::invalid_argument(
        fmt::format("damped fit: {} times but {} values", time.size(), x.size()));
  }
  // Initial guess from the extrema that swing by more than 5 % of the record's range and more
  // than 8 noise levels, so that noise blips do not count as half-periods (the least-squares
  // fit then uses every sample).
  const auto [low, high] = std::minmax_element(x.begin(), x.end());
  const double range = x.empty() ? 0.0 : *high - *low;
  const std::vector<Extremum> extrema =
      find_extrema(time, x, std::max(0.05 * range, 8.0 * noise_level(x)));
  if (extrema.size() < 2) {
    throw std::invalid_argument(fmt::format(
        "damped fit: {} extrema in the record (t = {} to {}); at least two (half "
        "a period) are needed",
        extrema.size(), time.empty() ? 0.0 : time.front(), time.empty() ? 0.0 : time.back()));
  }
  // Initial guess: half-period from the extrema spacing, decay from the swings.
  Parameters p = Parameters::Zero();
  const double half_period =
      (extrema.back().time - extrema.front().time) / static_cast<double>(extrema.size() - 1);
  p[4] = kPi / half_period;
  if (extrema.size() >= 3) {
    // Least-squares slope of ln(swing) against time: -sigma.
    double st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
    const auto n = static_cast<double>(extrema.size() - 1);
    for (std::size_t i = 0; i + 1 < extrema.size(); ++i) {
      const double t = 0.5 * (extrema[i].time + extrema[i + 1].time);
      const double y = std::log(std::abs(extrema[i + 1].value - extrema[i].value));
      st += t;
      sy += y;
      stt += t * t;
      sty += t * y;
    }
    p[3] = -(n * sty - st * sy) / (n * stt - st * st);
  }
  linear_part(p, time, x);

  // Levenberg-Marquardt on all five parameters.
  const std::size_t m = time.size();
  Eigen::MatrixXd jacobian(m, 5);
  Eigen::VectorXd residual(m);
  double lambda = 1e-3;
  double current = cost(p, time, x);
  DampedFit fit;
  for (int iteration = 0; iteration < settings.max_iterations; ++iteration) {
    fit.iterations = iteration + 1;
    for (std::size_t i = 0; i < m; ++i) {
      const double tau = time[i] - time[0];
      const double e = std::exp(-p[3] * tau);
      const double c = std::cos(p[4] * tau), s = std::sin(p[4] * tau);
      const double wave = p[1] * c + p[2] * s;
      jacobian(i, 0) = 1.0;
      jacobian(i, 1) = e * c;
      jacobian(i, 2) = e * s;
      jacobian(i, 3) = -tau * e * wave;
      jacobian(i, 4) = tau * e * (-p[1] * s + p[2] * c);
      residual[i] = p[0] + e * wave - x[i];
    }
    const Eigen::Matrix<double, 5, 5> normal = jacobian.transpose() * jacobian;
    const Eigen::Matrix<double, 5, 1> gradient = jacobian.transpose() * residual;
    bool improved = false;
    Parameters step = Parameters::Zero();
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      Eigen::Matrix<double, 5, 5> damped = normal;
      for (int j = 0; j < 5; ++j) damped(j, j) *= 1.0 + lambda;
      step = damped.ldlt().solve(-gradient);
      const Parameters trial = p + step;
      const double trial_cost = cost(trial, time, x);
      if (trial_cost <= current) {
        p = trial;
        const double previous = current;
        current = trial_cost;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        if (previous - current <= 1e-15 * previous) fit.converged = true;
      } else {
        lambda *= 10.0;
      }
    }
    const double relative_step =
        std::max(std::abs(step[3]), std::abs(step[4])) / std::hypot(p[3], p[4]);
    if (!improved || relative_step < 1e-14 || current == 0.0) fit.converged = true;
    if (fit.converged) break;
  }
  fit.t0 = time[0];
  fit.x_inf = p[0];
  fit.amplitude = std::hypot(p[1], p[2]);
  fit.phase = std::atan2(-p[2], p[1]);
  fit.decay_rate = p[3];
  fit.omega_d = std::abs(p[4]);
  if (p[4] < 0.0) fit.phase = -fit.phase;
  fit.omega_n = std::hypot(fit.omega_d, fit.decay_rate);
  fit.zeta = fit.decay_rate / fit.omega_n;
  fit.log_decrement = 2.0 * kPi * fit.decay_rate / fit.omega_d;
  fit.rms_residual = std::sqrt(current / static_cast<double>(m));
  return fit;
}

PitchDynamicsParameters per_unit_span(double inertia_star, double density, double chord,
                                      double speed) {
  PitchDynamicsParameters p;
  p.inertia = inertia_star * density * std::pow(chord, 4);
  p.dynamic_pressure = 0.5 * density * speed * speed;
  p.reference_area = chord;
  p.reference_length = chord;
  p.speed = speed;
  return p;
}

PitchResponse predict_pitch_response(const PitchDerivatives& d, const PitchDynamicsParameters& p) {
  const double qsl = p.dynamic_pressure * p.reference_area * p.reference_length;
  if (!(d.Cm_alpha < 0.0)) {
    throw std::invalid_argument(fmt::format(
        "pitch model: Cm_alpha = {} is not statically stable (< 0): no oscillation", d.Cm_alpha));
  }
  PitchResponse r;
  r.omega_n = std::sqrt(-qsl * d.Cm_alpha / p.inertia);
  r.zeta = -qsl * p.reference_length * d.damping_sum / (4.0 * p.speed * p.inertia * r.omega_n);
  if (!(std::abs(r.zeta) < 1.0)) {
    throw std::invalid_argument(fmt::format(
        "pitch model: damping ratio {} is not below 1 in magnitude: no oscillation", r.zeta));
  }
  r.omega_d = r.omega_n * std::sqrt(1.0 - r.zeta * r.zeta);
  r.decay_rate = r.zeta * r.omega_n;
  r.log_decrement = 2.0 * kPi * r.zeta / std::sqrt(1.0 - r.zeta * r.zeta);
  r.k = r.omega_d * p.reference_length / (2.0 * p.speed);
  return r;
}

PitchDerivatives pitch_derivatives_from_response(double omega_n, double zeta,
                                                 const PitchDynamicsParameters& p) {
  const double qsl = p.dynamic_pressure * p.reference_area * p.reference_length;
  PitchDerivatives d;
  d.Cm_alpha = -p.inertia * omega_n * omega_n / qsl;
  d.damping_sum = -4.0 * p.speed * p.inertia * omega_n * zeta / (qsl * p.reference_length);
  return d;
}

std::string pitch_model_text() {
  return "Linear 1-DOF pitch about a fixed pivot (REFERENCES.md section 10): I thetaddot = "
         "q_inf S l [Cm_alpha theta + D (l/(2 V)) thetadot], D = Cm_q + Cm_alphadot; "
         "omega_n^2 = -q_inf S l Cm_alpha / I, zeta = -q_inf S l^2 D / (4 V I omega_n), "
         "omega_d = omega_n sqrt(1 - zeta^2), Lambda = 2 pi zeta / sqrt(1 - zeta^2). Fit: x = "
         "x_inf + A exp(-zeta omega_n (t - t0)) cos(omega_d (t - t0) + phi).";
}

}  // namespace redyn::dynamics
