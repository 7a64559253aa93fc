#pragma once
/// \file
/// \brief Ideal-gas state types and conversions: small register structs, pure functions, callable
///        on host and device. The flow state of a node is `Dim + 2` conservative variables
///        (rho, rho u_1..u_Dim, rho E).

#include "kernels/kokkos_compat.hpp"

namespace redyn::kernels {

template <int Dim>
inline constexpr int variable_count = Dim + 2;

/// \brief A spatial vector (dual-face area vector, velocity) in registers.
template <int Dim>
struct Vector {
  double v[Dim];
  KOKKOS_INLINE_FUNCTION double operator[](int k) const { return v[k]; }
  KOKKOS_INLINE_FUNCTION double& operator[](int k) { return v[k]; }
};

template <int Dim>
KOKKOS_INLINE_FUNCTION double dot(const Vector<Dim>& a, const Vector<Dim>& b) {
  double s = 0.0;
  for (int k = 0; k < Dim; ++k) s += a[k] * b[k];
  return s;
}

/// \brief Conservative variables (also the layout of fluxes and residuals).
template <int Dim>
struct Conservative {
  double rho;
  double m[Dim];  ///< momentum rho u
  double E;       ///< total energy per volume rho (e + |u|^2 / 2)
};

/// \brief Primitive variables (what MUSCL reconstructs).
template <int Dim>
struct Primitive {
  double rho;
  double u[Dim];
  double p;
};

/// \brief Calorically perfect gas.
struct IdealGas {
  double gamma = 1.4;

  KOKKOS_INLINE_FUNCTION double sound_speed(double rho, double p) const {
    return compat::sqrt(gamma * p / rho);
  }
};

template <int Dim>
KOKKOS_INLINE_FUNCTION double kinetic_energy_density(const Primitive<Dim>& w) {
  double u2 = 0.0;
  for (int k = 0; k < Dim; ++k) u2 += w.u[k] * w.u[k];
  return 0.5 * w.rho * u2;
}

template <int Dim>
KOKKOS_INLINE_FUNCTION Conservative<Dim> to_conservative(const Primitive<Dim>& w,
                                                         const IdealGas& gas) {
  Conservative<Dim> q;
  q.rho = w.rho;
  for (int k = 0; k < Dim; ++k) q.m[k] = w.rho * w.u[k];
  q.E = w.p / (gas.gamma - 1.0) + kinetic_energy_density(w);
  return q;
}

template <int Dim>
KOKKOS_INLINE_FUNCTION Primitive<Dim> to_primitive(const Conservative<Dim>& q,
                                                   const IdealGas& gas) {
  Primitive<Dim> w;
  w.rho = q.rho;
  double m2 = 0.0;
  for (int k = 0; k < Dim; ++k) {
    w.u[k] = q.m[k] / q.rho;
    m2 += q.m[k] * q.m[k];
  }
  w.p = (gas.gamma - 1.0) * (q.E - 0.5 * m2 / q.rho);
  return w;
}

/// \brief Whether a state is physical: finite, with density and pressure > 0 (the physical
///        admissibility of a-posteriori limiting, and the solver's divergence check).
template <int Dim>
KOKKOS_INLINE_FUNCTION bool is_physical(const Primitive<Dim>& w) {
  bool ok = w.rho > 0.0 && w.p > 0.0 && compat::isfinite(w.rho) && compat::isfinite(w.p);
  for (int k = 0; k < Dim; ++k) ok = ok && compat::isfinite(w.u[k]);
  return ok;
}

/// \brief A division-free screen for is_physical(to_primitive(q)): true when rho and E are
///        finite, rho, E and 2 rho E are above 1e-290 (clear of the subnormal range, where
///        relative rounding is lost) and 2 rho E exceeds |m|^2 by a relative margin (1e-12) far
///        above the rounding of to_primitive(), so that the pressure and velocity it computes are
///        finite and the pressure positive. False does not mean non-physical (is_physical()
///        decides); the stage update counts with this screen, which keeps its loop free of
///        divisions.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool clearly_physical(const Conservative<Dim>& q) {
  // Comparisons only (false for NaN; `largest` is DBL_MAX), so that the stage update's loop
  // vectorises.
  constexpr double smallest = 1e-290;
  constexpr double largest = 1.7976931348623157e308;
  double m2 = 0.0;
  for (int k = 0; k < Dim; ++k) m2 += q.m[k] * q.m[k];
  const double two_rho_e = 2.0 * q.rho * q.E;
  return (q.rho > smallest) & (q.rho <= largest) & (q.E > smallest) & (q.E <= largest) &
         (two_rho_e > smallest) & (two_rho_e > m2 * (1.0 + 1e-12));
}

/// \brief Velocity component along an (area-weighted) vector n: u . n.
template <int Dim>
KOKKOS_INLINE_FUNCTION double normal_velocity(const Primitive<Dim>& w, const Vector<Dim>& n) {
  double s = 0.0;
  for (int k = 0; k < Dim; ++k) s += w.u[k] * n[k];
  return s;
}

/// \brief Exact Euler flux through an area vector n of a surface moving with normal speed
///        `face_speed` (= x_t . n, area-weighted; 0 on fixed grids): F(w).n - face_speed q.
template <int Dim>
KOKKOS_INLINE_FUNCTION Conservative<Dim> euler_flux(const Primitive<Dim>& w, const Vector<Dim>& n,
                                                    const IdealGas& gas, double face_speed = 0.0) {
  const Conservative<Dim> q = to_conservative(w, gas);
  const double vn = normal_velocity(w, n) - face_speed;
  Conservative<Dim> f;
  f.rho = q.rho * vn;
  for (int k = 0; k < Dim; ++k) f.m[k] = q.m[k] * vn + w.p * n[k];
  f.E = q.E * vn + w.p * (vn + face_speed);
  return f;
}

}  // namespace redyn::kernels
