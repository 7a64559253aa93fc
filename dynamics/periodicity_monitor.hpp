#pragma once
/// \file
/// \brief Stops a forced-oscillation run once its response repeats (motion.periodicity): the
///        start-up periods are discarded, and from startup_periods + analysis_periods whole
///        periods on, every period end compares the harmonics of the last period with those of
///        the period before (analyse_forced_run's periodic change, over the coefficients that
///        respond). A run that is not periodic by time.end_time stops there and says so.

#include "dynamics/flow_case.hpp"
#include "dynamics/flow_run.hpp"
#include "dynamics/forced_oscillation.hpp"

#include <optional>
#include <string>
#include <vector>

namespace redyn::dynamics {

/// \brief The case's forced pitch or plunge (motion.kind pitch or plunge) for the analysis:
///        omega from omega or k, L_ref and V of the case, amplitude, mean and phase.
ForcedMotion forced_motion_of(const FlowCase& c);

class PeriodicityMonitor {
 public:
  /// \brief For a case with motion.periodicity enabled and a pitch or plunge motion.
  explicit PeriodicityMonitor(const FlowCase& c);

  /// \brief Records a step of the forced motion (not a held step); at a period end from
  ///        startup_periods + analysis_periods on, analyses the record and returns the reason
  ///        to stop when the change is below the tolerance.
  std::optional<std::string> observe(const StepRecord& record);

  /// \brief The last check made, if any.
  const std::optional<PeriodicityCheck>& last_check() const { return m_last; }

 private:
  ForcedMotion m_motion;
  PeriodicitySettings m_settings;
  double m_period = 0.0;
  int m_next_period = 0;  ///< the next period end to check
  std::vector<std::string> m_names;
  std::vector<std::vector<double>> m_columns;  ///< time, attitude (body), coefficients
  std::optional<PeriodicityCheck> m_last;
};

}  // namespace redyn::dynamics
