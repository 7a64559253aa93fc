// The run drivers' divergence diagnostics (kernels/time_integration.hpp): the node where the
// state grew most against the initial state's largest density and total energy, and the node
// with the largest density residual per unit volume. Each is an exact maximum, then the
// smallest node index holding it, so every backend and thread count names the same node; a
// non-finite state counts as DBL_MAX.
#include "kernels/time_integration.hpp"

#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <limits>

using namespace redyn;

namespace {

using Space = Kokkos::DefaultExecutionSpace;

/// A 2-D workspace of n nodes with the state and residual arrays only.
kernels::FlowWorkspace<2, Space> workspace(mesh::Index n) {
  kernels::FlowWorkspace<2, Space> w;
  w.conservative = decltype(w.conservative)("test::u", n);
  w.residual = decltype(w.residual)("test::r", n);
  return w;
}

/// U = (1 + i/n, 0, 0, 2 + i/n), then change(i, U) at every node.
template <class Change>
void fill(const kernels::FlowWorkspace<2, Space>& w, mesh::Index n, const Change& change) {
  auto u = Kokkos::create_mirror_view(w.conservative);
  for (mesh::Index i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n);
    u(i, 0) = 1.0 + s;
    u(i, 1) = u(i, 2) = 0.0;
    u(i, 3) = 2.0 + s;
    change(i, u);
  }
  Kokkos::deep_copy(w.conservative, u);
}

}  // namespace

TEST_CASE("state growth: largest of rho / rho_ref and E / E_ref, smallest index on ties",
          "[unit]") {
  constexpr mesh::Index n = 1000;
  const auto w = workspace(n);
  fill(w, n, [](mesh::Index, auto&) {});
  const auto [rho, energy] = kernels::largest_density_and_energy(w, n);
  CHECK(rho == 1.0 + 999.0 / 1000.0);
  CHECK(energy == 2.0 + 999.0 / 1000.0);
  const kernels::NodeValue none = kernels::largest_state_growth(w, n, rho, energy);
  CHECK(none.node == n - 1);
  CHECK(none.value == 1.0);
  // Density 40 x at node 700 and 300; energy 50 x at node 900: energy's node wins.
  fill(w, n, [&](mesh::Index i, auto& u) {
    if (i == 300 || i == 700) u(i, 0) = 40.0 * rho;
    if (i == 900) u(i, 3) = 50.0 * energy;
  });
  kernels::NodeValue g = kernels::largest_state_growth(w, n, rho, energy);
  CHECK(g.node == 900);
  CHECK(g.value == Approx(50.0).epsilon(1e-15));
  fill(w, n, [&](mesh::Index i, auto& u) {
    if (i == 300 || i == 700) u(i, 0) = 40.0 * rho;
  });
  g = kernels::largest_state_growth(w, n, rho, energy);
  CHECK(g.node == 300);
  CHECK(g.value == Approx(40.0).epsilon(1e-15));
  // Non-finite density or energy: DBL_MAX, the first such node.
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    for (const int first : {0, 3}) {
      fill(w, n, [&](mesh::Index i, auto& u) {
        if (i == 612) u(i, first) = bad;
        if (i == 800) u(i, 3 - first) = bad;
      });
      g = kernels::largest_state_growth(w, n, rho, energy);
      CHECK(g.node == 612);
      CHECK(g.value == DBL_MAX);
    }
  }
  CHECK(kernels::largest_state_growth(w, 0, rho, energy).node == -1);
}

TEST_CASE("largest density residual per unit volume, smallest index on ties", "[unit]") {
  constexpr mesh::Index n = 500;
  const auto w = workspace(n);
  Kokkos::View<double*, Space> volumes("test::volumes", n);
  auto r = Kokkos::create_mirror_view(w.residual);
  auto v = Kokkos::create_mirror_view(volumes);
  for (mesh::Index i = 0; i < n; ++i) {
    v(i) = i % 2 == 0 ? 0.5 : 2.0;
    for (int k = 0; k < 4; ++k) r(i, k) = 0.0;
    r(i, 0) = 1e-3 * static_cast<double>(i % 7);
  }
  r(123, 0) = -3.0;  // |R| / V = 1.5 (V = 2): the largest, through the absolute value
  r(400, 0) = 0.75;  // 1.5 as well (V = 0.5): the tie goes to node 123
  r(401, 3) = 1e9;   // other equations do not count
  Kokkos::deep_copy(w.residual, r);
  Kokkos::deep_copy(volumes, v);
  const kernels::NodeValue largest = kernels::largest_density_residual(w, volumes, n);
  CHECK(largest.node == 123);
  CHECK(largest.value == 1.5);
}
