// The vectorised host loops of kernels/simd_blocks.hpp: simd_parallel_for and its small-range
// form small_simd_parallel_for visit every index once for any count, and the edge-flux kernel
// (blocks of edges in vector lanes, its settings as template parameters) gives the same bits as the
// flux evaluated edge by edge with the run-time edge-state dispatch, for every edge-state form,
// with the positivity fallback acting, for the Roe (with and without the linear-wave fix), HLLC and
// AUSM+-up fluxes, in 2-D and 3-D.
#include "kernels/execution_spaces.hpp"
#include "kernels/flow_residual.hpp"
#include "kernels/gradients.hpp"
#include "kernels/limiters.hpp"
#include "kernels/reconstruction.hpp"
#include "kernels/riemann/ausm_plus_up.hpp"
#include "kernels/riemann/hllc.hpp"
#include "kernels/riemann/roe.hpp"
#include "kernels/simd_blocks.hpp"
#include "kernels/small_kernels.hpp"
#include "test_gradients_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

using namespace redyn::kernels;
namespace compat = redyn::compat;
using namespace redyn::kernels::test;
using redyn::mesh::Index;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

/// A smooth positive state with random perturbations, random gradients (some steep enough to
/// make reconstructed pressures negative, so that the positivity fallback acts), random limiter
/// values in [0, 1] and van Albada eps^2 per node.
template <int Dim>
struct RandomFields {
  PrimitiveView<Dim> w;
  GradientField<Dim, Space> grad;
  LimiterField<Dim, Space> phi;
  Kokkos::View<double*, Space::memory_space> epsilon2;

  RandomFields(const redyn::mesh::DeviceMesh<Dim, Space>& m, unsigned seed)
      : w("test::w", m.node_count),
        grad("test::grad", m.node_count),
        phi("test::phi", m.node_count),
        epsilon2("test::epsilon2", m.node_count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto hw = Kokkos::create_mirror_view(w);
    auto hg = Kokkos::create_mirror_view(grad);
    auto hp = Kokkos::create_mirror_view(phi);
    auto he = Kokkos::create_mirror_view(epsilon2);
    for (Index i = 0; i < m.node_count; ++i) {
      hw(i, 0) = 0.5 + unit(rng);
      for (int k = 0; k < Dim; ++k) hw(i, 1 + k) = 2.0 * unit(rng) - 1.0;
      hw(i, Dim + 1) = 0.3 + unit(rng);
      const double steep = i % 7 == 0 ? 40.0 : 1.0;
      for (int v = 0; v < Dim + 2; ++v) {
        for (int k = 0; k < Dim; ++k) hg(i, v, k) = steep * (2.0 * unit(rng) - 1.0);
        hp(i, v) = unit(rng);
      }
      he(i) = 1e-3 * unit(rng);
    }
    Kokkos::deep_copy(w, hw);
    Kokkos::deep_copy(grad, hg);
    Kokkos::deep_copy(phi, hp);
    Kokkos::deep_copy(epsilon2, he);
  }
};

/// The edge fluxes, wave speeds and fallback flags of compute_edge_fluxes() against the same
/// quantities from a plain per-edge loop over MusclEdgeStates::reconstruct() and `flux`.
template <int Dim, class Flux>
void require_kernel_matches_edge_by_edge(const std::string& source, const Flux& flux,
                                         const std::string& name) {
  const auto m = device_mesh<Dim>(prepared_mesh(source, 0.3));
  const RandomFields<Dim> f(m, 11);
  const IdealGas gas{};
  FlowWorkspace<Dim, Space> work = make_flow_workspace(m);
  Kokkos::deep_copy(work.primitive, f.w);
  // Face speeds of a moving grid, so that the ALE term is exercised.
  {
    auto speeds = Kokkos::create_mirror_view(m.edge_face_speeds);
    for (Index e = 0; e < m.edge_count; ++e) speeds(e) = 0.01 * static_cast<double>(e % 5) - 0.02;
    Kokkos::deep_copy(m.edge_face_speeds, speeds);
  }
  struct Variant {
    const char* name;
    ReconstructionOrder order;
    bool van_albada;
    bool safeguard;
  };
  for (const Variant& variant :
       {Variant{"first order", ReconstructionOrder::First, false, true},
        Variant{"MUSCL", ReconstructionOrder::Second, false, true},
        Variant{"MUSCL, no safeguard", ReconstructionOrder::Second, false, false},
        Variant{"van Albada", ReconstructionOrder::Second, true, true}}) {
    INFO(name << ", " << variant.name << ", " << source);
    Kokkos::View<int*, Space::memory_space> reference_flags("test::reference_flags", m.edge_count);
    MusclEdgeStates<Dim, Space> states = make_muscl_edge_states(
        m, variant.order, f.grad, f.phi, work.first_order_edges,
        variant.van_albada ? Kokkos::View<const double*, Space::memory_space>(f.epsilon2)
                           : Kokkos::View<const double*, Space::memory_space>());
    states.positivity_safeguard = variant.safeguard;
    compute_edge_fluxes(m, work, flux, states, gas, true);

    MusclEdgeStates<Dim, Space> reference_states = states;
    reference_states.first_order_edges = reference_flags;
    Kokkos::View<double * [Dim + 2], Space::memory_space> reference_flux("test::reference_flux",
                                                                         m.edge_count);
    Kokkos::View<double*, Space::memory_space> reference_speed("test::reference_speed",
                                                               m.edge_count);
    const auto edge_nodes = m.edge_nodes;
    const auto normals = m.edge_normals;
    const auto face_speeds = m.edge_face_speeds;
    const auto w = f.w;
    Kokkos::parallel_for(
        REDYN_LABEL("test::edge_by_edge"), Kokkos::RangePolicy<Space>(0, m.edge_count),
        KOKKOS_LAMBDA(const Index e) {
          const Index i = edge_nodes(e, 0);
          const Index j = edge_nodes(e, 1);
          Vector<Dim> n;
          double area2 = 0.0;
          for (int k = 0; k < Dim; ++k) {
            n[k] = normals(e, k);
            area2 += n[k] * n[k];
          }
          const Primitive<Dim> wi = node_primitive<Dim>(w, i);
          const Primitive<Dim> wj = node_primitive<Dim>(w, j);
          Primitive<Dim> left, right;
          reference_states.reconstruct(e, i, j, wi, wj, left, right);
          store(reference_flux, e, flux(left, right, n, gas, face_speeds(e)));
          const double vn =
              0.5 * (normal_velocity(wi, n) + normal_velocity(wj, n)) - face_speeds(e);
          const double c = 0.5 * (gas.sound_speed(wi.rho, wi.p) + gas.sound_speed(wj.rho, wj.p));
          reference_speed(e) = compat::abs(vn) + c * compat::sqrt(area2);
        });
    const auto got_flux = to_host(work.edge_flux);
    const auto got_speed = to_host(work.edge_wave_speed);
    const auto got_flags = to_host(work.first_order_edges);
    const auto want_flux = to_host(reference_flux);
    const auto want_speed = to_host(reference_speed);
    const auto want_flags = to_host(reference_flags);
    Index fallbacks = 0;
    for (Index e = 0; e < m.edge_count; ++e) {
      INFO("edge " << e);
      for (int v = 0; v < Dim + 2; ++v) REQUIRE(same_bits(got_flux(e, v), want_flux(e, v)));
      REQUIRE(same_bits(got_speed(e), want_speed(e)));
      REQUIRE(got_flags(e) == want_flags(e));
      fallbacks += got_flags(e);
    }
    // The fields are rough enough for the fallback to act on the MUSCL states when it is on;
    // van Albada's states are convex averages of positive node states, so it never acts there.
    if (variant.order == ReconstructionOrder::Second && variant.safeguard && !variant.van_albada) {
      CHECK(fallbacks > 0);
    } else {
      CHECK(fallbacks == 0);
    }
  }
}

}  // namespace

TEST_CASE("simd_parallel_for and small_simd_parallel_for visit every index exactly once",
          "[unit]") {
  for (const bool small : {false, true}) {
    for (const Index n :
         {Index(0), Index(1), simd_block_items - 1, simd_block_items, simd_block_items + 1,
          Index(5 * simd_block_items + 3), small_kernel_items + 5, Index(1000)}) {
      INFO((small ? "small_simd_parallel_for" : "simd_parallel_for") << ", n = " << n);
      Kokkos::View<int*, Space::memory_space> visits("test::visits", n + 1);
      const auto visit = KOKKOS_LAMBDA(const Index i) { visits(i) += 1; };
      if (small) {
        small_simd_parallel_for<Space>(REDYN_LABEL("test::small_simd_visits"), n, visit);
      } else {
        simd_parallel_for<Space>(REDYN_LABEL("test::simd_visits"), n, visit);
      }
      const auto h = to_host(visits);
      for (Index i = 0; i < n; ++i) REQUIRE(h(i) == 1);
      REQUIRE(h(n) == 0);
    }
  }
}

TEST_CASE("vectorised edge fluxes equal the fluxes evaluated edge by edge", "[unit]") {
  const std::string plane = "rectangle(nx=13,ny=11,type=mixed)";
  const std::string box = "box(type=mixed,nx=4,ny=3,nz=3)";
  require_kernel_matches_edge_by_edge<2>(plane, RoeFlux{}, "Roe");
  require_kernel_matches_edge_by_edge<2>(plane, RoeFlux{0.1, 0.2}, "Roe, linear-wave fix");
  require_kernel_matches_edge_by_edge<2>(plane, HllcFlux{}, "HLLC");
  require_kernel_matches_edge_by_edge<2>(plane, AusmPlusUpFlux{}, "AUSM+-up");
  require_kernel_matches_edge_by_edge<3>(box, RoeFlux{}, "Roe");
  require_kernel_matches_edge_by_edge<3>(box, HllcFlux{}, "HLLC");
  require_kernel_matches_edge_by_edge<3>(box, AusmPlusUpFlux{}, "AUSM+-up");
}
