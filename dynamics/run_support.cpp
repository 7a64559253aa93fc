#include "dynamics/run_support.hpp"

#include "dynamics/end_time.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace redyn::dynamics {

double reference_dynamic_pressure(const FlowCase& c, double rho, double p) {
  const double speed2 = c.freestream.mach * c.freestream.mach * c.gas.gamma * p / rho;
  return speed2 > 0.0 ? 0.5 * rho * speed2 : p;
}

Coefficients coefficients_of(const kernels::Wrench& w, int dimension, const FlowCase& c, double q) {
  const double pi = std::acos(-1.0);
  const double a = c.freestream.alpha_deg * pi / 180.0;
  const double b = c.freestream.beta_deg * pi / 180.0;
  const double qs = q * c.loads.reference_area;
  const double qsl = qs * c.loads.reference_length;
  const double cx = w.force[0] / qs, cy = w.force[1] / qs, cz = w.force[2] / qs;
  if (dimension == 2) {
    return {{"CL", -cx * std::sin(a) + cy * std::cos(a)},
            {"CD", cx * std::cos(a) + cy * std::sin(a)},
            {"CM", -w.moment[2] / qsl},
            {"CX", cx},
            {"CY", cy}};
  }
  // Wind axes: drag along the free stream d, lift along l in the x-y plane, side force to the
  // right, s = l x d (the flight-mechanics y axis, -z at alpha = beta = 0).
  const double d[3] = {std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b)};
  const double l[3] = {-std::sin(a), std::cos(a), 0.0};
  const double s[3] = {std::cos(a) * std::sin(b), std::sin(a) * std::sin(b), -std::cos(b)};
  const double f[3] = {cx, cy, cz};
  const auto along = [&](const double(&e)[3]) { return f[0] * e[0] + f[1] * e[1] + f[2] * e[2]; };
  return {{"CX", cx},
          {"CY", cy},
          {"CZ", cz},
          {"Cl", -w.moment[0] / qsl},
          {"Cm", -w.moment[2] / qsl},
          {"Cn", -w.moment[1] / qsl},
          {"CL", along(l)},
          {"CD", along(d)},
          {"CS", along(s)}};
}

std::string format_duration(double seconds) {
  const long s = std::lround(seconds);
  return fmt::format("{:02d}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
}

double relative_residuals(StepRecord& record, std::vector<double>& first) {
  if (first.empty()) first = record.residual;
  record.residual_relative.clear();
  for (std::size_t k = 0; k < record.residual.size(); ++k) {
    record.residual_relative.push_back(first[k] > 0.0 ? record.residual[k] / first[k] : 0.0);
  }
  return record.residual_relative[0] > 0.0 ? -std::log10(record.residual_relative[0])
                                           : std::numeric_limits<double>::infinity();
}

bool residual_diverged(double drop, const TimeSettings& time) {
  return -drop >= time.divergence_orders;
}

std::string residual_growth_message(double drop, const TimeSettings& time,
                                    const std::string& where) {
  return fmt::format(
      "the density residual rose {:.3g} orders above the first step's (time.divergence_orders "
      "{:g}); the largest is at {}",
      -drop, time.divergence_orders, where);
}

std::string state_growth_message(double growth, double rho_ref, double energy_ref,
                                 const TimeSettings& time, const std::string& where) {
  return fmt::format(
      "the density or total energy at {} grew to {:.3g} x the initial state's largest (density "
      "{:.4g}, energy {:.4g}; time.divergence_growth_factor {:g})",
      where, growth, rho_ref, energy_ref, time.divergence_growth_factor);
}

std::string progress_head(const StepRecord& record, double drop) {
  std::string line = fmt::format("step {:6d}  t {:.5g}  res {:.3e} ({:+.2f})", record.step,
                                 record.time, record.residual[0], -drop);
  for (std::size_t k = 0; k < 2 && k < record.coefficients.size(); ++k) {
    line += fmt::format("  {} {:.5f}", record.coefficients[k].first, record.coefficients[k].second);
  }
  return line;
}

bool CoefficientWindow::settled(const Coefficients& latest) {
  if (m_time.coefficient_tolerance <= 0.0) return true;
  m_window.push_back(latest);
  if (static_cast<int>(m_window.size()) > m_time.coefficient_window) m_window.pop_front();
  if (static_cast<int>(m_window.size()) < m_time.coefficient_window) return false;
  double variation = 0.0;
  for (std::size_t k = 0; k < latest.size(); ++k) {
    double lo = m_window.front()[k].second, hi = lo;
    for (const auto& w : m_window) {
      lo = std::min(lo, w[k].second);
      hi = std::max(hi, w[k].second);
    }
    variation = std::max(variation, hi - lo);
  }
  return variation < m_time.coefficient_tolerance;
}

StoppingRule::StoppingRule(const FlowCase& c)
    : m_time(c.time), m_window(c.time), m_first_order_steps(c.numerics.first_order_steps) {
  if (c.motion.forced_given && c.motion.forced.periodicity.enabled) m_periodicity.emplace(c);
}

bool StoppingRule::stop_after(const StepRecord& record, double drop, RunResult& result) {
  const auto reason = reason_after(record, drop);
  if (!reason) return false;
  result.converged = true;
  result.stop_reason = *reason;
  result.periodicity = periodicity();
  return true;
}

std::optional<std::string> StoppingRule::reason_after(const StepRecord& record, double drop) {
  if (m_time.mode == TimeSettings::Mode::Unsteady) {
    if (m_periodicity) {
      if (auto reason = m_periodicity->observe(record)) return reason;
    }
    if (end_time_reached(record.time, m_time.end_time)) {
      const auto check = periodicity();
      if (check && check->change) {
        return fmt::format(
            "end time reached, not periodic (harmonics changed {:.3g} after {} "
            "periods)",
            *check->change, check->periods);
      }
      return "end time reached";
    }
    return std::nullopt;
  }
  // A converged first-order start is not the converged solution of the case's scheme.
  if (record.step <= m_first_order_steps) return std::nullopt;
  const bool settled = m_window.settled(record.coefficients);
  if (drop >= m_time.residual_drop_orders && settled) {
    return fmt::format("residual dropped {:.2f} orders", drop);
  }
  return std::nullopt;
}

std::optional<PeriodicityCheck> StoppingRule::periodicity() const {
  if (!m_periodicity) return std::nullopt;
  return m_periodicity->last_check();
}

}  // namespace redyn::dynamics
