#pragma once
/// \file
/// \brief Closure of the median-dual cells, computed on the device: for every node the sum of
///        its outward dual-face area vectors (interior edges and boundary faces) must vanish.
///        This is the discrete geometric identity behind freestream preservation.

#include "kernels/kokkos_compat.hpp"
#include "mesh/device_mesh.hpp"

namespace redyn::mesh {

/// \brief Worst closure defect over all dual cells.
struct ClosureSummary {
  /// max over nodes of |sum of outward area vectors| / sum of their magnitudes
  double max_relative_defect = 0.0;
  /// lowest-numbered node attaining the maximum
  Index worst_node = -1;
  /// nodes whose relative defect exceeds `open_tolerance` (open dual cells)
  Index open_cells = 0;
};

/// \brief Per node: the closure vector (sum of outward area vectors) and its relative defect.
///        Deterministic: each node gathers over its ascending edge and boundary lists.
template <int Dim, class ExecSpace>
void dual_closure(const DeviceMesh<Dim, ExecSpace>& mesh,
                  const Kokkos::View<double* [Dim], typename ExecSpace::memory_space>& closure,
                  const Kokkos::View<double*, typename ExecSpace::memory_space>& relative) {
  const auto edge_nodes = mesh.edge_nodes;
  const auto edge_normals = mesh.edge_normals;
  const auto node_edge_offsets = mesh.node_edge_offsets;
  const auto node_edges = mesh.node_edges;
  const auto node_boundary_offsets = mesh.node_boundary_offsets;
  const auto node_boundary_entries = mesh.node_boundary_entries;
  const auto boundary_normals = mesh.boundary_normals;
  Kokkos::parallel_for(
      REDYN_LABEL("mesh::dual_closure"), Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count),
      KOKKOS_LAMBDA(const Index i) {
        double sum[Dim] = {};
        double magnitude = 0.0;
        for (Index p = node_edge_offsets(i); p < node_edge_offsets(i + 1); ++p) {
          const Index e = node_edges(p);
          const double sign = edge_nodes(e, 0) == i ? 1.0 : -1.0;
          double length2 = 0.0;
          for (int k = 0; k < Dim; ++k) {
            sum[k] += sign * edge_normals(e, k);
            length2 += edge_normals(e, k) * edge_normals(e, k);
          }
          magnitude += compat::sqrt(length2);
        }
        for (Index p = node_boundary_offsets(i); p < node_boundary_offsets(i + 1); ++p) {
          const Index b = node_boundary_entries(p);
          double length2 = 0.0;
          for (int k = 0; k < Dim; ++k) {
            sum[k] += boundary_normals(b, k);
            length2 += boundary_normals(b, k) * boundary_normals(b, k);
          }
          magnitude += compat::sqrt(length2);
        }
        double defect2 = 0.0;
        for (int k = 0; k < Dim; ++k) {
          closure(i, k) = sum[k];
          defect2 += sum[k] * sum[k];
        }
        relative(i) = magnitude > 0.0 ? compat::sqrt(defect2) / magnitude : 1.0;
      });
}

/// \brief Reduces the per-node relative defects to a summary (max, lowest worst node, count
///        above `open_tolerance`); every step is exact, so the result is thread-count independent.
template <int Dim, class ExecSpace>
ClosureSummary summarize_dual_closure(const DeviceMesh<Dim, ExecSpace>& mesh,
                                      double open_tolerance = 1e-10) {
  using memory_space = typename ExecSpace::memory_space;
  Kokkos::View<double* [Dim], memory_space> closure("mesh::closure_vectors", mesh.node_count);
  Kokkos::View<double*, memory_space> relative("mesh::closure_relative", mesh.node_count);
  dual_closure(mesh, closure, relative);
  ClosureSummary s;
  const Kokkos::RangePolicy<ExecSpace> nodes(0, mesh.node_count);
  Kokkos::parallel_reduce(
      REDYN_LABEL("mesh::dual_closure::max"), nodes,
      KOKKOS_LAMBDA(const Index i, double& m) { m = relative(i) > m ? relative(i) : m; },
      Kokkos::Max<double>(s.max_relative_defect));
  const double worst = s.max_relative_defect;
  Index worst_node = mesh.node_count;
  Kokkos::parallel_reduce(
      REDYN_LABEL("mesh::dual_closure::worst_node"), nodes,
      KOKKOS_LAMBDA(const Index i, Index& m) {
        if (relative(i) == worst && i < m) m = i;
      },
      Kokkos::Min<Index>(worst_node));
  s.worst_node = worst_node < mesh.node_count ? worst_node : -1;
  Index open = 0;
  Kokkos::parallel_reduce(
      REDYN_LABEL("mesh::dual_closure::open_cells"), nodes,
      KOKKOS_LAMBDA(const Index i, Index& n) { n += relative(i) > open_tolerance ? 1 : 0; }, open);
  s.open_cells = open;
  return s;
}

}  // namespace redyn::mesh
