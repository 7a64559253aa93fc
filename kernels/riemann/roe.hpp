#pragma once
/// \file
/// \brief Roe's approximate Riemann solver (Roe 1981, doi:10.1016/0021-9991(81)90128-5) for a
///        moving dual face, with Harten's entropy fix on the two acoustic waves (Harten 1983,
///        doi:10.1016/0021-9991(83)90136-5) and optionally on the entropy and shear waves
///        (Harten & Hyman 1983, doi:10.1016/0021-9991(83)90066-9).

#include "kernels/riemann/common.hpp"

namespace redyn::kernels {

namespace riemann {

/// \brief Harten's smoothed |lambda|: (lambda^2 + delta^2) / (2 delta) inside |lambda| < delta,
///        |lambda| outside (so exactly |lambda| there, and for delta = 0 everywhere).
KOKKOS_INLINE_FUNCTION double harten_abs(double lambda, double delta) {
  const double a = compat::abs(lambda);
  return a >= delta ? a : 0.5 * (lambda * lambda + delta * delta) / delta;
}

}  // namespace riemann

/// \brief Roe flux F(left, right) through the area vector n of a face moving with area-weighted
///        normal speed face_speed (the ALE flux F.n - face_speed q of euler_flux).
///
/// Upwind-side form: F = F_L + |n| sum_k lambda_k^- alpha_k r_k when the Roe-averaged relative
/// normal velocity v~ = u~.n^ - s^ is >= 0, else F = F_R - |n| sum_k lambda_k^+ alpha_k r_k.
/// With Roe's property F_R - F_L = |n| sum_k lambda_k alpha_k r_k both equal the textbook
/// (F_L + F_R)/2 - |n| sum_k |lambda_k| alpha_k r_k / 2, but this form is exact in floating
/// point where it matters: F(q, q) = euler_flux(q) bitwise (every alpha_k is 0), and
/// F = euler_flux(left) bitwise whenever every Roe-averaged eigenvalue exceeds the entropy-fix
/// band (v~ - c~ >= delta; correspondingly euler_flux(right) for v~ + c~ <= -delta). The
/// eigenvalues are those of the relative frame, lambda = v~ - c~, v~, v~, v~ + c~: the grid
/// motion shifts them by -s^ and leaves the eigenvectors (and the pressure work p u.n inside
/// F_L and F_R) unchanged, so F(q, q, n, s) = euler_flux(q, n, gas, s). The entropy and shear
/// waves move with v~, on the upwind side by the choice of side, so in this form only the two
/// acoustic waves contribute.
///
/// Entropy fix: |lambda| of the acoustic waves is replaced by Harten's smoothed value with
/// delta = entropy_fix (|v~| + c~), a fraction of the face's spectral radius. It removes
/// expansion shocks at sonic points; the price is that a stationary shock, captured exactly by
/// Roe's original flux, is spread over one more cell. It does not cure the carbuncle of strong
/// blunt-body shocks (use AusmPlusUpFlux there). The entropy and shear waves are not fixed, so
/// contacts and shear layers stay exact (a stationary contact carries no mass flux), unless
/// linear_wave_fix > 0: then |v~| of the entropy and shear waves is smoothed the same way with
/// delta_l = linear_wave_fix (|v~| + c~), as Harten & Hyman apply the fix to every eigenvalue
/// (SU2's Roe flux bounds all of them below by ENTROPY_FIX_COEFF times the spectral radius).
/// That puts a dissipation of about delta_l / 2 on entropy and shear jumps across faces with
/// v~ ~ 0, e.g. the wall-normal faces of the first node row of a slip wall. Both
/// states need positive density and pressure; the Roe sound speed is then positive (see
/// riemann::roe_average).
///
/// Both-supersonic end states do not by themselves make the flux one-sided: a strong pressure
/// or shear jump gives a Roe average (and an exact Riemann solution) with a wave running
/// against the flow, and the Roe flux then rightly differs from euler_flux(left).
struct RoeFlux {
  /// Harten's coefficient epsilon in delta = epsilon (|v~| + c~); 0 gives Roe's original flux.
  /// 0.1 is the customary value for external aerodynamics (Harten 1983 uses a fixed delta; the
  /// scaling with the spectral radius makes it dimensionless and grid-independent).
  double entropy_fix = 0.1;
  /// The same coefficient for the entropy and shear waves (eigenvalue v~); 0 (the default)
  /// leaves them unfixed.
  double linear_wave_fix = 0.0;

  template <int Dim>
  KOKKOS_FORCEINLINE_FUNCTION Conservative<Dim> operator()(const Primitive<Dim>& left,
                                                           const Primitive<Dim>& right,
                                                           const Vector<Dim>& n,
                                                           const IdealGas& gas,
                                                           double face_speed = 0.0) const {
    const riemann::UnitFace<Dim> face = riemann::unit_face(n, face_speed);
    const riemann::RoeAverage<Dim> roe = riemann::roe_average(left, right, gas);
    double un = 0.0;  // Roe-averaged absolute normal velocity u~.n^
    double dun = 0.0;
    for (int k = 0; k < Dim; ++k) {
      un += roe.u[k] * face.normal[k];
      dun += (right.u[k] - left.u[k]) * face.normal[k];
    }
    const double v = un - face.speed;
    const double c = roe.c;
    const double c2 = c * c;
    const double delta = entropy_fix * (compat::abs(v) + c);
    // mu_k = lambda_k^- (from the left) or -lambda_k^+ (from the right) of the acoustic waves
    // lambda = v~ -+ c~; each is exactly 0 for a wave running away from the upwind side outside
    // the entropy-fix band.
    const bool from_left = v >= 0.0;
    const double side = from_left ? 1.0 : -1.0;
    const double lambda[2] = {v - c, v + c};
    double mu[2];
    for (int w = 0; w < 2; ++w) {
      mu[w] = 0.5 * (side * lambda[w] - riemann::harten_abs(lambda[w], delta)) * face.area;
    }

    // mu_k alpha_k of the acoustic waves, alpha = (dp -+ rho~ c~ du_n) / (2 c~^2).
    const double dp = right.p - left.p;
    const double a1 = mu[0] * (dp - roe.rho * c * dun) / (2.0 * c2);
    const double a3 = mu[1] * (dp + roe.rho * c * dun) / (2.0 * c2);

    // The upwind state chosen before its flux is formed: one Euler flux per face (the vector
    // lanes of the edge-flux kernel would otherwise evaluate both and select).
    const Primitive<Dim> upwind = from_left ? left : right;
    Conservative<Dim> f = euler_flux(upwind, n, gas, face_speed);
    f.rho += a1 + a3;
    for (int k = 0; k < Dim; ++k) {
      f.m[k] += a1 * (roe.u[k] - c * face.normal[k]) + a3 * (roe.u[k] + c * face.normal[k]);
    }
    f.E += a1 * (roe.H - c * un) + a3 * (roe.H + c * un);
    if (linear_wave_fix > 0.0) {
      // Entropy wave alpha_2 = d rho - dp / c~^2 along (1, u~, |u~|^2 / 2) and shear waves
      // rho~ (du - du_n n^) along (0, du_t, u~ . du_t), all with eigenvalue v~; mu is 0 outside
      // the band |v~| < delta_l, so the flux is unchanged there.
      const double delta_l = linear_wave_fix * (compat::abs(v) + c);
      const double mu_l = 0.5 * (side * v - riemann::harten_abs(v, delta_l)) * face.area;
      if (mu_l != 0.0) {
        const double a2 = mu_l * ((right.rho - left.rho) - dp / c2);
        double q2 = 0.0;
        double u_dut = 0.0;
        Vector<Dim> dut{};
        for (int k = 0; k < Dim; ++k) {
          q2 += roe.u[k] * roe.u[k];
          dut[k] = (right.u[k] - left.u[k]) - dun * face.normal[k];
          u_dut += roe.u[k] * dut[k];
        }
        f.rho += a2;
        for (int k = 0; k < Dim; ++k) f.m[k] += a2 * roe.u[k] + mu_l * roe.rho * dut[k];
        f.E += a2 * 0.5 * q2 + mu_l * roe.rho * u_dut;
      }
    }
    return f;
  }
};

/// \brief The Roe flux with the default entropy fix; see RoeFlux.
template <int Dim>
KOKKOS_INLINE_FUNCTION Conservative<Dim> roe_flux(const Primitive<Dim>& left,
                                                  const Primitive<Dim>& right, const Vector<Dim>& n,
                                                  const IdealGas& gas, double face_speed = 0.0) {
  return RoeFlux{}(left, right, n, gas, face_speed);
}

}  // namespace redyn::kernels
