#pragma once
/// \file
/// \brief The residual of the Euler equations on the median dual, as a flat list of named
///        device steps (Trixi.jl's rhs! layout): primitives, [gradients, limiter], edge fluxes,
///        boundary fluxes, per-node gather. Deterministic: each flux is computed once into an
///        edge or boundary-entry array and every node sums its own entries in ascending order,
///        so no atomics are needed and every backend and thread count gives the same bits
///        (nalu-wind's edge assembly, made two-pass).

#include "kernels/boundary_flux.hpp"
#include "kernels/flow_workspace.hpp"
#include "kernels/reconstruction.hpp"
#include "kernels/simd_blocks.hpp"

#include <vector>

namespace redyn::kernels {

/// \brief The boundary condition of one patch: its entries [begin, end) of the device mesh's
///        boundary arrays and its parameters.
template <int Dim>
struct PatchCondition {
  Index begin = 0;
  Index end = 0;
  BoundaryParameters<Dim> parameters;
};

/// \brief W = W(U) at every node.
template <int Dim, class ExecSpace>
void compute_primitives(const FlowWorkspace<Dim, ExecSpace>& w, Index node_count,
                        const IdealGas& gas) {
  const auto u = w.conservative;
  const auto prim = w.primitive;
  Kokkos::parallel_for(
      REDYN_LABEL("kernels::primitives"), Kokkos::RangePolicy<ExecSpace>(0, node_count),
      KOKKOS_LAMBDA(const Index i) {
        store(prim, i, to_primitive(load_conservative<Dim>(u, i), gas));
      });
}

namespace detail {
/// compute_edge_fluxes() with the wave speeds (WaveSpeeds) and the edge-state form (Form, which
/// must be states.form()) as template parameters: the kernel's loop then has no branch on the
/// settings, which lets the host compiler vectorise it (kernels/simd_blocks.hpp).
template <bool WaveSpeeds, EdgeStateForm Form, int Dim, class ExecSpace, class Flux,
          class EdgeStates>
void launch_edge_fluxes(const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                        const FlowWorkspace<Dim, ExecSpace>& w, const Flux& flux,
                        const EdgeStates& states, const IdealGas& gas) {
  const auto edge_nodes = mesh.edge_nodes;
  const auto normals = mesh.edge_normals;
  const auto prim = w.primitive;
  const auto edge_flux = w.edge_flux;
  const auto wave_speed = w.edge_wave_speed;
  const auto face_speeds = mesh.edge_face_speeds;
  simd_parallel_for<ExecSpace>(
      REDYN_LABEL("kernels::edge_fluxes"), mesh.edge_count, KOKKOS_LAMBDA(const Index e) {
        const Index i = edge_nodes(e, 0);
        const Index j = edge_nodes(e, 1);
        Vector<Dim> n;
        for (int k = 0; k < Dim; ++k) n[k] = normals(e, k);
        // Node states loaded once, for the edge states and the wave speed.
        const Primitive<Dim> wi = load_primitive<Dim>(prim, i);
        const Primitive<Dim> wj = load_primitive<Dim>(prim, j);
        Primitive<Dim> left, right;
        states.template reconstruct_as<Form>(e, i, j, wi, wj, left, right);
        const double face_speed = face_speeds(e);
        store(edge_flux, e, flux(left, right, n, gas, face_speed));
        // Wave speed from the node states (not the reconstructed ones): the time step must not
        // depend on the limiter.
        if constexpr (WaveSpeeds) {
          double area2 = 0.0;
          for (int k = 0; k < Dim; ++k) area2 += n[k] * n[k];
          const double vn = 0.5 * (normal_velocity(wi, n) + normal_velocity(wj, n)) - face_speed;
          const double c = 0.5 * (gas.sound_speed(wi.rho, wi.p) + gas.sound_speed(wj.rho, wj.p));
          wave_speed(e) = compat::abs(vn) + c * compat::sqrt(area2);
        }
      });
}

template <EdgeStateForm Form, int Dim, class ExecSpace, class Flux, class EdgeStates>
void launch_edge_fluxes(const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                        const FlowWorkspace<Dim, ExecSpace>& w, const Flux& flux,
                        const EdgeStates& states, const IdealGas& gas, bool wave_speeds) {
  if (wave_speeds) {
    launch_edge_fluxes<true, Form>(mesh, w, flux, states, gas);
  } else {
    launch_edge_fluxes<false, Form>(mesh, w, flux, states, gas);
  }
}
}  // namespace detail

/// \brief Flux through every edge's dual face with the scheme `flux` and the edge states of
///        `states` (kernels::MusclEdgeStates::reconstruct_as, first or second order) through the
///        face moving with the mesh's edge_face_speeds (ALE), and (when `wave_speeds`) the
///        edge's wave speed |u.n - x_t.n| + c|n| for the time step.
template <int Dim, class ExecSpace, class Flux, class EdgeStates>
void compute_edge_fluxes(const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                         const FlowWorkspace<Dim, ExecSpace>& w, const Flux& flux,
                         const EdgeStates& states, const IdealGas& gas, bool wave_speeds = true) {
  switch (states.form()) {
    case EdgeStateForm::First:
      detail::launch_edge_fluxes<EdgeStateForm::First>(mesh, w, flux, states, gas, wave_speeds);
      return;
    case EdgeStateForm::Muscl:
      detail::launch_edge_fluxes<EdgeStateForm::Muscl>(mesh, w, flux, states, gas, wave_speeds);
      return;
    case EdgeStateForm::VanAlbada:
      detail::launch_edge_fluxes<EdgeStateForm::VanAlbada>(mesh, w, flux, states, gas, wave_speeds);
      return;
  }
}

/// \brief Outward flux through every boundary entry of each patch, by its condition, and (when
///        `wave_speeds`) its wave speed.
template <int Dim, class ExecSpace>
void compute_boundary_fluxes(const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                             const FlowWorkspace<Dim, ExecSpace>& w,
                             const std::vector<PatchCondition<Dim>>& patches, const IdealGas& gas,
                             bool wave_speeds = true) {
  const auto nodes = mesh.boundary_nodes;
  const auto normals = mesh.boundary_normals;
  const auto prim = w.primitive;
  const auto boundary_flux_view = w.boundary_flux;
  const auto wave_speed = w.boundary_wave_speed;
  const auto face_speeds = mesh.boundary_face_speeds;
  for (const PatchCondition<Dim>& patch : patches) {
    const BoundaryParameters<Dim> bc = patch.parameters;
    Kokkos::parallel_for(
        REDYN_LABEL("kernels::boundary_fluxes"),
        Kokkos::RangePolicy<ExecSpace>(patch.begin, patch.end), KOKKOS_LAMBDA(const Index b) {
          Vector<Dim> n;
          double area2 = 0.0;
          for (int k = 0; k < Dim; ++k) {
            n[k] = normals(b, k);
            area2 += n[k] * n[k];
          }
          const Primitive<Dim> wi = load_primitive<Dim>(prim, nodes(b));
          store(boundary_flux_view, b, boundary_flux(bc, wi, n, gas, face_speeds(b)));
          if (wave_speeds) {
            wave_speed(b) = compat::abs(normal_velocity(wi, n) - face_speeds(b)) +
                            gas.sound_speed(wi.rho, wi.p) * compat::sqrt(area2);
          }
        });
  }
}

/// \brief R_i = sum of the outgoing fluxes of node i's edges and boundary entries, and (when
///        `update_time_step`; the wave speeds are then read, else not) its local time step
///        dt_i = cfl V_i / sum of wave speeds.
template <int Dim, class ExecSpace>
void gather_residual(const mesh::DeviceMesh<Dim, ExecSpace>& mesh,
                     const FlowWorkspace<Dim, ExecSpace>& w, double cfl,
                     bool update_time_step = true) {
  constexpr int nvar = variable_count<Dim>;
  const auto edge_nodes = mesh.edge_nodes;
  const auto node_edge_offsets = mesh.node_edge_offsets;
  const auto node_edges = mesh.node_edges;
  const auto node_boundary_offsets = mesh.node_boundary_offsets;
  const auto node_boundary_entries = mesh.node_boundary_entries;
  const auto volumes = mesh.dual_volumes;
  const auto edge_flux = w.edge_flux;
  const auto boundary_flux_view = w.boundary_flux;
  const auto edge_speed = w.edge_wave_speed;
  const auto boundary_speed = w.boundary_wave_speed;
  const auto residual = w.residual;
  const auto time_step = w.time_step;
  Kokkos::parallel_for(
      REDYN_LABEL("kernels::gather_residual"), Kokkos::RangePolicy<ExecSpace>(0, mesh.node_count),
      KOKKOS_LAMBDA(const Index i) {
        double r[nvar] = {};
        double speed = 0.0;
        for (Index p = node_edge_offsets(i); p < node_edge_offsets(i + 1); ++p) {
          const Index e = node_edges(p);
          const double sign = edge_nodes(e, 0) == i ? 1.0 : -1.0;
          for (int v = 0; v < nvar; ++v) r[v] += sign * edge_flux(e, v);
          if (update_time_step) speed += edge_speed(e);
        }
        for (Index p = node_boundary_offsets(i); p < node_boundary_offsets(i + 1); ++p) {
          const Index b = node_boundary_entries(p);
          for (int v = 0; v < nvar; ++v) r[v] += boundary_flux_view(b, v);
          if (update_time_step) speed += boundary_speed(b);
        }
        for (int v = 0; v < nvar; ++v) residual(i, v) = r[v];
        if (update_time_step) time_step(i) = cfl * volumes(i) / speed;
      });
}

}  // namespace redyn::kernels
