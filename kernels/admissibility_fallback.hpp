#pragma once
/// \file
/// \brief A-posteriori first-order fallback of an explicit stage: the MOOD idea (Clain, Diot &
///        Loubere, J. Comput. Phys. 230, 4028-4050, 2011, doi:10.1016/j.jcp.2011.02.026) with
///        its physical admissibility detection and first order as the last scheme of the
///        cascade. After the stage update, every node whose new state is not physical (not
///        finite, density or pressure <= 0: is_physical()) gets first-order HLLC fluxes of the
///        stage's node states on all its edges, and its boundary faces the patch's flux of its
///        own state. Its update is rebuilt from the stage's input states with that residual,
///
///     U_i = a U0_i + b U_s,i - c dt_i / V_i R'_i,
///
///        and each neighbour touching a replaced edge has its update corrected by the change of
///        its residual,
///
///     U_j <- U_j - c dt_j / V_j sum_{replaced e of j} s_je (F'_e - F_e).
///
///        Each replaced flux enters both its nodes with opposite signs, so the fallback
///        conserves exactly (but for the boundary faces of the failing nodes). A failing node is
///        rebuilt rather than corrected because its stage update may hold nothing of it but
///        rounding: a near-vacuum node beside dense gas whose reconstructed face states carry
///        that gas past it has fluxes many orders larger than its content, which cancel to
///        their rounding (the wake of the NACA 0012 at Mach 20 on the medium mesh: density
///        1e-20 beside 3, fluxes of 1e-3). HLLC with the Einfeldt-Batten wave speeds is
///        positively conservative (Batten, Clarke, Lambert & Causon 1997,
///        doi:10.1137/S1064827593260140), and so are the first-order boundary fluxes (the slip
///        wall's p_i n too, while gamma |u.n| dt l / V stays below the node's share of its
///        faces): a node whose fluxes are all of these gets a physical forward-Euler update
///        within its CFL bound. The
///        replaced fluxes are those of the state the stage steps from, so that the redone
///        update is such a forward-Euler step:
///        - an SSP-RK3 stage U = a U0 + b (U_s - dt R(U_s) / V) (b = c) is a convex combination
///          of U0 and a forward-Euler step from the stage's input state U_s: fluxes of U_s;
///        - a stage of the multistage scheme U = U0 - alpha dt R(U_(k-1)) / V (b = 0) is not: the
///          outflow of a near-vacuum node computed from U_(k-1) can exceed what U0 holds. The
///          replaced fluxes are then those of U0, which makes the node's update a forward-Euler
///          step from U0.
///        The a-priori positivity fallback of
///        kernels/reconstruction.hpp only sees the reconstructed states; a hypersonic expansion
///        to near vacuum (the leeward side of cases/naca0012_m20_a20.yaml) makes the update
///        itself non-physical with positive edge states.
///
///        The correction can make a neighbour non-physical in turn: passes repeat over the
///        nodes the last pass touched until none fails anew (at most max_passes; the medium
///        NACA mesh needed up to 19, a chain along the leeward wall). Positivity holds in exact
///        arithmetic: a rebuilt node whose internal energy is negative by no more than the
///        rounding of its update, where the flow has expanded to zero temperature, gets the
///        vacuum floor (floor_rounding_vacuum()). A node still not physical is left for the
///        solver's state check to report.
///
///        Persistent (steady runs once the limiter is frozen, numerics.freeze_limiter_after): a
///        node redone once keeps the replaced fluxes at every later stage, found at the first
///        pass whether or not its update fails. A node that fails at one stage and not at the
///        next makes the operator switch from step to step, and the residual then stalls (the
///        NACA 0012 at Mach 20: 3.5 orders, with 20-28 nodes redone at every step).
///
///        Deterministic: node lists come from scans, the flags from integer stores whose result
///        does not depend on their order, and every node sums its own edges in its edge order.

#include "kernels/boundary_flux.hpp"
#include "kernels/flow_workspace.hpp"
#include "kernels/riemann/hllc.hpp"
#include "kernels/small_kernels.hpp"
#include "mesh/device_mesh.hpp"

#include <cfloat>

namespace redyn::kernels {

/// \brief Work arrays of the fallback, allocated with the solver (none in the time loop).
template <int Dim, class ExecSpace>
struct AdmissibilityFallback {
  using memory_space = typename ExecSpace::memory_space;
  /// Per node: 0 its edges keep their fluxes, 1 replaced in an earlier pass of this stage,
  /// 2 failing in the current pass (its edges are replaced now).
  Kokkos::View<int*, memory_space> status;
  /// Per node: 1 when it touches an edge replaced in the current pass.
  Kokkos::View<int*, memory_space> touched;
  /// The nodes whose edges this stage replaced, pass after pass (ascending within a pass).
  Kokkos::View<Index*, memory_space> replaced;
  /// The nodes touching an edge replaced in the current pass, ascending.
  Kokkos::View<Index*, memory_space> affected;
  /// Per node: 1 once a persistent call redid it (its fluxes are replaced from then on).
  Kokkos::View<int*, memory_space> kept;
  /// The boundary conditions, for the failing nodes' boundary fluxes: entry -> patch ->
  /// parameters.
  Kokkos::View<const int*, memory_space> entry_patch;
  Kokkos::View<const BoundaryParameters<Dim>*, memory_space> patch_parameters;
  int max_passes = 64;
};

/// \brief What one call did: the nodes whose edges it replaced, and how many of them it gave
///        the vacuum floor (floor_rounding_vacuum()).
struct FallbackCounts {
  Index redone = 0;
  Index floored = 0;
};

/// \brief Internal energy a floored node keeps, as a fraction of its kinetic energy: a
///        temperature of 1e-10 of the flow's kinetic temperature, far below any the flow
///        reaches but far above rounding, so that the screen of the next stage update
///        (clearly_physical(), margin 1e-12) passes the node.
inline constexpr double vacuum_floor_fraction = 1e-10;

/// \brief Adds sign x f to the sums of the nvar = Dim + 2 equations.
template <int Dim>
KOKKOS_INLINE_FUNCTION void accumulate(double (&sum)[variable_count<Dim>],
                                       const Conservative<Dim>& f, double sign) {
  sum[0] += sign * f.rho;
  for (int k = 0; k < Dim; ++k) sum[1 + k] += sign * f.m[k];
  sum[Dim + 1] += sign * f.E;
}

/// \brief The vacuum floor of a node whose update, with every flux first-order, is still not
///        physical: where the flow expands to vacuum its temperature goes to zero, and its
///        internal energy E - |m|^2 / (2 rho) drops to the rounding of that difference (the
///        leeward wall of the NACA 0012 at Mach 20 on the medium mesh: density 1e-32, internal
///        energy 4e-16 of the total, then exactly 0 after an update that scaled the state by
///        0.72). Positivity of the scheme holds in exact arithmetic only; a state whose
///        internal energy is negative by no more than the rounding of its own update
///        (64 eps x (`gross_energy`, the sum of the magnitudes of its energy terms, plus the
///        kinetic energy)) is indistinguishable from one at zero temperature, and gets the
///        internal energy rounding + vacuum_floor_fraction x kinetic energy. The energy added
///        is of that size, against the node's own (at density 1e-32, nothing for the flow);
///        counted and reported. A density that is not positive, anything not finite, or a
///        larger deficit is left (unchanged) for the solver's check to report. Returns whether it
///        floored.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool floor_rounding_vacuum(Conservative<Dim>& x, double gross_energy,
                                                  const IdealGas& gas) {
  if (is_physical(to_primitive(x, gas))) return false;
  bool finite = x.rho > 0.0 && compat::isfinite(x.rho) && compat::isfinite(x.E);
  double m2 = 0.0;
  for (int k = 0; k < Dim; ++k) {
    finite = finite && compat::isfinite(x.m[k]);
    m2 += x.m[k] * x.m[k];
  }
  if (!finite) return false;
  const double kinetic = 0.5 * m2 / x.rho;
  const double rounding = 64.0 * DBL_EPSILON * (gross_energy + kinetic);
  if (!(kinetic > 0.0) || x.E - kinetic < -rounding) return false;
  Conservative<Dim> floored = x;
  floored.E = kinetic + rounding + vacuum_floor_fraction * kinetic;
  if (!is_physical(to_primitive(floored, gas))) return false;
  x = floored;
  return true;
}

/// \brief The fallback's arrays for a mesh of node_count nodes, with the boundary conditions
///        `patch_parameters(entry_patch(b))` of each boundary entry b (shared, not copied).
template <int Dim, class ExecSpace>
AdmissibilityFallback<Dim, ExecSpace> make_admissibility_fallback(
    Index node_count, const Kokkos::View<const int*, typename ExecSpace::memory_space>& entry_patch,
    const Kokkos::View<const BoundaryParameters<Dim>*, typename ExecSpace::memory_space>&
        patch_parameters) {
  AdmissibilityFallback<Dim, ExecSpace> f;
  f.entry_patch = entry_patch;
  f.patch_parameters = patch_parameters;
  f.status = decltype(f.status)("fallback::status", node_count);
  f.touched = decltype(f.touched)("fallback::touched", node_count);
  f.replaced = decltype(f.replaced)("fallback::replaced", node_count);
  f.affected = decltype(f.affected)("fallback::affected", node_count);
  f.kept = decltype(f.kept)("fallback::kept", node_count);
  return f;
}

/// \brief After update_stage(mesh, w, a, b, c, global_dt) found nodes that may not be
///        physical: replaces the fluxes of the failing nodes' edges, rebuilds their updates and
///        corrects their neighbours' (see the file comment; U0 is w.stage_start, U_s the state
///        of w.primitive; a, b, c and global_dt those of the stage). Nodes with a non-zero
///        `blanking` entry (classical Chimera holes and fringes; an empty View: none) are neither
///        checked nor corrected, as their residual is zero. w.residual gets the new residuals;
///        w.edge_flux and w.boundary_flux keep the stage's fluxes. With `persistent`, the nodes
///        redone in earlier persistent calls are redone again, and this call's are added to them
///        (see the file comment). Returns how many nodes had their edges replaced, and how many
///        of them got the vacuum floor.
template <int Dim, class ExecSpace>
FallbackCounts apply_admissibility_fallback(
    const mesh::DeviceMesh<Dim, ExecSpace>& mesh, const FlowWorkspace<Dim, ExecSpace>& w,
    const AdmissibilityFallback<Dim, ExecSpace>& fallback,
    const Kokkos::View<const int*, typename ExecSpace::memory_space>& blanking, const IdealGas& gas,
    double a, double b, double c, double global_dt, bool persistent = false) {
  constexpr int nvar = variable_count<Dim>;
  const auto u = w.conservative;
  const auto prim = w.primitive;
  const auto u0 = w.stage_start;
  const auto boundary_flux_view = w.boundary_flux;
  const auto boundary_normals = mesh.boundary_normals;
  const auto boundary_face_speeds = mesh.boundary_face_speeds;
  const auto node_boundary_offsets = mesh.node_boundary_offsets;
  const auto node_boundary_entries = mesh.node_boundary_entries;
  const auto entry_patch = fallback.entry_patch;
  const auto patch_parameters = fallback.patch_parameters;
  const bool from_start = b == 0.0;
  const auto residual = w.residual;
  const auto edge_flux = w.edge_flux;
  const auto dt_local = w.time_step;
  const auto volumes = mesh.dual_volumes;
  const auto edge_nodes = mesh.edge_nodes;
  const auto normals = mesh.edge_normals;
  const auto face_speeds = mesh.edge_face_speeds;
  const auto offsets = mesh.node_edge_offsets;
  const auto node_edges = mesh.node_edges;
  const auto status = fallback.status;
  const auto touched = fallback.touched;
  const auto replaced = fallback.replaced;
  const auto affected = fallback.affected;
  const auto kept = fallback.kept;
  const bool has_blanking = blanking.extent(0) > 0;
  const Index n = mesh.node_count;
  const auto computed = KOKKOS_LAMBDA(const Index i) { return !has_blanking || blanking(i) == 0; };
  // The state the replaced fluxes are evaluated at (see the file comment).
  const auto state = KOKKOS_LAMBDA(const Index i) {
    return from_start ? to_primitive(load_conservative<Dim>(u0, i), gas)
                      : load_primitive<Dim>(prim, i);
  };
  const auto fails = KOKKOS_LAMBDA(const Index i) {
    return status(i) == 0 && computed(i) &&
           ((persistent && kept(i) != 0) ||
            !is_physical(to_primitive(load_conservative<Dim>(u, i), gas)));
  };

  Index total = 0;
  Index floored = 0;
  Index affected_count = 0;
  for (int pass = 0; pass < fallback.max_passes; ++pass) {
    // The nodes failing anew: at the first pass any node, later only those the last pass touched.
    Index fresh = 0;
    const Index first = total;
    if (pass == 0) {
      Kokkos::parallel_scan(
          REDYN_LABEL("fallback::detect"), Kokkos::RangePolicy<ExecSpace>(0, n),
          KOKKOS_LAMBDA(const Index i, Index& slot, const bool final) {
            const bool failing = fails(i);
            if (final && failing) replaced(first + slot) = i;
            slot += failing ? 1 : 0;
          },
          fresh);
    } else {
      small_parallel_scan<ExecSpace>(
          REDYN_LABEL("fallback::detect_touched"), affected_count,
          KOKKOS_LAMBDA(const Index q, Index& slot, const bool final) {
            const Index i = affected(q);
            const bool failing = fails(i);
            if (final && failing) replaced(first + slot) = i;
            slot += failing ? 1 : 0;
          },
          fresh);
    }
    if (fresh == 0) break;
    total += fresh;
    small_parallel_for<ExecSpace>(
        REDYN_LABEL("fallback::mark"), fresh, KOKKOS_LAMBDA(const Index q) {
          const Index i = replaced(first + q);
          status(i) = 2;
          Kokkos::atomic_exchange(&touched(i), 1);
          for (Index p = offsets(i); p < offsets(i + 1); ++p) {
            const Index e = node_edges(p);
            const Index j = edge_nodes(e, 0) == i ? edge_nodes(e, 1) : edge_nodes(e, 0);
            Kokkos::atomic_exchange(&touched(j), 1);
          }
        });
    Kokkos::parallel_scan(
        REDYN_LABEL("fallback::list_affected"), Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i, Index& slot, const bool final) {
          const bool marked = touched(i) != 0;
          if (final && marked) {
            affected(slot) = i;
            touched(i) = 0;
          }
          slot += marked ? 1 : 0;
        },
        affected_count);
    // A failing node's update is rebuilt from the stage's input states and its new residual
    // (all its edges and boundary faces replaced). Correcting its stored update instead would
    // lose it to rounding where the stage's fluxes were large against the node's content: a
    // near-vacuum node next to dense gas (the wake of the NACA 0012 at Mach 20, density 1e-20
    // beside 3) had an update of round-off size from fluxes of 1e-3 that cancel. Its
    // neighbours are corrected by the change of their replaced edges; one that the correction
    // makes fail is rebuilt in the next pass. An edge is replaced in this pass when one node
    // fails now and neither failed before (a node that failed before had all its edges
    // replaced then).
    Index floored_now = 0;
    small_parallel_reduce<ExecSpace>(
        REDYN_LABEL("fallback::correct"), affected_count,
        KOKKOS_LAMBDA(const Index q, Index& floored_sum) {
          const Index i = affected(q);
          if (!computed(i)) return;
          const double dt = global_dt > 0.0 ? global_dt : dt_local(i);
          const double scale = c * dt / volumes(i);
          if (status(i) == 2) {
            // Its residual from scratch: the replaced fluxes of every edge and boundary face,
            // plus what the residual holds besides them (the fluxes a conservative Chimera
            // interface adds at its Coupled faces; elsewhere nothing, and not recomputed as a
            // difference, which would be rounding of the old fluxes).
            double sum[nvar] = {};
            double current[nvar] = {};  // the fluxes the residual holds now
            double gross_energy = 0.0;
            bool coupled = false;
            for (Index p = offsets(i); p < offsets(i + 1); ++p) {
              const Index e = node_edges(p);
              const Index from_node = edge_nodes(e, 0);
              const Index to_node = edge_nodes(e, 1);
              Vector<Dim> normal;
              for (int k = 0; k < Dim; ++k) normal[k] = normals(e, k);
              const Conservative<Dim> f =
                  HllcFlux{}(state(from_node), state(to_node), normal, gas, face_speeds(e));
              const double sign = from_node == i ? 1.0 : -1.0;
              accumulate(sum, f, sign);
              gross_energy += compat::abs(f.E);
              // The edge's flux in the residual now: replaced in an earlier pass when its other
              // node failed then.
              const Index j = from_node == i ? to_node : from_node;
              if (status(j) == 1) {
                accumulate(current, f, sign);
              } else {
                for (int v = 0; v < nvar; ++v) current[v] += sign * edge_flux(e, v);
              }
            }
            const Primitive<Dim> wi = state(i);
            for (Index p = node_boundary_offsets(i); p < node_boundary_offsets(i + 1); ++p) {
              const Index entry = node_boundary_entries(p);
              Vector<Dim> normal;
              for (int k = 0; k < Dim; ++k) normal[k] = boundary_normals(entry, k);
              const BoundaryParameters<Dim>& bc = patch_parameters(entry_patch(entry));
              const Conservative<Dim> f =
                  boundary_flux(bc, wi, normal, gas, boundary_face_speeds(entry));
              accumulate(sum, f, 1.0);
              gross_energy += compat::abs(f.E);
              for (int v = 0; v < nvar; ++v) current[v] += boundary_flux_view(entry, v);
              coupled = coupled || bc.kind == BoundaryKind::Coupled;
            }
            double start[nvar];
            for (int v = 0; v < nvar; ++v) start[v] = a * u0(i, v);
            if (b != 0.0) {
              accumulate(start, to_conservative(load_primitive<Dim>(prim, i), gas), b);
            }
            Conservative<Dim> x;
            double r[nvar];
            for (int v = 0; v < nvar; ++v) {
              r[v] = sum[v] + (coupled ? residual(i, v) - current[v] : 0.0);
              residual(i, v) = r[v];
            }
            x.rho = start[0] - scale * r[0];
            for (int k = 0; k < Dim; ++k) x.m[k] = start[1 + k] - scale * r[1 + k];
            x.E = start[nvar - 1] - scale * r[nvar - 1];
            if (floor_rounding_vacuum(x, compat::abs(start[nvar - 1]) + scale * gross_energy,
                                      gas)) {
              ++floored_sum;
            }
            store(u, i, x);
            return;
          }
          double change[nvar] = {};
          bool any = false;
          for (Index p = offsets(i); p < offsets(i + 1); ++p) {
            const Index e = node_edges(p);
            const Index from_node = edge_nodes(e, 0);
            const Index to_node = edge_nodes(e, 1);
            const int s_from = status(from_node);
            const int s_to = status(to_node);
            if (!((s_from == 2 || s_to == 2) && s_from != 1 && s_to != 1)) continue;
            Vector<Dim> normal;
            for (int k = 0; k < Dim; ++k) normal[k] = normals(e, k);
            const Conservative<Dim> f =
                HllcFlux{}(state(from_node), state(to_node), normal, gas, face_speeds(e));
            const double sign = from_node == i ? 1.0 : -1.0;
            // The difference first: the change, not the two fluxes, is what is summed.
            change[0] += sign * (f.rho - edge_flux(e, 0));
            for (int k = 0; k < Dim; ++k) change[1 + k] += sign * (f.m[k] - edge_flux(e, 1 + k));
            change[nvar - 1] += sign * (f.E - edge_flux(e, nvar - 1));
            any = true;
          }
          if (!any) return;
          for (int v = 0; v < nvar; ++v) {
            u(i, v) -= scale * change[v];
            residual(i, v) += change[v];
          }
        },
        Kokkos::Sum<Index>(floored_now));
    floored += floored_now;
    small_parallel_for<ExecSpace>(
        REDYN_LABEL("fallback::settle"), fresh,
        KOKKOS_LAMBDA(const Index q) { status(replaced(first + q)) = 1; });
  }
  small_parallel_for<ExecSpace>(
      REDYN_LABEL("fallback::reset"), total, KOKKOS_LAMBDA(const Index q) {
        status(replaced(q)) = 0;
        if (persistent) kept(replaced(q)) = 1;
      });
  return FallbackCounts{total, floored};
}

}  // namespace redyn::kernels
