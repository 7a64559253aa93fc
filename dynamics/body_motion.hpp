#pragma once
/// \file
/// \brief A moving body as the flow coupling sees it: settings in, the grid's rigid transform
///        at every stage out, loads of each stage in.
///
/// Each of the six degrees of freedom is Locked, Prescribed by a MotionLaw, or Free (6-DOF);
/// see DofSettings. A typical coupled SSP-RK3 step:
///
///   motion.begin_step(dt);
///   for (int s = 0; s < motion.stage_count(); ++s) {
///     move_grid(motion.transform());        // x(t_s), grid velocities at t_s
///     flow_stage(s);                        // loads about a stated inertial point
///     motion.stage(s, Loads::from_arrays(w.force, w.moment, moment_point));
///   }
///
/// Fully prescribed motion needs no loads: transform_at(t) gives the grid at any time, and
/// stage() may be called with empty loads.

#include "dynamics/body_model.hpp"
#include "dynamics/body_settings.hpp"
#include "dynamics/rigid_body.hpp"
#include "dynamics/rigid_body_integrator.hpp"
#include "dynamics/rigid_transform.hpp"

namespace redyn::dynamics {

/// \brief One body: its model, its integrator, and what it reports.
class BodyMotion {
 public:
  /// \brief Throws std::invalid_argument for inconsistent settings.
  explicit BodyMotion(const BodySettings& settings);

  const BodySettings& settings() const { return m_integrator.model().settings(); }
  const BodyModel& model() const { return m_integrator.model(); }
  const RigidBodyIntegrator& integrator() const { return m_integrator; }
  /// \brief No Free degree of freedom: loads are not needed.
  bool fully_prescribed() const { return model().fully_prescribed(); }

  /// \brief Time of the current (stage) state.
  double time() const { return m_integrator.time(); }
  /// \brief Centre-of-mass state at time().
  RigidBodyState state() const { return m_integrator.state(); }
  /// \brief The grid's transform at time() (the stage state).
  RigidTransform transform() const { return m_integrator.transform(); }
  /// \brief Fully prescribed motion: the grid's transform at any time (analytic).
  RigidTransform transform_at(double t) const;
  /// \brief Inertial position of the pivot.
  Eigen::Vector3d pivot_position() const { return m_integrator.vector().segment<3>(0); }
  /// \brief 2-D angle of attack of the body, degrees (nose-up positive = rotation about -z).
  double alpha_deg() const { return state().alpha_deg(); }
  /// \brief Reaction of the constraints under the last loads handed over (at their state);
  ///        zero before any. Solved when asked, not at every stage (the time loop never reads
  ///        it, and the solve would double the 6-DOF cost of a stage).
  ConstraintReaction reaction() const;

  // Stepping: forwarded to RigidBodyIntegrator (see its protocol).
  int stage_count() const { return m_integrator.stage_count(); }
  void begin_step(double dt) { m_integrator.begin_step(dt); }
  void stage(int s, const Loads& loads);
  double iterate(const Loads& loads);
  void end_step() { m_integrator.end_step(); }
  void start(const Loads& loads);
  void correct(const Loads& loads);

 private:
  void record_reaction(const Loads& loads);

  RigidBodyIntegrator m_integrator;
  /// What reaction() needs: the last loads handed over and the state they acted on.
  bool m_reaction_recorded = false;
  double m_reaction_time = 0.0;
  BodyVector m_reaction_state = BodyVector::Zero();
  Loads m_reaction_loads;
};

}  // namespace redyn::dynamics
