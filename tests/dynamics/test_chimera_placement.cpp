// ChimeraFlow::update_geometry keeps the interface overlaps and the overset assembly of the
// placement before as a spare and swaps them back in when the moving grids return there
// (SSP-RK3 visits t0 + dt twice a step). The swap must give the bits of computing them again:
// two flows step a turning inner grid through the same RK3 stages, one passing the placements,
// one not, and their states must agree bit for bit after every step (eq. (1), the conservative
// interface, classical overlap).
#include "chimera_case_support.hpp"
#include "dynamics/chimera_flow.hpp"
#include "kernels/riemann/roe.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

using namespace redyn;

namespace {

using Space = Kokkos::DefaultExecutionSpace;
using Flow = dynamics::ChimeraFlow<2, Space, kernels::RoeFlux>;

dynamics::RigidTransform turn(double angle, double centre) {
  dynamics::RigidTransform t;
  t.rotation = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation = t.mesh_reference = Eigen::Vector3d(centre, centre, 0.0);
  t.angular_velocity = Eigen::Vector3d(0.0, 0.0, 0.1);
  return t;
}

/// Moves grid 0 to `angle`, then the Chimera geometry (with or without the placement).
void move(Flow& flow, double angle, double centre, bool with_placement) {
  const dynamics::RigidTransform t = turn(angle, centre);
  flow.grid(0).move_grid(t);
  const dynamics::GridPlacement p = dynamics::grid_placement(t);
  flow.update_geometry(with_placement ? &p : nullptr);
  chimera::RigidFaceMotion m;
  m.omega[2] = 0.1;
  m.centre[0] = m.centre[1] = centre;
  for (std::size_t i = 0; i < flow.interface_count(); ++i) flow.set_interface_motion(i, m);
}

/// One SSP-RK3 step from `angle` to `angle + step`: stages at the step's start, its end and its
/// middle, then the grid back at its end (where the spare overlap is).
void rk3_step(Flow& flow, double angle, double step, double centre, bool with_placement) {
  constexpr double coefficients[3][3] = {
      {0.0, 1.0, 1.0}, {0.75, 0.25, 0.25}, {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0}};
  constexpr double stage_time[3] = {0.0, 1.0, 0.5};
  for (std::size_t g = 0; g < 2; ++g) flow.grid(g).start_step();
  for (int s = 0; s < 3; ++s) {
    if (s > 0) move(flow, angle + stage_time[s] * step, centre, with_placement);
    for (std::size_t g = 0; g < 2; ++g) flow.grid(g).evaluate_residual(0.8, s == 0);
    flow.add_interface_fluxes();
    for (std::size_t g = 0; g < 2; ++g) {
      flow.grid(g).update_stage(coefficients[s][0], coefficients[s][1], coefficients[s][2], 1e-2);
    }
    flow.couple();
  }
  move(flow, angle + step, centre, with_placement);
  for (std::size_t g = 0; g < 2; ++g) (void)flow.grid(g).end_step(1e-2);
}

/// Values whose bits differ between the two flows' conservative states.
std::size_t state_differences(Flow& a, Flow& b) {
  std::size_t n = 0;
  for (std::size_t g = 0; g < 2; ++g) {
    const auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                       a.grid(g).workspace().conservative);
    const auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                       b.grid(g).workspace().conservative);
    for (std::size_t k = 0; k < u.size(); ++k) {
      n += std::memcmp(u.data() + k, v.data() + k, sizeof(double)) != 0;
    }
  }
  return n;
}

}  // namespace

TEST_CASE("returning to a placement swaps in its overlap: the bits of computing it again",
          "[unit]") {
  // The cases' inner grid (grid 0) turns about (centre, centre).
  const std::vector<std::pair<std::string, double>> cases = {
      {"vortex_chimera_rotating_extrapolation", 5.0},
      {"vortex_chimera_rotating_conservative", 5.0},
      {"rotating_freestream_classical", 0.0}};
  for (const auto& [name, centre] : cases) {
    INFO(name);
    const auto [c, zones] = dynamics::test::load_case(name);
    Flow cached(c, zones, kernels::RoeFlux{});
    Flow computed(c, zones, kernels::RoeFlux{});
    cached.grid(0).enable_grid_motion();
    computed.grid(0).enable_grid_motion();
    // Large turns (a tenth of a piece and more per stage), so that the overlaps change.
    const double step = 0.01;
    for (int k = 0; k < 4; ++k) {
      rk3_step(cached, k * step, step, centre, true);
      rk3_step(computed, k * step, step, centre, false);
      CHECK(state_differences(cached, computed) == 0);
    }
  }
}
