#pragma once
/// \file
/// \brief Slope limiters per node and primitive variable for MUSCL reconstruction on the median
///        dual: phi_i in [0, 1] scales the unlimited increment to each edge midpoint,
///        Delta_ij = g_i . (x_j - x_i) / 2, against the range of W over the node and its edge
///        neighbours, W_min,i = min(W_i, min_j W_j) and W_max,i = max(W_i, max_j W_j).
///
///   - Barth-Jespersen (T. J. Barth, D. C. Jespersen, AIAA 89-0366, 1989,
///     doi:10.2514/6.1989-366): phi_i = min_j phi_ij with phi_ij = min(1, (W_max,i - W_i) /
///     Delta_ij) for Delta_ij > 0, min(1, (W_min,i - W_i) / Delta_ij) for Delta_ij < 0 and 1 for
///     Delta_ij = 0. The limited midpoint values stay within [W_min,i, W_max,i] (monotone), but
///     the min() is not differentiable, which stalls steady convergence. One guard against
///     round-off: an increment |Delta_ij| <= tau (W_max,i - W_min,i) counts as 0. Without it, a
///     node that is the extremum of its neighbourhood with a neighbour of equal value (a wall
///     node of a field that varies normal to the wall only) sees a round-off Delta_ij of
///     arbitrary sign towards that neighbour against a zero bound and is set to phi = 0, i.e.
///     to first order, although the field is linear. The guard lets the states leave the bounds
///     by at most tau times the local range (tau = 1e-10 by default; 0 gives the textbook form).
///   - Venkatakrishnan (V. Venkatakrishnan, J. Comput. Phys. 118, 120-130, 1995,
///     doi:10.1006/jcph.1995.1084): the smooth
///     phi_ij = min(1, (D+^2 + eps^2 + 2 D- D+) / (D+^2 + 2 D-^2 + D- D+ + eps^2)),
///     D- = Delta_ij, D+ = W_max,i - W_i (D- > 0) or W_min,i - W_i (D- < 0), phi_ij = 1 for
///     D- = 0, with eps_i^2 = (K dx_i)^3 and dx_i = V_i^(1/Dim). eps^2 switches the limiter off
///     in smooth regions whose variations are below ~ (K dx)^(3/2); K is the user's trade-off
///     between monotonicity (small K) and accuracy/convergence (large K). The min(1, .) clips the
///     overshoot of the published function above 1 for D+/D- > 2 (eps = 0). eps^2 has units of
///     length^3 while D^2 has the units of W^2, so K is meaningful only for W of order one (the
///     solver's non-dimensional primitives).
///   - Venkatakrishnan-Wang (Z. J. Wang, AIAA 96-2091, 1996, doi:10.2514/6.1996-2091; SU2's
///     VENKATAKRISHNAN_WANG): the same function with eps_v = eps' (W_v,max - W_v,min), the range
///     of primitive v over the whole grid at the current iterate, for every node. eps then has
///     the units of W_v, so the limiter is invariant under a rescaling of each variable (phi(a W)
///     = phi(W)), which the cell-size form is not: at Mach 20 (p up to ~300 p_inf, |u| = 20 in
///     the solver's units) (K dx)^(3/2) ~ 0.005 is far below the noise of a converging
///     iterate, so the cell-size limiter switches on and off at every smooth node. eps' ~
///     0.01-0.1 (larger limits less).
///   - van Albada (G. D. van Albada, B. van Leer, W. W. Roberts, Astron. Astrophys. 108,
///     76-84, 1982; the smooth edge form of Anderson, Thomas & van Leer, AIAA J. 24, 1453-1460,
///     1986, doi:10.2514/3.9465, used by unstructured Newton solvers such as FUN3D and NSU3D):
///     not a node factor but an edge average in the reconstruction (reconstruction.hpp,
///     van_albada_states()), so phi = 1 here. It needs no min() over the neighbours and is
///     differentiable everywhere, which a Newton-Krylov iteration needs to converge on a flow
///     with shocks; eps_i^2 = (K dx_i)^3 as for Venkatakrishnan (the same K and length keys),
///     above which variations are not limited.
///   - None: phi = 1.

#include "kernels/gas.hpp"
#include "kernels/gradients.hpp"
#include "kernels/kokkos_compat.hpp"
#include "kernels/simd_blocks.hpp"
#include "kernels/small_kernels.hpp"
#include "kernels/view_arguments.hpp"
#include "mesh/device_mesh.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace redyn::kernels {

using mesh::Index;

/// \brief Which limiter compute_limiters() applies.
enum class LimiterType { None, BarthJespersen, Venkatakrishnan, VenkatakrishnanWang, VanAlbada };

/// \brief The configuration name of a limiter: "none", "barth_jespersen", "venkatakrishnan",
///        "venkatakrishnan_wang", "van_albada".
inline std::string_view to_string(LimiterType type) {
  switch (type) {
    case LimiterType::None:
      return "none";
    case LimiterType::BarthJespersen:
      return "barth_jespersen";
    case LimiterType::Venkatakrishnan:
      return "venkatakrishnan";
    case LimiterType::VenkatakrishnanWang:
      return "venkatakrishnan_wang";
    case LimiterType::VanAlbada:
      return "van_albada";
  }
  return "unknown";
}

/// \brief The limiter of a configuration name (see to_string()), or nothing.
inline std::optional<LimiterType> limiter_type_from_name(std::string_view name) {
  for (LimiterType t :
       {LimiterType::None, LimiterType::BarthJespersen, LimiterType::Venkatakrishnan,
        LimiterType::VenkatakrishnanWang, LimiterType::VanAlbada}) {
    if (to_string(t) == name) return t;
  }
  return std::nullopt;
}

/// \brief Parameters of make_limiter().
struct LimiterOptions {
  /// Venkatakrishnan's K in eps^2 = (K dx)^3. Venkatakrishnan (1995) uses O(1) values; larger K
  /// limits less (phi -> 1 for smooth fields as K grows), K -> 0 approaches Barth-Jespersen.
  double venkatakrishnan_k = 5.0;
  /// Barth-Jespersen's round-off guard tau (see the file comment): increments below tau times
  /// the neighbourhood range are not limited. Far above the relative round-off of exact
  /// gradients of linear fields (~1e-12 on stretched O-grids), far below any physical overshoot.
  double barth_jespersen_roundoff = 1e-10;
  /// Venkatakrishnan's length scale: 0 takes each node's V_i^(1/Dim) (Venkatakrishnan 1995);
  /// a positive value L gives eps^2 = (K L)^3 everywhere, as SU2 does with its reference length,
  /// so that the limiter stays off in smooth regions of fine (near-wall) cells, where the local
  /// eps^2 is tiny and the limiter acts at every smooth extremum, stalling steady convergence.
  double venkatakrishnan_length = 0.0;
  /// Venkatakrishnan-Wang's eps' in eps_v = eps' (W_v,max - W_v,min) (grid-wide range).
  double wang_epsilon = 0.05;
};

/// \brief Per-mesh data of a limiter: Venkatakrishnan's or van Albada's eps_i^2 per node
///        (empty otherwise).
///        Built once by make_limiter(); copyable into kernels.
template <int Dim, class ExecSpace>
struct Limiter {
  using memory_space = typename ExecSpace::memory_space;
  LimiterType type = LimiterType::None;
  double venkatakrishnan_k = 5.0;
  double barth_jespersen_roundoff = 1e-10;
  double wang_epsilon = 0.05;
  Index node_count = 0;
  Kokkos::View<double*, memory_space> epsilon2;
};

/// \brief Limiter values: phi(i, v) in [0, 1] for node i and primitive v.
template <int Dim, class ExecSpace>
using LimiterField = Kokkos::View<double * [Dim + 2], typename ExecSpace::memory_space>;

/// \brief Barth-Jespersen factor of one increment `delta` = Delta_ij against the node's
///        bounds `to_max` = W_max - W_i >= 0 and `to_min` = W_min - W_i <= 0; increments with
///        |delta| <= `roundoff` (tau times the range) are not limited.
///        Selects, not branches (the same values), so that the loops over the primitives
///        vectorise; the quotient of an unused branch is discarded.
KOKKOS_INLINE_FUNCTION double barth_jespersen_factor(double delta, double to_max, double to_min,
                                                     double roundoff = 0.0) {
  const double limited = compat::fmin(1.0, (delta > 0.0 ? to_max : to_min) / delta);
  return (compat::abs(delta) <= roundoff) | (delta == 0.0) ? 1.0 : limited;
}

/// \brief Venkatakrishnan factor of one increment `delta` = D- (see the file comment), with
///        the numerator and denominator divided by D- so that nothing is divided by it.
///        Selects, not branches (the same values), so that the loops over the primitives
///        vectorise; the quotient for delta = 0 is discarded.
KOKKOS_INLINE_FUNCTION double venkatakrishnan_factor(double delta, double to_max, double to_min,
                                                     double epsilon2) {
  const double dp = delta > 0.0 ? to_max : to_min;
  const double numerator = dp * dp + epsilon2 + 2.0 * delta * dp;
  const double denominator = dp * dp + 2.0 * delta * delta + delta * dp + epsilon2;
  return delta == 0.0 ? 1.0 : compat::fmin(1.0, numerator / denominator);
}

/// \brief Builds the limiter of `type` on `mesh`: for Venkatakrishnan eps_i^2 = (K V_i^(1/Dim))^3,
///        computed on the host and copied. Throws std::invalid_argument for a round-off guard
///        outside [0, 1) or, for Venkatakrishnan, K <= 0 or not finite.
template <int Dim, class ExecSpace>
Limiter<Dim, ExecSpace> make_limiter(const mesh::DeviceMesh<Dim, ExecSpace>& mesh, LimiterType type,
                                     const LimiterOptions& options = {}) {
  Limiter<Dim, ExecSpace> limiter;
  limiter.type = type;
  limiter.venkatakrishnan_k = options.venkatakrishnan_k;
  limiter.barth_jespersen_roundoff = options.barth_jespersen_roundoff;
  limiter.wang_epsilon = options.wang_epsilon;
  limiter.node_count = mesh.node_count;
  if (!(options.barth_jespersen_roundoff >= 0.0 && options.barth_jespersen_roundoff < 1.0)) {
    throw std::invalid_argument("make_limiter: Barth-Jespersen round-off guard " +
                                std::to_string(options.barth_jespersen_roundoff) +
                                " must lie in [0, 1)");
  }
  if (type == LimiterType::VenkatakrishnanWang &&
      (!(options.wang_epsilon > 0.0) || !std::isfinite(options.wang_epsilon))) {
    throw std::invalid_argument(
        "make_limiter: Venkatakrishnan-Wang eps' = " + std::to_string(options.wang_epsilon) +
        " must be a positive number");
  }
  if (type != LimiterType::Venkatakrishnan && type != LimiterType::VanAlbada) return limiter;
  const double k = options.venkatakrishnan_k;
  if (!(k > 0.0) || !std::isfinite(k)) {
    throw std::invalid_argument("make_limiter: Venkatakrishnan / van Albada K = " +
                                std::to_string(k) + " must be a positive number");
  }
  limiter.epsilon2 = Kokkos::View<double*, typename ExecSpace::memory_space>(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, "kernels::venkatakrishnan_epsilon2"),
      mesh.node_count);
  const auto volumes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.dual_volumes);
  auto host = Kokkos::create_mirror_view(limiter.epsilon2);
  for (Index i = 0; i < mesh.node_count; ++i) {
    const double dx = options.venkatakrishnan_length > 0.0
                          ? options.venkatakrishnan_length
                          : (Dim == 2 ? std::sqrt(volumes(i)) : std::cbrt(volumes(i)));
    const double kdx = k * dx;
    host(i) = kdx * kdx * kdx;
  }
  Kokkos::deep_copy(limiter.epsilon2, host);
  return limiter;
}

namespace limiter_detail {

/// \brief What the per-node limiter needs besides the mesh: the type as flags and the
///        Venkatakrishnan-Wang eps_v^2.
template <int Dim>
struct Settings {
  bool wang = false;
  bool venkatakrishnan = false;
  double tau = 0.0;
  double wang_eps2[Dim + 2] = {};
};

/// \brief Grid-wide minimum and maximum of every primitive in one pass over the nodes (one
///        launch and one host round trip instead of two per primitive). Min and max are exact,
///        so any order of the joins, i.e. every backend and thread count, gives the same bits.
template <int Dim, class PrimitiveView>
struct PrimitiveRange {
  static constexpr int nvar = variable_count<Dim>;
  struct value_type {
    double lo[nvar];
    double hi[nvar];
  };
  PrimitiveView w;

  KOKKOS_INLINE_FUNCTION void init(value_type& r) const {
    for (int v = 0; v < nvar; ++v) {
      r.lo[v] = Kokkos::reduction_identity<double>::min();
      r.hi[v] = Kokkos::reduction_identity<double>::max();
    }
  }
  KOKKOS_INLINE_FUNCTION void join(value_type& d, const value_type& s) const {
    for (int v = 0; v < nvar; ++v) {
      d.lo[v] = compat::fmin(d.lo[v], s.lo[v]);
      d.hi[v] = compat::fmax(d.hi[v], s.hi[v]);
    }
  }
  // Kokkos 3.4's backends join through volatile references as well.
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& d, const volatile value_type& s) const {
    for (int v = 0; v < nvar; ++v) {
      d.lo[v] = compat::fmin(d.lo[v], s.lo[v]);
      d.hi[v] = compat::fmax(d.hi[v], s.hi[v]);
    }
  }
  KOKKOS_INLINE_FUNCTION void operator()(const Index i, value_type& r) const {
    for (int v = 0; v < nvar; ++v) {
      r.lo[v] = compat::fmin(r.lo[v], w(i, v));
      r.hi[v] = compat::fmax(r.hi[v], w(i, v));
    }
  }
};

/// \brief The settings of `limiter` for the primitives `w`: for Venkatakrishnan-Wang,
///        eps_v^2 = (eps' range_v)^2 from the grid-wide range of each primitive.
template <int Dim, class ExecSpace, class PrimitiveView>
Settings<Dim> settings(const Limiter<Dim, ExecSpace>& limiter, const PrimitiveView& w) {
  constexpr int nvar = variable_count<Dim>;
  Settings<Dim> s;
  s.wang = limiter.type == LimiterType::VenkatakrishnanWang;
  s.venkatakrishnan = s.wang || limiter.type == LimiterType::Venkatakrishnan;
  s.tau = limiter.barth_jespersen_roundoff;
  if (s.wang) {
    using Range = PrimitiveRange<Dim, PrimitiveView>;
    typename Range::value_type range;
    Kokkos::parallel_reduce(REDYN_LABEL("kernels::limiter_wang_range"),
                            Kokkos::RangePolicy<ExecSpace>(0, limiter.node_count), Range{w}, range);
    for (int v = 0; v < nvar; ++v) {
      const double e = limiter.wang_epsilon * (range.hi[v] - range.lo[v]);
      s.wang_eps2[v] = e * e;
    }
  }
  return s;
}

/// \brief The kernel label of a limiter's per-node pass.
template <int Dim>
const std::string& label(const Settings<Dim>& s) {
  return s.wang ? REDYN_LABEL("kernels::limiter_venkatakrishnan_wang")
                : (s.venkatakrishnan ? REDYN_LABEL("kernels::limiter_venkatakrishnan")
                                     : REDYN_LABEL("kernels::limiter_barth_jespersen"));
}

/// \brief The other node of node i's edge list entry q (node_factors()' neighbour from the
///        mesh's edge list).
template <class EdgeNodes, class Edges>
struct EdgeListNeighbour {
  const EdgeNodes& edge_nodes;  // references: no View copies inside the kernel
  const Edges& node_edges;
  Index i;
  KOKKOS_FORCEINLINE_FUNCTION Index operator()(const Index q) const {
    const Index e = node_edges(q);
    return edge_nodes(e, 0) == i ? edge_nodes(e, 1) : edge_nodes(e, 0);
  }
};

/// \brief phi of node i (not None) from its value wi, the bounds w_max, w_min over its
///        neighbourhood and its gradient g, over its ascending edge list [begin, end) whose
///        other nodes `neighbour(q)` gives: the factors of the increments g . (x_j - x_i) / 2 to
///        its edge midpoints.
template <int Dim, class Coordinates, class Neighbour, class Epsilon2>
KOKKOS_FORCEINLINE_FUNCTION void node_factors(
    const Settings<Dim>& s, const Epsilon2& epsilon2, const Coordinates& coordinates,
    const Neighbour& neighbour, Index begin, Index end, Index i, const double (&wi)[Dim + 2],
    const double (&w_max)[Dim + 2], const double (&w_min)[Dim + 2], const double (&g)[Dim + 2][Dim],
    double (&phi)[Dim + 2]) {
  constexpr int nvar = variable_count<Dim>;
  double to_max[nvar], to_min[nvar], factor[nvar], roundoff[nvar], eps2[nvar];
  const double eps2_node = s.venkatakrishnan && !s.wang ? epsilon2(i) : 0.0;
  for (int v = 0; v < nvar; ++v) {
    to_max[v] = w_max[v] - wi[v];
    to_min[v] = w_min[v] - wi[v];
    factor[v] = 1.0;
    roundoff[v] = s.tau * (to_max[v] - to_min[v]);
    eps2[v] = s.wang ? s.wang_eps2[v] : eps2_node;
  }
  // The gradient with the primitives innermost, for contiguous lanes in the loops over them.
  double gt[Dim][nvar];
  for (int v = 0; v < nvar; ++v) {
    for (int k = 0; k < Dim; ++k) gt[k][v] = g[v][k];
  }
  double xi[Dim];
  for (int k = 0; k < Dim; ++k) xi[k] = coordinates(i, k);
  for (Index q = begin; q < end; ++q) {
    const Index j = neighbour(q);
    double dx[Dim];
    for (int k = 0; k < Dim; ++k) dx[k] = coordinates(j, k) - xi[k];
    if (s.venkatakrishnan) {
      REDYN_PRAGMA_SIMD
      for (int v = 0; v < nvar; ++v) {
        double projection = 0.0;
        for (int k = 0; k < Dim; ++k) projection += gt[k][v] * dx[k];
        const double delta = 0.5 * projection;
        factor[v] =
            compat::fmin(factor[v], venkatakrishnan_factor(delta, to_max[v], to_min[v], eps2[v]));
      }
    } else {
      REDYN_PRAGMA_SIMD
      for (int v = 0; v < nvar; ++v) {
        double projection = 0.0;
        for (int k = 0; k < Dim; ++k) projection += gt[k][v] * dx[k];
        const double delta = 0.5 * projection;
        factor[v] = compat::fmin(factor[v],
                                 barth_jespersen_factor(delta, to_max[v], to_min[v], roundoff[v]));
      }
    }
  }
  // Every factor lies in [0, 1] for finite input; the comparison (false for a NaN from a
  // non-finite gradient) keeps phi in [0, 1] for any input.
  for (int v = 0; v < nvar; ++v) phi[v] = factor[v] > 0.0 ? factor[v] : 0.0;
}

}  // namespace limiter_detail

/// \brief phi(i, v) of `limiter` for every node i and primitive v from the primitives `w` and
///        their gradients `grad`. Per node: one pass over its ascending edge list for the bounds
///        (the node itself included), one for the factors of the increments to its edge
///        midpoints. Deterministic, no atomics, no allocation. compute_gradients_and_limiters()
///        (gradients.hpp's operator and this limiter in one pass) gives the same bits.
template <int Dim, class ExecSpace>
void compute_limiters(const Limiter<Dim, ExecSpace>& limiter,
                      const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                      const ViewArgument<const double * [Dim + 2], ExecSpace>& w,
                      const ViewArgument<const double * [Dim + 2][Dim], ExecSpace>& grad,
                      const ViewArgument<double * [Dim + 2], ExecSpace>& phi) {
  constexpr int nvar = variable_count<Dim>;
  if (limiter.node_count != mesh.node_count || static_cast<Index>(w.extent(0)) < mesh.node_count ||
      static_cast<Index>(grad.extent(0)) < mesh.node_count ||
      static_cast<Index>(phi.extent(0)) < mesh.node_count) {
    throw std::invalid_argument("compute_limiters: limiter, mesh and fields disagree in size");
  }
  const Kokkos::RangePolicy<ExecSpace> nodes(0, mesh.node_count);
  if (limiter.type == LimiterType::None || limiter.type == LimiterType::VanAlbada) {
    fill_view<ExecSpace>(REDYN_LABEL("kernels::limiter_none"), phi, 1.0);
    return;
  }
  const limiter_detail::Settings<Dim> settings = limiter_detail::settings(limiter, w);
  const auto epsilon2 = limiter.epsilon2;
  const auto coordinates = mesh.coordinates;
  const auto edge_nodes = mesh.edge_nodes;
  const auto node_edge_offsets = mesh.node_edge_offsets;
  const auto node_edges = mesh.node_edges;
  Kokkos::parallel_for(
      limiter_detail::label(settings), nodes, KOKKOS_LAMBDA(const Index i) {
        double wi[nvar], w_max[nvar], w_min[nvar], g[nvar][Dim], out[nvar];
        for (int v = 0; v < nvar; ++v) wi[v] = w_max[v] = w_min[v] = w(i, v);
        for (Index q = node_edge_offsets(i); q < node_edge_offsets(i + 1); ++q) {
          const Index e = node_edges(q);
          const Index j = edge_nodes(e, 0) == i ? edge_nodes(e, 1) : edge_nodes(e, 0);
          for (int v = 0; v < nvar; ++v) {
            w_max[v] = compat::fmax(w_max[v], w(j, v));
            w_min[v] = compat::fmin(w_min[v], w(j, v));
          }
        }
        for (int v = 0; v < nvar; ++v) {
          for (int k = 0; k < Dim; ++k) g[v][k] = grad(i, v, k);
        }
        const limiter_detail::EdgeListNeighbour<decltype(edge_nodes), decltype(node_edges)>
            neighbour{edge_nodes, node_edges, i};
        limiter_detail::node_factors<Dim>(settings, epsilon2, coordinates, neighbour,
                                          node_edge_offsets(i), node_edge_offsets(i + 1), i, wi,
                                          w_max, w_min, g, out);
        for (int v = 0; v < nvar; ++v) phi(i, v) = out[v];
      });
}

/// \brief compute_gradients() and compute_limiters() in one pass over the nodes, with the same
///        bits: per node, one pass over its edges gathers the neighbours' primitives for both
///        the gradient sums and the limiter bounds, the gradient stays in registers for the
///        limiter's pass over the edge midpoints, and W and the gradient are not read back.
template <int Dim, class ExecSpace>
void compute_gradients_and_limiters(const GradientOperator<Dim, ExecSpace>& op,
                                    const Limiter<Dim, ExecSpace>& limiter,
                                    const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                                    const ViewArgument<const double * [Dim + 2], ExecSpace>& w,
                                    const ViewArgument<double * [Dim + 2][Dim], ExecSpace>& grad,
                                    const ViewArgument<double * [Dim + 2], ExecSpace>& phi) {
  constexpr int nvar = variable_count<Dim>;
  if (limiter.type == LimiterType::None || limiter.type == LimiterType::VanAlbada) {
    compute_gradients(op, mesh, w, grad);
    compute_limiters(limiter, mesh, w, grad, phi);
    return;
  }
  if (op.node_count != mesh.node_count || limiter.node_count != mesh.node_count ||
      static_cast<Index>(w.extent(0)) < mesh.node_count ||
      static_cast<Index>(grad.extent(0)) < mesh.node_count ||
      static_cast<Index>(phi.extent(0)) < mesh.node_count) {
    throw std::invalid_argument(
        "compute_gradients_and_limiters: operator, limiter, mesh and fields disagree in size");
  }
  const limiter_detail::Settings<Dim> settings = limiter_detail::settings(limiter, w);
  const auto epsilon2 = limiter.epsilon2;
  const auto c = op.edge_vectors;
  const auto inverse_matrices = op.inverse_matrices;
  const auto coordinates = mesh.coordinates;
  const auto edge_nodes = mesh.edge_nodes;
  const auto node_edge_offsets = mesh.node_edge_offsets;
  const auto node_edges = mesh.node_edges;
  Kokkos::parallel_for(
      settings.wang              ? REDYN_LABEL("kernels::gradients_limiter_venkatakrishnan_wang")
      : settings.venkatakrishnan ? REDYN_LABEL("kernels::gradients_limiter_venkatakrishnan")
                                 : REDYN_LABEL("kernels::gradients_limiter_barth_jespersen"),
      Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count), KOKKOS_LAMBDA(const Index i) {
        // r[k][v]: the primitives innermost, so that the loops over them use contiguous lanes.
        double wi[nvar], w_max[nvar], w_min[nvar], r[Dim][nvar] = {}, g[nvar][Dim], out[nvar];
        // The neighbours of the first pass, kept for the limiter's pass (up to a bound; a node
        // with more edges finds them again from its edges).
        constexpr Index kept = 16;
        Index neighbours[kept];
        const Index begin = node_edge_offsets(i), end = node_edge_offsets(i + 1);
        for (int v = 0; v < nvar; ++v) wi[v] = w_max[v] = w_min[v] = w(i, v);
        for (Index q = begin; q < end; ++q) {
          const Index e = node_edges(q);
          const bool first = edge_nodes(e, 0) == i;
          const Index j = first ? edge_nodes(e, 1) : edge_nodes(e, 0);
          if (q - begin < kept) neighbours[q - begin] = j;
          const double sign = first ? 1.0 : -1.0;
          double ce[Dim];
          for (int k = 0; k < Dim; ++k) ce[k] = sign * c(e, k);
          REDYN_PRAGMA_SIMD
          for (int v = 0; v < nvar; ++v) {
            const double wj = w(j, v);
            const double df = wj - wi[v];
            for (int k = 0; k < Dim; ++k) r[k][v] += df * ce[k];
            w_max[v] = compat::fmax(w_max[v], wj);
            w_min[v] = compat::fmin(w_min[v], wj);
          }
        }
        double b_inverse[Dim][Dim];
        for (int k = 0; k < Dim; ++k) {
          for (int l = 0; l < Dim; ++l) b_inverse[k][l] = inverse_matrices(i, k, l);
        }
        for (int v = 0; v < nvar; ++v) {
          for (int k = 0; k < Dim; ++k) {
            double sum = 0.0;
            for (int l = 0; l < Dim; ++l) sum += b_inverse[k][l] * r[l][v];
            g[v][k] = sum;
            grad(i, v, k) = sum;
          }
        }
        if (end - begin <= kept) {
          const auto neighbour = [&](const Index q) { return neighbours[q - begin]; };
          limiter_detail::node_factors<Dim>(settings, epsilon2, coordinates, neighbour, begin, end,
                                            i, wi, w_max, w_min, g, out);
        } else {
          const limiter_detail::EdgeListNeighbour<decltype(edge_nodes), decltype(node_edges)>
              neighbour{edge_nodes, node_edges, i};
          limiter_detail::node_factors<Dim>(settings, epsilon2, coordinates, neighbour, begin, end,
                                            i, wi, w_max, w_min, g, out);
        }
        for (int v = 0; v < nvar; ++v) phi(i, v) = out[v];
      });
}

}  // namespace redyn::kernels
