#pragma once
/// \file
/// \brief Rigid motion of a zone's grid on the device (arbitrary Lagrangian-Eulerian form):
///        current coordinates and dual-face area vectors from the reference (t = 0) ones kept
///        on the device, and the exact grid flux of every dual face.
///
/// A rigid motion x(t) = T + R (x0 - r0) keeps every dual volume; face vectors rotate,
/// n = R n0, and the grid flux through a face with moment m0 = integral of x0 x dA0
/// (mesh/dual_face_moments.hpp) is, exactly,
///   w = integral of x_t . dA = v . n + omega . R (m0 - r0 x n0),
/// with v the velocity of the reference point and omega the inertial angular velocity. The
/// per-cell sum of the w is zero to round-off (closed dual cells), which is the geometric
/// conservation law for constant volumes: a uniform flow stays uniform on a grid in any rigid
/// motion (Thomas & Lombard 1979, doi:10.2514/3.61273; Farhat, Geuzaine & Grandmont 2001,
/// doi:10.1006/jcph.2001.6932, for the discrete GCL of ALE time integrators).
/// Only the motion (a few doubles, by value) crosses from host to device per stage.

#include "kernels/gradients.hpp"
#include "mesh/device_mesh.hpp"
#include "mesh/dual_face_moments.hpp"

#include <Kokkos_Core.hpp>

namespace redyn::kernels {

using mesh::Index;

/// \brief A rigid motion as plain numbers (host and device): x = translation + rotation (x0 -
///        reference), point velocities velocity + angular_velocity x (x - translation).
struct RigidMotion {
  double rotation[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  double translation[3] = {0.0, 0.0, 0.0};
  double reference[3] = {0.0, 0.0, 0.0};  ///< r0, mesh coordinates
  double velocity[3] = {0.0, 0.0, 0.0};
  double angular_velocity[3] = {0.0, 0.0, 0.0};  ///< inertial axes
};

/// \brief The reference metrics of a zone (t = 0, as read) and the reference gradient operator,
///        resident on the device, allocated once.
template <int Dim, class ExecSpace>
struct GridMotionMetrics {
  using memory_space = typename ExecSpace::memory_space;
  Kokkos::View<double* [Dim], memory_space> coordinates;
  Kokkos::View<double* [Dim], memory_space> edge_normals;
  Kokkos::View<double* [Dim], memory_space> boundary_normals;
  /// m0 - r0 x n0 needs m0: 3 components (2-D: only z is used).
  Kokkos::View<double* [3], memory_space> edge_moments;
  Kokkos::View<double* [3], memory_space> boundary_moments;
  /// Reference gradient operator: B_i^{-1} and (least squares) the stencil vectors.
  Kokkos::View<double* [Dim][Dim], memory_space> gradient_inverse_matrices;
  Kokkos::View<double* [Dim], memory_space> gradient_edge_vectors;  ///< empty for Green-Gauss
};

/// \brief Copies the current (reference) metrics of a device mesh and the face moments.
template <int Dim, class ExecSpace>
GridMotionMetrics<Dim, ExecSpace> make_grid_motion_metrics(
    const mesh::DeviceMesh<Dim, ExecSpace>& mesh, const mesh::DualFaceMoments& moments,
    const GradientOperator<Dim, ExecSpace>& gradient) {
  using G = GridMotionMetrics<Dim, ExecSpace>;
  G g;
  g.coordinates = decltype(g.coordinates)("grid_motion::coordinates0", mesh.node_count);
  g.edge_normals = decltype(g.edge_normals)("grid_motion::edge_normals0", mesh.edge_count);
  g.boundary_normals =
      decltype(g.boundary_normals)("grid_motion::boundary_normals0", mesh.boundary_entry_count);
  Kokkos::deep_copy(g.coordinates, mesh.coordinates);
  Kokkos::deep_copy(g.edge_normals, mesh.edge_normals);
  Kokkos::deep_copy(g.boundary_normals, mesh.boundary_normals);
  g.edge_moments = decltype(g.edge_moments)("grid_motion::edge_moments", mesh.edge_count);
  g.boundary_moments =
      decltype(g.boundary_moments)("grid_motion::boundary_moments", mesh.boundary_entry_count);
  {
    auto h = Kokkos::create_mirror_view(g.edge_moments);
    for (std::size_t e = 0; e < moments.edges.size(); ++e) {
      h(e, 0) = moments.edges[e].x;
      h(e, 1) = moments.edges[e].y;
      h(e, 2) = moments.edges[e].z;
    }
    Kokkos::deep_copy(g.edge_moments, h);
  }
  {
    auto h = Kokkos::create_mirror_view(g.boundary_moments);
    std::size_t b = 0;
    for (const auto& patch : moments.patches) {
      for (const mesh::Vec3& m : patch) {
        h(b, 0) = m.x;
        h(b, 1) = m.y;
        h(b, 2) = m.z;
        ++b;
      }
    }
    Kokkos::deep_copy(g.boundary_moments, h);
  }
  g.gradient_inverse_matrices = decltype(g.gradient_inverse_matrices)(
      "grid_motion::gradient_inverse_matrices0", gradient.inverse_matrices.extent(0));
  Kokkos::deep_copy(g.gradient_inverse_matrices, gradient.inverse_matrices);
  if (gradient.method == GradientMethod::WeightedLeastSquares) {
    g.gradient_edge_vectors = decltype(g.gradient_edge_vectors)(
        "grid_motion::gradient_edge_vectors0", gradient.edge_vectors.extent(0));
    Kokkos::deep_copy(g.gradient_edge_vectors, gradient.edge_vectors);
  }
  return g;
}

namespace detail {

template <int Dim>
KOKKOS_INLINE_FUNCTION double rigid_face_speed(const RigidMotion& m, const double (&n0)[Dim],
                                               const double (&n)[Dim], const double (&m0)[3]) {
  double r_cross_n[3];
  const double* r = m.reference;
  const double n3[3] = {n0[0], n0[1], Dim == 3 ? n0[Dim - 1] : 0.0};
  r_cross_n[0] = r[1] * n3[2] - r[2] * n3[1];
  r_cross_n[1] = r[2] * n3[0] - r[0] * n3[2];
  r_cross_n[2] = r[0] * n3[1] - r[1] * n3[0];
  double speed = 0.0;
  for (int k = 0; k < Dim; ++k) speed += m.velocity[k] * n[k];
  if constexpr (Dim == 2) {
    // Planar motion: R is a rotation about z, which keeps the z component.
    speed += m.angular_velocity[2] * (m0[2] - r_cross_n[2]);
  } else {
    for (int k = 0; k < 3; ++k) {
      double rotated = 0.0;
      for (int l = 0; l < 3; ++l) rotated += m.rotation[k][l] * (m0[l] - r_cross_n[l]);
      speed += m.angular_velocity[k] * rotated;
    }
  }
  return speed;
}

}  // namespace detail

/// \brief Puts the grid of `mesh` where the motion says: coordinates, edge and boundary area
///        vectors, their grid fluxes, and the gradient operator (B^{-1} -> R B^{-1} R^T,
///        least-squares stencils rotated). Volumes are unchanged. 2-D grids take the motion's
///        in-plane part (rotation about z, x-y translation and velocity).
template <int Dim, class ExecSpace>
void move_grid(const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
               const GridMotionMetrics<Dim, ExecSpace>& g,
               const GradientOperator<Dim, ExecSpace>& gradient, const RigidMotion& motion) {
  const RigidMotion m = motion;
  {
    const auto x0 = g.coordinates;
    const auto x = mesh.coordinates;
    Kokkos::parallel_for(
        REDYN_LABEL("kernels::move_grid::coordinates"),
        Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count), KOKKOS_LAMBDA(const Index i) {
          for (int k = 0; k < Dim; ++k) {
            double v = m.translation[k];
            for (int l = 0; l < Dim; ++l) v += m.rotation[k][l] * (x0(i, l) - m.reference[l]);
            x(i, k) = v;
          }
        });
  }
  const auto faces = [&m](const std::string& label, Index count, const auto& n0_view,
                          const auto& m0_view, const auto& n_view, const auto& speed_view) {
    Kokkos::parallel_for(
        label, Kokkos::RangePolicy<ExecSpace>(0, count), KOKKOS_LAMBDA(const Index e) {
          double n0[Dim], n[Dim];
          const double m0[3] = {m0_view(e, 0), m0_view(e, 1), m0_view(e, 2)};
          for (int k = 0; k < Dim; ++k) n0[k] = n0_view(e, k);
          for (int k = 0; k < Dim; ++k) {
            double v = 0.0;
            for (int l = 0; l < Dim; ++l) v += m.rotation[k][l] * n0[l];
            n[k] = v;
            n_view(e, k) = v;
          }
          speed_view(e) = detail::rigid_face_speed<Dim>(m, n0, n, m0);
        });
  };
  faces(REDYN_LABEL("kernels::move_grid::edges"), mesh.edge_count, g.edge_normals, g.edge_moments,
        mesh.edge_normals, mesh.edge_face_speeds);
  faces(REDYN_LABEL("kernels::move_grid::boundary"), mesh.boundary_entry_count, g.boundary_normals,
        g.boundary_moments, mesh.boundary_normals, mesh.boundary_face_speeds);
  {
    const auto b0 = g.gradient_inverse_matrices;
    const auto b = gradient.inverse_matrices;
    Kokkos::parallel_for(
        REDYN_LABEL("kernels::move_grid::gradient_matrices"),
        Kokkos::RangePolicy<ExecSpace>(0, static_cast<Index>(b.extent(0))),
        KOKKOS_LAMBDA(const Index i) {
          double rb[Dim][Dim];
          for (int k = 0; k < Dim; ++k) {
            for (int l = 0; l < Dim; ++l) {
              double s = 0.0;
              for (int q = 0; q < Dim; ++q) s += m.rotation[k][q] * b0(i, q, l);
              rb[k][l] = s;
            }
          }
          for (int k = 0; k < Dim; ++k) {
            for (int l = 0; l < Dim; ++l) {
              double s = 0.0;
              for (int q = 0; q < Dim; ++q) s += rb[k][q] * m.rotation[l][q];
              b(i, k, l) = s;
            }
          }
        });
  }
  if (g.gradient_edge_vectors.extent(0) > 0) {
    const auto c0 = g.gradient_edge_vectors;
    const auto c = gradient.edge_vectors;
    Kokkos::parallel_for(
        REDYN_LABEL("kernels::move_grid::gradient_stencils"),
        Kokkos::RangePolicy<ExecSpace>(0, mesh.edge_count), KOKKOS_LAMBDA(const Index e) {
          double v[Dim];
          for (int k = 0; k < Dim; ++k) {
            v[k] = 0.0;
            for (int l = 0; l < Dim; ++l) v[k] += m.rotation[k][l] * c0(e, l);
          }
          for (int k = 0; k < Dim; ++k) c(e, k) = v[k];
        });
  }
}

}  // namespace redyn::kernels
