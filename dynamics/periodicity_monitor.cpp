#include "dynamics/periodicity_monitor.hpp"

#include "dynamics/history_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace redyn::dynamics {

ForcedMotion forced_motion_of(const FlowCase& c) {
  const ForcedMotionSettings& f = c.motion.forced;
  if (!c.motion.forced_given || f.kind == ForcedMotionSettings::Kind::PitchPlunge) {
    throw std::logic_error("forced_motion_of: the case has no forced pitch, plunge or yaw");
  }
  ForcedMotion m;
  m.kind = f.kind == ForcedMotionSettings::Kind::Pitch ? ForcedMotion::Kind::Pitch
           : f.kind == ForcedMotionSettings::Kind::Yaw ? ForcedMotion::Kind::Yaw
                                                       : ForcedMotion::Kind::Plunge;
  m.speed = freestream_speed(c);
  m.reference_length = c.loads.reference_length;
  m.omega = f.k_given ? 2.0 * f.k * m.speed / m.reference_length : f.omega;
  m.mean_alpha_deg = f.mean_alpha_deg;
  m.amplitude_deg = f.amplitude_deg;
  m.plunge_amplitude = f.plunge_amplitude;
  m.phase_deg = m.kind == ForcedMotion::Kind::Plunge ? f.plunge_phase_deg : f.phase_deg;
  return m;
}

PeriodicityMonitor::PeriodicityMonitor(const FlowCase& c)
    : m_motion(forced_motion_of(c)), m_settings(c.motion.forced.periodicity) {
  m_period = 2.0 * std::numbers::pi / m_motion.omega;
  m_next_period = m_settings.startup_periods + m_settings.analysis_periods;
}

std::optional<std::string> PeriodicityMonitor::observe(const StepRecord& record) {
  if (m_names.empty()) {
    m_names.push_back("time");
    if (record.has_body) {
      for (const char* name : {"alpha_deg", "phi_deg", "theta_deg", "psi_deg"}) {
        m_names.push_back(name);
      }
    }
    for (const auto& [name, value] : record.coefficients) m_names.push_back(name);
    m_columns.resize(m_names.size());
  }
  std::size_t k = 0;
  m_columns[k++].push_back(record.time);
  if (record.has_body) {
    m_columns[k++].push_back(record.alpha_deg);
    for (const double angle : record.euler_deg) m_columns[k++].push_back(angle);
  }
  for (const auto& [name, value] : record.coefficients) m_columns[k++].push_back(value);

  // A period end: the first step at or past it (steps that divide the period land on it up to
  // rounding).
  if (record.time < (m_next_period - 1e-9) * m_period) return std::nullopt;
  const int completed = static_cast<int>(std::floor(record.time / m_period + 1e-9));
  m_next_period = completed + 1;
  HistoryTable table("the run's history", {});
  for (std::size_t c = 0; c < m_names.size(); ++c) table.set_column(m_names[c], m_columns[c]);
  HarmonicSettings settings;
  settings.periods = m_settings.analysis_periods;
  settings.tolerance = m_settings.tolerance;
  const ForcedOscillationRun run = analyse_forced_run(table, m_motion, settings);
  PeriodicityCheck check;
  check.periods = completed;
  check.change = run.periodic_change;
  check.periodic = run.periodic_change && *run.periodic_change < m_settings.tolerance;
  m_last = check;
  if (!check.periodic) return std::nullopt;
  return fmt::format("periodic after {} periods (harmonics changed {:.3g} < {:.3g})", completed,
                     *check.change, m_settings.tolerance);
}

}  // namespace redyn::dynamics
