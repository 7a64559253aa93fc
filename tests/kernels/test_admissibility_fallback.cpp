// The a-posteriori fallback of kernels/admissibility_fallback.hpp: a first-order Roe stage of a
// flow that expands into near vacuum, at a time step past Roe's positivity, leaves nodes with
// negative density or pressure; the fallback makes every node physical and gives the update that
// a from-scratch evaluation with the replaced fluxes gives (first-order HLLC of the stage's
// input state for SSP-RK3 stages, of U0 for multistage stages, boundary fluxes and walls
// included), pass after pass, with the same nodes replaced (also where a correction makes a
// neighbour fail, past the positivity bound); a replaced node's update is exact to the rounding
// of its own new terms, however large the stage's fluxes were; with a global step it conserves
// to round-off; the same bits on Serial and the default space; nothing changes where every node
// is physical; the stage update's division-free screen never passes a state whose computed
// pressure is not positive; a persistent fallback keeps replacing the nodes it redid; the vacuum
// floor takes only states within the rounding of zero temperature.
#include "kernels/admissibility_fallback.hpp"
#include "kernels/flow_residual.hpp"
#include "kernels/reconstruction.hpp"
#include "kernels/riemann/hllc.hpp"
#include "kernels/riemann/roe.hpp"
#include "kernels/time_integration.hpp"
#include "test_gradients_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <tuple>
#include <vector>

using namespace redyn::kernels;
using namespace redyn::kernels::test;
using redyn::mesh::Index;

namespace {

/// How the near-vacuum core of expansion_state() is set up.
struct Core {
  double density = 1e-4;  ///< near vacuum, against 1 around it
  double speed = 6.0;     ///< radially outwards: Mach ~5 of the surroundings
  /// y of the centre: 0.05 puts the core against the boundary y = 0, whose nodes then fail
  /// too (boundary fluxes), 0.25 keeps it inside.
  double centre_y = 0.05;
};

/// The stage's input state: gas at rest except for a core of radius 0.3 whose gas runs
/// radially outwards, and a pressure jump across x = 0.35. `scale` > 1 makes a second, different
/// positive state (the U0 of the tests).
template <int Dim>
Primitive<Dim> expansion_state(const std::array<double, Dim>& x, double scale, const Core& core) {
  double r2 = 0.0;
  std::array<double, Dim> d{};
  for (int k = 0; k < Dim; ++k) {
    d[k] = x[k] - (k == 1 ? core.centre_y : 0.5);
    r2 += d[k] * d[k];
  }
  const double r = std::sqrt(r2);
  Primitive<Dim> w;
  const bool inside = r < 0.3;
  w.rho = (inside ? core.density : 1.0) * scale;
  w.p = (inside ? 0.1 * core.density : (x[0] < 0.35 ? 1.0 : 0.5)) * scale;
  for (int k = 0; k < Dim; ++k) w.u[k] = inside && r > 0.0 ? core.speed * d[k] / r : 0.0;
  return w;
}

/// The boundary condition of every boundary face of run_stage(), and an optional large flux
/// that the stage's fluxes carry through every dual face.
struct StageSetup {
  BoundaryParameters<2> boundary_2d = outflow_parameters<2>();
  BoundaryParameters<3> boundary_3d = outflow_parameters<3>();
  /// > 0: the stage's edge and boundary fluxes also carry the flux of a uniform state of this
  /// density (velocity (2, 1, ...), pressure 1 x density) through every face. A closed dual
  /// cell's residual gains only the rounding of it, but its terms become that large: the stage
  /// of a near-vacuum node beside dense gas, whose reconstructed face states carry the dense
  /// gas past it (the wake of the NACA 0012 at Mach 20).
  double carried_density = 0.0;
  /// > 0 (with a Coupled boundary): the residual of every boundary node also gets, after the
  /// gather, the flux through its boundary faces of a uniform state of this density (velocity
  /// (2, -1, ...), pressure 1 x density), as a conservative Chimera interface adds its fluxes.
  double interface_density = 0.0;

  template <int Dim>
  static BoundaryParameters<Dim> outflow_parameters() {
    BoundaryParameters<Dim> bc;
    bc.kind = BoundaryKind::SupersonicOutflow;
    return bc;
  }
  template <int Dim>
  const BoundaryParameters<Dim>& boundary() const {
    if constexpr (Dim == 2) {
      return boundary_2d;
    } else {
      return boundary_3d;
    }
  }
};

struct StageResult {
  Index non_physical = 0;         ///< update_stage's count
  Index redone = 0;               ///< apply_admissibility_fallback's counts
  Index floored = 0;              ///< (no state of these tests is at zero temperature)
  std::vector<double> fallback;   ///< U after the fallback
  std::vector<double> reference;  ///< U of the from-scratch evaluation
  /// Per value, the sum of |terms| of its update (its round-off scale): for a replaced node the
  /// terms of its rebuilt update only, for the others also the stage's fluxes of their
  /// replaced edges, which their correction subtracts.
  std::vector<double> magnitude;
  std::vector<double> plain;  ///< U after update_stage alone
  std::vector<double> volumes;
  std::size_t reference_replaced = 0;
  std::size_t boundary_replaced = 0;  ///< of those, nodes on the boundary
  int reference_passes = 0;
  bool all_physical = false;
  std::vector<bool> reference_set;  ///< the nodes the reference replaced
  std::vector<bool> kept;           ///< the fallback's persistent flags after the call
};

/// One stage U = a U0 + b U_s - c dt R(U_s) / V with first-order Roe fluxes and supersonic
/// outflow boundaries, dt global (cfl times the smallest local step) or local, then the fallback;
/// and the reference: the replaced-node set grown pass after pass as the file comment says, the
/// update evaluated from scratch on the host with the replaced fluxes. `persistent` calls the
/// fallback so, with the persistent flags `kept` of earlier calls (the reference replaces those
/// nodes at its first pass).
template <int Dim, class ExecSpace>
StageResult run_stage(const redyn::mesh::PreparedZone& p, double a, double b, double c, double cfl,
                      bool global_step, const Core& core = {}, bool persistent = false,
                      const std::vector<bool>& kept = {}, const StageSetup& setup = {}) {
  using Memory = typename ExecSpace::memory_space;
  constexpr int nvar = Dim + 2;
  const auto m = device_mesh<Dim, ExecSpace>(p);
  const IdealGas gas{};
  FlowWorkspace<Dim, ExecSpace> w = make_flow_workspace(m);
  const auto coordinates = to_host(m.coordinates);
  {
    auto prim = Kokkos::create_mirror_view(w.primitive);
    auto u = Kokkos::create_mirror_view(w.conservative);
    auto u0 = Kokkos::create_mirror_view(w.stage_start);
    for (Index i = 0; i < m.node_count; ++i) {
      std::array<double, Dim> x;
      for (int k = 0; k < Dim; ++k) x[k] = coordinates(i, k);
      const Primitive<Dim> ws = expansion_state<Dim>(x, 1.0, core);
      store(prim, i, ws);
      store(u, i, to_conservative(ws, gas));
      store(u0, i, to_conservative(expansion_state<Dim>(x, 1.3, core), gas));
    }
    Kokkos::deep_copy(w.primitive, prim);
    Kokkos::deep_copy(w.conservative, u);
    Kokkos::deep_copy(w.stage_start, u0);
  }
  const MusclEdgeStates<Dim, ExecSpace> states = make_muscl_edge_states<Dim, ExecSpace>(
      m, ReconstructionOrder::First, w.gradients, w.limiter, w.first_order_edges);
  PatchCondition<Dim> condition;
  condition.begin = 0;
  condition.end = m.boundary_entry_count;
  condition.parameters = setup.boundary<Dim>();
  compute_edge_fluxes(m, w, RoeFlux{}, states, gas);
  compute_boundary_fluxes(m, w, {condition}, gas);
  if (setup.carried_density > 0.0) {
    Primitive<Dim> carried;
    carried.rho = setup.carried_density;
    carried.p = setup.carried_density;
    for (int k = 0; k < Dim; ++k) carried.u[k] = k == 0 ? 2.0 : 1.0;
    const auto add_carried = [&](auto& flux, const auto& normals_view, Index count) {
      auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), flux);
      const auto n_host = to_host(normals_view);
      for (Index e = 0; e < count; ++e) {
        Vector<Dim> normal;
        for (int k = 0; k < Dim; ++k) normal[k] = n_host(e, k);
        const Conservative<Dim> f = euler_flux(carried, normal, gas);
        h(e, 0) += f.rho;
        for (int k = 0; k < Dim; ++k) h(e, 1 + k) += f.m[k];
        h(e, nvar - 1) += f.E;
      }
      Kokkos::deep_copy(flux, h);
    };
    add_carried(w.edge_flux, m.edge_normals, m.edge_count);
    add_carried(w.boundary_flux, m.boundary_normals, m.boundary_entry_count);
  }
  gather_residual(m, w, cfl);
  // Leaving through y = 0, so that it drains the boundary nodes next to the core.
  const auto uniform_state = [](double density) {
    Primitive<Dim> q;
    q.rho = density;
    q.p = density;
    for (int k = 0; k < Dim; ++k) q.u[k] = k == 0 ? 2.0 : -1.0;
    return q;
  };
  // Per boundary entry, what an interface adds to its node's residual.
  std::vector<Conservative<Dim>> interface_flux;
  if (setup.interface_density > 0.0) {
    const auto n_host = to_host(m.boundary_normals);
    const auto nodes = to_host(m.boundary_nodes);
    auto r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), w.residual);
    for (Index q = 0; q < m.boundary_entry_count; ++q) {
      Vector<Dim> normal;
      for (int k = 0; k < Dim; ++k) normal[k] = n_host(q, k);
      interface_flux.push_back(euler_flux(uniform_state(setup.interface_density), normal, gas));
      const Conservative<Dim>& f = interface_flux.back();
      r(nodes(q), 0) += f.rho;
      for (int k = 0; k < Dim; ++k) r(nodes(q), 1 + k) += f.m[k];
      r(nodes(q), nvar - 1) += f.E;
    }
    Kokkos::deep_copy(w.residual, r);
  }
  const double dt = global_step ? min_time_step(w, m.node_count) : 0.0;

  Kokkos::View<int*, Memory> entry_patch("test::entry_patch", m.boundary_entry_count);
  Kokkos::View<BoundaryParameters<Dim>*, Memory> parameters("test::parameters", 1);
  {
    auto h = Kokkos::create_mirror_view(parameters);
    h(0) = condition.parameters;
    Kokkos::deep_copy(parameters, h);
  }
  const AdmissibilityFallback<Dim, ExecSpace> fallback =
      make_admissibility_fallback<Dim, ExecSpace>(m.node_count, entry_patch, parameters);
  if (!kept.empty()) {
    auto h = Kokkos::create_mirror_view(fallback.kept);
    for (Index i = 0; i < m.node_count; ++i) h(i) = kept[i] ? 1 : 0;
    Kokkos::deep_copy(fallback.kept, h);
  }

  StageResult result;
  result.non_physical = update_stage(m, w, a, b, c, dt);
  // A copy (to_host() returns the View itself where the space's memory is the host's).
  auto plain = Kokkos::create_mirror(Kokkos::HostSpace(), w.conservative);
  Kokkos::deep_copy(plain, w.conservative);
  const FallbackCounts counts =
      apply_admissibility_fallback(m, w, fallback, {}, gas, a, b, c, dt, persistent);
  result.redone = counts.redone;
  result.floored = counts.floored;
  const auto after = to_host(w.conservative);

  // The reference on the host.
  const auto edge_nodes = to_host(m.edge_nodes);
  const auto normals = to_host(m.edge_normals);
  const auto boundary_nodes = to_host(m.boundary_nodes);
  const auto boundary_normals = to_host(m.boundary_normals);
  const auto edge_flux = to_host(w.edge_flux);
  const auto boundary_flux_host = to_host(w.boundary_flux);
  const auto prim = to_host(w.primitive);
  const auto u0 = to_host(w.stage_start);
  const auto time_step = to_host(w.time_step);
  const auto volumes = to_host(m.dual_volumes);
  const std::size_t n = static_cast<std::size_t>(m.node_count);
  const bool from_start = b == 0.0;
  const auto state = [&](Index i) {
    return from_start ? to_primitive(load_conservative<Dim>(u0, i), gas)
                      : load_primitive<Dim>(prim, i);
  };
  const auto unpack = [](const Conservative<Dim>& q, double* f) {
    f[0] = q.rho;
    for (int k = 0; k < Dim; ++k) f[1 + k] = q.m[k];
    f[nvar - 1] = q.E;
  };
  std::vector<double> us(n * nvar);
  for (Index i = 0; i < m.node_count; ++i) {
    unpack(to_conservative(load_primitive<Dim>(prim, i), gas), &us[i * nvar]);
  }
  std::vector<bool> replaced(n, false);
  std::vector<double> u(n * nvar), magnitude(n * nvar);
  const auto evaluate = [&] {
    std::vector<double> r(n * nvar, 0.0), size(n * nvar, 0.0);
    const auto add = [&](Index i, double sign, const double* f) {
      for (int v = 0; v < nvar; ++v) {
        r[i * nvar + v] += sign * f[v];
        size[i * nvar + v] += std::abs(f[v]);
      }
    };
    // The stage's flux of a replaced edge, in the round-off scale of a node not replaced.
    const auto add_size = [&](Index i, const double* f) {
      if (replaced[i]) return;
      for (int v = 0; v < nvar; ++v) size[i * nvar + v] += std::abs(f[v]);
    };
    for (Index e = 0; e < m.edge_count; ++e) {
      const Index i = edge_nodes(e, 0), j = edge_nodes(e, 1);
      double f[nvar];
      if (replaced[i] || replaced[j]) {
        Vector<Dim> normal;
        for (int k = 0; k < Dim; ++k) normal[k] = normals(e, k);
        unpack(HllcFlux{}(state(i), state(j), normal, gas), f);
        double old[nvar];
        for (int v = 0; v < nvar; ++v) old[v] = edge_flux(e, v);
        add_size(i, old);
        add_size(j, old);
      } else {
        for (int v = 0; v < nvar; ++v) f[v] = edge_flux(e, v);
      }
      add(i, 1.0, f);
      add(j, -1.0, f);
    }
    for (Index q = 0; q < m.boundary_entry_count; ++q) {
      const Index i = boundary_nodes(q);
      double f[nvar];
      if (replaced[i]) {
        Vector<Dim> normal;
        for (int k = 0; k < Dim; ++k) normal[k] = boundary_normals(q, k);
        unpack(boundary_flux(condition.parameters, state(i), normal, gas), f);
      } else {
        for (int v = 0; v < nvar; ++v) f[v] = boundary_flux_host(q, v);
      }
      add(i, 1.0, f);
      if (!interface_flux.empty()) {
        unpack(interface_flux[q], f);
        add(i, 1.0, f);
      }
    }
    for (Index i = 0; i < m.node_count; ++i) {
      const double scale = c * (dt > 0.0 ? dt : time_step(i)) / volumes(i);
      for (int v = 0; v < nvar; ++v) {
        const std::size_t k = i * nvar + v;
        u[k] = a * u0(i, v) + b * us[k] - scale * r[k];
        magnitude[k] = std::abs(a * u0(i, v)) + std::abs(b * us[k]) + scale * size[k];
      }
    }
  };
  const auto physical = [&](Index i) {
    Conservative<Dim> q;
    q.rho = u[i * nvar];
    for (int k = 0; k < Dim; ++k) q.m[k] = u[i * nvar + 1 + k];
    q.E = u[i * nvar + nvar - 1];
    return is_physical(to_primitive(q, gas));
  };
  evaluate();
  for (int pass = 0; pass < fallback.max_passes; ++pass) {
    std::vector<Index> fresh;
    for (Index i = 0; i < m.node_count; ++i) {
      const bool sticky = persistent && pass == 0 && !kept.empty() && kept[i];
      if (!replaced[i] && (sticky || !physical(i))) fresh.push_back(i);
    }
    if (fresh.empty()) break;
    for (const Index i : fresh) replaced[i] = true;
    result.reference_replaced += fresh.size();
    result.reference_passes = pass + 1;
    evaluate();
  }

  result.all_physical = true;
  for (Index i = 0; i < m.node_count; ++i) {
    const bool ok = is_physical(to_primitive(load_conservative<Dim>(after, i), gas));
    result.all_physical = result.all_physical && ok;
    result.volumes.push_back(volumes(i));
    for (int v = 0; v < nvar; ++v) {
      result.fallback.push_back(after(i, v));
      result.plain.push_back(plain(i, v));
    }
  }
  result.reference = u;
  result.reference_set = replaced;
  for (Index q = 0; q < m.boundary_entry_count; ++q) {
    const Index i = boundary_nodes(q);
    if (replaced[i] && (q == 0 || boundary_nodes(q - 1) != i)) ++result.boundary_replaced;
  }
  const auto flags = to_host(fallback.kept);
  for (Index i = 0; i < m.node_count; ++i) result.kept.push_back(flags(i) != 0);
  result.magnitude = magnitude;
  return result;
}

/// Largest |fallback - reference| / magnitude (the update's round-off scale).
double largest_relative_difference(const StageResult& r) {
  double largest = 0.0;
  for (std::size_t k = 0; k < r.reference.size(); ++k) {
    largest = std::max(largest, std::abs(r.fallback[k] - r.reference[k]) / r.magnitude[k]);
  }
  return largest;
}

/// The three kinds of stage with the fallback against the from-scratch reference; with
/// `conserves`, the replaced fluxes' conservation under a global step too (only where the
/// boundary fluxes of the replaced nodes stay those of the stage: outflow, nothing carried).
template <int Dim>
void require_fallback_matches_reference(const std::string& source, double jitter,
                                        const Core& core = {}, const StageSetup& setup = {},
                                        bool conserves = true, bool global_steps = true) {
  const auto p = prepared_mesh(source, jitter);
  struct Stage {
    const char* name;
    double a, b, c;
    bool global;
  };
  for (const Stage& s : {Stage{"SSP-RK3 stage 1, global step", 0.0, 1.0, 1.0, true},
                         Stage{"SSP-RK3 stage 2, global step", 0.75, 0.25, 0.25, true},
                         Stage{"multistage, local steps", 1.0, 0.0, 1.0, false}}) {
    INFO(source << ": " << s.name << (global_steps ? "" : " (with local steps)"));
    const StageResult r = run_stage<Dim, Space>(p, s.a, s.b, s.c, 0.9, s.global && global_steps,
                                                core, false, {}, setup);
    // The test needs a stage that fails without the fallback.
    REQUIRE(r.non_physical > 0);
    CHECK(r.all_physical);
    CHECK(static_cast<std::size_t>(r.redone) == r.reference_replaced);
    CHECK(r.floored == 0);
    CHECK(largest_relative_difference(r) <= 1e-13);
    if (setup.boundary<Dim>().kind != BoundaryKind::SupersonicOutflow) {
      CHECK(r.boundary_replaced > 0);
    }
    UNSCOPED_INFO(source << ": " << s.name << ": " << r.non_physical << " non-physical, "
                         << r.redone << " redone in " << r.reference_passes << " passes");
    if (s.global && conserves) {
      // Every replaced flux enters both its nodes: sum V (U - U_plain) = 0 to round-off.
      const int nvar = Dim + 2;
      for (int v = 0; v < nvar; ++v) {
        double sum = 0.0, change = 0.0, scale = 0.0;
        for (std::size_t i = 0; i < r.volumes.size(); ++i) {
          const std::size_t k = i * nvar + v;
          const double d = r.volumes[i] * (r.fallback[k] - r.plain[k]);
          sum += d;
          change += std::abs(d);
          // The round-off scale of the nodes the fallback changed.
          if (d != 0.0) scale += r.volumes[i] * r.magnitude[k];
        }
        REQUIRE(change > 1e-6 * scale);
        CHECK(std::abs(sum) <= 1e-13 * scale);
      }
    }
  }
}

}  // namespace

TEST_CASE("The fallback redoes non-physical updates with first-order HLLC fluxes, 2-D",
          "[fallback]") {
  require_fallback_matches_reference<2>("rectangle(nx=24,ny=24,type=mixed)", 0.3);
}

TEST_CASE("The fallback redoes non-physical updates with first-order HLLC fluxes, 3-D",
          "[fallback]") {
  require_fallback_matches_reference<3>("box(nx=8,ny=8,nz=8,type=mixed)", 0.12);
}

TEST_CASE("Failing wall nodes are rebuilt with their wall faces", "[fallback]") {
  // Slip walls all round (the node's own pressure), the core against the wall y = 0: wall nodes
  // fail, and their rebuilt updates hold their wall faces' fluxes.
  StageSetup walls;
  walls.boundary_2d.kind = BoundaryKind::SlipWall;
  walls.boundary_3d.kind = BoundaryKind::SlipWall;
  const Core near_wall{1e-4, 6.0, 0.02};
  require_fallback_matches_reference<2>("rectangle(nx=24,ny=24,type=mixed)", 0.3, near_wall, walls,
                                        false, false);
  require_fallback_matches_reference<3>("box(nx=8,ny=8,nz=8,type=mixed)", 0.12, near_wall, walls,
                                        false, false);
}

TEST_CASE("Failing nodes on a conservative interface keep the interface's fluxes", "[fallback]") {
  // Coupled boundaries (no boundary flux of their own) whose nodes get an interface's fluxes in
  // their residual after the gather, the core against the boundary y = 0: the rebuilt updates
  // of the failing boundary nodes hold those fluxes, as the from-scratch reference does.
  StageSetup interface;
  interface.boundary_2d.kind = BoundaryKind::Coupled;
  interface.boundary_3d.kind = BoundaryKind::Coupled;
  interface.interface_density = 1e-6;
  const Core near_boundary{1e-4, 6.0, 0.02};
  require_fallback_matches_reference<2>("rectangle(nx=24,ny=24,type=mixed)", 0.3, near_boundary,
                                        interface, false, false);
  require_fallback_matches_reference<3>("box(nx=8,ny=8,nz=8,type=mixed)", 0.12, near_boundary,
                                        interface, false, false);
}

TEST_CASE("A replaced node's update is exact to the rounding of its own terms", "[fallback]") {
  // A core at density 1e-12 whose stage fluxes also carry a flux of size 1e-6 through every face:
  // it cancels in each closed dual cell but for rounding, 1e-22, ten orders above the round-off
  // of the core's own update. Rebuilt from U0, U_s and the replaced fluxes, the replaced nodes
  // match the reference to 1e-13 of their own terms; correcting the stage's update by the flux
  // change would leave them the carried flux's rounding.
  StageSetup carried;
  carried.carried_density = 1e-6;
  const Core thin{1e-12, 6.0, 0.25};
  require_fallback_matches_reference<2>("rectangle(nx=24,ny=24,type=mixed)", 0.3, thin, carried,
                                        false);
  require_fallback_matches_reference<3>("box(nx=8,ny=8,nz=8,type=mixed)", 0.12, thin, carried,
                                        false);
}

TEST_CASE("The vacuum floor takes only states within the rounding of zero temperature",
          "[fallback]") {
  const IdealGas gas{};
  const double eps = std::numeric_limits<double>::epsilon();
  // Density 1e-32 at Mach 20 speeds, internal energy a relative -4e-16 of the kinetic: rounding.
  const auto state = [](double relative) {
    Conservative<2> q;
    q.rho = 1e-32;
    q.m[0] = 18.8e-32;
    q.m[1] = 6.8e-32;
    q.E = 0.5 * (q.m[0] * q.m[0] + q.m[1] * q.m[1]) / q.rho * (1.0 + relative);
    return q;
  };
  const Conservative<2> before = state(-4e-16);
  const double kinetic = 0.5 * (before.m[0] * before.m[0] + before.m[1] * before.m[1]) / before.rho;
  REQUIRE_FALSE(is_physical(to_primitive(before, gas)));
  Conservative<2> q = before;
  CHECK(floor_rounding_vacuum(q, before.E, gas));
  CHECK(is_physical(to_primitive(q, gas)));
  CHECK(clearly_physical(q));
  CHECK(q.rho == before.rho);
  CHECK(q.m[0] == before.m[0]);
  CHECK(q.m[1] == before.m[1]);
  // The energy added: the rounding bound plus the floor's fraction of the kinetic energy.
  CHECK(q.E - before.E <= (64.0 * eps * 2.0 + 1.1 * vacuum_floor_fraction) * kinetic);
  // A deficit beyond the rounding of the update's terms is a failure, not rounding.
  Conservative<2> deficit = state(-1e-3);
  CHECK_FALSE(floor_rounding_vacuum(deficit, deficit.E, gas));
  CHECK(deficit.E == state(-1e-3).E);
  // ... unless the update's terms were that large (here 1e15 times the node's energy).
  Conservative<2> large = state(-1e-3);
  CHECK(floor_rounding_vacuum(large, 1e15 * large.E, gas));
  // Physical states, densities that are not positive and non-finite values are left alone.
  Conservative<2> physical = state(1e-3);
  CHECK_FALSE(floor_rounding_vacuum(physical, physical.E, gas));
  CHECK(physical.E == state(1e-3).E);
  for (const double rho : {0.0, -1e-32, std::numeric_limits<double>::quiet_NaN()}) {
    Conservative<2> bad = before;
    bad.rho = rho;
    CHECK_FALSE(floor_rounding_vacuum(bad, bad.E, gas));
  }
  Conservative<2> still = Conservative<2>{1e-32, {0.0, 0.0}, 0.0};
  CHECK_FALSE(floor_rounding_vacuum(still, 0.0, gas));
}

TEST_CASE("The fallback gives the same bits on Serial and the default space", "[fallback]") {
  using Serial = std::tuple_element_t<0, redyn::EnabledExecutionSpaces>;
  const auto p2 = prepared_mesh("rectangle(nx=24,ny=24,type=mixed)", 0.3);
  const auto p3 = prepared_mesh("box(nx=8,ny=8,nz=8,type=mixed)", 0.12);
  // Two passes in 2-D (multistage stage past the positivity bound), one in 3-D.
  const Core inner{1e-2, 4.0, 0.25};
  const StageResult a2 = run_stage<2, Serial>(p2, 1.0, 0.0, 1.0, 3.0, false, inner);
  const StageResult b2 = run_stage<2, Space>(p2, 1.0, 0.0, 1.0, 3.0, false, inner);
  const StageResult a3 = run_stage<3, Serial>(p3, 0.0, 1.0, 1.0, 0.9, true);
  const StageResult b3 = run_stage<3, Space>(p3, 0.0, 1.0, 1.0, 0.9, true);
  REQUIRE(a2.reference_passes >= 2);
  REQUIRE(a3.redone > 0);
  CHECK(a2.redone == b2.redone);
  CHECK(a3.redone == b3.redone);
  CHECK(std::memcmp(a2.fallback.data(), b2.fallback.data(), a2.fallback.size() * sizeof(double)) ==
        0);
  CHECK(std::memcmp(a3.fallback.data(), b3.fallback.data(), a3.fallback.size() * sizeof(double)) ==
        0);
}

TEST_CASE("Where every update is physical nothing changes", "[fallback]") {
  const auto p = prepared_mesh("rectangle(nx=12,ny=12,type=mixed)", 0.3);
  const StageResult r = run_stage<2, Space>(p, 0.0, 1.0, 1.0, 0.5, true, Core{0.5, 0.5, 0.25});
  REQUIRE(r.non_physical == 0);
  CHECK(r.redone == 0);
  CHECK(std::memcmp(r.fallback.data(), r.plain.data(), r.plain.size() * sizeof(double)) == 0);
}

TEST_CASE("Passes repeat over the nodes a correction made non-physical", "[fallback]") {
  // Past the positivity bound (a multistage stage at CFL 3) the corrections make neighbours
  // non-physical: the second pass must replace exactly the reference's further nodes, and give
  // the update from scratch.
  const auto p = prepared_mesh("rectangle(nx=24,ny=24,type=mixed)", 0.3);
  const StageResult r = run_stage<2, Space>(p, 1.0, 0.0, 1.0, 3.0, false, Core{1e-2, 4.0, 0.25});
  REQUIRE(r.reference_passes >= 2);
  CHECK(static_cast<std::size_t>(r.redone) == r.reference_replaced);
  CHECK(largest_relative_difference(r) <= 1e-13);
}

TEST_CASE("The stage update's screen passes only states to_primitive keeps physical",
          "[fallback]") {
  // clearly_physical() is division-free; where it passes a state, the pressure to_primitive()
  // computes must be positive and finite, down to internal energies of 1e-11 of the kinetic one
  // and densities from 1e-300 to 1e300. Beyond its margin it must still pass ordinary states.
  const IdealGas gas{};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int passed = 0, near = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    Conservative<3> q;
    q.rho = std::pow(10.0, 300.0 * unit(rng));
    const double speed = std::pow(10.0, 3.0 * unit(rng));
    double m2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      q.m[k] = q.rho * speed * unit(rng);
      m2 += q.m[k] * q.m[k];
    }
    // Internal energy a relative 1e-9 .. 1e-17 (either sign) of the kinetic energy.
    const double relative = std::pow(10.0, -9.0 - 8.0 * std::abs(unit(rng))) * unit(rng);
    q.E = 0.5 * m2 / q.rho * (1.0 + relative);
    if (!std::isfinite(q.E)) continue;
    if (clearly_physical(q)) {
      ++passed;
      INFO("rho " << q.rho << " m " << q.m[0] << " " << q.m[1] << " " << q.m[2] << " E " << q.E
                  << " relative " << relative << " p " << to_primitive(q, gas).p);
      REQUIRE(is_physical(to_primitive(q, gas)));
    }
    if (std::abs(relative) < 1e-12 && relative > 0.0) ++near;
  }
  CHECK(passed > 10000);
  CHECK(near > 1000);
  Conservative<2> ordinary{1.0, {0.5, -0.2}, 2.5};
  CHECK(clearly_physical(ordinary));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int v = 0; v < 4; ++v) {
    for (const double bad : {nan, inf, -inf}) {
      Conservative<2> q = ordinary;
      (v == 0 ? q.rho : v == 3 ? q.E : q.m[v - 1]) = bad;
      CHECK_FALSE(clearly_physical(q));
    }
  }
  CHECK_FALSE(clearly_physical(Conservative<2>{0.0, {0.0, 0.0}, 1.0}));
  CHECK_FALSE(clearly_physical(Conservative<2>{1.0, {1.0, 0.0}, 0.5}));
}

TEST_CASE("A persistent fallback keeps replacing the nodes it redid", "[fallback]") {
  // Stage A fails and is redone persistently: the flags are exactly the nodes redone. Stage B is
  // a benign flow on the same mesh: nothing fails, yet with the flags of A the persistent call
  // redoes A's nodes, as the from-scratch update with them replaced; without persistence, none.
  const auto p = prepared_mesh("rectangle(nx=24,ny=24,type=mixed)", 0.3);
  const StageResult a = run_stage<2, Space>(p, 1.0, 0.0, 1.0, 0.9, false, Core{}, true);
  REQUIRE(a.redone > 0);
  CHECK(a.kept == a.reference_set);
  const Core benign{0.5, 0.5, 0.25};
  const StageResult b = run_stage<2, Space>(p, 1.0, 0.0, 1.0, 0.9, false, benign, true, a.kept);
  REQUIRE(b.non_physical == 0);
  CHECK(b.redone == a.redone);
  CHECK(static_cast<std::size_t>(b.redone) == b.reference_replaced);
  CHECK(largest_relative_difference(b) <= 1e-13);
  CHECK(b.kept == a.kept);
  const StageResult c = run_stage<2, Space>(p, 1.0, 0.0, 1.0, 0.9, false, benign, false, a.kept);
  CHECK(c.redone == 0);
}
