#pragma once
/// \file
/// \brief MUSCL reconstruction of the primitive variables at the edge midpoint (van Leer,
///        J. Comput. Phys. 32, 101-136, 1979, doi:10.1016/0021-9991(79)90145-1, in the
///        edge-based form of Barth & Jespersen, AIAA 89-0366): for the edge from node i to node
///        j, dx = x_j - x_i,
///
///     W_L = W_i + phi_i o (g_i . dx / 2),   W_R = W_j - phi_j o (g_j . dx / 2),
///
///        componentwise (o) over the Dim + 2 primitives; W_L = W_i, W_R = W_j at first order.
///        With exact gradients of a linear field and phi = 1 both states equal W at the
///        midpoint. A positivity fallback returns the edge to first order where a reconstructed
///        density or pressure is not positive.

#include "kernels/gas.hpp"
#include "kernels/kokkos_compat.hpp"
#include "kernels/view_arguments.hpp"
#include "mesh/device_mesh.hpp"

#include <stdexcept>

namespace redyn::kernels {

using mesh::Index;

/// \brief Spatial order of the edge states.
enum class ReconstructionOrder : int { First = 1, Second = 2 };

/// \brief Gradients of the Dim + 2 primitives of one node in registers: g[v][k] = dW_v/dx_k.
template <int Dim>
struct NodeGradient {
  double g[Dim + 2][Dim];
};

/// \brief Limiter values of the Dim + 2 primitives of one node in registers.
template <int Dim>
struct NodeLimiter {
  double phi[Dim + 2];
};

/// \brief The two states of an edge's Riemann problem: left (node i's side), right (node j's).
template <int Dim>
struct MusclStates {
  Primitive<Dim> left;
  Primitive<Dim> right;
};

/// \brief Primitive v of a state in the storage order (rho, u_1..u_Dim, p).
template <int Dim>
KOKKOS_INLINE_FUNCTION double primitive_component(const Primitive<Dim>& w, int v) {
  return v == 0 ? w.rho : (v <= Dim ? w.u[v - 1] : w.p);
}

template <int Dim>
KOKKOS_INLINE_FUNCTION double& primitive_component(Primitive<Dim>& w, int v) {
  return v == 0 ? w.rho : (v <= Dim ? w.u[v - 1] : w.p);
}

/// \brief W_L and W_R of the edge from node i to node j with dx = x_j - x_i (see the file
///        comment); the increments are g . dx / 2 formed as in compute_limiters(), so that the
///        Barth-Jespersen bounds hold for the states returned here.
template <int Dim>
KOKKOS_FORCEINLINE_FUNCTION MusclStates<Dim> muscl_states(
    ReconstructionOrder order, const Vector<Dim>& dx, const Primitive<Dim>& w_i,
    const Primitive<Dim>& w_j, const NodeGradient<Dim>& g_i, const NodeGradient<Dim>& g_j,
    const NodeLimiter<Dim>& phi_i, const NodeLimiter<Dim>& phi_j) {
  MusclStates<Dim> s{w_i, w_j};
  if (order == ReconstructionOrder::First) return s;
  for (int v = 0; v < Dim + 2; ++v) {
    double projection_i = 0.0, projection_j = 0.0;
    for (int k = 0; k < Dim; ++k) {
      projection_i += g_i.g[v][k] * dx[k];
      projection_j += g_j.g[v][k] * dx[k];
    }
    primitive_component(s.left, v) += phi_i.phi[v] * (0.5 * projection_i);
    primitive_component(s.right, v) -= phi_j.phi[v] * (0.5 * projection_j);
  }
  return s;
}

/// \brief van Albada's smooth average of the differences a and b (van Albada, van Leer &
///        Roberts 1982): (a (b^2 + eps^2) + b (a^2 + eps^2)) / (a^2 + b^2 + 2 eps^2). It is a for
///        a = b, near 0 where the two have opposite signs (an extremum), (a + b) / 2 for
///        eps^2 >> a^2, b^2, and differentiable in a and b for eps^2 > 0.
KOKKOS_FORCEINLINE_FUNCTION double van_albada_average(double a, double b, double epsilon2) {
  const double denominator = a * a + b * b + 2.0 * epsilon2;
  if (!(denominator > 0.0)) return 0.0;
  return (a * (b * b + epsilon2) + b * (a * a + epsilon2)) / denominator;
}

/// \brief W_L and W_R of the edge from node i to node j with the van Albada edge limiter
///        (Anderson, Thomas & van Leer, AIAA J. 24, 1453-1460, 1986, doi:10.2514/3.9465, in
///        the edge-based form of unstructured codes): with D = W_j - W_i and each node's
///        extrapolated upwind difference D_i = 2 g_i . dx - D (D_j = 2 g_j . dx - D),
///
///     W_L = W_i + va(D_i, D, eps_i^2) / 2,   W_R = W_j - va(D_j, D, eps_j^2) / 2.
///
///        Unlimited (eps -> infinity) this is the MUSCL state of muscl_states() with phi = 1
///        (Fromm's kappa = 0 scheme); for a linear field with exact gradients D_i = D and both
///        states are the midpoint value. Componentwise over the primitives.
template <int Dim>
KOKKOS_FORCEINLINE_FUNCTION MusclStates<Dim> van_albada_states(
    const Vector<Dim>& dx, const Primitive<Dim>& w_i, const Primitive<Dim>& w_j,
    const NodeGradient<Dim>& g_i, const NodeGradient<Dim>& g_j, double epsilon2_i,
    double epsilon2_j) {
  MusclStates<Dim> s{w_i, w_j};
  for (int v = 0; v < Dim + 2; ++v) {
    double projection_i = 0.0, projection_j = 0.0;
    for (int k = 0; k < Dim; ++k) {
      projection_i += g_i.g[v][k] * dx[k];
      projection_j += g_j.g[v][k] * dx[k];
    }
    const double difference = primitive_component(w_j, v) - primitive_component(w_i, v);
    primitive_component(s.left, v) +=
        0.5 * van_albada_average(2.0 * projection_i - difference, difference, epsilon2_i);
    primitive_component(s.right, v) -=
        0.5 * van_albada_average(2.0 * projection_j - difference, difference, epsilon2_j);
  }
  return s;
}

/// \brief Positivity fallback: if the density or pressure of either reconstructed state is not
///        positive (or is NaN), both states become the first-order ones W_i, W_j, unless the
///        fallback is not `enabled`. Returns true when it did so, for the solver's count of
///        first-order edges. Written as selects, not branches, so that the edge-flux loop stays
///        vectorisable (kernels/simd_blocks.hpp).
template <int Dim>
KOKKOS_INLINE_FUNCTION bool apply_positivity_fallback(MusclStates<Dim>& s,
                                                      const Primitive<Dim>& w_i,
                                                      const Primitive<Dim>& w_j,
                                                      bool enabled = true) {
  const bool positive =
      (s.left.rho > 0.0) & (s.left.p > 0.0) & (s.right.rho > 0.0) & (s.right.p > 0.0);
  const bool keep = positive || !enabled;
  for (int v = 0; v < Dim + 2; ++v) {
    primitive_component(s.left, v) =
        keep ? primitive_component(s.left, v) : primitive_component(w_i, v);
    primitive_component(s.right, v) =
        keep ? primitive_component(s.right, v) : primitive_component(w_j, v);
  }
  return !keep;
}

/// \brief Node i's primitives from a View laid out (node, rho | u_1..u_Dim | p).
template <int Dim, class PrimitiveView>
KOKKOS_INLINE_FUNCTION Primitive<Dim> node_primitive(const PrimitiveView& w, Index i) {
  Primitive<Dim> p;
  for (int v = 0; v < Dim + 2; ++v) primitive_component(p, v) = w(i, v);
  return p;
}

/// \brief Node i's gradients from a View laid out (node, variable, direction).
template <int Dim, class GradientView>
KOKKOS_INLINE_FUNCTION NodeGradient<Dim> node_gradient(const GradientView& grad, Index i) {
  NodeGradient<Dim> g;
  for (int v = 0; v < Dim + 2; ++v) {
    for (int k = 0; k < Dim; ++k) g.g[v][k] = grad(i, v, k);
  }
  return g;
}

/// \brief Node i's limiter values from a View laid out (node, variable).
template <int Dim, class LimiterView>
KOKKOS_INLINE_FUNCTION NodeLimiter<Dim> node_limiter(const LimiterView& phi, Index i) {
  NodeLimiter<Dim> l;
  for (int v = 0; v < Dim + 2; ++v) l.phi[v] = phi(i, v);
  return l;
}

/// \brief MUSCL states of the edge from node i to node j, read from the Views of the
///        coordinates, primitives, gradients and limiter values.
template <int Dim, class CoordinateView, class PrimitiveView, class GradientView, class LimiterView>
KOKKOS_INLINE_FUNCTION MusclStates<Dim> muscl_edge_states(
    ReconstructionOrder order, const CoordinateView& x, const PrimitiveView& w,
    const GradientView& grad, const LimiterView& phi, Index i, Index j) {
  const Primitive<Dim> w_i = node_primitive<Dim>(w, i);
  const Primitive<Dim> w_j = node_primitive<Dim>(w, j);
  if (order == ReconstructionOrder::First) return MusclStates<Dim>{w_i, w_j};
  Vector<Dim> dx;
  for (int k = 0; k < Dim; ++k) dx[k] = x(j, k) - x(i, k);
  return muscl_states(order, dx, w_i, w_j, node_gradient<Dim>(grad, i), node_gradient<Dim>(grad, j),
                      node_limiter<Dim>(phi, i), node_limiter<Dim>(phi, j));
}

/// \brief The edge states a MusclEdgeStates forms: first order, MUSCL with node limiter values,
///        or the van Albada edge limiter.
enum class EdgeStateForm : int { First, Muscl, VanAlbada };

/// \brief Edge-state functor for the edge-flux kernel: MUSCL states with the positivity
///        fallback, recording 1 in `first_order_edges(e)` for an edge returned to first order
///        and 0 otherwise. Holds Views only (copied into device lambdas by value).
template <int Dim, class ExecSpace>
struct MusclEdgeStates {
  using memory_space = typename ExecSpace::memory_space;
  ReconstructionOrder order = ReconstructionOrder::Second;
  Kokkos::View<const double* [Dim], memory_space> coordinates;
  Kokkos::View<const double * [Dim + 2][Dim], memory_space> gradients;
  Kokkos::View<const double * [Dim + 2], memory_space> limiter;
  Kokkos::View<int*, memory_space> first_order_edges;
  /// van Albada's eps_i^2 per node when the edge limiter is van Albada's (van_albada_states());
  /// empty: node limiter values `limiter` (muscl_states()).
  Kokkos::View<const double*, memory_space> van_albada_epsilon2;
  /// The positivity fallback is on (numerics.positivity_safeguard); off, a non-positive
  /// reconstructed state goes into the flux and the run stops on the non-physical state.
  bool positivity_safeguard = true;

  /// \brief The states of edge e from node i to node j, reading the primitives from `w`.
  template <int D, class PrimitiveView>
  KOKKOS_INLINE_FUNCTION void operator()(const PrimitiveView& w, Index e, Index i, Index j,
                                         Primitive<D>& left, Primitive<D>& right) const {
    static_assert(D == Dim);
    reconstruct(e, i, j, node_primitive<Dim>(w, i), node_primitive<Dim>(w, j), left, right);
  }

  /// \brief The form of this functor's edge states (order and limiter kind).
  KOKKOS_INLINE_FUNCTION EdgeStateForm form() const {
    if (order == ReconstructionOrder::First) return EdgeStateForm::First;
    return van_albada_epsilon2.extent(0) > 0 ? EdgeStateForm::VanAlbada : EdgeStateForm::Muscl;
  }

  /// \brief The same from the node states w_i, w_j already in registers (the edge-flux kernel
  ///        loads them once for the states and the wave speed), for this functor's form().
  KOKKOS_FORCEINLINE_FUNCTION void reconstruct(Index e, Index i, Index j, const Primitive<Dim>& w_i,
                                               const Primitive<Dim>& w_j, Primitive<Dim>& left,
                                               Primitive<Dim>& right) const {
    switch (form()) {
      case EdgeStateForm::First:
        reconstruct_as<EdgeStateForm::First>(e, i, j, w_i, w_j, left, right);
        return;
      case EdgeStateForm::VanAlbada:
        reconstruct_as<EdgeStateForm::VanAlbada>(e, i, j, w_i, w_j, left, right);
        return;
      case EdgeStateForm::Muscl:
        reconstruct_as<EdgeStateForm::Muscl>(e, i, j, w_i, w_j, left, right);
        return;
    }
  }

  /// \brief reconstruct() for the form Form, which must be form(): no branch on the settings,
  ///        so that the edge-flux loop vectorises (kernels/simd_blocks.hpp). Forced inline: as a
  ///        call, the states went through memory and cost more than the reconstruction itself.
  template <EdgeStateForm Form>
  KOKKOS_FORCEINLINE_FUNCTION void reconstruct_as(Index e, Index i, Index j,
                                                  const Primitive<Dim>& w_i,
                                                  const Primitive<Dim>& w_j, Primitive<Dim>& left,
                                                  Primitive<Dim>& right) const {
    MusclStates<Dim> s{w_i, w_j};
    bool fallback = false;
    if constexpr (Form != EdgeStateForm::First) {
      Vector<Dim> dx;
      for (int k = 0; k < Dim; ++k) dx[k] = coordinates(j, k) - coordinates(i, k);
      if constexpr (Form == EdgeStateForm::VanAlbada) {
        s = van_albada_states(dx, w_i, w_j, node_gradient<Dim>(gradients, i),
                              node_gradient<Dim>(gradients, j), van_albada_epsilon2(i),
                              van_albada_epsilon2(j));
      } else {
        s = muscl_states(ReconstructionOrder::Second, dx, w_i, w_j,
                         node_gradient<Dim>(gradients, i), node_gradient<Dim>(gradients, j),
                         node_limiter<Dim>(limiter, i), node_limiter<Dim>(limiter, j));
      }
      fallback = apply_positivity_fallback(s, w_i, w_j, positivity_safeguard);
    }
    first_order_edges(e) = fallback ? 1 : 0;
    left = s.left;
    right = s.right;
  }
};

/// \brief The MUSCL edge-state functor over a mesh's coordinates, node gradients and limiter
///        values; `first_order_edges` (one int per edge) is the workspace of the fallback
///        flags. A non-empty `van_albada_epsilon2` (one per node) selects the van Albada edge
///        limiter instead of the node limiter values.
template <int Dim, class ExecSpace>
MusclEdgeStates<Dim, ExecSpace> make_muscl_edge_states(
    const mesh::DeviceMesh<Dim, ExecSpace>& mesh, ReconstructionOrder order,
    const ViewArgument<const double * [Dim + 2][Dim], ExecSpace>& gradients,
    const ViewArgument<const double * [Dim + 2], ExecSpace>& limiter,
    const ViewArgument<int*, ExecSpace>& first_order_edges,
    const Kokkos::View<const double*, typename ExecSpace::memory_space>& van_albada_epsilon2 = {}) {
  if (static_cast<Index>(first_order_edges.extent(0)) < mesh.edge_count ||
      (van_albada_epsilon2.extent(0) > 0 &&
       static_cast<Index>(van_albada_epsilon2.extent(0)) < mesh.node_count) ||
      static_cast<Index>(gradients.extent(0)) < mesh.node_count ||
      static_cast<Index>(limiter.extent(0)) < mesh.node_count) {
    throw std::invalid_argument("make_muscl_edge_states: fields smaller than the mesh");
  }
  MusclEdgeStates<Dim, ExecSpace> states;
  states.order = order;
  states.coordinates = mesh.coordinates;
  states.gradients = gradients;
  states.limiter = limiter;
  states.first_order_edges = first_order_edges;
  states.van_albada_epsilon2 = van_albada_epsilon2;
  return states;
}

/// \brief Number of edges flagged in `first_order_edges(0 .. edge_count)` (an integer sum:
///        exact, the same on every backend).
template <class ExecSpace>
Index count_first_order_edges(const ViewArgument<const int*, ExecSpace>& first_order_edges,
                              Index edge_count) {
  Index count = 0;
  Kokkos::parallel_reduce(
      REDYN_LABEL("kernels::count_first_order_edges"),
      Kokkos::RangePolicy<ExecSpace>(0, edge_count),
      KOKKOS_LAMBDA(const Index e, Index& n) { n += first_order_edges(e) != 0 ? 1 : 0; }, count);
  return count;
}

}  // namespace redyn::kernels
