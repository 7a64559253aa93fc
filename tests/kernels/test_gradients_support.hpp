#pragma once
// Shared helpers of the gradient and limiter tests: generated (optionally jittered) meshes on a
// device, analytic fields sampled at the nodes, host copies of device results.
#include "kernels/execution_spaces.hpp"
#include "kernels/gradients.hpp"
#include "mesh/device_mesh.hpp"
#include "mesh/generators/generator_spec.hpp"
#include "mesh/io/read_mesh.hpp"
#include "mesh/prepared_zone.hpp"

#include <Kokkos_Core.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace redyn::kernels::test {

using Space = Kokkos::DefaultExecutionSpace;

template <int Dim, class ExecSpace = Space>
using PrimitiveView = Kokkos::View<double * [Dim + 2], typename ExecSpace::memory_space>;

/// \brief Moves every node that is on no boundary patch by up to `amplitude` times its shortest
///        incident edge in each coordinate (z stays 0 in 2-D), from a fixed seed, so that the
///        lattice loses its symmetry but no element folds.
inline void jitter_interior(mesh::Zone& zone, const mesh::DualMetrics& metrics, double amplitude,
                            unsigned seed) {
  const std::size_t n = zone.coordinates.size();
  std::vector<double> shortest(n, HUGE_VAL);
  for (const auto& edge : metrics.edges) {
    const double length = norm(zone.coordinates[edge[1]] - zone.coordinates[edge[0]]);
    for (const mesh::Index i : edge) shortest[i] = std::min(shortest[i], length);
  }
  std::vector<bool> on_boundary(n, false);
  for (const mesh::BoundaryPatch& patch : zone.patches) {
    for (const mesh::Index i : patch.faces.nodes) on_boundary[i] = true;
  }
  // Raw mt19937 words (fully specified by the standard), not a std:: distribution (whose
  // output is implementation-defined), so that every platform gets the same mesh.
  std::mt19937 rng(seed);
  const auto uniform = [&rng] { return 2.0 * (static_cast<double>(rng()) / 4294967295.0) - 1.0; };
  for (std::size_t i = 0; i < n; ++i) {
    const double a = amplitude * shortest[i];
    const double dx = a * uniform(), dy = a * uniform(), dz = a * uniform();
    if (on_boundary[i]) continue;
    zone.coordinates[i].x += dx;
    zone.coordinates[i].y += dy;
    if (zone.dimension == 3) zone.coordinates[i].z += dz;
  }
}

/// \brief Zone 0 of a generator spec or mesh file, jittered when `jitter` > 0, prepared
///        (validated, renumbered, metrics) as the solver does it.
inline mesh::PreparedZone prepared_mesh(const std::string& source, double jitter = 0.0,
                                        unsigned seed = 7) {
  const mesh::Mesh m = source.find(".su2") != std::string::npos ? mesh::read_mesh(source)
                                                                : mesh::generate_mesh(source);
  mesh::PreparedZone p = mesh::prepare_zone(m.zones.at(0), source);
  if (jitter <= 0.0) return p;
  mesh::Zone z = p.zone;
  jitter_interior(z, p.metrics, jitter, seed);
  return mesh::prepare_zone(std::move(z), source + " jittered");
}

template <int Dim, class ExecSpace = Space>
mesh::DeviceMesh<Dim, ExecSpace> device_mesh(const mesh::PreparedZone& p) {
  return mesh::make_device_mesh<Dim, ExecSpace>(p.zone, p.metrics);
}

/// \brief Nodes without boundary entries.
template <int Dim, class ExecSpace>
std::vector<bool> interior_nodes(const mesh::DeviceMesh<Dim, ExecSpace>& m) {
  const auto offsets =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m.node_boundary_offsets);
  std::vector<bool> interior(static_cast<std::size_t>(m.node_count));
  for (mesh::Index i = 0; i < m.node_count; ++i) interior[i] = offsets(i + 1) == offsets(i);
  return interior;
}

/// \brief W(i, v) = field(x_i, v) with x_i as std::array<double, Dim>.
template <int Dim, class ExecSpace, class Field>
PrimitiveView<Dim, ExecSpace> sample(const mesh::DeviceMesh<Dim, ExecSpace>& m, Field field) {
  const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m.coordinates);
  PrimitiveView<Dim, ExecSpace> w("test::primitives", m.node_count);
  auto h = Kokkos::create_mirror_view(w);
  for (mesh::Index i = 0; i < m.node_count; ++i) {
    std::array<double, Dim> xi;
    for (int k = 0; k < Dim; ++k) xi[k] = x(i, k);
    for (int v = 0; v < Dim + 2; ++v) h(i, v) = field(xi, v);
  }
  Kokkos::deep_copy(w, h);
  return w;
}

/// \brief A linear field per variable, f_v = a_v + b_v . x, with distinct coefficients.
template <int Dim>
struct LinearField {
  static constexpr double a[5] = {1.0, -0.5, 2.0, 0.25, 3.0};
  static constexpr double b[5][3] = {
      {0.7, -1.3, 0.4}, {-0.2, 0.9, 1.1}, {1.5, 0.3, -0.6}, {-1.1, -0.4, 0.8}, {0.25, 1.7, -0.9}};
  double operator()(const std::array<double, Dim>& x, int v) const {
    double f = a[v];
    for (int k = 0; k < Dim; ++k) f += b[v][k] * x[k];
    return f;
  }
};

/// \brief Node gradients of `w` by `method`, copied to the host.
template <int Dim, class ExecSpace>
auto host_gradients(const mesh::DeviceMesh<Dim, ExecSpace>& m, GradientMethod method,
                    const PrimitiveView<Dim, ExecSpace>& w, const GradientOptions& options = {}) {
  const GradientOperator<Dim, ExecSpace> op = make_gradient_operator(m, method, options);
  GradientField<Dim, ExecSpace> grad("test::gradients", m.node_count);
  compute_gradients(op, m, w, grad);
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grad);
}

/// \brief A host copy of a device View.
template <class View>
auto to_host(const View& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

/// Runs `bits(space, prepared_zone, std::integral_constant<int, Dim>)` on Serial (the first
/// enabled space) and on TestSpace, on a jittered 2-D and 3-D mixed mesh, and checks the two
/// backends give the same bits.
template <class TestSpace, class Bits>
void require_bitwise_identical_backends(const Bits& bits) {
  using Reference = std::tuple_element_t<0, redyn::EnabledExecutionSpaces>;
  const auto p2 = prepared_mesh("rectangle(nx=20,ny=20,type=mixed)", 0.3);
  const auto p3 = prepared_mesh("box(nx=6,ny=6,nz=6,type=mixed)", 0.12);
  const std::vector<double> r2 = bits(Reference(), p2, std::integral_constant<int, 2>());
  const std::vector<double> h2 = bits(TestSpace(), p2, std::integral_constant<int, 2>());
  const std::vector<double> r3 = bits(Reference(), p3, std::integral_constant<int, 3>());
  const std::vector<double> h3 = bits(TestSpace(), p3, std::integral_constant<int, 3>());
  REQUIRE(r2.size() == h2.size());
  REQUIRE(r3.size() == h3.size());
  CHECK(std::memcmp(r2.data(), h2.data(), r2.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(r3.data(), h3.data(), r3.size() * sizeof(double)) == 0);
}

}  // namespace redyn::kernels::test
