#include "dynamics/flow_coupling.hpp"

#include "dynamics/flow_run.hpp"

#include <cmath>
#include <stdexcept>

namespace redyn::dynamics {

BodySettings resolve_body_settings(const FlowCase& c, double freestream_speed) {
  BodySettings b = c.motion.body;
  const double pi = std::acos(-1.0);
  if (c.motion.forced_given) {
    const ForcedMotionSettings& f = c.motion.forced;
    const auto harmonic = [&](double mean, double amplitude, double phase_deg, double scale) {
      MotionLawSettings law;
      law.kind = MotionLawSettings::Kind::Harmonic;
      law.scale = scale;
      law.mean = mean;
      law.amplitude = amplitude;
      law.phase = phase_deg * pi / 180.0;
      law.omega = f.omega;
      law.reduced_frequency = f.k;
      law.reduced_frequency_given = f.k_given;
      law.reference_length = c.loads.reference_length;
      law.reference_speed = freestream_speed;
      return law;
    };
    using Kind = ForcedMotionSettings::Kind;
    const bool yaw = f.kind == Kind::Yaw;
    if (f.kind != Kind::Plunge) {
      b.dofs[RotationZ].mode = DofSettings::Mode::Prescribed;
      // Nose-up alpha is a rotation about -z; a yawing body holds the mean attitude.
      b.dofs[RotationZ].law = harmonic(f.mean_alpha_deg - c.freestream.alpha_deg,
                                       yaw ? 0.0 : f.amplitude_deg, f.phase_deg, -pi / 180.0);
    }
    if (yaw) {
      // ZYX Euler angles: theta turns about the pitched body's y axis (up); nose right
      // (toward -z, the nose pointing to -x) is a rotation about -y.
      b.dofs[RotationY].mode = DofSettings::Mode::Prescribed;
      b.dofs[RotationY].law = harmonic(0.0, f.amplitude_deg, f.phase_deg, -pi / 180.0);
    }
    if (f.kind == Kind::Plunge || f.kind == Kind::PitchPlunge) {
      b.dofs[TranslationY].mode = DofSettings::Mode::Prescribed;
      b.dofs[TranslationY].law = harmonic(0.0, f.plunge_amplitude, f.plunge_phase_deg, 1.0);
    }
  }
  using Scheme = IntegratorSettings::Scheme;
  if (c.time.unsteady_scheme == TimeSettings::UnsteadyScheme::Rk3) {
    b.integrator.scheme = Scheme::SspRk3;
  } else {
    b.integrator.scheme = c.motion.coupling == MovingBodySettings::Coupling::Strong
                              ? Scheme::Bdf2
                              : Scheme::PredictorCorrector;
  }
  return b;
}

void record_body_state(StepRecord& r, const BodyMotion& body, double time,
                       double freestream_alpha_deg) {
  // Fully prescribed motion is analytic (the integrator is not stepped).
  const RigidBodyState s = body.fully_prescribed()
                               ? body.model().state(body.model().prescribed_vector(time))
                               : body.state();
  r.has_body = true;
  r.alpha_deg = freestream_alpha_deg + s.alpha_deg();
  const Eigen::Vector3d euler = s.euler_angles_deg();
  for (int k = 0; k < 3; ++k) {
    r.position[k] = s.position[k];
    r.velocity[k] = s.velocity[k];
    r.euler_deg[k] = euler[k];
    r.rates[k] = s.angular_velocity[k];
  }
}

BodySettings resolve_body_settings(const FlowCase& c, double freestream_speed, int dimension) {
  BodySettings settings = resolve_body_settings(c, freestream_speed);
  if (dimension == 2) {
    if (c.motion.forced_given && c.motion.forced.kind == ForcedMotionSettings::Kind::Yaw) {
      throw std::runtime_error(c.source +
                               ": motion.kind: yaw needs a 3-D mesh (a 2-D body "
                               "moves in its plane only)");
    }
    for (const int dof : {TranslationZ, RotationX, RotationY}) {
      if (settings.dofs[dof].mode != DofSettings::Mode::Locked) {
        throw std::runtime_error(c.source +
                                 ": body: a 2-D body moves in its plane only (z, roll and yaw "
                                 "must be locked)");
      }
    }
  }
  return settings;
}

}  // namespace redyn::dynamics
