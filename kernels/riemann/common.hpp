#pragma once
/// \file
/// \brief Building blocks shared by the convective numerical fluxes of kernels/riemann/: the
///        unit frame of a (moving) dual face and the Roe-averaged state (namespace
///        redyn::kernels::riemann, so that they cannot clash with kernels/gas.hpp).

#include "kernels/gas.hpp"

namespace redyn::kernels::riemann {

/// \brief A dual face split into its area |n|, unit normal n/|n| and the normal face speed
///        per unit area. The schemes compute their wave structure in this frame and scale the
///        result by the area, so that F(a, b, lambda n, lambda s) = lambda F(a, b, n, s).
template <int Dim>
struct UnitFace {
  Vector<Dim> normal;  ///< n / |n| (zero for a degenerate face)
  double area;         ///< |n|
  double speed;        ///< face_speed / |n|: normal grid velocity x_t . n / |n|
};

/// \brief Unit frame of the area vector n moving with area-weighted normal speed face_speed.
///        A zero-area face gets a zero frame (and so a zero flux) instead of NaNs.
template <int Dim>
KOKKOS_INLINE_FUNCTION UnitFace<Dim> unit_face(const Vector<Dim>& n, double face_speed) {
  static_assert(Dim == 2 || Dim == 3, "ReDyn flows are 2-D or 3-D");
  UnitFace<Dim> f;
  f.area = compat::sqrt(dot(n, n));
  const double inverse = f.area > 0.0 ? 1.0 / f.area : 0.0;
  for (int k = 0; k < Dim; ++k) {
    f.normal[k] = n[k] * inverse;
  }
  f.speed = face_speed * inverse;
  return f;
}

/// \brief Roe-averaged state (Roe 1981, doi:10.1016/0021-9991(81)90128-5): weights
///        sqrt(rho_L) : sqrt(rho_R) on velocity and total enthalpy.
template <int Dim>
struct RoeAverage {
  double rho;       ///< sqrt(rho_L rho_R), the density of the Roe linearisation
  Vector<Dim> u;    ///< Roe-averaged velocity
  double H;         ///< Roe-averaged total enthalpy, c^2 / (gamma - 1) + |u|^2 / 2
  double c;         ///< Roe-averaged speed of sound
  double weight_l;  ///< sqrt(rho_L) / (sqrt(rho_L) + sqrt(rho_R))
  double weight_r;  ///< sqrt(rho_R) / (sqrt(rho_L) + sqrt(rho_R))
};

/// \brief Roe average of two valid (positive density and pressure) states.
///
/// The sound speed is evaluated from the identity
///   c~^2 = w_L c_L^2 + w_R c_R^2 + (gamma - 1)/2 w_L w_R |u_R - u_L|^2
/// (equal to (gamma - 1)(H~ - |u~|^2 / 2) in exact arithmetic) rather than from that
/// difference: it is a sum of positive terms, so c~ > 0 for every valid pair, also at Mach 20
/// where H~ - |u~|^2 / 2 cancels badly, and near vacuum.
template <int Dim>
KOKKOS_INLINE_FUNCTION RoeAverage<Dim> roe_average(const Primitive<Dim>& left,
                                                   const Primitive<Dim>& right,
                                                   const IdealGas& gas) {
  const double sl = compat::sqrt(left.rho);
  const double sr = compat::sqrt(right.rho);
  const double inverse = 1.0 / (sl + sr);
  RoeAverage<Dim> a;
  a.weight_l = sl * inverse;
  a.weight_r = sr * inverse;
  a.rho = sl * sr;
  double jump2 = 0.0;
  double u2 = 0.0;
  for (int k = 0; k < Dim; ++k) {
    a.u[k] = a.weight_l * left.u[k] + a.weight_r * right.u[k];
    const double du = right.u[k] - left.u[k];
    jump2 += du * du;
    u2 += a.u[k] * a.u[k];
  }
  const double gm1 = gas.gamma - 1.0;
  const double c2 = a.weight_l * gas.gamma * left.p / left.rho +
                    a.weight_r * gas.gamma * right.p / right.rho +
                    0.5 * gm1 * a.weight_l * a.weight_r * jump2;
  a.c = compat::sqrt(c2);
  a.H = c2 / gm1 + 0.5 * u2;
  return a;
}

/// \brief Specific total enthalpy H = (rho E + p) / rho of a primitive state.
template <int Dim>
KOKKOS_INLINE_FUNCTION double total_enthalpy(const Primitive<Dim>& w, const IdealGas& gas) {
  return gas.gamma / (gas.gamma - 1.0) * w.p / w.rho + kinetic_energy_density(w) / w.rho;
}

}  // namespace redyn::kernels::riemann
