// The implicit smoother's diagonal blocks (kernels/implicit_smoother.hpp): the finite-difference
// block D_i = V_i/dt_i I + sum_j dF(W_i, W_j, n_ij)/dU_i + sum_b dF_b(W_i, n_b)/dU_i against the
// analytic one for a flux whose Jacobian is known in closed form: the physical flux of the left
// state plus a constant-coefficient dissipation, F = F(U_i).n + lambda |n| (U_i - U_j), with
// supersonic-outflow boundaries (F_b = F(U_i).n_b). Then D_i = V_i/dt_i I + A(U_i, sum n) +
// lambda sum|n_ij| I, where A(U, n) = dF.n/dU is the Euler flux Jacobian (Blazek 2015,
// appendix A.9; doi:10.1016/C2013-0-19038-1). And the first-order implicit steady solver
// converges 8 orders on a small subsonic case. Stored off-diagonal blocks (the twin slot's
// dF_ji/dU_j) and the matrix-free products give the same sweeps' correction.
#include "dynamics/flow_run.hpp"
#include "dynamics/flow_solver.hpp"
#include "flow_test_support.hpp"
#include "kernels/implicit_smoother.hpp"
#include "kernels/riemann/flux_scheme.hpp"
#include "mesh/generators/generator_spec.hpp"
#include "mesh/node_colouring.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

using namespace redyn;

namespace {

using Space = Kokkos::DefaultExecutionSpace;

/// F(U_i).n + lambda |n| (U_i - U_j): dF/dU_i = A(U_i, n) + lambda |n| I.
struct LeftFluxWithDissipation {
  double lambda = 0.3;
  template <int Dim>
  KOKKOS_INLINE_FUNCTION kernels::Conservative<Dim> operator()(const kernels::Primitive<Dim>& left,
                                                               const kernels::Primitive<Dim>& right,
                                                               const kernels::Vector<Dim>& n,
                                                               const kernels::IdealGas& gas,
                                                               double = 0.0) const {
    kernels::Conservative<Dim> f = kernels::euler_flux(left, n, gas, 0.0);
    const kernels::Conservative<Dim> ql = kernels::to_conservative(left, gas);
    const kernels::Conservative<Dim> qr = kernels::to_conservative(right, gas);
    double area = 0.0;
    for (int k = 0; k < Dim; ++k) area += n[k] * n[k];
    const double s = lambda * std::sqrt(area);
    f.rho += s * (ql.rho - qr.rho);
    for (int k = 0; k < Dim; ++k) f.m[k] += s * (ql.m[k] - qr.m[k]);
    f.E += s * (ql.E - qr.E);
    return f;
  }
};

/// A(U, n) = d(F.n)/dU of the 2-D Euler equations, U = (rho, rho u, rho v, E).
void euler_jacobian(const kernels::Primitive<2>& w, double g, const double (&n)[2],
                    double (&a)[4][4]) {
  const double u = w.u[0], v = w.u[1], nx = n[0], ny = n[1];
  const double un = u * nx + v * ny;
  const double phi = 0.5 * (g - 1.0) * (u * u + v * v);
  const double h = g / (g - 1.0) * w.p / w.rho + 0.5 * (u * u + v * v);
  const double rows[4][4] = {
      {0.0, nx, ny, 0.0},
      {phi * nx - u * un, un - (g - 2.0) * u * nx, u * ny - (g - 1.0) * v * nx, (g - 1.0) * nx},
      {phi * ny - v * un, v * nx - (g - 1.0) * u * ny, un - (g - 2.0) * v * ny, (g - 1.0) * ny},
      {un * (phi - h), h * nx - (g - 1.0) * u * un, h * ny - (g - 1.0) * v * un, g * un}};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) a[r][c] = rows[r][c];
  }
}

/// A smooth, non-uniform subsonic state and non-uniform time steps dt_scale (1 + x / 2).
template <class Work>
void fill_smooth_state(const mesh::Zone& zone, const Work& work, double dt_scale) {
  auto prim = Kokkos::create_mirror_view(work.primitive);
  auto dt = Kokkos::create_mirror_view(work.time_step);
  const auto& x = zone.coordinates;
  for (mesh::Index i = 0; i < static_cast<mesh::Index>(x.size()); ++i) {
    prim(i, 0) = 1.0 + 0.2 * x[i].x + 0.1 * x[i].y;
    prim(i, 1) = 0.5 + 0.3 * x[i].y;
    prim(i, 2) = -0.2 + 0.25 * x[i].x;
    prim(i, 3) = 0.7 + 0.1 * x[i].x * x[i].y;
    dt(i) = dt_scale * (1.0 + 0.5 * x[i].x);
  }
  Kokkos::deep_copy(work.primitive, prim);
  Kokkos::deep_copy(work.time_step, dt);
}

/// Every patch a supersonic outflow (F_b = F(U_i).n_b).
template <class DeviceMesh>
std::vector<kernels::PatchCondition<2>> outflow_patches(const mesh::PreparedZone& zone,
                                                        const DeviceMesh& dmesh) {
  std::vector<kernels::PatchCondition<2>> patches;
  for (std::size_t p = 0; p < zone.metrics.patches.size(); ++p) {
    kernels::PatchCondition<2> c;
    c.begin = dmesh.boundary_patch_offsets(p);
    c.end = dmesh.boundary_patch_offsets(p + 1);
    c.parameters.kind = kernels::BoundaryKind::SupersonicOutflow;
    patches.push_back(c);
  }
  return patches;
}

/// A host copy of a device View.
template <class View>
auto host_copy(const View& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

/// A generated 2-D zone with its device mesh and a workspace holding fill_smooth_state().
struct SmoothStateCase {
  mesh::PreparedZone zone;
  mesh::DeviceMesh<2, Space> dmesh;
  kernels::FlowWorkspace<2, Space> work;
};

SmoothStateCase smooth_state_case(const std::string& spec, double dt_scale) {
  const mesh::Mesh generated = mesh::generate_mesh(mesh::parse_generator_spec(spec));
  SmoothStateCase c{mesh::prepare_zone(generated.zones[0], spec), {}, {}};
  c.dmesh = mesh::make_device_mesh<2, Space>(c.zone.zone, c.zone.metrics);
  c.work = kernels::make_flow_workspace(c.dmesh);
  fill_smooth_state(c.zone.zone, c.work, dt_scale);
  return c;
}

/// R_i = sin(1 + 3 x + v y) per variable v in the workspace's residual; returns its host copy.
auto fill_sine_residual(const SmoothStateCase& c) {
  auto residual = Kokkos::create_mirror_view(c.work.residual);
  const auto& x = c.zone.zone.coordinates;
  for (mesh::Index i = 0; i < c.dmesh.node_count; ++i) {
    for (int v = 0; v < 4; ++v) residual(i, v) = std::sin(1.0 + 3.0 * x[i].x + v * x[i].y);
  }
  Kokkos::deep_copy(c.work.residual, residual);
  return residual;
}

/// The settings of a first-order implicit steady run: 6 sweeps a step, the CFL number ramped
/// from cfl_start to cfl over `ramp` steps, at most max_steps, stopping at `orders`.
void implicit_steady(dynamics::FlowCase& c, double cfl, double cfl_start, int ramp, int max_steps,
                     double orders) {
  c.numerics.order = 1;
  c.time.mode = dynamics::TimeSettings::Mode::Steady;
  c.time.steady_scheme = dynamics::TimeSettings::SteadyScheme::Implicit;
  c.time.implicit_sweeps = 6;
  c.time.cfl = cfl;
  c.time.cfl_start = cfl_start;
  c.time.cfl_ramp_steps = ramp;
  c.time.max_steps = max_steps;
  c.time.residual_drop_orders = orders;
}

}  // namespace

TEST_CASE("implicit diagonal block by finite differences matches the analytic Jacobian", "[unit]") {
  const SmoothStateCase sc = smooth_state_case("rectangle(nx=5,ny=4,type=mixed)", 0.01);
  const auto& [zone, dmesh, work] = sc;
  const kernels::IdealGas gas{1.4};
  const auto prim = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), work.primitive);
  const auto dt = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), work.time_step);
  const std::vector<kernels::PatchCondition<2>> patches = outflow_patches(zone, dmesh);
  const auto smoother = kernels::make_implicit_smoother(
      dmesh, mesh::colour_nodes(dmesh.node_count, zone.metrics.edges), patches, {});
  const LeftFluxWithDissipation flux;
  kernels::assemble_implicit_diagonal(dmesh, work, smoother, flux, gas);
  const auto inverse =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), smoother.diagonal_inverse);
  const auto offsets = host_copy(dmesh.node_edge_offsets);
  const auto node_edges = host_copy(dmesh.node_edges);
  const auto edge_nodes = host_copy(dmesh.edge_nodes);
  const auto normals = host_copy(dmesh.edge_normals);
  const auto b_offsets = host_copy(dmesh.node_boundary_offsets);
  const auto b_entries = host_copy(dmesh.node_boundary_entries);
  const auto b_normals = host_copy(dmesh.boundary_normals);
  const auto volumes = host_copy(dmesh.dual_volumes);
  double worst = 0.0;
  for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
    kernels::Primitive<2> w;
    w.rho = prim(i, 0);
    w.u[0] = prim(i, 1);
    w.u[1] = prim(i, 2);
    w.p = prim(i, 3);
    double n_sum[2] = {0.0, 0.0};
    double area = 0.0;
    for (mesh::Index p = offsets(i); p < offsets(i + 1); ++p) {
      const mesh::Index e = node_edges(p);
      const double s = edge_nodes(e, 0) == i ? 1.0 : -1.0;
      for (int k = 0; k < 2; ++k) n_sum[k] += s * normals(e, k);
      area += std::hypot(normals(e, 0), normals(e, 1));
    }
    for (mesh::Index p = b_offsets(i); p < b_offsets(i + 1); ++p) {
      for (int k = 0; k < 2; ++k) n_sum[k] += b_normals(b_entries(p), k);
    }
    double d[4][4];
    euler_jacobian(w, gas.gamma, n_sum, d);
    for (int r = 0; r < 4; ++r) d[r][r] += volumes(i) / dt(i) + flux.lambda * area;
    // D (FD inverse) should be the identity; measured relative to the size of D.
    double scale = 0.0;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) scale = std::max(scale, std::abs(d[r][c]));
    }
    double inverse_scale = 0.0;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c)
        inverse_scale = std::max(inverse_scale, std::abs(inverse(i, r, c)));
    }
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        double product = 0.0;
        for (int k = 0; k < 4; ++k) product += d[r][k] * inverse(i, k, c);
        worst = std::max(worst, std::abs(product - (r == c ? 1.0 : 0.0)));
      }
    }
    INFO("node " << i << ": |D| " << scale << ", |D^-1| " << inverse_scale);
  }
  // Forward differences with relative step 1e-7: about 1e-7 relative error per entry.
  CHECK(worst <= 1e-5);
}

TEST_CASE("stored off-diagonal blocks and matrix-free products give one correction", "[unit]") {
  // dF_ij/dU_j dU_j as -dF_ji/dU_j dU_j from the block of the edge's slot at node j, against
  // the directional finite difference of F(W_i, W_j + eps dU_j, n_ij): both approximate the
  // first-order flux Jacobian to about the finite-difference step (1e-7 relative), for Roe,
  // HLLC and AUSM+-up, on a grid moving with non-zero face speeds.
  SmoothStateCase sc = smooth_state_case("rectangle(nx=9,ny=7,type=mixed)", 0.05);
  auto& [zone, dmesh, work] = sc;  // dmesh: the test sets its face speeds
  const kernels::IdealGas gas{1.4};
  const auto residual = fill_sine_residual(sc);
  auto speeds = Kokkos::create_mirror_view(dmesh.edge_face_speeds);
  for (std::size_t e = 0; e < speeds.extent(0); ++e) speeds(e) = 0.01 * std::cos(double(e));
  dmesh.edge_face_speeds = decltype(dmesh.edge_face_speeds)("test::edge_speeds", speeds.extent(0));
  Kokkos::deep_copy(dmesh.edge_face_speeds, speeds);
  const std::vector<kernels::PatchCondition<2>> patches = outflow_patches(zone, dmesh);
  const mesh::NodeColouring colouring = mesh::colour_nodes(dmesh.node_count, zone.metrics.edges);
  const auto correction = [&](const auto& flux, kernels::ImplicitJacobian jacobian) {
    kernels::ImplicitOptions options;
    options.sweeps = 3;
    options.jacobian = jacobian;
    const auto smoother = kernels::make_implicit_smoother(dmesh, colouring, patches, options);
    kernels::assemble_implicit_diagonal(dmesh, work, smoother, flux, gas);
    kernels::implicit_solve(dmesh, work, smoother, work.residual, flux, gas);
    return std::pair{Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), smoother.correction),
                     smoother};
  };
  {
    // Deferred storage (a flow solver's, until its first implicit step): nothing per slot.
    kernels::ImplicitOptions options;
    options.deferred_storage = true;
    auto deferred = kernels::make_implicit_smoother(dmesh, colouring, patches, options);
    CHECK(deferred.neighbour_jacobian.extent(0) == 0);
    CHECK(deferred.correction.extent(0) == 0);
    kernels::allocate_implicit_storage(deferred, dmesh);
    CHECK(deferred.neighbour_jacobian.extent(0) == dmesh.node_edges.extent(0));
    CHECK(deferred.twin_slot.extent(0) == dmesh.node_edges.extent(0));
    CHECK(deferred.correction.extent(0) == static_cast<std::size_t>(dmesh.node_count));
  }
  const kernels::FluxParameters parameters;
  for (const kernels::FluxScheme scheme : kernels::all_flux_schemes) {
    kernels::with_flux_scheme(scheme, parameters, [&](const auto& flux) {
      const auto [stored, stored_smoother] = correction(flux, kernels::ImplicitJacobian::Stored);
      const auto [free, free_smoother] = correction(flux, kernels::ImplicitJacobian::MatrixFree);
      CHECK(stored_smoother.slot_flux.extent(0) == 0);
      CHECK(free_smoother.neighbour_jacobian.extent(0) == 0);
      const auto inverse = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                               stored_smoother.diagonal_inverse);
      double size = 0.0, difference = 0.0, change = 0.0;
      for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
        for (int v = 0; v < 4; ++v) {
          size = std::max(size, std::abs(stored(i, v)));
          difference = std::max(difference, std::abs(stored(i, v) - free(i, v)));
          // The off-diagonal products matter: a point-Jacobi step D^-1 (-R) differs by O(1).
          double jacobi = 0.0;
          for (int c = 0; c < 4; ++c) jacobi -= inverse(i, v, c) * residual(i, c);
          change = std::max(change, std::abs(stored(i, v) - jacobi));
        }
      }
      INFO(kernels::to_string(scheme) << ": |dU| " << size << ", stored - matrix-free "
                                      << difference << ", stored - point Jacobi " << change);
      CHECK(size > 0.0);
      CHECK(difference <= 1e-5 * size);
      CHECK(change >= 1e-2 * size);
      // Every slot's twin is the same edge at the edge's other node.
      const auto twin =
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stored_smoother.twin_slot);
      const auto offsets =
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dmesh.node_edge_offsets);
      const auto node_edges =
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dmesh.node_edges);
      const auto edge_nodes =
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dmesh.edge_nodes);
      // Each slot's neighbour is the edge's other node.
      const auto slot_neighbour =
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stored_smoother.slot_neighbour);
      mesh::Index wrong = 0;
      for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
        for (mesh::Index p = offsets(i); p < offsets(i + 1); ++p) {
          const mesh::Index e = node_edges(p), t = twin(p);
          const mesh::Index j = edge_nodes(e, 0) == i ? edge_nodes(e, 1) : edge_nodes(e, 0);
          if (node_edges(t) != e || t < offsets(j) || t >= offsets(j + 1)) ++wrong;
          if (slot_neighbour(p) != j) ++wrong;
        }
      }
      CHECK(wrong == 0);
      return 0;
    });
  }
}

TEST_CASE("coupled nodes' corrections stay out of their neighbours' sweeps", "[unit]") {
  // The eq. (1) entries of a Chimera interface (ImplicitSmoother::coupled): whatever their own
  // residual, the corrections of every other node are the same bits, with stored blocks and
  // matrix-free; without the flags the entries' residual reaches their neighbours.
  SmoothStateCase sc = smooth_state_case("rectangle(nx=9,ny=7,type=mixed)", 0.05);
  auto& [zone, dmesh, work] = sc;
  const kernels::IdealGas gas{1.4};
  auto residual = fill_sine_residual(sc);
  const std::vector<kernels::PatchCondition<2>> patches = outflow_patches(zone, dmesh);
  const mesh::NodeColouring colouring = mesh::colour_nodes(dmesh.node_count, zone.metrics.edges);
  Kokkos::View<int*> coupled("test::coupled", dmesh.node_count);
  auto flags = Kokkos::create_mirror_view(coupled);
  for (mesh::Index i = 0; i < dmesh.node_count; i += 5) flags(i) = 1;
  Kokkos::deep_copy(coupled, flags);
  const kernels::RoeFlux flux;
  for (const kernels::ImplicitJacobian jacobian :
       {kernels::ImplicitJacobian::Stored, kernels::ImplicitJacobian::MatrixFree}) {
    const auto correction = [&](bool with_flags, double coupled_scale) {
      for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
        for (int v = 0; v < 4; ++v) {
          const double r =
              std::sin(1.0 + 3.0 * zone.zone.coordinates[i].x + v * zone.zone.coordinates[i].y);
          residual(i, v) = flags(i) ? coupled_scale * r : r;
        }
      }
      Kokkos::deep_copy(work.residual, residual);
      kernels::ImplicitOptions options;
      options.sweeps = 3;
      options.jacobian = jacobian;
      auto smoother = kernels::make_implicit_smoother(dmesh, colouring, patches, options);
      if (with_flags) smoother.coupled = coupled;
      kernels::assemble_implicit_diagonal(dmesh, work, smoother, flux, gas);
      kernels::implicit_solve(dmesh, work, smoother, work.residual, flux, gas);
      return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), smoother.correction);
    };
    const auto base = correction(true, 1.0);
    const auto scaled = correction(true, 10.0);
    const auto plain = correction(false, 1.0);
    const auto plain_scaled = correction(false, 10.0);
    mesh::Index other_changed = 0, coupled_changed = 0, plain_changed = 0;
    for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
      for (int v = 0; v < 4; ++v) {
        if (flags(i)) {
          coupled_changed += base(i, v) != scaled(i, v) ? 1 : 0;
        } else {
          other_changed += base(i, v) != scaled(i, v) ? 1 : 0;
          plain_changed += plain(i, v) != plain_scaled(i, v) ? 1 : 0;
        }
      }
    }
    CHECK(other_changed == 0);
    CHECK(coupled_changed > 0);
    CHECK(plain_changed > 0);
  }
}

TEST_CASE("the colour sweeps give the bits of symmetric Gauss-Seidel over every colour", "[unit]") {
  // implicit_solve() leaves out the colour a half-sweep ends with at the start of the next
  // (its update would repeat the same values): against a host reference that updates every
  // colour in every half-sweep, with the same sums in the same order, dU is bitwise the same.
  const SmoothStateCase sc = smooth_state_case("rectangle(nx=9,ny=7,type=mixed)", 0.05);
  const auto& [zone, dmesh, work] = sc;
  const kernels::IdealGas gas{1.4};
  const auto residual = fill_sine_residual(sc);
  const mesh::NodeColouring colouring = mesh::colour_nodes(dmesh.node_count, zone.metrics.edges);
  REQUIRE(colouring.colour_count() >= 2);
  kernels::ImplicitOptions options;
  options.sweeps = 3;
  const auto smoother =
      kernels::make_implicit_smoother(dmesh, colouring, outflow_patches(zone, dmesh), options);
  const kernels::RoeFlux flux;
  kernels::assemble_implicit_diagonal(dmesh, work, smoother, flux, gas);
  kernels::implicit_solve(dmesh, work, smoother, work.residual, flux, gas);
  const auto solved = host_copy(smoother.correction);
  const auto blocks = host_copy(smoother.neighbour_jacobian);
  const auto neighbour = host_copy(smoother.slot_neighbour);
  const auto inverse = host_copy(smoother.diagonal_inverse);
  const auto offsets = host_copy(dmesh.node_edge_offsets);
  std::vector<double> du(static_cast<std::size_t>(dmesh.node_count) * 4, 0.0);
  const int colours = colouring.colour_count();
  for (int sweep = 0; sweep < 2 * options.sweeps; ++sweep) {
    for (int k = 0; k < colours; ++k) {
      const int colour = sweep % 2 == 0 ? k : colours - 1 - k;
      for (mesh::Index q = colouring.offsets[colour]; q < colouring.offsets[colour + 1]; ++q) {
        const mesh::Index i = colouring.nodes[q];
        double rhs[4];
        for (int v = 0; v < 4; ++v) rhs[v] = -residual(i, v);
        for (mesh::Index p = offsets(i); p < offsets(i + 1); ++p) {
          const mesh::Index j = neighbour(p);
          for (int r = 0; r < 4; ++r) {
            double product = 0.0;
            for (int c = 0; c < 4; ++c) product += blocks(p, r, c) * du[4 * j + c];
            rhs[r] += product;
          }
        }
        for (int r = 0; r < 4; ++r) {
          double value = 0.0;
          for (int c = 0; c < 4; ++c) value += inverse(i, r, c) * rhs[c];
          du[4 * i + r] = value;
        }
      }
    }
  }
  mesh::Index differing = 0;
  double largest = 0.0;
  for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
    for (int v = 0; v < 4; ++v) {
      if (std::memcmp(&du[4 * i + v], &solved(i, v), sizeof(double)) != 0) ++differing;
      largest = std::max(largest, std::abs(du[4 * i + v]));
    }
  }
  CHECK(largest > 0.0);
  CHECK(differing == 0);
}

TEST_CASE("relaxed implicit correction: per-node factors, or their minimum everywhere", "[unit]") {
  // At rest, U = (rho, 0, 0, E) and dU = -s U change density and pressure by the fraction s, so
  // with bound 0.5 node 3 (s = 3) takes 1/8, node 5 (s = 0.9) 1/2, and the rest (s = 0.01) 1.
  const std::string spec = "rectangle(nx=5,ny=4,type=mixed)";
  const mesh::Mesh generated = mesh::generate_mesh(mesh::parse_generator_spec(spec));
  const mesh::PreparedZone zone = mesh::prepare_zone(generated.zones[0], spec);
  const auto dmesh = mesh::make_device_mesh<2, Space>(zone.zone, zone.metrics);
  const kernels::IdealGas gas{1.4};
  const auto fraction = [](mesh::Index i) { return i == 3 ? 3.0 : (i == 5 ? 0.9 : 0.01); };
  const auto run = [&](bool uniform, std::vector<double>& density) {
    const auto work = kernels::make_flow_workspace(dmesh);
    kernels::ImplicitOptions options;
    options.uniform_relaxation = uniform;
    const auto smoother = kernels::make_implicit_smoother(
        dmesh, mesh::colour_nodes(dmesh.node_count, zone.metrics.edges), {}, options);
    auto u = Kokkos::create_mirror_view(work.conservative);
    auto du = Kokkos::create_mirror_view(smoother.correction);
    for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
      const double rho = 1.0 + 0.01 * static_cast<double>(i),
                   energy = 2.5 + 0.02 * static_cast<double>(i);
      u(i, 0) = rho;
      u(i, 1) = u(i, 2) = du(i, 1) = du(i, 2) = 0.0;
      u(i, 3) = energy;
      du(i, 0) = -fraction(i) * rho;
      du(i, 3) = -fraction(i) * energy;
    }
    Kokkos::deep_copy(work.conservative, u);
    Kokkos::deep_copy(smoother.correction, du);
    const kernels::CorrectionReport report =
        kernels::apply_implicit_correction(work, smoother, dmesh.node_count, gas);
    Kokkos::deep_copy(u, work.conservative);
    density.resize(dmesh.node_count);
    for (mesh::Index i = 0; i < dmesh.node_count; ++i) density[i] = u(i, 0);
    return report;
  };
  std::vector<double> per_node, uniform;
  const kernels::CorrectionReport a = run(false, per_node);
  const kernels::CorrectionReport b = run(true, uniform);
  CHECK(a.relaxed_nodes == 2);
  CHECK(b.relaxed_nodes == 2);
  CHECK(b.factor == 0.125);
  for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
    const double rho = 1.0 + 0.01 * static_cast<double>(i);
    const double own = i == 3 ? 0.125 : (i == 5 ? 0.5 : 1.0);
    INFO("node " << i);
    CHECK(per_node[i] == Approx(rho * (1.0 - own * fraction(i))).epsilon(1e-14));
    CHECK(uniform[i] == Approx(rho * (1.0 - 0.125 * fraction(i))).epsilon(1e-14));
  }
}

TEST_CASE("point-explicit step where no part of a correction fits; local CFL factors follow",
          "[unit]") {
  // At rest, U = (rho, 0, 0, E) and dU = -s U change density and pressure by the fraction s:
  // with bound 0.5, node 3 (s = 1000: 0.5 / 2^-10 < s, so no fraction fits) takes the
  // point-explicit step U - R / (V (1/dtau + c)), dtau = ratio x dt / factor; node 5 (s = 0.9)
  // half its correction; the rest (s = 0.01) all of it.
  const std::string spec = "rectangle(nx=5,ny=4,type=mixed)";
  const mesh::Mesh generated = mesh::generate_mesh(mesh::parse_generator_spec(spec));
  const mesh::PreparedZone zone = mesh::prepare_zone(generated.zones[0], spec);
  const auto dmesh = mesh::make_device_mesh<2, Space>(zone.zone, zone.metrics);
  const kernels::IdealGas gas{1.4};
  const auto fraction = [](mesh::Index i) { return i == 3 ? 1000.0 : (i == 5 ? 0.9 : 0.01); };
  const double ratio = 0.25, c_t = 0.7, dt = 0.02;
  auto volumes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dmesh.dual_volumes);
  const auto state = [](mesh::Index i) {
    return std::pair{1.0 + 0.01 * static_cast<double>(i), 2.5 + 0.02 * static_cast<double>(i)};
  };
  // residual(3): what the explicit step takes (a little mass and energy in, so physical); huge:
  // a step that would make node 3 non-physical, so it stays.
  const auto run = [&](double point_ratio, double residual_scale, bool adapt,
                       std::vector<double>& density, std::vector<double>& factor,
                       bool uniform = false) {
    const auto work = kernels::make_flow_workspace(dmesh);
    kernels::ImplicitOptions options;
    options.adapt_local_cfl = adapt;
    options.uniform_relaxation = uniform;
    auto smoother = kernels::make_implicit_smoother(
        dmesh, mesh::colour_nodes(dmesh.node_count, zone.metrics.edges), {}, options);
    auto u = Kokkos::create_mirror_view(work.conservative);
    auto du = Kokkos::create_mirror_view(smoother.correction);
    auto r = Kokkos::create_mirror_view(work.residual);
    auto steps = Kokkos::create_mirror_view(work.time_step);
    auto f = Kokkos::create_mirror_view(smoother.local_cfl);
    for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
      const auto [rho, energy] = state(i);
      u(i, 0) = rho;
      u(i, 1) = u(i, 2) = du(i, 1) = du(i, 2) = r(i, 1) = r(i, 2) = 0.0;
      u(i, 3) = energy;
      du(i, 0) = -fraction(i) * rho;
      du(i, 3) = -fraction(i) * energy;
      r(i, 0) = -0.1 * residual_scale * volumes(i);
      r(i, 3) = -0.3 * residual_scale * volumes(i);
      steps(i) = dt;
      f(i) = i == 3 || i == 7 ? 0.5 : 1.0;
    }
    Kokkos::deep_copy(work.conservative, u);
    Kokkos::deep_copy(work.residual, r);
    Kokkos::deep_copy(work.time_step, steps);
    Kokkos::deep_copy(smoother.correction, du);
    Kokkos::deep_copy(smoother.local_cfl, f);
    kernels::PointExplicitStep<Space> point;
    point.volumes = dmesh.dual_volumes;
    point.step_ratio = point_ratio;
    point.time_derivative_coefficient = c_t;
    const kernels::CorrectionReport report =
        kernels::apply_implicit_correction(work, smoother, dmesh.node_count, gas, point);
    Kokkos::deep_copy(u, work.conservative);
    Kokkos::deep_copy(f, smoother.local_cfl);
    density.resize(dmesh.node_count);
    factor.resize(dmesh.node_count);
    for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
      density[i] = u(i, 0);
      factor[i] = f(i);
    }
    return report;
  };
  std::vector<double> density, factor;
  const kernels::CorrectionReport report = run(ratio, 1.0, true, density, factor);
  CHECK(report.relaxed_nodes == 2);
  for (mesh::Index i = 0; i < dmesh.node_count; ++i) {
    INFO("node " << i);
    const double rho = state(i).first;
    if (i == 3) {
      // factor 0.5 before the update: dtau = ratio dt / 0.5; R_rho / V = -0.1.
      const double dtau = ratio * dt / 0.5;
      CHECK(density[i] == Approx(rho + 0.1 / (1.0 / dtau + c_t)).epsilon(1e-14));
      CHECK(factor[i] == 0.25);
    } else if (i == 5) {
      CHECK(density[i] == Approx(rho * (1.0 - 0.5 * fraction(i))).epsilon(1e-14));
      CHECK(factor[i] == 0.5);
    } else {
      CHECK(density[i] == Approx(rho * (1.0 - fraction(i))).epsilon(1e-14));
      CHECK(factor[i] == (i == 7 ? 0.625 : 1.0));  // 0.5 x 1.25, and 1 x 1.25 capped at 1
    }
  }
  // Off (ratio 0), or an explicit step that is not physical either: node 3 stays.
  for (const auto& [point_ratio, scale] : {std::pair{0.0, 1.0}, std::pair{ratio, -1e6}}) {
    run(point_ratio, scale, true, density, factor);
    CHECK(density[3] == state(3).first);
  }
  // Without adaptation the factors are left alone and dtau is ratio x dt.
  run(ratio, 1.0, false, density, factor);
  CHECK(density[3] == Approx(state(3).first + 0.1 / (1.0 / (ratio * dt) + c_t)).epsilon(1e-14));
  CHECK(factor[3] == 0.5);
  CHECK(factor[5] == 1.0);
  // Uniform relaxation: node 3 takes the same point-explicit step and stays out of the
  // minimum, so every other node takes half its correction (node 5's factor), not none.
  const kernels::CorrectionReport uniform = run(ratio, 1.0, true, density, factor, true);
  CHECK(uniform.factor == 0.5);
  CHECK(uniform.relaxed_nodes == 2);
  CHECK(density[3] ==
        Approx(state(3).first + 0.1 / (1.0 / (ratio * dt / 0.5) + c_t)).epsilon(1e-14));
  for (const mesh::Index i : {0, 5, 10}) {
    INFO("node " << i);
    CHECK(density[i] == Approx(state(i).first * (1.0 - 0.5 * fraction(i))).epsilon(1e-14));
  }
  // The factor's law: halved on relaxation down to local_cfl_min, regrown by 1.25 up to 1.
  const kernels::ImplicitOptions o;
  double x = 1.0;
  for (int k = 0; k < 20; ++k) x = kernels::detail::adapted_cfl_factor(x, true, o);
  CHECK(x == o.local_cfl_min);
  CHECK(kernels::detail::adapted_cfl_factor(0.4, false, o) == 0.5);
  CHECK(kernels::detail::adapted_cfl_factor(0.9, false, o) == 1.0);
}

TEST_CASE("implicit steady iteration past a Mach 3 capsule converges (local CFL, point-explicit)",
          "[unit]") {
  // A blunt body at Mach 3 and 45 degrees, first order, AUSM+-up, CFL ramped to 5: the wake
  // behind the shoulder expands to near vacuum, where every fraction of the implicit
  // correction of some nodes breaks max_relative_change. Before the local CFL factors and the
  // point-explicit step those nodes were frozen (factor 0) and the run diverged at step 99;
  // with the point-explicit step alone it drops 0.7 orders in 250 steps, with the factors
  // alone 2. The pitot pressure is Rayleigh's, p02/p_inf = 12.061 at M 3 (first order on a
  // coarse grid: within 2 %).
  const std::string spec =
      "capsule(diameter=1,farfield_radius=6,farfield_center_x=0.35,level=coarse,normal_cells=48)";
  const mesh::Mesh generated = mesh::generate_mesh(mesh::parse_generator_spec(spec));
  const mesh::PreparedZone zone = mesh::prepare_zone(generated.zones[0], spec);
  dynamics::FlowCase c = dynamics::test::airfoil_flow_case(3.0, 45.0);
  c.numerics.flux = dynamics::NumericsSettings::Flux::AusmPlusUp;
  implicit_steady(c, 5.0, 0.2, 100, 300, 3.0);
  double largest_pressure = 0.0;
  dynamics::RunObserver observer;
  observer.on_solution = [&](const dynamics::SolutionSnapshot& s) {
    largest_pressure = *std::max_element(s.pressure.begin(), s.pressure.end());
  };
  const dynamics::RunResult r = dynamics::run_flow_case(c, zone, observer);
  INFO(r.stop_reason << " after " << r.iterations << " steps, " << r.residual_drop_orders
                     << " orders");
  CHECK(r.converged);
  CHECK(r.residual_drop_orders >= 3.0);
  CHECK(largest_pressure / r.freestream_pressure == Approx(12.061).epsilon(0.02));
}

TEST_CASE("3-D implicit steady iteration past a Mach 3 capsule gives the explicit one's loads",
          "[unit]") {
  // The 3-D capsule at Mach 3 and 20 degrees, first order, AUSM+-up: before the local CFL
  // factors and the point-explicit step the implicit run (CFL ramped to 5) ended its 400 steps
  // with CX = 2997 (exit 0, every state positive); the explicit multistage run gives 7.714.
  const std::string spec = "capsule3d(surface_cells=32,normal_cells=10,quad_layers=3,segments=8)";
  const mesh::Mesh generated = mesh::generate_mesh(mesh::parse_generator_spec(spec));
  const mesh::PreparedZone zone = mesh::prepare_zone(generated.zones[0], spec);
  dynamics::FlowCase implicit = dynamics::test::airfoil_flow_case(3.0, 20.0);
  implicit.numerics.flux = dynamics::NumericsSettings::Flux::AusmPlusUp;
  dynamics::FlowCase explicit_case = implicit;
  implicit_steady(implicit, 5.0, 0.2, 100, 400, 4.0);
  explicit_case.numerics.order = 1;
  explicit_case.time.mode = dynamics::TimeSettings::Mode::Steady;
  explicit_case.time.cfl = 0.8;
  explicit_case.time.cfl_start = 0.2;
  explicit_case.time.cfl_ramp_steps = 100;
  explicit_case.time.max_steps = 3000;
  explicit_case.time.residual_drop_orders = 4.0;
  const dynamics::RunResult a = dynamics::run_flow_case(implicit, zone, {});
  const dynamics::RunResult b = dynamics::run_flow_case(explicit_case, zone, {});
  const auto coefficient = [](const dynamics::RunResult& r, const std::string& name) {
    for (const auto& [key, value] : r.coefficients) {
      if (key == name) return value;
    }
    FAIL("no coefficient " << name);
    return 0.0;
  };
  INFO("implicit: " << a.stop_reason << ", " << a.residual_drop_orders << " orders; explicit: "
                    << b.stop_reason << ", " << b.residual_drop_orders << " orders");
  CHECK(a.stop_reason != "diverged");
  CHECK(a.residual_drop_orders >= 3.0);
  CHECK(b.residual_drop_orders >= 3.0);
  for (const char* name : {"CX", "CY", "Cm"}) {
    INFO(name);
    CHECK(coefficient(a, name) == Approx(coefficient(b, name)).epsilon(1e-3));
  }
}

TEST_CASE("first-order implicit steady solver converges 8 orders on a small subsonic case",
          "[unit]") {
  const std::string spec = "cylinder(level=coarse,surface_cells=48,normal_cells=16,quad_layers=4)";
  const mesh::Mesh generated = mesh::generate_mesh(mesh::parse_generator_spec(spec));
  const mesh::PreparedZone zone = mesh::prepare_zone(generated.zones[0], spec);
  dynamics::FlowCase c;
  c.source = "test";
  c.freestream.mach = 0.3;
  c.boundaries["wall"].kind = dynamics::BoundarySettings::Kind::SlipWall;
  c.boundaries["farfield"].kind = dynamics::BoundarySettings::Kind::Farfield;
  c.loads.patches = {"wall"};
  implicit_steady(c, 1000.0, 2.0, 50, 400, 8.0);
  const dynamics::RunResult r = dynamics::run_flow_case(c, zone, {});
  INFO(r.stop_reason << " after " << r.iterations << " steps");
  CHECK(r.converged);
  CHECK(r.residual_drop_orders >= 8.0);
}

TEST_CASE("second-order Newton-Krylov steps converge 8 orders to one steady state", "[unit]") {
  // A small NACA 0012 O-grid at M 0.5, second order, no limiter, the CFL number adapted (SER,
  // bounded after stagnated linear solves): three preconditioner / Krylov settings reach the
  // same discrete steady state. With a fixed ramp to CFL 1000 instead, the linear solves
  // stagnate (residual drop 1.000 in 20 iterations) and the run stalls at ~2 orders
  // (docs/design.md).
  const std::string spec =
      "naca(level=coarse,surface_cells=64,normal_cells=20,quad_layers=6,farfield_radius=15)";
  const mesh::Mesh generated = mesh::generate_mesh(mesh::parse_generator_spec(spec));
  const mesh::PreparedZone zone = mesh::prepare_zone(generated.zones[0], spec);
  dynamics::FlowCase c = dynamics::test::airfoil_flow_case(0.5, 2.0);
  c.numerics.limiter = dynamics::NumericsSettings::Limiter::None;
  c.numerics.first_order_steps = 20;
  c.time.mode = dynamics::TimeSettings::Mode::Steady;
  c.time.steady_scheme = dynamics::TimeSettings::SteadyScheme::Implicit;
  c.time.residual_drop_orders = 8.0;
  c.time.cfl = 1000.0;
  c.time.cfl_start = 5.0;
  c.time.cfl_adapt = true;
  c.time.max_steps = 500;
  std::optional<dynamics::RunResult> first;
  for (const auto& [sweeps, vectors] : {std::pair{2, 20}, std::pair{1, 20}, std::pair{2, 10}}) {
    dynamics::FlowCase newton = c;
    newton.time.implicit_sweeps = sweeps;
    newton.time.krylov_iterations = vectors;
    const dynamics::RunResult r = dynamics::run_flow_case(newton, zone, {});
    INFO(sweeps << " sweeps, " << vectors << " Krylov vectors: " << r.stop_reason << " after "
                << r.iterations << " steps");
    CHECK(r.converged);
    CHECK(r.residual_drop_orders >= 8.0);
    if (!first) {
      first = r;
      continue;
    }
    REQUIRE(r.coefficients.size() == first->coefficients.size());
    for (std::size_t k = 0; k < r.coefficients.size(); ++k) {
      INFO(r.coefficients[k].first << " " << r.coefficients[k].second << " vs "
                                   << first->coefficients[k].second);
      CHECK(std::abs(r.coefficients[k].second - first->coefficients[k].second) <= 1e-6);
    }
  }
}
