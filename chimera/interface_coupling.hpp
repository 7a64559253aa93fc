#pragma once
/// \file
/// \brief The seed paper's coupling of the neighbour points across a common surface, eq. (1):
///
///     W_i = (W_i^exp V_i + sum_j a_j W_j^exp V_j) / (V_i + sum_j a_j V_j),   a_j = l'_j / l_j,
///
/// with W the conservative variables, V the dual volumes, l_j the measure of point j's boundary
/// dual face and l'_j the part of it that overlaps point i's face. Applied symmetrically: every
/// side-A entry i sums over its side-B partners j with a_j = l'(i,j) / l_j, every side-B entry j
/// over its side-A partners i with a_i = l'(i,j) / l_i (the same sub-face measures l'(i,j)),
/// all from the extrapolated states of the stage (a work array; nothing is overwritten until
/// every entry is evaluated). Sums run over sub-faces (a partner may own several sub-faces:
/// eq. (1) is linear in a_j, so summing sub-face by sub-face is the same formula). For
/// coincident points a_j = 1 and both points get (W_i V_i + W_j V_j) / (V_i + V_j): the two
/// half control volumes act as one, which conserves sum W V exactly. For displaced points the
/// formula is not conservative; the defect is measured and reported (see
/// sliding_interface_flux.hpp for the conservative alternative). Entries without partners keep
/// their extrapolated state and are counted.
///
/// Options (the case key `partner_states`; not the paper's; docs/chimera.md section 1): the
/// partners' states are first corrected to the receiving point with the grids' limited
/// gradients of the primitive variables (those of the stage's residual).
///  * PartnerStates::Gradient: W_j -> C(P_j + phi_j o (G_j . (x_i - x_j))), P_j the primitives
///    of W_j, C() the conservative state; side B symmetrically. Exact for fields linear in the
///    primitives; unstable without a limiter (a centred gradient fed back every stage).
///  * PartnerStates::MeanGradient: W_j -> W_j + d_ij, d_ij = (g_i + g_j) / 2 . (x_i - x_j) with g
///    the limited gradients in conservative variables; side B's entry gets W_i - d_ij, so the
///    two corrections of a pair cancel and the exchange is as conservative as eq. (1). Exact for
///    fields linear in the conservative variables.
/// Fallbacks to the uncorrected W_j: a partner at exactly the receiving point (x_i == x_j bit
/// for bit: matching points get eq. (1) bit for bit), a corrected density or pressure that would
/// not be positive (or NaN; MeanGradient checks both sides of the pair), a side without
/// gradients (an empty View: first order).

#include "chimera/common_surface_interface.hpp"
#include "kernels/gas.hpp"
#include "kernels/small_kernels.hpp"

namespace redyn::chimera {

/// \brief Which partner states eq. (1) averages (the interface's `partner_states`).
enum class PartnerStates {
  Nodal,     ///< W_j at the partner's own point x_j: the seed paper's eq. (1) (default)
  Gradient,  ///< W_j carried to the receiving point with the partner's limited gradient
  /// W_j + (G_i + G_j)/2 . (x_i - x_j) in conservative variables (G the limited gradients
  /// converted): each pair's two corrections cancel, so the exchange stays as conservative as
  /// eq. (1) itself
  MeanGradient,
};

/// \brief What PartnerStates::Gradient and MeanGradient need: per side the gradients of the
///        primitive variables (View (nodes, Dim+2, Dim)) and the limiter factors (View (nodes,
///        Dim+2)) of the solver's last residual evaluation, and the gas. An empty gradient View
///        for a side (first-order run: no gradients) gives that side no correction (Gradient)
///        or a zero gradient in the pairs' mean (MeanGradient).
template <int Dim, class ExecSpace>
struct PartnerGradients {
  using Memory = typename ExecSpace::memory_space;
  Kokkos::View<const double * [Dim + 2][Dim], Memory> gradient_a, gradient_b;
  Kokkos::View<const double * [Dim + 2], Memory> limiter_a, limiter_b;
  kernels::IdealGas gas;
  /// PartnerStates::Gradient or MeanGradient (Nodal: use couple_interface without gradients)
  PartnerStates mode = PartnerStates::Gradient;
};

namespace detail {

/// \brief The conservative state of node `j` (state View `w`, coordinates `x`) carried to the
///        point `xi` with the limited primitive gradient `phi o grad` of node j:
///        C(P_j + phi_j o (G_j . (xi - x_j))). Without gradients (`use_gradient` false), at
///        xi == x_j, or when the carried density or pressure would not be positive, W_j as it is.
template <int Dim, class StateView, class GradientView, class LimiterView, class CoordinateView>
KOKKOS_INLINE_FUNCTION void carried_partner_state(const StateView& w, const GradientView& grad,
                                                  const LimiterView& phi, const CoordinateView& x,
                                                  const Index j, const double (&xi)[Dim],
                                                  const bool use_gradient,
                                                  const kernels::IdealGas& gas,
                                                  double (&out)[Dim + 2]) {
  constexpr int nvar = Dim + 2;
  for (int k = 0; k < nvar; ++k) {
    out[k] = w(j, k);
  }
  if (!use_gradient) {
    return;
  }
  double dx[Dim];
  bool displaced = false;
  for (int d = 0; d < Dim; ++d) {
    dx[d] = xi[d] - x(j, d);
    displaced = displaced || dx[d] != 0.0;
  }
  if (!displaced) {
    return;
  }
  kernels::Conservative<Dim> q;
  q.rho = out[0];
  for (int d = 0; d < Dim; ++d) {
    q.m[d] = out[1 + d];
  }
  q.E = out[nvar - 1];
  const kernels::Primitive<Dim> p = kernels::to_primitive(q, gas);
  double pv[nvar];
  pv[0] = p.rho;
  for (int d = 0; d < Dim; ++d) {
    pv[1 + d] = p.u[d];
  }
  pv[nvar - 1] = p.p;
  for (int v = 0; v < nvar; ++v) {
    double increment = 0.0;
    for (int d = 0; d < Dim; ++d) {
      increment += grad(j, v, d) * dx[d];
    }
    pv[v] += phi(j, v) * increment;
  }
  if (!(pv[0] > 0.0 && pv[nvar - 1] > 0.0)) {
    return;  // not positive (or NaN): the uncorrected state
  }
  kernels::Primitive<Dim> carried;
  carried.rho = pv[0];
  for (int d = 0; d < Dim; ++d) {
    carried.u[d] = pv[1 + d];
  }
  carried.p = pv[nvar - 1];
  const kernels::Conservative<Dim> c = kernels::to_conservative(carried, gas);
  out[0] = c.rho;
  for (int d = 0; d < Dim; ++d) {
    out[1 + d] = c.m[d];
  }
  out[nvar - 1] = c.E;
}

/// \brief The limited primitive gradient phi o G of node `j` converted to the conservative
///        variables at W_j: d rho, d(rho u) = u d rho + rho d u,
///        d E = d p / (gamma - 1) + |u|^2 / 2 d rho + rho u . d u; zero without gradients.
template <int Dim, class StateView, class GradientView, class LimiterView>
KOKKOS_INLINE_FUNCTION void conservative_gradient(const StateView& w, const GradientView& grad,
                                                  const LimiterView& phi, const Index j,
                                                  const bool use_gradient,
                                                  const kernels::IdealGas& gas,
                                                  double (&g)[Dim + 2][Dim]) {
  constexpr int nvar = Dim + 2;
  if (!use_gradient) {
    for (int k = 0; k < nvar; ++k) {
      for (int d = 0; d < Dim; ++d) {
        g[k][d] = 0.0;
      }
    }
    return;
  }
  const double rho = w(j, 0);
  double u[Dim], u2 = 0.0;
  for (int c = 0; c < Dim; ++c) {
    u[c] = w(j, 1 + c) / rho;
    u2 += u[c] * u[c];
  }
  for (int d = 0; d < Dim; ++d) {
    const double drho = phi(j, 0) * grad(j, 0, d);
    double e = phi(j, nvar - 1) * grad(j, nvar - 1, d) / (gas.gamma - 1.0) + 0.5 * u2 * drho;
    g[0][d] = drho;
    for (int c = 0; c < Dim; ++c) {
      const double du = phi(j, 1 + c) * grad(j, 1 + c, d);
      g[1 + c][d] = u[c] * drho + rho * du;
      e += rho * u[c] * du;
    }
    g[nvar - 1][d] = e;
  }
}

/// Density and pressure of a conservative state positive (false for NaN).
template <int Dim>
KOKKOS_INLINE_FUNCTION bool positive_state(const double (&q)[Dim + 2],
                                           const kernels::IdealGas& gas) {
  if (!(q[0] > 0.0)) {
    return false;
  }
  double m2 = 0.0;
  for (int c = 0; c < Dim; ++c) {
    m2 += q[1 + c] * q[1 + c];
  }
  return (gas.gamma - 1.0) * (q[Dim + 1] - 0.5 * m2 / q[0]) > 0.0;
}

/// \brief PartnerStates::MeanGradient: the partner state W_p + d for the receiving node r,
///        d = (g_r + g_p) / 2 . (x_r - x_p) (conservative gradients); W_p where x_r == x_p or
///        where W_p + d or W_r - d would not be positive. The partner's eq. (1) gets -d
///        (the same bits negated) under the same condition, so the pair's corrections cancel.
template <int Dim, class StateView, class CoordinateView>
KOKKOS_INLINE_FUNCTION void mean_gradient_partner_state(
    const StateView& w_r, const Index r, const double (&g_r)[Dim + 2][Dim],
    const double (&x_r)[Dim], const StateView& w_p, const CoordinateView& x, const Index p,
    const double (&g_p)[Dim + 2][Dim], const kernels::IdealGas& gas, double (&out)[Dim + 2]) {
  constexpr int nvar = Dim + 2;
  for (int k = 0; k < nvar; ++k) {
    out[k] = w_p(p, k);
  }
  double dx[Dim];
  bool displaced = false;
  for (int d = 0; d < Dim; ++d) {
    dx[d] = x_r[d] - x(p, d);
    displaced = displaced || dx[d] != 0.0;
  }
  if (!displaced) {
    return;
  }
  double carried[nvar], left[nvar];
  for (int k = 0; k < nvar; ++k) {
    double c = 0.0;
    for (int d = 0; d < Dim; ++d) {
      c += 0.5 * (g_r[k][d] + g_p[k][d]) * dx[d];
    }
    carried[k] = out[k] + c;
    left[k] = w_r(r, k) - c;
  }
  if (!positive_state<Dim>(carried, gas) || !positive_state<Dim>(left, gas)) {
    return;
  }
  for (int k = 0; k < nvar; ++k) {
    out[k] = carried[k];
  }
}

/// sum over both sides' interface nodes of W V (deterministic).
template <int Dim, class ExecSpace, class VolumeView, class StateView>
std::array<double, Dim + 2> interface_totals(const CommonSurfaceInterface<Dim, ExecSpace>& c,
                                             const char* label, const VolumeView& va,
                                             const StateView& w_a, const VolumeView& vb,
                                             const StateView& w_b) {
  constexpr int nvar = Dim + 2;
  const auto a = compat::untracked_copy(c.side_a);
  const auto b = compat::untracked_copy(c.side_b);
  const Index na = a.entry_count;
  return c.totals(
      label, 0, na + b.entry_count, KOKKOS_LAMBDA(const Index e, double(&out)[nvar]) {
        const bool on_a = e < na;
        const Index node = on_a ? a.entry_nodes(e) : b.entry_nodes(e - na);
        const double v = on_a ? va(node) : vb(node);
        for (int k = 0; k < nvar; ++k) {
          out[k] += (on_a ? w_a(node, k) : w_b(node, k)) * v;
        }
      });
}
}  // namespace detail

namespace detail {
/// eq. (1) with nodal partner states (`gradients` null) or carried ones.
template <int Dim, class ExecSpace, class StateView>
InterfaceReport couple_interface_states(
    CommonSurfaceInterface<Dim, ExecSpace>& c, const mesh::DeviceMesh<Dim, ExecSpace>& mesh_a,
    const StateView& w_a, const mesh::DeviceMesh<Dim, ExecSpace>& mesh_b, const StateView& w_b,
    const PartnerGradients<Dim, ExecSpace>* gradients, bool measure) {
  compat::ScopedRegion region(REDYN_LABEL("chimera::couple_interface"));
  constexpr int nvar = Dim + 2;
  const auto a = compat::untracked_copy(c.side_a);
  const auto b = compat::untracked_copy(c.side_b);
  const auto o = compat::untracked_copy(c.overlap);
  const auto va = mesh_a.dual_volumes;
  const auto vb = mesh_b.dual_volumes;
  const auto state_a = c.state_a;
  const auto state_b = c.state_b;
  const Index na = a.entry_count;
  const Index n = na + b.entry_count;
  std::array<double, nvar> before{}, after{};
  if (measure) {
    before = detail::interface_totals(c, "chimera::interface_totals_before", va, w_a, vb, w_b);
  }
  if (gradients == nullptr) {
    kernels::small_parallel_for<ExecSpace>(
        REDYN_LABEL("chimera::interface_coupling"), n, KOKKOS_LAMBDA(const Index e) {
          double num[nvar];
          if (e < na) {
            const Index node = a.entry_nodes(e);
            double den = va(node);
            for (int k = 0; k < nvar; ++k) {
              num[k] = w_a(node, k) * den;
            }
            for (Index s = o.entry_offsets_a(e); s < o.entry_offsets_a(e + 1); ++s) {
              const Index j = o.sub_entry_b(s);
              const Index nj = b.entry_nodes(j);
              const double weight = o.sub_area(s) / b.entry_measure(j) * vb(nj);
              for (int k = 0; k < nvar; ++k) {
                num[k] += weight * w_b(nj, k);
              }
              den += weight;
            }
            for (int k = 0; k < nvar; ++k) {
              state_a(e, k) = num[k] / den;
            }
          } else {
            const Index j = e - na;
            const Index node = b.entry_nodes(j);
            double den = vb(node);
            for (int k = 0; k < nvar; ++k) {
              num[k] = w_b(node, k) * den;
            }
            for (Index t = o.entry_offsets_b(j); t < o.entry_offsets_b(j + 1); ++t) {
              const Index s = o.by_b(t);
              const Index i = o.sub_entry_a(s);
              const Index ni = a.entry_nodes(i);
              const double weight = o.sub_area(s) / a.entry_measure(i) * va(ni);
              for (int k = 0; k < nvar; ++k) {
                num[k] += weight * w_a(ni, k);
              }
              den += weight;
            }
            for (int k = 0; k < nvar; ++k) {
              state_b(j, k) = num[k] / den;
            }
          }
        });
  } else {
    // Partner states carried to the receiving point (PartnerStates::Gradient).
    const auto xa = mesh_a.coordinates;
    const auto xb = mesh_b.coordinates;
    const auto ga = gradients->gradient_a;
    const auto gb = gradients->gradient_b;
    const auto pa = gradients->limiter_a;
    const auto pb = gradients->limiter_b;
    const bool use_a = ga.extent(0) > 0 && pa.extent(0) > 0;
    const bool use_b = gb.extent(0) > 0 && pb.extent(0) > 0;
    const kernels::IdealGas gas = gradients->gas;
    const bool mean = gradients->mode == PartnerStates::MeanGradient;
    kernels::small_parallel_for<ExecSpace>(
        REDYN_LABEL("chimera::interface_coupling_carried"), n, KOKKOS_LAMBDA(const Index e) {
          double num[nvar], partner[nvar], xi[Dim], g_own[nvar][Dim], g_partner[nvar][Dim];
          if (e < na) {
            const Index node = a.entry_nodes(e);
            for (int d = 0; d < Dim; ++d) {
              xi[d] = xa(node, d);
            }
            if (mean) {
              conservative_gradient<Dim>(w_a, ga, pa, node, use_a, gas, g_own);
            }
            double den = va(node);
            for (int k = 0; k < nvar; ++k) {
              num[k] = w_a(node, k) * den;
            }
            for (Index s = o.entry_offsets_a(e); s < o.entry_offsets_a(e + 1); ++s) {
              const Index j = o.sub_entry_b(s);
              const Index nj = b.entry_nodes(j);
              const double weight = o.sub_area(s) / b.entry_measure(j) * vb(nj);
              if (mean) {
                conservative_gradient<Dim>(w_b, gb, pb, nj, use_b, gas, g_partner);
                mean_gradient_partner_state<Dim>(w_a, node, g_own, xi, w_b, xb, nj, g_partner, gas,
                                                 partner);
              } else {
                carried_partner_state<Dim>(w_b, gb, pb, xb, nj, xi, use_b, gas, partner);
              }
              for (int k = 0; k < nvar; ++k) {
                num[k] += weight * partner[k];
              }
              den += weight;
            }
            for (int k = 0; k < nvar; ++k) {
              state_a(e, k) = num[k] / den;
            }
          } else {
            const Index j = e - na;
            const Index node = b.entry_nodes(j);
            for (int d = 0; d < Dim; ++d) {
              xi[d] = xb(node, d);
            }
            if (mean) {
              conservative_gradient<Dim>(w_b, gb, pb, node, use_b, gas, g_own);
            }
            double den = vb(node);
            for (int k = 0; k < nvar; ++k) {
              num[k] = w_b(node, k) * den;
            }
            for (Index t = o.entry_offsets_b(j); t < o.entry_offsets_b(j + 1); ++t) {
              const Index s = o.by_b(t);
              const Index i = o.sub_entry_a(s);
              const Index ni = a.entry_nodes(i);
              const double weight = o.sub_area(s) / a.entry_measure(i) * va(ni);
              if (mean) {
                conservative_gradient<Dim>(w_a, ga, pa, ni, use_a, gas, g_partner);
                mean_gradient_partner_state<Dim>(w_b, node, g_own, xi, w_a, xa, ni, g_partner, gas,
                                                 partner);
              } else {
                carried_partner_state<Dim>(w_a, ga, pa, xa, ni, xi, use_a, gas, partner);
              }
              for (int k = 0; k < nvar; ++k) {
                num[k] += weight * partner[k];
              }
              den += weight;
            }
            for (int k = 0; k < nvar; ++k) {
              state_b(j, k) = num[k] / den;
            }
          }
        });
  }
  kernels::small_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::interface_coupling_store"), n, KOKKOS_LAMBDA(const Index e) {
        if (e < na) {
          if (o.entry_offsets_a(e + 1) == o.entry_offsets_a(e)) {
            return;
          }
          for (int k = 0; k < nvar; ++k) {
            w_a(a.entry_nodes(e), k) = state_a(e, k);
          }
        } else {
          const Index j = e - na;
          if (o.entry_offsets_b(j + 1) == o.entry_offsets_b(j)) {
            return;
          }
          for (int k = 0; k < nvar; ++k) {
            w_b(b.entry_nodes(j), k) = state_b(j, k);
          }
        }
      });
  if (measure) {
    after = detail::interface_totals(c, "chimera::interface_totals_after", va, w_a, vb, w_b);
  }
  InterfaceReport r = c.last;
  for (int k = 0; k < nvar; ++k) {
    r.conserved_before[k] = before[k];
    r.conserved_after[k] = after[k];
    r.defect[k] = after[k] - before[k];
  }
  return r;
}
}  // namespace detail

/// \brief Couples the conservative states `w_a` (grid A, View (nodes, Dim+2)) and `w_b` by
///        eq. (1) after a Runge-Kutta stage, in place. The overlap must be current
///        (update_interface_overlap after the last motion). Returns the interface report with
///        the conserved totals over both sides' interface nodes before and after; with
///        `measure` false those two reductions (and their host copies) are skipped and the
///        totals and the defect are reported as 0 (the driver measures on history steps only).
template <int Dim, class ExecSpace, class StateView>
InterfaceReport couple_interface(CommonSurfaceInterface<Dim, ExecSpace>& c,
                                 const mesh::DeviceMesh<Dim, ExecSpace>& mesh_a,
                                 const StateView& w_a,
                                 const mesh::DeviceMesh<Dim, ExecSpace>& mesh_b,
                                 const StateView& w_b, bool measure = true) {
  return detail::couple_interface_states(
      c, mesh_a, w_a, mesh_b, w_b, static_cast<const PartnerGradients<Dim, ExecSpace>*>(nullptr),
      measure);
}

/// \brief couple_interface() with PartnerStates::Gradient: every partner's state carried to the
///        receiving point with `gradients` before the average (see the file comment). For
///        states only (not for the merges of R/V, 1/dt or D/V).
template <int Dim, class ExecSpace, class StateView>
InterfaceReport couple_interface(
    CommonSurfaceInterface<Dim, ExecSpace>& c, const mesh::DeviceMesh<Dim, ExecSpace>& mesh_a,
    const StateView& w_a, const mesh::DeviceMesh<Dim, ExecSpace>& mesh_b, const StateView& w_b,
    const PartnerGradients<Dim, ExecSpace>& gradients, bool measure = true) {
  return detail::couple_interface_states(c, mesh_a, w_a, mesh_b, w_b, &gradients, measure);
}

}  // namespace redyn::chimera
