#pragma once
/// \file
/// \brief Stage updates of the explicit schemes. Integrators see only the residual R (sum of
///        outgoing fluxes, dU/dt = -R/V) and these vector updates.

#include "kernels/flow_workspace.hpp"
#include "kernels/simd_blocks.hpp"
#include "kernels/view_arguments.hpp"

#include <cfloat>
#include <string>
#include <utility>

namespace redyn::kernels {

/// \brief One stage U <- a U0 + b U - c dt R / V at every node, with dt the global step
///        (`global_dt` > 0) or each node's local step (global_dt <= 0).
///        SSP-RK3 (Shu & Osher 1988, doi:10.1016/0021-9991(88)90177-5):
///          U1 = U0 - dt R(U0)/V                    (a, b, c) = (0, 1, 1)
///          U2 = 3/4 U0 + 1/4 U1 - 1/4 dt R(U1)/V   (3/4, 1/4, 1/4)
///          U3 = 1/3 U0 + 2/3 U2 - 2/3 dt R(U2)/V   (1/3, 2/3, 2/3)
///        Multistage local time stepping (Jameson, Schmidt & Turkel 1981, AIAA 81-1259):
///          U(k) = U0 - alpha_k dt_i R(U(k-1))/V    (1, 0, alpha_k)
///        Returns how many of the new states may not be physical (kernels/gas.hpp
///        clearly_physical(), a division-free screen: 0 means every node is physical), counted in
///        the same pass, for the a-posteriori fallback (kernels/admissibility_fallback.hpp) and
///        the divergence check.
template <int Dim, class ExecSpace>
Index update_stage(const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                   const FlowWorkspace<Dim, ExecSpace>& w, double a, double b, double c,
                   double global_dt) {
  constexpr int nvar = variable_count<Dim>;
  const auto u = w.conservative;
  const auto u0 = w.stage_start;
  const auto r = w.residual;
  const auto dt_local = w.time_step;
  const auto volumes = mesh.dual_volumes;
  return simd_parallel_count<ExecSpace>(
      REDYN_LABEL("kernels::update_stage"), mesh.node_count, KOKKOS_LAMBDA(const Index i) {
        const double dt = global_dt > 0.0 ? global_dt : dt_local(i);
        const double scale = c * dt / volumes(i);
        // The new state in registers, stored and screened from there (not read back).
        Conservative<Dim> q;
        q.rho = a * u0(i, 0) + b * u(i, 0) - scale * r(i, 0);
        for (int k = 0; k < Dim; ++k) {
          q.m[k] = a * u0(i, 1 + k) + b * u(i, 1 + k) - scale * r(i, 1 + k);
        }
        q.E = a * u0(i, nvar - 1) + b * u(i, nvar - 1) - scale * r(i, nvar - 1);
        store(u, i, q);
        return !clearly_physical(q);
      });
}

/// \brief Lowest-numbered node whose state is not finite or has density or pressure <= 0, or -1.
template <int Dim, class ExecSpace>
Index first_invalid_node(const FlowWorkspace<Dim, ExecSpace>& w, Index node_count,
                         const IdealGas& gas) {
  const auto u = w.conservative;
  Index first = node_count;
  Kokkos::parallel_reduce(
      REDYN_LABEL("kernels::first_invalid_node"), Kokkos::RangePolicy<ExecSpace>(0, node_count),
      KOKKOS_LAMBDA(const Index i, Index& m) {
        const bool ok = is_physical(to_primitive(load_conservative<Dim>(u, i), gas));
        if (!ok && i < m) m = i;
      },
      Kokkos::Min<Index>(first));
  return first < node_count ? first : -1;
}

/// \brief A node and the value there of a per-node quantity (the largest of it: the density
///        residual per unit volume, the state growth).
struct NodeValue {
  Index node = -1;
  double value = 0.0;
};

namespace detail {
/// The largest of `quantity(i)` over the nodes, then the smallest node index holding it: both
/// reductions exact, so every backend and thread count names the same node (-1 when empty).
template <class ExecSpace, class Quantity>
NodeValue largest_at_node(Index node_count, const Quantity& quantity, const std::string& label,
                          const std::string& node_label) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  double value = 0.0;
  Kokkos::parallel_reduce(
      label, Policy(0, node_count),
      KOKKOS_LAMBDA(const Index i, double& m) {
        const double x = quantity(i);
        m = x > m ? x : m;
      },
      Kokkos::Max<double>(value));
  Index node = node_count;
  Kokkos::parallel_reduce(
      node_label, Policy(0, node_count),
      KOKKOS_LAMBDA(const Index i, Index& m) {
        if (quantity(i) == value && i < m) m = i;
      },
      Kokkos::Min<Index>(node));
  NodeValue largest;
  largest.node = node < node_count ? node : -1;
  largest.value = value;
  return largest;
}
}  // namespace detail

/// \brief The node with the largest |R_rho| / V (where a diverging iteration blows up first),
///        and that value (detail::largest_at_node).
template <int Dim, class ExecSpace>
NodeValue largest_density_residual(const FlowWorkspace<Dim, ExecSpace>& w,
                                   const ViewArgument<const double*, ExecSpace>& volumes,
                                   Index node_count) {
  const auto r = w.residual;
  const auto v = volumes;
  return detail::largest_at_node<ExecSpace>(
      node_count, KOKKOS_LAMBDA(const Index i) { return compat::abs(r(i, 0) / v(i)); },
      REDYN_LABEL("kernels::largest_density_residual"),
      REDYN_LABEL("kernels::largest_density_residual_node"));
}

/// \brief The node whose density or total energy is the largest multiple of the references
///        rho_ref, E_ref: max(rho / rho_ref, E / E_ref) (a run whose states grow without bound
///        diverges, also while every state stays positive), and that value
///        (detail::largest_at_node). A non-finite state counts as DBL_MAX. Density and energy,
///        not speeds: a near-vacuum node may flash to large |u| + c and recover, but carries
///        neither mass nor energy.
template <int Dim, class ExecSpace>
NodeValue largest_state_growth(const FlowWorkspace<Dim, ExecSpace>& w, Index node_count,
                               double rho_ref, double energy_ref) {
  const auto u = w.conservative;
  const double to_rho = 1.0 / rho_ref, to_energy = 1.0 / energy_ref;
  return detail::largest_at_node<ExecSpace>(
      node_count,
      KOKKOS_LAMBDA(const Index i) {
        const double a = u(i, 0) * to_rho, b = u(i, Dim + 1) * to_energy;
        // NaN fails every comparison, infinity the bounds: both count as DBL_MAX.
        const bool finite = a >= -DBL_MAX && a <= DBL_MAX && b >= -DBL_MAX && b <= DBL_MAX;
        return finite ? (a > b ? a : b) : DBL_MAX;
      },
      REDYN_LABEL("kernels::largest_state_growth"),
      REDYN_LABEL("kernels::largest_state_growth_node"));
}

/// \brief The largest density and total energy of the state (the references of
///        largest_state_growth()).
template <int Dim, class ExecSpace>
std::pair<double, double> largest_density_and_energy(const FlowWorkspace<Dim, ExecSpace>& w,
                                                     Index node_count) {
  const auto u = w.conservative;
  const NodeValue rho = detail::largest_at_node<ExecSpace>(
      node_count, KOKKOS_LAMBDA(const Index i) { return u(i, 0); },
      REDYN_LABEL("kernels::largest_density"), REDYN_LABEL("kernels::largest_density_node"));
  const NodeValue energy = detail::largest_at_node<ExecSpace>(
      node_count, KOKKOS_LAMBDA(const Index i) { return u(i, Dim + 1); },
      REDYN_LABEL("kernels::largest_energy"), REDYN_LABEL("kernels::largest_energy_node"));
  return {rho.value, energy.value};
}

/// \brief Smallest local time step (the global step of time-accurate runs): exact, so
///        independent of the thread count.
template <int Dim, class ExecSpace>
double min_time_step(const FlowWorkspace<Dim, ExecSpace>& w, Index node_count) {
  const auto dt = w.time_step;
  double m = 0.0;
  Kokkos::parallel_reduce(
      REDYN_LABEL("kernels::min_time_step"), Kokkos::RangePolicy<ExecSpace>(0, node_count),
      KOKKOS_LAMBDA(const Index i, double& x) { x = dt(i) < x ? dt(i) : x; },
      Kokkos::Min<double>(m));
  return m;
}

}  // namespace redyn::kernels
