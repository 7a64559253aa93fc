#pragma once
/// \file
/// \brief Pressure force and moment over wall patches, reduced on the device to six doubles.

#include "kernels/deterministic_sum.hpp"
#include "kernels/flow_workspace.hpp"

#include <array>
#include <vector>

namespace redyn::kernels {

/// \brief Force and moment (about a reference point) in the mesh axes; 2-D leaves z force and
///        x, y moments zero.
struct Wrench {
  std::array<double, 3> force{};
  std::array<double, 3> moment{};
};

/// \brief Integrates (p - p_ref) n over the boundary entries [begin, end) of each listed range
///        (p_ref = free-stream pressure: the same total on a closed body, less round-off) and
///        its moment about `point`. Deterministic (block sums in index order). `weight`, when
///        not empty, scales each boundary entry's share (overlapping grids whose walls cover
///        the same surface count each half there; see chimera/shared_wall_loads.hpp).
template <int Dim, class ExecSpace>
Wrench integrate_wall_loads(
    const mesh::DeviceMesh<Dim, ExecSpace>& mesh, const FlowWorkspace<Dim, ExecSpace>& w,
    const std::vector<std::array<Index, 2>>& ranges, double reference_pressure,
    const std::array<double, 3>& point, const DeterministicSum<6, ExecSpace>& sum,
    const Kokkos::View<const double*, typename ExecSpace::memory_space>& weight = {}) {
  const bool weighted = weight.extent(0) > 0;
  const auto nodes = mesh.boundary_nodes;
  const auto normals = mesh.boundary_normals;
  const auto x = mesh.coordinates;
  const auto prim = w.primitive;
  const double x0 = point[0], y0 = point[1], z0 = point[2];
  Wrench total;
  for (const auto& [begin, end] : ranges) {
    const auto part = sum(
        "kernels::wall_loads", begin, end, KOKKOS_LAMBDA(const Index b, double(&out)[6]) {
          const Index i = nodes(b);
          const double dp = (prim(i, Dim + 1) - reference_pressure) * (weighted ? weight(b) : 1.0);
          double f[3] = {dp * normals(b, 0), dp * normals(b, 1), 0.0};
          double r[3] = {x(i, 0) - x0, x(i, 1) - y0, 0.0};
          if constexpr (Dim == 3) {
            f[2] = dp * normals(b, 2);
            r[2] = x(i, 2) - z0;
          }
          out[0] += f[0];
          out[1] += f[1];
          out[2] += f[2];
          out[3] += r[1] * f[2] - r[2] * f[1];
          out[4] += r[2] * f[0] - r[0] * f[2];
          out[5] += r[0] * f[1] - r[1] * f[0];
        });
    for (int k = 0; k < 3; ++k) {
      total.force[k] += part[k];
      total.moment[k] += part[3 + k];
    }
  }
  return total;
}

}  // namespace redyn::kernels
