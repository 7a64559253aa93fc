#pragma once
/// \file
/// \brief Node gradients of the Dim + 2 primitive variables on the median dual, for MUSCL
///        reconstruction: Green-Gauss (plain or corrected to be exact for linear fields) and
///        weighted least squares over the edge neighbours.
///
/// All three methods share one form. Every edge e = (a, b), a < b, carries a stencil vector
/// c_e and its edge vector dx_e = x_b - x_a; for node i with neighbour j across e, let s = +1
/// if i = a and s = -1 otherwise, so that x_j - x_i = s dx_e. Then
///
///     g_i = B_i^{-1} sum_{e ni i} s c_e (f_j - f_i),   B_i = sum_{e ni i} c_e (x) dx_e,
///
/// with (c (x) d)_{kl} = c_k d_l. For a linear field f = a + b.x, f_j - f_i = s dx_e . b, so the
/// sum is B_i b and g_i = b exactly, whatever the element types, at interior and boundary nodes
/// alike. The methods differ only in c_e:
///   - Green-Gauss: c_e = n_e, the dual-face area vector.
///     Plain, B_i = 2 V_i I: the edge form V_i g_i = sum_j (f_j - f_i)/2 n_ij of the median-dual
///     Green-Gauss gradient, n_ij = s n_e pointing out of node i's dual cell. By the closure of
///     the dual cell, sum_j n_ij + n_b,i = 0 (n_b,i: its boundary area vector), it equals the
///     usual sum_j (f_i + f_j)/2 n_ij + f_i n_b,i. For a linear field its right-hand side is
///     A_i b with A_i = sum_j n_ij (x) (x_j - x_i)/2, so it is exact only where A_i = V_i I. That
///     holds at interior nodes of simplex meshes (per simplex T the median-dual face vector is
///     n_ij = |T|/(Dim+1) (grad phi_j - grad phi_i) for the linear shape functions phi, and the
///     divergence theorem over the closed star of elements around node i sums the A_i
///     contributions to V_i I), but not at boundary nodes (the star is open; the boundary term
///     f_i n_b,i takes the node value for the face average) nor on quadrilaterals, hexahedra,
///     prisms and pyramids once they are distorted. There the error in g of a linear field does
///     not shrink with the mesh spacing: the plain gradient is zeroth-order accurate, as Syrakos
///     et al. show for the cell-centred Green-Gauss gradient on unstructured meshes (Phys.
///     Fluids 29, 127103, 2017, doi:10.1063/1.4997682).
///     Corrected, B_i = 2 A_i = sum_e n_e (x) dx_e: V_i replaced by the matrix A_i, which makes
///     the gradient exact for linear fields on every element type and at boundary nodes, hence
///     consistent (first order or better) on any mesh, at the cost of one Dim x Dim matrix per
///     node computed once per mesh. On simplices' interior nodes A_i = V_i I and both agree.
///     Equivalently, g_i solves the edge differences f_j - f_i = g.(x_j - x_i) projected
///     obliquely onto the face normals, sum_j n_ij (f_j - f_i - g.(x_j - x_i)) = 0; cf. the
///     consistent "Taylor-Gauss" gradients of Syrakos et al. (arXiv:2111.02182).
///   - Weighted least squares: c_e = w_e dx_e with w_e = 1/|dx_e|^p; B_i is then the matrix of
///     the normal equations of min_g sum_j w_j (f_j - f_i - g.(x_j - x_i))^2 (symmetric, stored
///     in full).
/// B_i^{-1} is computed and stored per node once per mesh by make_gradient_operator() (again,
/// in place, by update_gradient_operator() after the mesh moves); compute_gradients() is a pure
/// gather.

#include "kernels/gas.hpp"
#include "kernels/kokkos_compat.hpp"
#include "kernels/simd_blocks.hpp"
#include "kernels/view_arguments.hpp"
#include "mesh/device_mesh.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace redyn::kernels {

using mesh::Index;

/// \brief How node gradients are computed (see the file comment for the common form).
enum class GradientMethod {
  /// Green-Gauss on the median dual with the volume V_i replaced by the per-node matrix
  /// A_i = sum_j n_ij (x) (x_j - x_i)/2: exact for linear fields on every element type and at
  /// boundary nodes. The default.
  CorrectedGreenGauss,
  /// Plain median-dual Green-Gauss, V_i g_i = sum_j (f_j - f_i)/2 n_ij. Exact for linear fields
  /// only at interior nodes of simplex meshes; zeroth-order (does not converge) on distorted
  /// quadrilateral/hexahedral meshes and at boundary nodes.
  PlainGreenGauss,
  /// Weighted least squares over the edge neighbours, weights 1/|x_j - x_i|^p.
  WeightedLeastSquares,
};

/// \brief The configuration name of a method: "green_gauss", "green_gauss_plain",
///        "least_squares".
inline std::string_view to_string(GradientMethod method) {
  switch (method) {
    case GradientMethod::CorrectedGreenGauss:
      return "green_gauss";
    case GradientMethod::PlainGreenGauss:
      return "green_gauss_plain";
    case GradientMethod::WeightedLeastSquares:
      return "least_squares";
  }
  return "unknown";
}

/// \brief The method of a configuration name (see to_string()), or nothing.
inline std::optional<GradientMethod> gradient_method_from_name(std::string_view name) {
  for (GradientMethod m : {GradientMethod::CorrectedGreenGauss, GradientMethod::PlainGreenGauss,
                           GradientMethod::WeightedLeastSquares}) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}

/// \brief Parameters of make_gradient_operator().
struct GradientOptions {
  /// Least-squares weights w_j = 1/|x_j - x_i|^p, p in {0, 1, 2}. The default p = 2 makes every
  /// neighbour's equation a directional-derivative fit of equal weight,
  /// ((f_j - f_i)/|dx| - g.dx/|dx|)^2, so that long edges (far-field, the tangential direction of
  /// stretched cells) do not dominate the short ones that resolve the field; p = 0 is the
  /// unweighted fit, which on stretched cells follows the long edges. Syrakos et al. (Phys.
  /// Fluids 29, 127103, 2017, doi:10.1063/1.4997682) show that every such choice is first-order
  /// accurate on irregular grids and second-order on smooth ones.
  int least_squares_weight_exponent = 2;
  /// A stencil is rank-deficient when det(D_i) < tolerance * prod_k |D_i e_k| for the direction
  /// matrix D_i = sum_j t_j (x) t_j of the unit edge directions t_j (Hadamard's bound makes the
  /// ratio lie in [0, 1] and it does not depend on edge lengths, so stretched cells pass). The
  /// same test is applied to B_i itself.
  double rank_tolerance = 1e-12;
};

/// \brief Per-mesh data of a gradient method: the stencil vector c_e of every edge and B_i^{-1}
///        of every node. Built once by make_gradient_operator(); copyable into kernels.
template <int Dim, class ExecSpace>
struct GradientOperator {
  using memory_space = typename ExecSpace::memory_space;
  GradientMethod method = GradientMethod::CorrectedGreenGauss;
  int least_squares_weight_exponent = 2;
  Index node_count = 0;
  /// c_e per edge: the mesh's edge_normals for Green-Gauss (shared, not copied), w_e dx_e for
  /// least squares.
  Kokkos::View<double* [Dim], memory_space> edge_vectors;
  /// B_i^{-1} per node, row-major: inverse_matrices(i, k, l).
  Kokkos::View<double* [Dim][Dim], memory_space> inverse_matrices;
  /// Rank test threshold (GradientOptions::rank_tolerance).
  double rank_tolerance = 1e-12;
  /// Workspace of update_gradient_operator(): per-node outcome of the precomputation.
  Kokkos::View<int*, memory_space> status;
};

/// \brief Node gradients of all primitives: grad(i, v, k) = d W_v / d x_k at node i.
template <int Dim, class ExecSpace>
using GradientField = Kokkos::View<double * [Dim + 2][Dim], typename ExecSpace::memory_space>;

namespace gradient_detail {

/// \brief Determinant and inverse of a small dense matrix by cofactors (exact enough for the
///        well-conditioned 2x2 and 3x3 matrices checked by the caller).
template <int Dim>
KOKKOS_INLINE_FUNCTION double invert(const double (&a)[Dim][Dim], double (&inverse)[Dim][Dim]) {
  if constexpr (Dim == 2) {
    const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    inverse[0][0] = a[1][1] / det;
    inverse[0][1] = -a[0][1] / det;
    inverse[1][0] = -a[1][0] / det;
    inverse[1][1] = a[0][0] / det;
    return det;
  } else {
    double cof[3][3];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        cof[r][c] = a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1];
      }
    }
    const double det = a[0][0] * cof[0][0] + a[0][1] * cof[0][1] + a[0][2] * cof[0][2];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) inverse[r][c] = cof[c][r] / det;
    }
    return det;
  }
}

/// \brief |det(a)| / prod_k |column k of a|: in [0, 1] by Hadamard's inequality, 1 for
///        orthogonal columns, 0 for singular matrices, invariant to scaling the columns.
template <int Dim>
KOKKOS_INLINE_FUNCTION double relative_determinant(const double (&a)[Dim][Dim], double det) {
  double product = 1.0;
  for (int c = 0; c < Dim; ++c) {
    double length2 = 0.0;
    for (int r = 0; r < Dim; ++r) length2 += a[r][c] * a[r][c];
    product *= compat::sqrt(length2);
  }
  return product > 0.0 ? compat::abs(det) / product : 0.0;
}

/// Per-node outcome of the precomputation.
enum StencilStatus : int { stencil_ok = 0, stencil_rank_deficient = 1, stencil_singular = 2 };

}  // namespace gradient_detail

/// \brief Recomputes the stencil vectors and B_i^{-1} of `op` from the current geometry of
///        `mesh`, in place (no allocation): after the mesh has moved or deformed. Throws
///        std::runtime_error naming the lowest-numbered bad node (and the number of bad nodes)
///        when a node's neighbour directions span fewer than Dim dimensions (e.g. it has fewer
///        than Dim neighbours), or when B_i is singular or not finite; `op` is then unusable.
template <int Dim, class ExecSpace>
void update_gradient_operator(GradientOperator<Dim, ExecSpace>& op,
                              const mesh::DeviceMesh<Dim, ExecSpace>& mesh) {
  using namespace gradient_detail;
  if (op.node_count != mesh.node_count ||
      static_cast<Index>(op.inverse_matrices.extent(0)) != mesh.node_count) {
    throw std::invalid_argument("update_gradient_operator: operator built for another mesh");
  }
  const auto coordinates = mesh.coordinates;
  const auto edge_nodes = mesh.edge_nodes;
  if (op.method == GradientMethod::WeightedLeastSquares) {
    const auto stencil = op.edge_vectors;
    const int p = op.least_squares_weight_exponent;
    Kokkos::parallel_for(
        REDYN_LABEL("kernels::gradient_operator::least_squares_weights"),
        Kokkos::RangePolicy<ExecSpace>(0, mesh.edge_count), KOKKOS_LAMBDA(const Index e) {
          double dx[Dim];
          double length2 = 0.0;
          for (int k = 0; k < Dim; ++k) {
            dx[k] = coordinates(edge_nodes(e, 1), k) - coordinates(edge_nodes(e, 0), k);
            length2 += dx[k] * dx[k];
          }
          const double w = p == 0 ? 1.0 : (p == 1 ? 1.0 / compat::sqrt(length2) : 1.0 / length2);
          for (int k = 0; k < Dim; ++k) stencil(e, k) = w * dx[k];
        });
  } else {
    op.edge_vectors = mesh.edge_normals;
  }
  const auto c = op.edge_vectors;
  const auto inverse_matrices = op.inverse_matrices;
  const auto status = op.status;
  const auto node_edge_offsets = mesh.node_edge_offsets;
  const auto node_edges = mesh.node_edges;
  const auto dual_volumes = mesh.dual_volumes;
  const bool plain = op.method == GradientMethod::PlainGreenGauss;
  const double tolerance = op.rank_tolerance;
  Kokkos::parallel_for(
      REDYN_LABEL("kernels::gradient_operator::matrices"),
      Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count), KOKKOS_LAMBDA(const Index i) {
        double b[Dim][Dim] = {};
        double directions[Dim][Dim] = {};
        for (Index q = node_edge_offsets(i); q < node_edge_offsets(i + 1); ++q) {
          const Index e = node_edges(q);
          double dx[Dim];
          double length2 = 0.0;
          for (int k = 0; k < Dim; ++k) {
            dx[k] = coordinates(edge_nodes(e, 1), k) - coordinates(edge_nodes(e, 0), k);
            length2 += dx[k] * dx[k];
          }
          // s c_e (x) s dx_e = c_e (x) dx_e: both ends of an edge add the same term (and the
          // same t (x) t), so the orientation does not matter here.
          for (int k = 0; k < Dim; ++k) {
            for (int l = 0; l < Dim; ++l) {
              b[k][l] += c(e, k) * dx[l];
              directions[k][l] += dx[k] * dx[l] / length2;
            }
          }
        }
        // Plain Green-Gauss: B_i = 2 V_i I (the 2 because c_e = n_e, not n_e / 2).
        if (plain) {
          for (int k = 0; k < Dim; ++k) {
            for (int l = 0; l < Dim; ++l) b[k][l] = k == l ? 2.0 * dual_volumes(i) : 0.0;
          }
        }
        double inverse[Dim][Dim];
        const double direction_det = invert(directions, inverse);
        int code = stencil_ok;
        if (!(relative_determinant(directions, direction_det) >= tolerance)) {
          code = stencil_rank_deficient;
        } else {
          const double det = invert(b, inverse);
          bool finite = compat::isfinite(det);
          for (int k = 0; k < Dim; ++k) {
            for (int l = 0; l < Dim; ++l) finite = finite && compat::isfinite(inverse[k][l]);
          }
          if (!finite || !(relative_determinant(b, det) >= tolerance) ||
              (plain && !(dual_volumes(i) > 0.0))) {
            code = stencil_singular;
          }
        }
        status(i) = code;
        for (int k = 0; k < Dim; ++k) {
          for (int l = 0; l < Dim; ++l) {
            inverse_matrices(i, k, l) = code == stencil_ok ? inverse[k][l] : 0.0;
          }
        }
      });
  Index first_bad = 0;
  Kokkos::parallel_reduce(
      REDYN_LABEL("kernels::gradient_operator::first_bad_node"),
      Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count),
      KOKKOS_LAMBDA(const Index i, Index& m) {
        if (status(i) != stencil_ok && i < m) m = i;
      },
      Kokkos::Min<Index>(first_bad));
  // The reducer starts from the identity of min (the largest Index), not from first_bad.
  if (first_bad >= mesh.node_count) return;
  Index bad_count = 0;
  Kokkos::parallel_reduce(
      REDYN_LABEL("kernels::gradient_operator::bad_nodes"),
      Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count),
      KOKKOS_LAMBDA(const Index i, Index& n) { n += status(i) != stencil_ok ? 1 : 0; }, bad_count);
  // The error path only: whole host copies are simpler than subviews.
  const auto host_status = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), status);
  const auto host_offsets =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), node_edge_offsets);
  const Index neighbours = host_offsets(first_bad + 1) - host_offsets(first_bad);
  const std::string what =
      host_status(first_bad) == stencil_rank_deficient
          ? "rank-deficient stencil: the directions to its " + std::to_string(neighbours) +
                " edge neighbour(s) span fewer than " + std::to_string(Dim) + " dimensions"
          : "singular or non-finite gradient matrix (" + std::to_string(neighbours) +
                " edge neighbours)";
  throw std::runtime_error("gradient operator (" + std::string(to_string(op.method)) + "): node " +
                           std::to_string(first_bad) + " has a " + what + "; " +
                           std::to_string(bad_count) + " node(s) affected");
}

/// \brief Builds the gradient operator of `method` on `mesh`: allocates its Views (labelled
///        "kernels::gradient_*") and computes them on the device by update_gradient_operator(),
///        whose exceptions it passes on. Throws std::invalid_argument for a least-squares weight
///        exponent outside {0, 1, 2} or a rank tolerance outside (0, 1).
template <int Dim, class ExecSpace>
GradientOperator<Dim, ExecSpace> make_gradient_operator(
    const mesh::DeviceMesh<Dim, ExecSpace>& mesh, GradientMethod method,
    const GradientOptions& options = {}) {
  using memory_space = typename ExecSpace::memory_space;
  const int p = options.least_squares_weight_exponent;
  if (method == GradientMethod::WeightedLeastSquares && (p < 0 || p > 2)) {
    throw std::invalid_argument("make_gradient_operator: least-squares weight exponent " +
                                std::to_string(p) + " is not one of 0, 1, 2");
  }
  if (!(options.rank_tolerance > 0.0 && options.rank_tolerance < 1.0)) {
    throw std::invalid_argument("make_gradient_operator: rank tolerance " +
                                std::to_string(options.rank_tolerance) + " is not in (0, 1)");
  }
  GradientOperator<Dim, ExecSpace> op;
  op.method = method;
  op.least_squares_weight_exponent = p;
  op.rank_tolerance = options.rank_tolerance;
  op.node_count = mesh.node_count;
  if (method == GradientMethod::WeightedLeastSquares) {
    op.edge_vectors = Kokkos::View<double* [Dim], memory_space>(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, "kernels::gradient_edge_vectors"),
        mesh.edge_count);
  }
  op.inverse_matrices = Kokkos::View<double* [Dim][Dim], memory_space>(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, "kernels::gradient_inverse_matrices"),
      mesh.node_count);
  op.status = Kokkos::View<int*, memory_space>(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, "kernels::gradient_status"), mesh.node_count);
  update_gradient_operator(op, mesh);
  return op;
}

/// \brief grad(i, v, :) = B_i^{-1} sum_{e ni i} s_e c_e (W(j, v) - W(i, v)) for every node i
///        and primitive v (see the file comment). A deterministic gather over each node's
///        ascending edge list: no atomics, the same bits on every backend and thread count.
template <int Dim, class ExecSpace>
void compute_gradients(const GradientOperator<Dim, ExecSpace>& op,
                       const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                       const ViewArgument<const double * [Dim + 2], ExecSpace>& w,
                       const ViewArgument<double * [Dim + 2][Dim], ExecSpace>& grad) {
  constexpr int nvar = variable_count<Dim>;
  if (op.node_count != mesh.node_count || static_cast<Index>(w.extent(0)) < mesh.node_count ||
      static_cast<Index>(grad.extent(0)) < mesh.node_count) {
    throw std::invalid_argument("compute_gradients: operator, mesh and fields disagree in size");
  }
  const auto c = op.edge_vectors;
  const auto inverse_matrices = op.inverse_matrices;
  const auto edge_nodes = mesh.edge_nodes;
  const auto node_edge_offsets = mesh.node_edge_offsets;
  const auto node_edges = mesh.node_edges;
  Kokkos::parallel_for(
      REDYN_LABEL("kernels::compute_gradients"), Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count),
      KOKKOS_LAMBDA(const Index i) {
        double wi[nvar];
        for (int v = 0; v < nvar; ++v) wi[v] = w(i, v);
        // r[k][v]: the primitives innermost, so that the loop over them uses contiguous lanes
        // (kernels/simd_blocks.hpp); each sum is formed in the same order as before.
        double r[Dim][nvar] = {};
        for (Index q = node_edge_offsets(i); q < node_edge_offsets(i + 1); ++q) {
          const Index e = node_edges(q);
          const bool first = edge_nodes(e, 0) == i;
          const Index j = first ? edge_nodes(e, 1) : edge_nodes(e, 0);
          const double sign = first ? 1.0 : -1.0;
          double ce[Dim];
          for (int k = 0; k < Dim; ++k) ce[k] = sign * c(e, k);
          REDYN_PRAGMA_SIMD
          for (int v = 0; v < nvar; ++v) {
            const double df = w(j, v) - wi[v];
            for (int k = 0; k < Dim; ++k) r[k][v] += df * ce[k];
          }
        }
        for (int v = 0; v < nvar; ++v) {
          for (int k = 0; k < Dim; ++k) {
            double g = 0.0;
            for (int l = 0; l < Dim; ++l) g += inverse_matrices(i, k, l) * r[l][v];
            grad(i, v, k) = g;
          }
        }
      });
}

}  // namespace redyn::kernels
