#pragma once
/// \file
/// \brief Dynamic stability derivatives from forced harmonic pitch, plunge and yaw oscillations.
///
/// Linear model of a coefficient about the mean state (rates non-dimensional, radians):
///   C(t) = C0 + C_alpha dalpha + C_q q_hat + C_alphadot alphadot_hat,
///   q_hat = q L_ref / (2 V), alphadot_hat = (dalpha/dt) L_ref / (2 V), k = omega L_ref / (2 V).
/// Every signal x is analysed in the motion phase theta = omega t + phi
/// (dynamics/harmonic_analysis.hpp); its first harmonic a1 cos(theta) + b1 sin(theta) has the
/// phasor X = a1 - i b1 (x = Re(X e^{i theta})). The transfer R = X_C / X_dalpha between the
/// coefficient and the aerodynamic angle-of-attack change then is
///   pitch:  R = C_alpha + i k (C_q + C_alphadot)   (q = dalpha/dt for pitch about a fixed axis)
///   plunge: R = C_alpha + i k C_alphadot           (q = 0)
/// and a pitch run plus a plunge run at the same k separate C_q from C_alphadot.
///
/// Pitch: alpha(t) = alpha0 + A sin(omega t + phi), so X_dalpha = -i A and
///   C_alpha = b1 / A,  C_q + C_alphadot = a1 / (A k).
/// Plunge: h(t) = H sin(omega t + phi), h positive along +y (normal to the free stream, the lift
/// direction at alpha = 0), attitude fixed; the induced angle is dalpha = -hdot / V =
/// -(H omega / V) cos(theta), so X_dalpha = -H omega / V and
///   C_alpha = -a1 / (H omega / V),  C_alphadot = b1 / (k H omega / V).
/// Moments are nose-up positive (CM/Cm of history.csv); a negative damping sum
/// Cm_q + Cm_alphadot is damped.
///
/// Coefficients analysed, where the history has them: Cm (column `Cm`, 3-D, or `CM`, 2-D), CN
/// and CA (columns `CN`, `CA`, or else from CL and CD with the attitude alpha(t):
/// CN = CL cos(alpha) + CD sin(alpha), CA = CD cos(alpha) - CL sin(alpha)), CL and CD.
/// alpha(t) is the angle between the free stream and the body x axis: the `alpha_deg` column
/// when there is one, otherwise the prescribed motion (alpha0 in plunge).
///
/// Yaw (3-D): psi(t) = A sin(omega t + phi) about the body's vertical axis at the mean angle of
/// attack alpha0, nose right positive (a rotation about the body's -y: the grid's Euler angle
/// theta = -psi, dynamics/flow_coupling.cpp). To first order the sideslip is
/// beta = -psi cos(alpha0) and the yaw rate r = dpsi/dt, so with
///   C(t) = C0 + C_beta beta + C_r r_hat + C_betadot betadot_hat,
///   r_hat = r L_ref / (2 V), betadot_hat = (dbeta/dt) L_ref / (2 V),
/// the transfer R = X_C / X_psi is
///   R = -C_beta cos(alpha0) + i k (C_r - C_betadot cos(alpha0)),
/// X_psi = -i A, and the outputs are the classical forced-yaw combinations
///   C_beta cos(alpha0) = -Re(R) = -b1 / A,  C_r - C_betadot cos(alpha0) = Im(R) / k = a1 / (A k).
/// They are formed for Cn, Cl and CY in the body's flight-mechanics axes (forward -x, right -z,
/// down -y of the body; yawing nose right, rolling right wing down, side force to the right
/// positive), computed at every sample from the flow-frame columns CX, CY, CZ, Cl, Cm, Cn of
/// history.csv (dynamics/flow_run.hpp) and the attitude columns phi_deg, theta_deg, psi_deg.
/// A weathercock-stable body has Cn_beta > 0; a negative Cn_r - Cn_betadot cos(alpha0) is
/// damped.

#include "dynamics/harmonic_analysis.hpp"
#include "dynamics/history_table.hpp"

#include <complex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace redyn::dynamics {

/// \brief The forced motion of one run.
struct ForcedMotion {
  enum class Kind { Pitch, Plunge, Yaw };
  Kind kind = Kind::Pitch;
  double omega = 0.0;             ///< angular frequency, radians per time unit
  double reference_length = 1.0;  ///< L_ref of q_hat = q L_ref / (2 V)
  double speed = 1.0;             ///< free-stream speed V
  double mean_alpha_deg = 0.0;    ///< alpha0, degrees
  /// Pitch or yaw amplitude A, degrees; 0: measured from the `alpha_deg` column (pitch) or the
  /// `theta_deg` column (yaw, psi = -theta).
  double amplitude_deg = 0.0;
  /// Plunge amplitude H, length units of L_ref; 0: measured from the `y` column.
  double plunge_amplitude = 0.0;
  double phase_deg = 0.0;  ///< phi, degrees

  /// \brief k = omega L_ref / (2 V).
  double reduced_frequency() const { return omega * reference_length / (2.0 * speed); }
};

/// \brief Name of a motion kind: "pitch", "plunge" or "yaw".
const char* motion_name(ForcedMotion::Kind kind);

/// \brief One coefficient of one run.
struct CoefficientResponse {
  std::string name;  ///< pitch, plunge: Cm, CN, CA, CL or CD; yaw: Cn, Cl or CY (body axes)
  /// The column, or the columns it is computed from ("CL, CD, alpha" for CN and CA; the
  /// flow-frame coefficients and the attitude for the body-axis yaw coefficients).
  std::string source;
  HarmonicResult harmonics;
  std::complex<double> transfer;  ///< X_C / X_dalpha (yaw: X_C / X_psi)
  /// Re(transfer): C_alpha; yaw: -Re(transfer) = C_beta cos(alpha0).
  double in_phase = 0.0;
  /// Im(transfer) / k: C_q + C_alphadot (pitch), C_alphadot (plunge),
  /// C_r - C_betadot cos(alpha0) (yaw).
  double out_of_phase = 0.0;
};

/// \brief One analysed run.
struct ForcedOscillationRun {
  ForcedMotion motion;
  std::string source;     ///< history file
  double k = 0.0;         ///< reduced frequency
  std::string reference;  ///< where dalpha (yaw: psi) comes from: "prescribed" or the column
  /// Phasor X_dalpha of the aerodynamic angle change (yaw: X_psi of the yaw angle), radians.
  std::complex<double> dalpha;
  std::vector<CoefficientResponse> coefficients;
  int periods_used = 0;
  bool periodic = false;                  ///< every coefficient periodic
  std::optional<double> periodic_change;  ///< the largest over the coefficients

  /// \brief The coefficient of that name, or nullptr.
  const CoefficientResponse* find(const std::string& name) const;
};

/// \brief Derivatives of a pitch run, a plunge run, or a pitch + plunge pair.
struct Derivatives {
  std::string motion;  ///< "pitch", "plunge" or "pitch_plunge"
  double k = 0.0;
  double omega = 0.0;
  /// Named derivatives in output order, per coefficient X: pitch X_alpha,
  /// X_q_plus_X_alphadot; plunge X_alpha, X_alphadot; pair X_alpha, X_q_plus_X_alphadot,
  /// X_alphadot, X_q and X_alpha_plunge (the plunge run's stiffness, a consistency check);
  /// yaw X_beta_cos_alpha, X_r_minus_X_betadot_cos_alpha.
  std::vector<std::pair<std::string, double>> values;
  std::vector<ForcedOscillationRun> runs;  ///< pitch then plunge
  int periods_used = 0;                    ///< smallest over the runs
  bool periodic = false;
  std::optional<double> periodic_change;
  std::string normalisation;  ///< the conventions above, as text for the output

  /// \brief A derivative by name; throws std::out_of_range naming it.
  double value(const std::string& name) const;
  bool has(const std::string& name) const;
};

/// \brief Analyses one forced-oscillation run (needs a `time` column and at least one of the
///        coefficients). Throws std::runtime_error naming the history on missing columns, too
///        few periods or a motion that is not described enough (no amplitude and no column to
///        measure it from).
ForcedOscillationRun analyse_forced_run(const HistoryTable& history, const ForcedMotion& motion,
                                        const HarmonicSettings& settings = {});

/// \brief Derivatives of one run (pitch, plunge or yaw).
Derivatives extract_derivatives(const HistoryTable& history, const ForcedMotion& motion,
                                const HarmonicSettings& settings = {});

/// \brief Derivatives of a pitch run and a plunge run at the same reduced frequency (relative
///        difference < 1e-6, else std::runtime_error): C_alphadot from the plunge,
///        C_q = (C_q + C_alphadot)_pitch - C_alphadot.
Derivatives extract_derivatives(const HistoryTable& pitch, const ForcedMotion& pitch_motion,
                                const HistoryTable& plunge, const ForcedMotion& plunge_motion,
                                const HarmonicSettings& settings = {});

/// \brief The normalisation text of a motion ("pitch", "plunge", "pitch_plunge" or "yaw").
std::string normalisation_text(const std::string& motion);

}  // namespace redyn::dynamics
