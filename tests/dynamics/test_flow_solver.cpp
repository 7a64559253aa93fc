// The flow solver on uniform flow: freestream preservation to round-off on 2-D and 3-D mixed
// meshes with every flux scheme and order, and bitwise-identical states on every backend.
#include "dynamics/flow_solver.hpp"
#include "flow_test_support.hpp"
#include "kernels/execution_spaces.hpp"
#include "kernels/riemann/ausm_plus_up.hpp"
#include "kernels/riemann/hllc.hpp"
#include "kernels/riemann/roe.hpp"
#include "mesh/generators/generator_spec.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>

using namespace redyn;

namespace {

dynamics::FlowCase uniform_case(const mesh::Zone& zone) {
  dynamics::FlowCase c;
  c.source = "test";
  c.freestream.mach = 0.7;
  c.freestream.alpha_deg = 12.0;
  c.freestream.beta_deg = 7.0;
  for (const auto& p : zone.patches)
    c.boundaries[p.name].kind = dynamics::BoundarySettings::Kind::Farfield;
  c.loads.patches = {zone.patches.front().name};
  return c;
}

/// Largest |R_i| relative to the sum of the magnitudes of the flux terms that make it up
/// (|F(q)| sum |n|): what round-off alone leaves of a cancellation that is exact.
template <int Dim, class Solver>
double relative_freestream_residual(Solver& solver) {
  solver.evaluate_residual(0.8);
  const auto& m = solver.device_mesh();
  const auto r =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.workspace().residual);
  const auto offsets =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m.node_edge_offsets);
  const auto edges = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m.node_edges);
  const auto normals = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m.edge_normals);
  const auto q = kernels::to_conservative(solver.freestream(), solver.gas());
  double flux_scale = std::abs(q.E) + solver.freestream().p;
  for (int k = 0; k < Dim; ++k) flux_scale += std::abs(q.m[k]);
  double worst = 0.0;
  for (mesh::Index i = 0; i < m.node_count; ++i) {
    double area = 0.0;
    for (mesh::Index p = offsets(i); p < offsets(i + 1); ++p) {
      double n2 = 0.0;
      for (int k = 0; k < Dim; ++k) n2 += normals(edges(p), k) * normals(edges(p), k);
      area += std::sqrt(n2);
    }
    for (int v = 0; v < Dim + 2; ++v)
      worst = std::max(worst, std::abs(r(i, v)) / (flux_scale * area));
  }
  return worst;
}

mesh::PreparedZone prepared(const std::string& spec) {
  const mesh::Mesh generated = mesh::generate_mesh(mesh::parse_generator_spec(spec));
  return mesh::prepare_zone(generated.zones[0], spec);
}

/// Sod's shock tube along x in a closed box of slip walls.
dynamics::FlowCase sod_case(const mesh::Zone& zone) {
  dynamics::FlowCase c = uniform_case(zone);
  c.freestream.mach = 0.0;
  for (auto& [name, b] : c.boundaries) b.kind = dynamics::BoundarySettings::Kind::SlipWall;
  c.initial.kind = dynamics::InitialSettings::Kind::Riemann;
  c.initial.left = {1.0, {0.0, 0.0, 0.0}, 1.0};
  c.initial.right = {0.125, {0.0, 0.0, 0.0}, 0.1};
  return c;
}

template <int Dim, class Flux>
void check_freestream(const std::string& spec, const Flux& flux) {
  const mesh::PreparedZone zone = prepared(spec);
  const dynamics::FlowCase c = uniform_case(zone.zone);
  dynamics::FlowSolver<Dim, Kokkos::DefaultExecutionSpace, Flux> solver(c, zone, flux);
  INFO(spec);
  CHECK(relative_freestream_residual<Dim>(solver) <= 1e-13);
  for (int s = 0; s < 20; ++s) solver.step_time_accurate(0.8, 0.0);
  CHECK(relative_freestream_residual<Dim>(solver) <= 1e-13);
}

}  // namespace

TEST_CASE("uniform flow stays uniform on 2-D and 3-D mixed meshes, every flux", "[unit]") {
  kernels::AusmPlusUpFlux ausm;
  ausm.mach_infinity = 0.7;
  for (const char* spec : {"rectangle(nx=9,ny=7,type=mixed)", "naca(level=coarse)"}) {
    check_freestream<2>(spec, kernels::RoeFlux{});
    check_freestream<2>(spec, kernels::HllcFlux{});
    check_freestream<2>(spec, ausm);
  }
  for (const char* spec : {"box(type=mixed,nx=4,ny=4,nz=6)", "box(type=pyramid,nx=3,ny=3,nz=3)"}) {
    check_freestream<3>(spec, kernels::RoeFlux{});
    check_freestream<3>(spec, kernels::HllcFlux{});
    check_freestream<3>(spec, ausm);
  }
}

namespace {

/// The solver's conservative state, copied to the host.
template <class Solver>
std::vector<double> conservative_on_host(const Solver& solver) {
  const auto h =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.workspace().conservative);
  return std::vector<double>(h.data(), h.data() + h.size());
}

/// The two states are bitwise equal.
void check_same_bits(const std::vector<double>& reference, const std::vector<double>& here) {
  REQUIRE(reference.size() == here.size());
  CHECK(std::memcmp(reference.data(), here.data(), here.size() * sizeof(double)) == 0);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("a Sod step gives the same bits on every backend", "[unit]",
                        redyn::EnabledExecutionSpaces) {
  const std::string spec = "rectangle(nx=60,ny=3,type=mixed)";
  const mesh::PreparedZone zone = prepared(spec);
  dynamics::FlowCase c = sod_case(zone.zone);
  const auto run = [&](auto space) {
    using Space = decltype(space);
    dynamics::FlowSolver<2, Space, kernels::HllcFlux> solver(c, zone, kernels::HllcFlux{});
    for (int s = 0; s < 30; ++s) solver.step_time_accurate(0.8, 0.0);
    return conservative_on_host(solver);
  };
  check_same_bits(run(std::tuple_element_t<0, redyn::EnabledExecutionSpaces>()), run(TestType()));
}

TEST_CASE("the residual norms without the coupled nodes leave exactly those out", "[unit]") {
  // residual_norms(true) averages R_i / V_i over the nodes not flagged by set_coupled_nodes()
  // (the dual-time inner drop on Chimera grids); without flags it is residual_norms().
  const mesh::PreparedZone zone = prepared("rectangle(nx=20,ny=4,type=mixed)");
  const dynamics::FlowCase c = sod_case(zone.zone);
  dynamics::FlowSolver<2, Kokkos::DefaultExecutionSpace, kernels::HllcFlux> solver(c, zone, {});
  solver.step_local(0.5);
  const dynamics::EquationNorms all = solver.residual_norms();
  const auto same = [](const dynamics::EquationNorms& a, const dynamics::EquationNorms& b) {
    for (int k = 0; k < 4; ++k) {
      if (a[k] != b[k]) return false;
    }
    return true;
  };
  CHECK(same(solver.residual_norms(true), all));
  CHECK(solver.residual_norm_nodes(true) == solver.node_count());
  const auto r =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.workspace().residual);
  const auto v =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.device_mesh().dual_volumes);
  // The nodes with the largest density residual are the flagged ones (the Sod jump's).
  std::vector<mesh::Index> flagged;
  double largest = 0.0;
  for (mesh::Index i = 0; i < solver.node_count(); ++i)
    largest = std::max(largest, std::abs(r(i, 0) / v(i)));
  for (mesh::Index i = 0; i < solver.node_count(); ++i) {
    if (std::abs(r(i, 0) / v(i)) > 0.5 * largest) flagged.push_back(i);
  }
  REQUIRE(!flagged.empty());
  solver.set_coupled_nodes(flagged);
  CHECK(same(solver.residual_norms(), all));
  CHECK(solver.residual_norm_nodes(true) ==
        solver.node_count() - static_cast<mesh::Index>(flagged.size()));
  double sum = 0.0;
  mesh::Index counted = 0;
  for (mesh::Index i = 0; i < solver.node_count(); ++i) {
    if (std::find(flagged.begin(), flagged.end(), i) != flagged.end()) continue;
    sum += (r(i, 0) / v(i)) * (r(i, 0) / v(i));
    ++counted;
  }
  const double expected = std::sqrt(sum / counted);
  CHECK(solver.residual_norms(true)[0] == Approx(expected).epsilon(1e-12));
  CHECK(solver.residual_norms(true)[0] < all[0]);
}

TEST_CASE("a frozen limiter keeps its values while the state changes", "[unit]") {
  const std::string spec = "rectangle(nx=20,ny=4,type=mixed)";
  const mesh::PreparedZone zone = prepared(spec);
  dynamics::FlowCase c = sod_case(zone.zone);
  c.numerics.limiter = dynamics::NumericsSettings::Limiter::BarthJespersen;
  dynamics::FlowSolver<2, Kokkos::DefaultExecutionSpace, kernels::HllcFlux> solver(c, zone, {});
  const auto host = [](const auto& view) {
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
    return std::vector<double>(h.data(), h.data() + h.size());
  };
  for (int s = 0; s < 5; ++s) solver.step_local(0.5);
  solver.freeze_limiter(true);
  const std::vector<double> frozen = host(solver.workspace().limiter);
  const std::vector<double> state = host(solver.workspace().conservative);
  for (int s = 0; s < 5; ++s) solver.step_local(0.5);
  CHECK(host(solver.workspace().limiter) == frozen);
  CHECK(host(solver.workspace().conservative) != state);
  solver.freeze_limiter(false);
  solver.step_local(0.5);
  CHECK(host(solver.workspace().limiter) != frozen);
}

TEMPLATE_LIST_TEST_CASE(
    "Newton-Krylov steps with van Albada and uniform relaxation give the same bits on every "
    "backend",
    "[unit]", redyn::EnabledExecutionSpaces) {
  // The transonic NACA 0012 settings of cases/naca0012_m08.yaml on a small O-grid: the FGMRES
  // dot products, the relaxation factor (a minimum over nodes) and the edge limiter must not
  // depend on the backend or the thread count. The first steps from the impulsive start are
  // relaxed (factor < 1), so that path is exercised too.
  const std::string spec =
      "naca(level=coarse,surface_cells=48,normal_cells=16,quad_layers=4,farfield_radius=15)";
  const mesh::PreparedZone zone = prepared(spec);
  dynamics::FlowCase c = dynamics::test::airfoil_flow_case(0.8, 1.25);
  c.numerics.limiter = dynamics::NumericsSettings::Limiter::VanAlbada;
  c.time.steady_scheme = dynamics::TimeSettings::SteadyScheme::Implicit;
  c.time.implicit_sweeps = 2;
  c.time.krylov_iterations = 10;
  c.time.relaxation = dynamics::TimeSettings::Relaxation::Uniform;
  const auto run = [&](auto space) {
    using Space = decltype(space);
    dynamics::FlowSolver<2, Space, kernels::RoeFlux> solver(c, zone, kernels::RoeFlux{});
    double smallest_factor = 1.0;
    for (int s = 0; s < 6; ++s) {
      smallest_factor =
          std::min(smallest_factor, solver.step_implicit(50.0 + 100.0 * s).relaxation);
    }
    CHECK(smallest_factor < 1.0);
    return conservative_on_host(solver);
  };
  check_same_bits(run(std::tuple_element_t<0, redyn::EnabledExecutionSpaces>()), run(TestType()));
}
