// No allocation inside the time loop: after a first step (which allocates the lazily sized
// work arrays), further steps of every kind allocate nothing through operator new, counted by
// a replacement of the global allocation functions in this test executable. Covers SSP-RK3
// steps on a moving grid (second order, limiter), steady multistage and implicit steps, and
// dual-time inner iterations, and the Chimera layer of a turning grid (eq. (1) and the
// conservative interface on a sliding circle, classical overlap with its donor search: geometry
// update, fluxes, coupling, report).
#include "chimera_case_support.hpp"
#include "dynamics/chimera_flow.hpp"
#include "dynamics/flow_solver.hpp"
#include "flow_test_support.hpp"
#include "kernels/riemann/roe.hpp"
#include "mesh/generators/generator_spec.hpp"
#include "mesh/load_mesh.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <utility>
#include <vector>

// GCC pairs the calls to the replaced operators below with the standard ones and warns that
// free() does not match new; here both sides are these replacements (malloc and free).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size > 0 ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace redyn;

namespace {

using Space = Kokkos::DefaultExecutionSpace;
using Solver = dynamics::FlowSolver<2, Space, kernels::RoeFlux>;

/// Allocations made by `work` (after it ran once unobserved).
template <class Work>
long allocations_of(const Work& work) {
  work();
  const long before = allocations.load();
  for (int k = 0; k < 3; ++k) work();
  return allocations.load() - before;
}

}  // namespace

TEST_CASE("time steps of every kind allocate nothing after the first", "[unit]") {
  // Above 2560 nodes, so that a Kokkos::deep_copy of the state (80 KB) would launch a kernel.
  const std::string spec = "naca(level=coarse,surface_cells=96,normal_cells=32,quad_layers=3)";
  const mesh::Mesh generated = mesh::generate_mesh(mesh::parse_generator_spec(spec));
  const mesh::PreparedZone zone = mesh::prepare_zone(generated.zones[0], spec);

  SECTION("SSP-RK3 on a pitching grid, second order with the Venkatakrishnan limiter") {
    Solver solver(dynamics::test::airfoil_flow_case(0.5, 2.0), zone, kernels::RoeFlux{});
    solver.enable_grid_motion();
    double angle = 0.0;
    const long n = allocations_of([&] {
      angle += 0.01;
      dynamics::RigidTransform t;
      t.rotation = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      t.angular_velocity = Eigen::Vector3d(0.0, 0.0, 0.1);
      dynamics::StageHooks hooks;
      hooks.before_stage = [&](int) { solver.move_grid(t); };
      solver.step_time_accurate(0.8, 0.0, 0.0, hooks);
      (void)solver.loads();
    });
    CHECK(n == 0);
  }
  SECTION("steady multistage and implicit steps") {
    Solver solver(dynamics::test::airfoil_flow_case(0.5, 2.0), zone, kernels::RoeFlux{});
    CHECK(allocations_of([&] { solver.step_local(1.0); }) == 0);
    CHECK(allocations_of([&] { solver.step_implicit(20.0); }) == 0);
  }
  SECTION("dual-time inner iterations") {
    dynamics::FlowCase c = dynamics::test::airfoil_flow_case(0.5, 2.0);
    c.numerics.order = 1;
    Solver solver(c, zone, kernels::RoeFlux{});
    const long n = allocations_of([&] {
      solver.begin_dual_step(0.1);
      for (int k = 0; k < 3; ++k) solver.inner_iteration(20.0);
    });
    CHECK(n == 0);
  }
}

TEST_CASE("a Chimera step on turning grids allocates nothing after the first", "[unit]") {
  // The cases' inner grid (grid 0) turns about (centre, centre).
  const std::vector<std::pair<std::string, double>> cases = {
      {"vortex_chimera_rotating_extrapolation", 5.0},
      {"vortex_chimera_rotating_conservative", 5.0},
      {"rotating_freestream_classical", 0.0}};
  for (const auto& [name, centre] : cases) {
    const auto [c, zones] = dynamics::test::load_case(name);
    dynamics::ChimeraFlow<2, Space, kernels::RoeFlux> flow(c, zones, kernels::RoeFlux{});
    flow.grid(0).enable_grid_motion();
    constexpr double coefficients[3][3] = {
        {0.0, 1.0, 1.0}, {0.75, 0.25, 0.25}, {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0}};
    double angle = 0.0;
    // The grid moves as in an RK3 step: to its end, its middle, and back to its end (where the
    // interfaces swap in the overlaps of that placement instead of computing them).
    const auto move = [&](double to) {
      dynamics::RigidTransform t;
      t.rotation = Eigen::AngleAxisd(to, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      t.translation = t.mesh_reference = Eigen::Vector3d(centre, centre, 0.0);
      t.angular_velocity = Eigen::Vector3d(0.0, 0.0, 0.1);
      flow.grid(0).move_grid(t);
      const auto placement = dynamics::grid_placement(t);
      flow.update_geometry(&placement);
      chimera::RigidFaceMotion m;
      m.omega[2] = 0.1;
      m.centre[0] = m.centre[1] = centre;
      for (std::size_t i = 0; i < flow.interface_count(); ++i) flow.set_interface_motion(i, m);
    };
    const long n = allocations_of([&] {
      flow.reset_defects();
      flow.measure_conservation(true);
      for (std::size_t g = 0; g < 2; ++g) flow.grid(g).start_step();
      for (int s = 0; s < 3; ++s) {
        if (s > 0) move(angle + (s == 1 ? 0.006 : 0.003));
        for (std::size_t g = 0; g < 2; ++g) flow.grid(g).evaluate_residual(0.8, s == 0);
        flow.add_interface_fluxes();
        for (std::size_t g = 0; g < 2; ++g) {
          flow.grid(g).update_stage(coefficients[s][0], coefficients[s][1], coefficients[s][2],
                                    1e-3);
        }
        flow.couple();
      }
      angle += 0.006;
      move(angle);
      for (std::size_t g = 0; g < 2; ++g) (void)flow.grid(g).end_step(1e-3);
      (void)flow.report();
    });
    INFO(name);
    CHECK(n == 0);
  }
}
