#include "dynamics/harmonic_analysis.hpp"

#include "dynamics/eigen_dense.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace redyn::dynamics {
namespace {

constexpr int kHarmonics = 3;
constexpr int kUnknowns = 2 * kHarmonics + 1;

/// Slack, in periods, when deciding whether a window edge falls on a sample.
constexpr double kPeriodSlack = 1e-9;

void check_record(std::span<const double> time, std::span<const double> signal, double omega) {
  if (time.size() != signal.size()) {
    throw std::invalid_argument(fmt::format("harmonic analysis: {} times but {} signal values",
                                            time.size(), signal.size()));
  }
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throw std::invalid_argument(
        fmt::format("harmonic analysis: motion frequency omega = {} must be positive", omega));
  }
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(time[i]) || !std::isfinite(signal[i])) {
      throw std::invalid_argument(
          fmt::format("harmonic analysis: sample {} (t = {}) is not finite", i, time[i]));
    }
    if (i > 0 && !(time[i] > time[i - 1])) {
      throw std::invalid_argument(
          fmt::format("harmonic analysis: times must increase (sample {}: t = {} after t = {})", i,
                      time[i], time[i - 1]));
    }
  }
}

}  // namespace

Harmonic make_harmonic(double cosine, double sine) {
  return {cosine, sine, std::hypot(cosine, sine), std::atan2(cosine, sine)};
}

int whole_periods(std::span<const double> time, double omega) {
  if (time.size() < 2 || !(omega > 0.0)) return 0;
  const double period = 2.0 * std::numbers::pi / omega;
  return static_cast<int>(std::floor((time.back() - time.front()) / period + kPeriodSlack));
}

HarmonicCoefficients fourier_coefficients(std::span<const double> time,
                                          std::span<const double> signal, double omega,
                                          double phase, double t_start, double t_end) {
  check_record(time, signal, omega);
  const double slack = kPeriodSlack * 2.0 * std::numbers::pi / omega;
  const auto first = std::lower_bound(time.begin(), time.end(), t_start - slack) - time.begin();
  const auto last = std::upper_bound(time.begin(), time.end(), t_end + slack) - time.begin();
  const auto count = last - first;
  if (count < kUnknowns + 1) {
    throw std::invalid_argument(
        fmt::format("harmonic analysis: {} samples in [{}, {}]; at least {} are needed to "
                    "resolve {} harmonics",
                    count, t_start, t_end, kUnknowns + 1, kHarmonics));
  }
  // Weighted normal equations G x = r with trapezoid weights; G is diagonal on uniform samples.
  Eigen::Matrix<double, kUnknowns, kUnknowns> gram =
      Eigen::Matrix<double, kUnknowns, kUnknowns>::Zero();
  Eigen::Matrix<double, kUnknowns, 1> rhs = Eigen::Matrix<double, kUnknowns, 1>::Zero();
  Eigen::Matrix<double, kUnknowns, 1> basis;
  for (auto i = first; i < last; ++i) {
    const double left = i > first ? time[i] - time[i - 1] : 0.0;
    const double right = i + 1 < last ? time[i + 1] - time[i] : 0.0;
    const double weight = 0.5 * (left + right);
    const double theta = omega * time[i] + phase;
    basis[0] = 1.0;
    for (int n = 1; n <= kHarmonics; ++n) {
      basis[2 * n - 1] = std::cos(n * theta);
      basis[2 * n] = std::sin(n * theta);
    }
    gram.noalias() += weight * basis * basis.transpose();
    rhs.noalias() += (weight * signal[i]) * basis;
  }
  const Eigen::Matrix<double, kUnknowns, 1> x = gram.ldlt().solve(rhs);
  HarmonicCoefficients c;
  c.offset = x[0];
  for (int n = 1; n <= kHarmonics; ++n) c.harmonics[n - 1] = make_harmonic(x[2 * n - 1], x[2 * n]);
  return c;
}

double evaluate(const HarmonicCoefficients& c, double omega, double phase, double t) {
  const double theta = omega * t + phase;
  double value = c.offset;
  for (int n = 1; n <= kHarmonics; ++n) {
    const Harmonic& h = c.harmonics[n - 1];
    value += h.cosine * std::cos(n * theta) + h.sine * std::sin(n * theta);
  }
  return value;
}

HarmonicResult analyse_harmonics(std::span<const double> time, std::span<const double> signal,
                                 double omega, const HarmonicSettings& settings) {
  check_record(time, signal, omega);
  if (settings.skip_periods < 0 || settings.periods < 0) {
    throw std::invalid_argument("harmonic analysis: negative period counts");
  }
  if (time.size() < 2) throw std::invalid_argument("harmonic analysis: fewer than two samples");
  const double period = 2.0 * std::numbers::pi / omega;
  const double record = time.back() - time.front();
  const int total = whole_periods(time, omega);
  const int available = total - settings.skip_periods;
  if (available < 1 || available < settings.periods) {
    throw std::invalid_argument(fmt::format(
        "harmonic analysis: the record spans {:.6g} periods of 2 pi / omega = {:.6g} "
        "(t = {:.6g} to {:.6g}); {} start-up period(s) skipped and {} to analyse need more",
        record / period, period, time.front(), time.back(), settings.skip_periods,
        settings.periods > 0 ? std::to_string(settings.periods) : std::string("at least one")));
  }
  HarmonicResult result;
  result.periods_used = settings.periods > 0 ? settings.periods : available;
  result.end_time = time.back();
  result.start_time = time.back() - result.periods_used * period;
  result.coefficients =
      fourier_coefficients(time, signal, omega, settings.phase, result.start_time, result.end_time);
  const double slack = kPeriodSlack * period;
  double square_sum = 0.0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < result.start_time - slack) continue;
    const double r = signal[i] - evaluate(result.coefficients, omega, settings.phase, time[i]);
    square_sum += r * r;
    ++result.samples;
  }
  result.residual_rms = std::sqrt(square_sum / result.samples);
  const auto& h = result.coefficients.harmonics;
  if (h[0].amplitude > 0.0) {
    result.nonlinearity = {h[1].amplitude / h[0].amplitude, h[2].amplitude / h[0].amplitude};
  }
  if (available >= 2) {
    const HarmonicCoefficients last = fourier_coefficients(time, signal, omega, settings.phase,
                                                           time.back() - period, time.back());
    const HarmonicCoefficients previous = fourier_coefficients(
        time, signal, omega, settings.phase, time.back() - 2.0 * period, time.back() - period);
    double change = std::abs(last.offset - previous.offset);
    for (int n = 0; n < kHarmonics; ++n) {
      change = std::max({change, std::abs(last.harmonics[n].cosine - previous.harmonics[n].cosine),
                         std::abs(last.harmonics[n].sine - previous.harmonics[n].sine)});
    }
    // Relative to the response; a coefficient that hardly responds (first harmonic below 1e-3
    // of its mean level) is compared with its mean level instead.
    const double scale = std::max(last.harmonics[0].amplitude, 1e-3 * std::abs(last.offset));
    result.periodic_change = change == 0.0 ? 0.0
                             : scale > 0.0 ? change / scale
                                           : std::numeric_limits<double>::infinity();
    result.periodic = *result.periodic_change < settings.tolerance;
  }
  return result;
}

}  // namespace redyn::dynamics
