#include "dynamics/body_motion.hpp"

namespace redyn::dynamics {

BodyMotion::BodyMotion(const BodySettings& settings) : m_integrator(settings) {}

RigidTransform BodyMotion::transform_at(double t) const {
  return model().transform(model().prescribed_vector(t));
}

void BodyMotion::record_reaction(const Loads& loads) {
  m_reaction_recorded = true;
  m_reaction_time = m_integrator.time();
  m_reaction_state = m_integrator.vector();
  m_reaction_loads = loads;
}

ConstraintReaction BodyMotion::reaction() const {
  if (!m_reaction_recorded) return {};
  return model().reaction(m_reaction_time, m_reaction_state, m_reaction_loads);
}

void BodyMotion::stage(int s, const Loads& loads) {
  record_reaction(loads);
  m_integrator.stage(s, loads);
}

double BodyMotion::iterate(const Loads& loads) {
  record_reaction(loads);
  return m_integrator.iterate(loads);
}

void BodyMotion::start(const Loads& loads) {
  record_reaction(loads);
  m_integrator.start(loads);
}

void BodyMotion::correct(const Loads& loads) {
  record_reaction(loads);
  m_integrator.correct(loads);
}

}  // namespace redyn::dynamics
