#pragma once
/// \file
/// \brief Implicit pseudo-time step: one backward-Euler linearisation per step,
///          (V_i/dt_i + c V_i) dU_i + sum_j (dF_ij/dU_i dU_i + dF_ij/dU_j dU_j) = -R_i,
///        with F_ij = F(W_i, W_j, n_ij) the case's own first-order numerical flux, solved by
///        symmetric Gauss-Seidel sweeps over node colours (mesh/node_colouring.hpp).
///        - The slot blocks dF_ij/dU_i (and the boundary fluxes' dF_b/dU_i) are formed by
///          one-sided finite differences of the flux functions, once per step; their sum is
///          the diagonal block, inverted.
///        - The off-diagonal products dF_ij/dU_j dU_j use the flux's antisymmetry,
///          F(W_j, W_i, -n_ij) = -F(W_i, W_j, n_ij), so dF_ij/dU_j = -dF_ji/dU_j: the block of
///          the same edge's slot at node j, kept from the assembly (ImplicitJacobian::Stored,
///          no further flux evaluation in the sweeps), or a directional finite difference of the
///          flux at every sweep, nothing stored (ImplicitJacobian::MatrixFree).
///          Either way the Jacobian is the first-order flux's exact one (Roe, HLLC or AUSM+-up
///          alike), so entropy and vorticity waves are treated with their own speeds. A
///          spectral-radius (Rusanov) splitting, as in classical LU-SGS, treats every wave with
///          |u| + c and stalls near stagnation points and at low Mach numbers.
///        Point-implicit block Gauss-Seidel: Jameson & Caughey 2001, AIAA 2001-2526; FD Jacobian
///        products: Knoll & Keyes 2004, doi:10.1016/j.jcp.2003.08.010; with the second-order
///        residual on the right this is the usual defect correction (Blazek 2015, sec. 6.2).
///        Every node of one colour is updated in parallel from its neighbours' newest values,
///        so the result does not depend on the backend or the thread count. c is the 3/(2 dt)
///        of a BDF2 physical step in dual time stepping (0 for steady runs).

#include "kernels/boundary_flux.hpp"
#include "kernels/flow_residual.hpp"
#include "kernels/flow_workspace.hpp"
#include "kernels/simd_blocks.hpp"
#include "kernels/small_kernels.hpp"
#include "kernels/view_arguments.hpp"
#include "mesh/node_colouring.hpp"

#include <stdexcept>
#include <vector>

namespace redyn::kernels {

/// \brief How the sweeps apply the off-diagonal blocks dF_ij/dU_j (file comment).
enum class ImplicitJacobian {
  Stored,     ///< kept per node-edge slot at assembly: nvar^2 doubles per slot, block products
  MatrixFree  ///< one flux evaluation per slot and sweep, nvar doubles per slot
};

/// \brief Parameters of the implicit step.
struct ImplicitOptions {
  ImplicitJacobian jacobian = ImplicitJacobian::Stored;
  int sweeps = 2;                    ///< symmetric (forward + backward) Gauss-Seidel sweeps
  double max_relative_change = 0.5;  ///< per node, |d rho| / rho and |d p| / p at most this
  /// false: each node's correction is scaled by its own factor; true: the whole correction by
  /// the smallest one (the direction of a Newton step is kept).
  bool uniform_relaxation = false;
  /// Local CFL adaptation (as SU2's CFL_ADAPT adapts a CFL number per point from its
  /// under-relaxation; SU2: Economon et al., AIAA J. 54(3), 2016, doi:10.2514/1.J053813): a node
  /// whose correction had to be relaxed (a_i < 1) takes its next local steps at
  /// local_cfl_decrease times its factor (at least local_cfl_min), one that was not at
  /// local_cfl_increase times (at most 1). The factors multiply the local steps
  /// (scale_implicit_time_steps()) before the blocks are formed, so a node that a large
  /// pseudo-time step overshoots (near vacuum behind a hypersonic body) is iterated with small
  /// steps until its correction fits, instead of being halved at every step.
  bool adapt_local_cfl = true;
  double local_cfl_decrease = 0.5;
  double local_cfl_increase = 1.25;
  double local_cfl_min = 1e-3;
  /// Allocate room for the uninverted blocks (drivers that change some before inverting).
  bool keep_blocks = false;
  /// Leave the step's arrays to allocate_implicit_storage() (a solver that may never take an
  /// implicit step); else make_implicit_smoother() allocates them.
  bool deferred_storage = false;
};

/// \brief The colouring, the boundary conditions per boundary entry, and the step's arrays.
template <int Dim, class ExecSpace>
struct ImplicitSmoother {
  using memory_space = typename ExecSpace::memory_space;
  static constexpr int nvar = variable_count<Dim>;
  Kokkos::View<Index*, memory_space> colour_nodes;  ///< nodes sorted by colour
  std::vector<Index> colour_offsets;                ///< host: colour c = [offsets[c], offsets[c+1])
  Kokkos::View<int*, memory_space> entry_patch;     ///< boundary entry -> patch
  Kokkos::View<BoundaryParameters<Dim>*, memory_space> patch_parameters;
  Kokkos::View<double* [nvar], memory_space> correction;  ///< dU
  /// Per node, the factor of its local step (ImplicitOptions::adapt_local_cfl), 1 at first.
  Kokkos::View<double*, memory_space> local_cfl;
  Kokkos::View<double* [nvar][nvar], memory_space> diagonal_inverse;  ///< per node
  /// The blocks before inversion (options.keep_blocks), filled when assemble_implicit_diagonal()
  /// is told not to invert (a driver changes some, then calls invert_implicit_diagonal()).
  Kokkos::View<double* [nvar][nvar], memory_space> diagonal;
  /// Matrix-free: F(W_i, W_j, n_ij) per node-edge slot (empty when stored).
  Kokkos::View<double* [nvar], memory_space> slot_flux;
  /// Stored: per node-edge slot p of node i (edge to node j) the block the sweeps multiply
  /// dU_j by, dF(W_j, W_i, n_ji)/dU_j (the twin slot's own block; empty when matrix-free).
  /// Kept at the slot that reads it, so that a sweep reads each node's blocks contiguously.
  Kokkos::View<double* [nvar][nvar], memory_space> neighbour_jacobian;
  /// Stored: the slot of the same edge at the edge's other node.
  Kokkos::View<Index*, memory_space> twin_slot;
  /// Stored: the other node of each slot's edge (the sweeps' neighbour, without the edge).
  Kokkos::View<Index*, memory_space> slot_neighbour;
  /// Nodes whose state a coupling sets after every update (1; empty: none): the common-surface
  /// entries of eq. (1), which take the merged volume's average of both sides' corrected
  /// states. Their neighbours' sweeps leave their corrections out (dU_j = 0), as implicit
  /// overset schemes leave out the interpolated fringe (Benek, Buning & Steger, AIAA 85-1523):
  /// the correction a sweep computes for such a node is not the change the coupling makes,
  /// and at a non-matching interface it does not vanish when the iteration has converged (the
  /// averaged states are not those the nodes' own residuals would give), so its neighbours
  /// would converge to R_i = -sum_j O_ij dU_j instead of R_i = 0.
  Kokkos::View<int*, memory_space> coupled;
  ImplicitOptions options;
  bool storage_allocated = false;  ///< allocate_implicit_storage() ran

  bool stores_jacobian() const { return options.jacobian == ImplicitJacobian::Stored; }
};

/// \brief The per-node and per-slot arrays of the step (the slot blocks are nvar^2 doubles per
///        node-edge slot), and the twin slots of stored blocks; once (ImplicitOptions::
///        deferred_storage: at a solver's first implicit step, so explicit runs hold none).
template <int Dim, class ExecSpace>
void allocate_implicit_storage(ImplicitSmoother<Dim, ExecSpace>& s,
                               const mesh::DeviceMesh<Dim, ExecSpace>& mesh) {
  if (s.storage_allocated) {
    return;
  }
  s.storage_allocated = true;
  s.correction = decltype(s.correction)("implicit::correction", mesh.node_count);
  s.local_cfl = decltype(s.local_cfl)("implicit::local_cfl", mesh.node_count);
  Kokkos::deep_copy(s.local_cfl, 1.0);
  s.diagonal_inverse = decltype(s.diagonal_inverse)("implicit::diagonal_inverse", mesh.node_count);
  const auto slots = mesh.node_edges.extent(0);
  if (s.stores_jacobian()) {
    s.neighbour_jacobian = decltype(s.neighbour_jacobian)("implicit::neighbour_jacobian", slots);
    s.twin_slot = decltype(s.twin_slot)("implicit::twin_slot", slots);
    s.slot_neighbour = decltype(s.slot_neighbour)("implicit::slot_neighbour", slots);
    const auto edge_nodes = mesh.edge_nodes;
    const auto node_edge_offsets = mesh.node_edge_offsets;
    const auto node_edges = mesh.node_edges;
    const auto twin_slot = s.twin_slot;
    const auto slot_neighbour = s.slot_neighbour;
    Kokkos::parallel_for(
        REDYN_LABEL("kernels::implicit_twin_slots"),
        Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count), KOKKOS_LAMBDA(const Index i) {
          for (Index p = node_edge_offsets(i); p < node_edge_offsets(i + 1); ++p) {
            const Index e = node_edges(p);
            const Index j = edge_nodes(e, 0) == i ? edge_nodes(e, 1) : edge_nodes(e, 0);
            slot_neighbour(p) = j;
            Index twin = p;  // every edge is in both of its nodes' lists (mesh/device_mesh.hpp)
            for (Index t = node_edge_offsets(j); t < node_edge_offsets(j + 1); ++t) {
              if (node_edges(t) == e) twin = t;
            }
            twin_slot(p) = twin;
          }
        });
  } else {
    s.slot_flux = decltype(s.slot_flux)("implicit::slot_flux", slots);
  }
  if (s.options.keep_blocks) {
    s.diagonal = decltype(s.diagonal)("implicit::diagonal", mesh.node_count);
  }
}

template <int Dim, class ExecSpace>
ImplicitSmoother<Dim, ExecSpace> make_implicit_smoother(
    const mesh::DeviceMesh<Dim, ExecSpace>& mesh, const mesh::NodeColouring& colouring,
    const std::vector<PatchCondition<Dim>>& patches, const ImplicitOptions& options) {
  using S = ImplicitSmoother<Dim, ExecSpace>;
  S s;
  s.options = options;
  s.colour_offsets = colouring.offsets;
  s.colour_nodes = decltype(s.colour_nodes)("implicit::colour_nodes", colouring.nodes.size());
  auto nodes = Kokkos::create_mirror_view(s.colour_nodes);
  for (std::size_t k = 0; k < colouring.nodes.size(); ++k) nodes(k) = colouring.nodes[k];
  Kokkos::deep_copy(s.colour_nodes, nodes);
  s.entry_patch = decltype(s.entry_patch)("implicit::entry_patch", mesh.boundary_entry_count);
  s.patch_parameters = decltype(s.patch_parameters)("implicit::patch_parameters", patches.size());
  auto entry_patch = Kokkos::create_mirror_view(s.entry_patch);
  auto parameters = Kokkos::create_mirror_view(s.patch_parameters);
  for (std::size_t p = 0; p < patches.size(); ++p) {
    parameters(p) = patches[p].parameters;
    for (Index b = patches[p].begin; b < patches[p].end; ++b) entry_patch(b) = static_cast<int>(p);
  }
  Kokkos::deep_copy(s.entry_patch, entry_patch);
  Kokkos::deep_copy(s.patch_parameters, parameters);
  if (!options.deferred_storage) {
    allocate_implicit_storage(s, mesh);
  }
  return s;
}

namespace detail {

/// Scales of the conservative variables (rho, rho c, rho c^2) for finite-difference steps.
template <int Dim>
KOKKOS_INLINE_FUNCTION double variable_scale(const Primitive<Dim>& w, const IdealGas& gas, int k) {
  const double c = gas.sound_speed(w.rho, w.p);
  return k == 0 ? w.rho : (k <= Dim ? w.rho * c : w.rho * c * c);
}

template <int Dim>
KOKKOS_INLINE_FUNCTION Conservative<Dim> add_scaled(const Conservative<Dim>& q, double s,
                                                    const double (&d)[variable_count<Dim>]) {
  Conservative<Dim> r = q;
  r.rho += s * d[0];
  for (int k = 0; k < Dim; ++k) r.m[k] += s * d[1 + k];
  r.E += s * d[Dim + 1];
  return r;
}

template <int Dim>
KOKKOS_INLINE_FUNCTION void to_array(const Conservative<Dim>& q,
                                     double (&out)[variable_count<Dim>]) {
  out[0] = q.rho;
  for (int k = 0; k < Dim; ++k) out[1 + k] = q.m[k];
  out[Dim + 1] = q.E;
}

/// In-place inverse of a small dense matrix by Gauss-Jordan elimination with partial pivoting.
/// Returns false when a pivot vanishes.
template <int N>
KOKKOS_INLINE_FUNCTION bool invert(double (&a)[N][N], double (&inv)[N][N]) {
  for (int r = 0; r < N; ++r) {
    for (int c = 0; c < N; ++c) inv[r][c] = r == c ? 1.0 : 0.0;
  }
  for (int c = 0; c < N; ++c) {
    int pivot = c;
    for (int r = c + 1; r < N; ++r) {
      if (compat::abs(a[r][c]) > compat::abs(a[pivot][c])) pivot = r;
    }
    if (!(compat::abs(a[pivot][c]) > 0.0)) return false;
    if (pivot != c) {
      for (int k = 0; k < N; ++k) {
        const double t = a[c][k];
        a[c][k] = a[pivot][k];
        a[pivot][k] = t;
        const double u = inv[c][k];
        inv[c][k] = inv[pivot][k];
        inv[pivot][k] = u;
      }
    }
    const double scale = 1.0 / a[c][c];
    for (int k = 0; k < N; ++k) {
      a[c][k] *= scale;
      inv[c][k] *= scale;
    }
    for (int r = 0; r < N; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      if (f == 0.0) continue;
      for (int k = 0; k < N; ++k) {
        a[r][k] -= f * a[c][k];
        inv[r][k] -= f * inv[c][k];
      }
    }
  }
  return true;
}

/// dU_i = D_i^-1 rhs: the point-implicit update of node i in a sweep.
template <int N, class Inverse, class Correction>
KOKKOS_INLINE_FUNCTION void apply_diagonal_inverse(const Inverse& inverse, const Correction& du,
                                                   Index i, const double (&rhs)[N]) {
  for (int r = 0; r < N; ++r) {
    double x = 0.0;
    for (int c = 0; c < N; ++c) x += inverse(i, r, c) * rhs[c];
    du(i, r) = x;
  }
}

/// Finite-difference step of the slot blocks, relative to each variable's scale.
inline constexpr double jacobian_relative_step = 1e-7;

/// The first-order flux of node-edge slot p (node i, its edge to node j, the normal and the
/// face's normal speed oriented out of i) at the current states, `base`, and its one-sided
/// finite-difference derivatives dF/dU_i, `derivative[r][c]` = dF_r/dU_c: one flux per
/// conservative variable of node i perturbed by jacobian_relative_step x its scale.
template <int Dim, class Flux, class Primitives, class EdgeNodes, class Normals, class Speeds,
          class NodeEdges>
KOKKOS_FORCEINLINE_FUNCTION void slot_flux_derivatives(
    const Flux& flux, const IdealGas& gas, const Primitives& prim, const EdgeNodes& edge_nodes,
    const Normals& normals, const Speeds& edge_speeds, const NodeEdges& node_edges, Index i,
    Index p, const Primitive<Dim>& wi, const Conservative<Dim>& qi,
    double (&base)[variable_count<Dim>],
    double (&derivative)[variable_count<Dim>][variable_count<Dim>]) {
  constexpr int nvar = variable_count<Dim>;
  const Index e = node_edges(p);
  const bool first = edge_nodes(e, 0) == i;
  const Index j = first ? edge_nodes(e, 1) : edge_nodes(e, 0);
  Vector<Dim> n;
  for (int k = 0; k < Dim; ++k) n[k] = (first ? 1.0 : -1.0) * normals(e, k);
  const Primitive<Dim> wj = load_primitive<Dim>(prim, j);
  const double ws = (first ? 1.0 : -1.0) * edge_speeds(e);
  to_array(flux(wi, wj, n, gas, ws), base);
  REDYN_PRAGMA_UNROLL
  for (int c = 0; c < nvar; ++c) {
    double unit[nvar] = {};
    const double h = jacobian_relative_step * variable_scale(wi, gas, c);
    unit[c] = 1.0;
    double perturbed[nvar];
    to_array(flux(to_primitive(add_scaled(qi, h, unit), gas), wj, n, gas, ws), perturbed);
    for (int r = 0; r < nvar; ++r) derivative[r][c] = (perturbed[r] - base[r]) / h;
  }
}

}  // namespace detail

/// \brief Forms and inverts the diagonal blocks V_i (1/dt_i + c) I + sum_j dF_ij/dU_i +
///        sum_b dF_b/dU_i (finite differences with steps 1e-7 of each variable's scale), and
///        stores the slot blocks dF_ij/dU_i (ImplicitJacobian::Stored) or the first-order slot
///        fluxes F(W_i, W_j, n_ij) the matrix-free sweeps difference against.
///        Needs the primitives and local time steps of the current state.
template <int Dim, class ExecSpace, class Flux>
void assemble_implicit_diagonal(const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                                const FlowWorkspace<Dim, ExecSpace>& w,
                                const ImplicitSmoother<Dim, ExecSpace>& s, const Flux& flux,
                                const IdealGas& gas, double time_derivative_coefficient = 0.0,
                                bool invert = true) {
  constexpr int nvar = variable_count<Dim>;
  if (!invert && s.diagonal.extent(0) != s.diagonal_inverse.extent(0)) {
    throw std::logic_error(
        "assemble_implicit_diagonal: the smoother keeps no blocks "
        "(ImplicitOptions::keep_blocks)");
  }
  const auto diagonal = s.diagonal;
  const auto edge_nodes = mesh.edge_nodes;
  const auto normals = mesh.edge_normals;
  const auto node_edge_offsets = mesh.node_edge_offsets;
  const auto node_edges = mesh.node_edges;
  const auto node_boundary_offsets = mesh.node_boundary_offsets;
  const auto node_boundary_entries = mesh.node_boundary_entries;
  const auto boundary_normals = mesh.boundary_normals;
  const auto volumes = mesh.dual_volumes;
  const auto prim = w.primitive;
  const auto time_step = w.time_step;
  const auto entry_patch = s.entry_patch;
  const auto patch_parameters = s.patch_parameters;
  const auto diagonal_inverse = s.diagonal_inverse;
  const auto slot_flux = s.slot_flux;
  const auto neighbour_jacobian = s.neighbour_jacobian;
  const auto twin_slot = s.twin_slot;
  const bool stored = s.stores_jacobian();
  const auto edge_speeds = mesh.edge_face_speeds;
  const auto boundary_speeds = mesh.boundary_face_speeds;
  const double c_t = time_derivative_coefficient;
  constexpr double relative_step = detail::jacobian_relative_step;
  if (stored) {
    // The slot blocks first, one slot per lane (the flux evaluations are chains of divisions and
    // square roots, simd_blocks.hpp): lane p forms the block of its twin slot t (node j's slot
    // of the same edge), the one slot p's sweeps read, so that the blocks are written in order.
    // The node pass below sums each node's own blocks in its slot order, which gives the same
    // bits as forming them inside it.
    const auto slot_neighbour = s.slot_neighbour;
    simd_parallel_for<ExecSpace>(
        REDYN_LABEL("kernels::implicit_slot_jacobians"), static_cast<Index>(node_edges.extent(0)),
        KOKKOS_LAMBDA(const Index p) {
          const Index j = slot_neighbour(p);
          const Primitive<Dim> wj = load_primitive<Dim>(prim, j);
          double base[nvar], derivative[nvar][nvar];
          detail::slot_flux_derivatives<Dim>(flux, gas, prim, edge_nodes, normals, edge_speeds,
                                             node_edges, j, twin_slot(p), wj,
                                             to_conservative(wj, gas), base, derivative);
          for (int r = 0; r < nvar; ++r) {
            for (int c = 0; c < nvar; ++c) neighbour_jacobian(p, r, c) = derivative[r][c];
          }
        });
  }
  Kokkos::parallel_for(
      REDYN_LABEL("kernels::implicit_diagonal"), Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count),
      KOKKOS_LAMBDA(const Index i) {
        const Primitive<Dim> wi = load_primitive<Dim>(prim, i);
        const Conservative<Dim> qi = to_conservative(wi, gas);
        double d[nvar][nvar];
        const double time_term = volumes(i) * (1.0 / time_step(i) + c_t);
        for (int r = 0; r < nvar; ++r) {
          for (int c = 0; c < nvar; ++c) d[r][c] = r == c ? time_term : 0.0;
        }
        for (Index p = node_edge_offsets(i); p < node_edge_offsets(i + 1); ++p) {
          if (stored) {
            for (int c = 0; c < nvar; ++c) {
              for (int r = 0; r < nvar; ++r) d[r][c] += neighbour_jacobian(twin_slot(p), r, c);
            }
            continue;
          }
          double base[nvar], derivative[nvar][nvar];
          detail::slot_flux_derivatives<Dim>(flux, gas, prim, edge_nodes, normals, edge_speeds,
                                             node_edges, i, p, wi, qi, base, derivative);
          for (int v = 0; v < nvar; ++v) slot_flux(p, v) = base[v];
          for (int c = 0; c < nvar; ++c) {
            for (int r = 0; r < nvar; ++r) d[r][c] += derivative[r][c];
          }
        }
        for (Index p = node_boundary_offsets(i); p < node_boundary_offsets(i + 1); ++p) {
          const Index b = node_boundary_entries(p);
          const BoundaryParameters<Dim> bc = patch_parameters(entry_patch(b));
          Vector<Dim> n;
          for (int k = 0; k < Dim; ++k) n[k] = boundary_normals(b, k);
          const double ws = boundary_speeds(b);
          double base[nvar];
          detail::to_array(boundary_flux(bc, wi, n, gas, ws), base);
          for (int c = 0; c < nvar; ++c) {
            double unit[nvar] = {};
            const double h = relative_step * detail::variable_scale(wi, gas, c);
            unit[c] = 1.0;
            double perturbed[nvar];
            detail::to_array(
                boundary_flux(bc, to_primitive(detail::add_scaled(qi, h, unit), gas), n, gas, ws),
                perturbed);
            for (int r = 0; r < nvar; ++r) d[r][c] += (perturbed[r] - base[r]) / h;
          }
        }
        if (!invert) {
          for (int r = 0; r < nvar; ++r) {
            for (int c = 0; c < nvar; ++c) diagonal(i, r, c) = d[r][c];
          }
          return;
        }
        double inv[nvar][nvar];
        if (!detail::invert<nvar>(d, inv)) {
          // A singular block cannot occur with a positive time term; keep the explicit step.
          for (int r = 0; r < nvar; ++r) {
            for (int c = 0; c < nvar; ++c) inv[r][c] = r == c ? 1.0 / time_term : 0.0;
          }
        }
        for (int r = 0; r < nvar; ++r) {
          for (int c = 0; c < nvar; ++c) diagonal_inverse(i, r, c) = inv[r][c];
        }
      });
}

/// \brief Inverts the blocks kept by assemble_implicit_diagonal(..., invert = false).
template <int Dim, class ExecSpace>
void invert_implicit_diagonal(const ImplicitSmoother<Dim, ExecSpace>& s, Index node_count) {
  constexpr int nvar = variable_count<Dim>;
  const auto diagonal = s.diagonal;
  const auto diagonal_inverse = s.diagonal_inverse;
  Kokkos::parallel_for(
      REDYN_LABEL("kernels::implicit_invert_diagonal"),
      Kokkos::RangePolicy<ExecSpace>(0, node_count), KOKKOS_LAMBDA(const Index i) {
        double d[nvar][nvar], inv[nvar][nvar];
        for (int r = 0; r < nvar; ++r) {
          for (int c = 0; c < nvar; ++c) d[r][c] = diagonal(i, r, c);
        }
        if (!detail::invert<nvar>(d, inv)) {
          // Singular only without a time term: no implicit correction at that node.
          for (int r = 0; r < nvar; ++r) {
            for (int c = 0; c < nvar; ++c) inv[r][c] = 0.0;
          }
        }
        for (int r = 0; r < nvar; ++r) {
          for (int c = 0; c < nvar; ++c) diagonal_inverse(i, r, c) = inv[r][c];
        }
      });
}

/// \brief Recomputes only the first-order slot fluxes F(W_i, W_j, n_ij) (one flux per
///        node-edge slot) that the sweeps difference against, keeping the diagonal blocks of the
///        last assemble_implicit_diagonal(): a chord (frozen-Jacobian) iteration, as the inner
///        iterations of dual time stepping use after the first of each physical step. The
///        converged state does not depend on the blocks. Stored off-diagonal blocks are kept
///        too (nothing to do).
template <int Dim, class ExecSpace, class Flux>
void update_implicit_slot_fluxes(const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                                 const FlowWorkspace<Dim, ExecSpace>& w,
                                 const ImplicitSmoother<Dim, ExecSpace>& s, const Flux& flux,
                                 const IdealGas& gas) {
  if (s.stores_jacobian()) return;
  constexpr int nvar = variable_count<Dim>;
  const auto edge_nodes = mesh.edge_nodes;
  const auto normals = mesh.edge_normals;
  const auto node_edge_offsets = mesh.node_edge_offsets;
  const auto node_edges = mesh.node_edges;
  const auto edge_speeds = mesh.edge_face_speeds;
  const auto prim = w.primitive;
  const auto slot_flux = s.slot_flux;
  Kokkos::parallel_for(
      REDYN_LABEL("kernels::implicit_slot_fluxes"),
      Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count), KOKKOS_LAMBDA(const Index i) {
        const Primitive<Dim> wi = load_primitive<Dim>(prim, i);
        for (Index p = node_edge_offsets(i); p < node_edge_offsets(i + 1); ++p) {
          const Index e = node_edges(p);
          const bool first = edge_nodes(e, 0) == i;
          const Index j = first ? edge_nodes(e, 1) : edge_nodes(e, 0);
          Vector<Dim> n;
          for (int k = 0; k < Dim; ++k) n[k] = (first ? 1.0 : -1.0) * normals(e, k);
          const double ws = (first ? 1.0 : -1.0) * edge_speeds(e);
          double base[nvar];
          detail::to_array(flux(wi, load_primitive<Dim>(prim, j), n, gas, ws), base);
          for (int v = 0; v < nvar; ++v) slot_flux(p, v) = base[v];
        }
      });
}

/// \brief Solves for dU (into s.correction) by the options' symmetric colour sweeps, given
///        the residual `residual` (sum of outgoing fluxes, plus any unsteady term) and the
///        diagonal blocks of assemble_implicit_diagonal().
template <int Dim, class ExecSpace, class Flux>
void implicit_solve(const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                    const FlowWorkspace<Dim, ExecSpace>& w,
                    const ImplicitSmoother<Dim, ExecSpace>& s,
                    ViewArgument<const double * [variable_count<Dim>], ExecSpace> residual,
                    const Flux& flux, const IdealGas& gas) {
  constexpr int nvar = variable_count<Dim>;
  const auto edge_nodes = mesh.edge_nodes;
  const auto normals = mesh.edge_normals;
  const auto node_edge_offsets = mesh.node_edge_offsets;
  const auto node_edges = mesh.node_edges;
  const auto prim = w.primitive;
  const auto du = s.correction;
  const auto nodes = s.colour_nodes;
  const auto diagonal_inverse = s.diagonal_inverse;
  const auto slot_flux = s.slot_flux;
  const auto edge_speeds = mesh.edge_face_speeds;
  constexpr double relative_step = detail::jacobian_relative_step;
  const auto neighbour_jacobian = s.neighbour_jacobian;
  const auto slot_neighbour = s.slot_neighbour;
  const auto coupled = s.coupled;
  const bool has_coupled = coupled.extent(0) > 0;
  fill_view<ExecSpace>(REDYN_LABEL("kernels::implicit_zero_correction"), du, 0.0);
  const int colours = static_cast<int>(s.colour_offsets.size()) - 1;
  for (int sweep = 0; sweep < 2 * s.options.sweeps; ++sweep) {
    const bool forward = sweep % 2 == 0;
    // A colour's update reads only its nodes' neighbours, which have other colours (a
    // distance-1 colouring), so updating the colour a sweep ended with again at the start of
    // the next (the turn of a symmetric sweep) would repeat the same values bit for bit: each
    // sweep after the first starts at its second colour.
    for (int k = sweep == 0 ? 0 : 1; k < colours; ++k) {
      const int colour = forward ? k : colours - 1 - k;
      if (s.stores_jacobian()) {
        // -dF_ij/dU_j dU_j = +dF_ji/dU_j dU_j, the block of the edge's slot at node j, kept at
        // slot p.
        Kokkos::parallel_for(
            REDYN_LABEL("kernels::implicit_stored_colour_sweep"),
            Kokkos::RangePolicy<ExecSpace>(s.colour_offsets[colour], s.colour_offsets[colour + 1]),
            KOKKOS_LAMBDA(const Index q) {
              const Index i = nodes(q);
              double rhs[nvar];
              for (int v = 0; v < nvar; ++v) rhs[v] = -residual(i, v);
              for (Index p = node_edge_offsets(i); p < node_edge_offsets(i + 1); ++p) {
                const Index j = slot_neighbour(p);
                if (has_coupled && coupled(j) != 0) continue;
                double dj[nvar];
                for (int v = 0; v < nvar; ++v) dj[v] = du(j, v);
                for (int r = 0; r < nvar; ++r) {
                  double product = 0.0;
                  for (int c = 0; c < nvar; ++c) product += neighbour_jacobian(p, r, c) * dj[c];
                  rhs[r] += product;
                }
              }
              detail::apply_diagonal_inverse(diagonal_inverse, du, i, rhs);
            });
        continue;
      }
      Kokkos::parallel_for(
          REDYN_LABEL("kernels::implicit_colour_sweep"),
          Kokkos::RangePolicy<ExecSpace>(s.colour_offsets[colour], s.colour_offsets[colour + 1]),
          KOKKOS_LAMBDA(const Index q) {
            const Index i = nodes(q);
            const Primitive<Dim> wi = load_primitive<Dim>(prim, i);
            double rhs[nvar];
            for (int v = 0; v < nvar; ++v) rhs[v] = -residual(i, v);
            for (Index p = node_edge_offsets(i); p < node_edge_offsets(i + 1); ++p) {
              const Index e = node_edges(p);
              const bool first = edge_nodes(e, 0) == i;
              const Index j = first ? edge_nodes(e, 1) : edge_nodes(e, 0);
              if (has_coupled && coupled(j) != 0) continue;
              const Primitive<Dim> wj = load_primitive<Dim>(prim, j);
              double dj[nvar];
              double size = 0.0;  // largest |dU_j| relative to its variable's scale
              for (int v = 0; v < nvar; ++v) {
                dj[v] = du(j, v);
                const double r = compat::abs(dj[v]) / detail::variable_scale(wj, gas, v);
                size = r > size ? r : size;
              }
              if (!(size > 0.0)) continue;
              Vector<Dim> n;
              for (int d = 0; d < Dim; ++d) n[d] = (first ? 1.0 : -1.0) * normals(e, d);
              const double eps = relative_step / size;
              const double ws = (first ? 1.0 : -1.0) * edge_speeds(e);
              double perturbed[nvar];
              detail::to_array(
                  flux(wi, to_primitive(detail::add_scaled(to_conservative(wj, gas), eps, dj), gas),
                       n, gas, ws),
                  perturbed);
              for (int v = 0; v < nvar; ++v) rhs[v] -= (perturbed[v] - slot_flux(p, v)) / eps;
            }
            detail::apply_diagonal_inverse(diagonal_inverse, du, i, rhs);
          });
    }
  }
}

/// \brief What apply_implicit_correction() did.
struct CorrectionReport {
  Index relaxed_nodes = 0;  ///< nodes whose own factor a_i is below 1
  double factor = 1.0;      ///< uniform relaxation: the factor applied to every node (min a_i)
};

/// \brief The point-explicit step of a node whose correction cannot be applied in any part
///        (detail::node_relaxation() gives 0: every fraction of it makes density or pressure
///        non-physical or changes them by more than the bound, which happens where the state
///        is within rounding of vacuum and the linearisation says nothing): the node takes the
///        explicit pseudo-time step U_i - R_i / (V_i (1/dtau_i + c)) instead, with dtau_i =
///        step_ratio x its local step at factor 1 (so step_ratio = CFL_explicit / CFL), c the
///        dual-time term 3/(2 dt) (0 when steady; implicit in c, as in point-implicit dual-time
///        Runge-Kutta schemes), if that state is physical; else the node stays as it is.
///        step_ratio 0 switches it off. At a steady state R_i = 0, so it changes no solution.
template <class ExecSpace>
struct PointExplicitStep {
  Kokkos::View<const double*, typename ExecSpace::memory_space> volumes;
  double step_ratio = 0.0;
  double time_derivative_coefficient = 0.0;
};

/// \brief The CFL number of the point-explicit step relative to the local step's: a
///        first-order explicit update with a positively conservative flux keeps states
///        physical below a CFL bound of this order (Perthame & Shu 1996,
///        doi:10.1007/s002110050187); the step is taken only if its state is physical.
inline constexpr double point_explicit_cfl = 0.5;

namespace detail {

/// \brief a_i: the largest of 1, 1/2, 1/4, ... (at least 2^-10, else 0) with which the
///        relative change of density and pressure stays within `bound`.
template <int Dim>
KOKKOS_INLINE_FUNCTION double node_relaxation(const Conservative<Dim>& q,
                                              const double (&d)[variable_count<Dim>], double bound,
                                              const IdealGas& gas) {
  const Primitive<Dim> old_state = to_primitive(q, gas);
  double a = 1.0;
  for (int attempt = 0; attempt <= 10; ++attempt) {
    if (attempt > 0) a *= 0.5;
    const Primitive<Dim> p = to_primitive(add_scaled(q, a, d), gas);
    if (compat::abs(p.rho - old_state.rho) <= bound * old_state.rho &&
        compat::abs(p.p - old_state.p) <= bound * old_state.p) {
      return a;
    }
  }
  return 0.0;
}

/// The next local CFL factor of a node from its factor and whether its correction was relaxed.
KOKKOS_INLINE_FUNCTION double adapted_cfl_factor(double factor, bool relaxed,
                                                 const ImplicitOptions& o) {
  const double next = factor * (relaxed ? o.local_cfl_decrease : o.local_cfl_increase);
  return next < o.local_cfl_min ? o.local_cfl_min : (next > 1.0 ? 1.0 : next);
}

}  // namespace detail

/// \brief dt_i <- local_cfl_i dt_i (ImplicitOptions::adapt_local_cfl; nothing otherwise or
///        before the storage exists).
template <int Dim, class ExecSpace>
void scale_implicit_time_steps(const FlowWorkspace<Dim, ExecSpace>& w,
                               const ImplicitSmoother<Dim, ExecSpace>& s, Index node_count) {
  if (!s.options.adapt_local_cfl || !s.storage_allocated) {
    return;
  }
  const auto dt = w.time_step;
  const auto factor = s.local_cfl;
  Kokkos::parallel_for(
      REDYN_LABEL("kernels::implicit_local_cfl"), Kokkos::RangePolicy<ExecSpace>(0, node_count),
      KOKKOS_LAMBDA(const Index i) { dt(i) *= factor(i); });
}

/// \brief U <- U + a_i dU with a_i from detail::node_relaxation() (options.max_relative_change),
///        so a start-up transient cannot make the state non-physical; with
///        options.uniform_relaxation every node takes a = min_i a_i instead, a damped Newton
///        step. A steady solution does not depend on a_i. With `point_explicit`, a node with
///        a_i = 0 takes its point-explicit step (or stays, if that is not physical) and, with
///        uniform relaxation, does not enter the minimum. With
///        options.adapt_local_cfl every node's local CFL factor follows whether it was relaxed
///        (a point-explicit node counts as relaxed).
template <int Dim, class ExecSpace>
CorrectionReport apply_implicit_correction(
    const FlowWorkspace<Dim, ExecSpace>& w, const ImplicitSmoother<Dim, ExecSpace>& s,
    Index node_count, const IdealGas& gas,
    const PointExplicitStep<ExecSpace>& point_explicit = {}) {
  constexpr int nvar = variable_count<Dim>;
  const auto u = w.conservative;
  const auto du = s.correction;
  const double bound = s.options.max_relative_change;
  const ImplicitOptions options = s.options;
  const bool adapt = options.adapt_local_cfl;
  const auto local_cfl = s.local_cfl;
  const auto residual = w.residual;
  const auto time_step = w.time_step;
  const auto volumes = point_explicit.volumes;
  const double ratio = point_explicit.step_ratio;
  const double c_t = point_explicit.time_derivative_coefficient;
  const bool uniform = options.uniform_relaxation;
  CorrectionReport report;
  if (uniform) {
    // The smallest a_i, over the nodes that take their correction at all (with the
    // point-explicit step on, a node with a_i = 0 takes that step instead of stopping every
    // node's update).
    Kokkos::parallel_reduce(
        REDYN_LABEL("kernels::implicit_relaxation_factor"),
        Kokkos::RangePolicy<ExecSpace>(0, node_count),
        KOKKOS_LAMBDA(const Index i, double& smallest) {
          double d[nvar];
          for (int v = 0; v < nvar; ++v) d[v] = du(i, v);
          const double a = detail::node_relaxation(load_conservative<Dim>(u, i), d, bound, gas);
          if (a < smallest && (a > 0.0 || !(ratio > 0.0))) smallest = a;
        },
        Kokkos::Min<double>(report.factor));
    // (No node in the minimum, e.g. every one point-explicit: nothing is scaled by it.)
    report.factor = report.factor < 1.0 ? report.factor : 1.0;
  }
  const double uniform_factor = report.factor;
  // The count is the per-node one (for uniform relaxation: how many nodes set or shared the
  // limit); one reducer per reduction, as Kokkos 3.4 has no multi-reducer parallel_reduce.
  Kokkos::parallel_reduce(
      uniform ? REDYN_LABEL("kernels::implicit_apply_uniform_correction")
              : REDYN_LABEL("kernels::implicit_apply_correction"),
      Kokkos::RangePolicy<ExecSpace>(0, node_count),
      KOKKOS_LAMBDA(const Index i, Index& count) {
        const Conservative<Dim> q = load_conservative<Dim>(u, i);
        double d[nvar];
        for (int v = 0; v < nvar; ++v) d[v] = du(i, v);
        const double a = detail::node_relaxation(q, d, bound, gas);
        if (a < 1.0) ++count;
        // time_step holds the local step at factor 1 times the factor before this update.
        const double factor = adapt ? local_cfl(i) : 1.0;
        if (adapt) local_cfl(i) = detail::adapted_cfl_factor(factor, a < 1.0, options);
        if (a == 0.0 && ratio > 0.0) {
          const double dtau = time_step(i) * ratio / factor;
          double r[nvar];
          for (int v = 0; v < nvar; ++v) r[v] = residual(i, v);
          const Conservative<Dim> step =
              detail::add_scaled(q, -1.0 / (volumes(i) * (1.0 / dtau + c_t)), r);
          if (is_physical(to_primitive(step, gas))) {
            store(u, i, step);
          }
          return;
        }
        store(u, i, detail::add_scaled(q, uniform ? uniform_factor : a, d));
      },
      report.relaxed_nodes);
  return report;
}

}  // namespace redyn::kernels
