#pragma once
/// \file
/// \brief Where a time-accurate run ends (time.end_time). The physical time is a sum of steps,
///        so after N steps of end_time / N it falls some ulps short of end_time; compared
///        exactly, the run would take one more step of ~1e-14, a sliver step with a BDF2 step
///        ratio near zero and a history row of its own.

namespace redyn::dynamics {

/// Relative tolerance on end_time: more than the rounding of a sum of a million steps, less
/// than any physical step.
inline constexpr double end_time_tolerance = 1e-10;

/// \brief Whether time t has reached end_time (> 0; 0: no end time) within the tolerance.
inline bool end_time_reached(double t, double end_time) {
  return end_time > 0.0 && t >= end_time - end_time_tolerance * end_time;
}

/// \brief The step dt from time t, shortened (or stretched within the tolerance) so that a
///        step that reaches end_time ends on it.
inline double step_to_end_time(double t, double dt, double end_time) {
  return end_time_reached(t + dt, end_time) ? end_time - t : dt;
}

}  // namespace redyn::dynamics
