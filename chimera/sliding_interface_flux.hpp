#pragma once
/// \file
/// \brief Conservative sliding-interface coupling (beyond the seed paper): instead of merging
///        states by eq. (1), the two grids exchange numerical fluxes through the sub-faces of
///        the common refinement of their boundary dual faces (interface_overlap.hpp), as in
///        Rai's conservative patched-grid interfaces (Rai 1986, doi:10.1016/0021-9991(86)90119-6)
///        and the mortar-type face splitting of Farhat & Lesoinne. The flux of sub-face s between
///        side-A entry i and side-B entry j,
///            F_s = flux(q_i, q_j, n_s, gas, face_speed_s),
///        n_s the sub-face area vector out of grid A, is added to node i's residual and
///        subtracted from node j's, so sum over both grids of the interface contributions is
///        zero to round-off whatever the overlap. Per-node sums are gathers over the entry's
///        sub-face list in a fixed order (deterministic, no atomics). The residual convention is
///        the solver's: R_i = sum of fluxes out of dual cell i (kernels/flow_residual.hpp).

#include "chimera/common_surface_interface.hpp"
#include "kernels/flow_workspace.hpp"
#include "kernels/gas.hpp"
#include "kernels/small_kernels.hpp"

#include <array>

namespace redyn::chimera {

/// \brief Normal speeds of the sub-faces (area-weighted, n_s . v(x_s)) for a rigid motion
///        v(x) = velocity + omega x (x - centre) (omega a scalar about z in 2-D).
struct RigidFaceMotion {
  double velocity[3] = {0.0, 0.0, 0.0};
  double omega[3] = {0.0, 0.0, 0.0};
  double centre[3] = {0.0, 0.0, 0.0};
};

/// \brief Fills `face_speed(s)` (size >= sub-face count) with n_s . v(centroid_s).
template <int Dim, class ExecSpace, class SpeedView>
void compute_sub_face_speeds(const CommonSurfaceInterface<Dim, ExecSpace>& c,
                             const RigidFaceMotion& motion, const SpeedView& face_speed) {
  const auto o = compat::untracked_copy(c.overlap);
  const RigidFaceMotion m = motion;
  kernels::small_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::sub_face_speeds"), o.sub_face_count, KOKKOS_LAMBDA(const Index s) {
        double r[3] = {0.0, 0.0, 0.0}, v[3];
        for (int k = 0; k < Dim; ++k) {
          r[k] = o.sub_centroid(s, k) - m.centre[k];
        }
        v[0] = m.velocity[0] + m.omega[1] * r[2] - m.omega[2] * r[1];
        v[1] = m.velocity[1] + m.omega[2] * r[0] - m.omega[0] * r[2];
        v[2] = m.velocity[2] + m.omega[0] * r[1] - m.omega[1] * r[0];
        double speed = 0.0;
        for (int k = 0; k < Dim; ++k) {
          speed += o.sub_area_vector(s, k) * v[k];
        }
        face_speed(s) = speed;
      });
}

namespace detail {
/// F_s of every sub-face into c.sub_flux, for a moving (face speeds read) or fixed surface: a
/// template parameter, so that the loop has no branch and vectorises on the host
/// (kernels/simd_blocks.hpp).
template <bool Moving, int Dim, class ExecSpace, class PrimitiveView, class Flux, class SpeedView>
void launch_sub_face_fluxes(const CommonSurfaceInterface<Dim, ExecSpace>& c,
                            const PrimitiveView& prim_a, const PrimitiveView& prim_b,
                            const Flux& flux, const kernels::IdealGas& gas,
                            const SpeedView& face_speed) {
  const auto a = compat::untracked_copy(c.side_a);
  const auto b = compat::untracked_copy(c.side_b);
  const auto o = compat::untracked_copy(c.overlap);
  const auto f = c.sub_flux;
  const kernels::IdealGas g = gas;
  kernels::small_simd_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::sub_face_flux"), o.sub_face_count, KOKKOS_LAMBDA(const Index s) {
        const Index ni = a.entry_nodes(o.sub_entry_a(s));
        const Index nj = b.entry_nodes(o.sub_entry_b(s));
        kernels::Primitive<Dim> ql, qr;
        kernels::Vector<Dim> n;
        ql.rho = prim_a(ni, 0);
        qr.rho = prim_b(nj, 0);
        for (int k = 0; k < Dim; ++k) {
          ql.u[k] = prim_a(ni, 1 + k);
          qr.u[k] = prim_b(nj, 1 + k);
          n[k] = o.sub_area_vector(s, k);
        }
        ql.p = prim_a(ni, Dim + 1);
        qr.p = prim_b(nj, Dim + 1);
        double speed = 0.0;
        if constexpr (Moving) {
          speed = face_speed(s);
        }
        const kernels::Conservative<Dim> fs = flux(ql, qr, n, g, speed);
        f(s, 0) = fs.rho;
        for (int k = 0; k < Dim; ++k) {
          f(s, 1 + k) = fs.m[k];
        }
        f(s, Dim + 1) = fs.E;
      });
}

/// F_s of every sub-face into c.sub_flux (see add_sliding_interface_fluxes).
template <int Dim, class ExecSpace, class PrimitiveView, class Flux, class SpeedView>
void compute_sub_face_fluxes(const CommonSurfaceInterface<Dim, ExecSpace>& c,
                             const PrimitiveView& prim_a, const PrimitiveView& prim_b,
                             const Flux& flux, const kernels::IdealGas& gas,
                             const SpeedView& face_speed) {
  if (face_speed.extent(0) > 0) {
    launch_sub_face_fluxes<true>(c, prim_a, prim_b, flux, gas, face_speed);
  } else {
    launch_sub_face_fluxes<false>(c, prim_a, prim_b, flux, gas, face_speed);
  }
}

/// Interface entry e (side A for e < na, else side-B entry e - na): its sub-face fluxes, summed
/// over its list in order, added to (side A) or subtracted from (side B) its node's residual.
template <int Dim, class Side, class Overlap, class FluxView, class ResidualView>
KOKKOS_INLINE_FUNCTION void gather_entry_sub_face_fluxes(const Side& a, const Side& b,
                                                         const Overlap& o, const FluxView& f,
                                                         const Index na, const Index e,
                                                         const ResidualView& residual_a,
                                                         const ResidualView& residual_b) {
  constexpr int nvar = Dim + 2;
  double r[nvar] = {};
  if (e < na) {
    for (Index s = o.entry_offsets_a(e); s < o.entry_offsets_a(e + 1); ++s) {
      for (int k = 0; k < nvar; ++k) {
        r[k] += f(s, k);
      }
    }
    for (int k = 0; k < nvar; ++k) {
      residual_a(a.entry_nodes(e), k) += r[k];
    }
  } else {
    const Index j = e - na;
    for (Index t = o.entry_offsets_b(j); t < o.entry_offsets_b(j + 1); ++t) {
      for (int k = 0; k < nvar; ++k) {
        r[k] += f(o.by_b(t), k);
      }
    }
    for (int k = 0; k < nvar; ++k) {
      residual_b(b.entry_nodes(j), k) -= r[k];
    }
  }
}
}  // namespace detail

/// \brief Adds the sub-face fluxes of the interface to the residuals of both grids:
///        residual_a(i) += sum F_s, residual_b(j) -= sum F_s. `prim_a`, `prim_b`: primitive
///        variables (rho, u.., p) per node, Views (nodes, Dim+2); `flux` a Riemann solver
///        functor of kernels/riemann (RoeFlux, HllcFlux, AusmPlusUpFlux, ...); `face_speed` a
///        View of sub-face normal speeds (compute_sub_face_speeds) or an empty View for a
///        fixed surface. The overlap must be current.
template <int Dim, class ExecSpace, class PrimitiveView, class ResidualView, class Flux,
          class SpeedView>
void add_sliding_interface_fluxes(const CommonSurfaceInterface<Dim, ExecSpace>& c,
                                  const PrimitiveView& prim_a, const PrimitiveView& prim_b,
                                  const Flux& flux, const kernels::IdealGas& gas,
                                  const SpeedView& face_speed, const ResidualView& residual_a,
                                  const ResidualView& residual_b) {
  compat::ScopedRegion region(REDYN_LABEL("chimera::sliding_interface_fluxes"));
  detail::compute_sub_face_fluxes(c, prim_a, prim_b, flux, gas, face_speed);
  const auto a = compat::untracked_copy(c.side_a);
  const auto b = compat::untracked_copy(c.side_b);
  const auto o = compat::untracked_copy(c.overlap);
  const auto f = c.sub_flux;
  const Index na = a.entry_count;
  kernels::small_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::sliding_interface_gather"), na + b.entry_count,
      KOKKOS_LAMBDA(const Index e) {
        detail::gather_entry_sub_face_fluxes<Dim>(a, b, o, f, na, e, residual_a, residual_b);
      });
}

/// \brief Normal motion of one interface side for add_interface_closure_fluxes(): `moving`
///        false for a fixed side, else the rigid motion of that side's grid.
struct SideMotion {
  bool moving = false;
  RigidFaceMotion motion;
};

namespace detail {
/// Swept normal speed n_p . v(c_p) of piece p of an interface side for a rigid motion (the
/// velocity is linear in x, so its centroid value is the piece's mean).
template <int Dim, class Side>
KOKKOS_INLINE_FUNCTION double piece_normal_speed(const Side& side, const Index p,
                                                 const RigidFaceMotion& m) {
  double r[3] = {0.0, 0.0, 0.0}, v[3];
  for (int k = 0; k < Dim; ++k) {
    r[k] = side.piece_centroid(p, k) - m.centre[k];
  }
  v[0] = m.velocity[0] + m.omega[1] * r[2] - m.omega[2] * r[1];
  v[1] = m.velocity[1] + m.omega[2] * r[0] - m.omega[0] * r[2];
  v[2] = m.velocity[2] + m.omega[0] * r[1] - m.omega[1] * r[0];
  double speed = 0.0;
  for (int k = 0; k < Dim; ++k) {
    speed += side.piece_area_vector(p, k) * v[k];
  }
  return speed;
}

/// The closure flux of one interface entry (see add_interface_closure_fluxes): a functor, so
/// that the closure kernel and the fused kernel of add_conservative_interface_fluxes() apply
/// the same code.
template <int Dim, class ExecSpace, class PrimitiveView, class SpeedView, class ResidualView>
struct EntryClosureFlux {
  static constexpr int nvar = Dim + 2;
  InterfaceSide<Dim, ExecSpace> a, b;
  InterfaceOverlap<Dim, ExecSpace> o;
  PrimitiveView prim_a, prim_b;
  SpeedView face_speed;
  bool moving = false;
  kernels::IdealGas g;
  SideMotion ma, mb;
  Index na = 0;
  /// Each entry's closure flux (the coupled-state work arrays, unused by this coupling), for
  /// the conservation defect.
  Kokkos::View<double*[nvar], typename ExecSpace::memory_space> closure_a, closure_b;
  ResidualView residual_a, residual_b;

  EntryClosureFlux(const CommonSurfaceInterface<Dim, ExecSpace>& c, const PrimitiveView& qa,
                   const PrimitiveView& qb, const kernels::IdealGas& gas, const SpeedView& speeds,
                   const SideMotion& motion_a, const SideMotion& motion_b, const ResidualView& ra,
                   const ResidualView& rb)
      : a(c.side_a),
        b(c.side_b),
        o(c.overlap),
        prim_a(qa),
        prim_b(qb),
        face_speed(speeds),
        moving(speeds.extent(0) > 0),
        g(gas),
        ma(motion_a),
        mb(motion_b),
        na(c.side_a.entry_count),
        closure_a(c.state_a),
        closure_b(c.state_b),
        residual_a(ra),
        residual_b(rb) {}

  /// Entry e: side A for e < na, else side-B entry e - na.
  KOKKOS_INLINE_FUNCTION void operator()(const Index e) const {
    const bool on_a = e < na;
    const Index j = on_a ? e : e - na;
    const auto& side = on_a ? a : b;
    const SideMotion& sm = on_a ? ma : mb;
    kernels::Vector<Dim> m;
    for (int k = 0; k < Dim; ++k) m[k] = 0.0;
    double w = 0.0;
    for (Index p = side.entry_piece_offsets(j); p < side.entry_piece_offsets(j + 1); ++p) {
      for (int k = 0; k < Dim; ++k) m[k] += side.piece_area_vector(p, k);
      if (sm.moving) w += piece_normal_speed<Dim>(side, p, sm.motion);
    }
    // Sub-face area vectors point out of grid A: subtract them on side A, add on side B.
    const double sign = on_a ? -1.0 : 1.0;
    const Index begin = on_a ? o.entry_offsets_a(j) : o.entry_offsets_b(j);
    const Index end = on_a ? o.entry_offsets_a(j + 1) : o.entry_offsets_b(j + 1);
    for (Index t = begin; t < end; ++t) {
      const Index s = on_a ? t : o.by_b(t);
      for (int k = 0; k < Dim; ++k) m[k] += sign * o.sub_area_vector(s, k);
      if (moving) w += sign * face_speed(s);
    }
    const Index node = on_a ? a.entry_nodes(j) : b.entry_nodes(j);
    const kernels::Conservative<Dim> f =
        kernels::euler_flux(kernels::load_primitive<Dim>(on_a ? prim_a : prim_b, node), m, g, w);
    double flux[nvar];
    flux[0] = f.rho;
    for (int k = 0; k < Dim; ++k) flux[1 + k] = f.m[k];
    flux[Dim + 1] = f.E;
    for (int k = 0; k < nvar; ++k) {
      if (on_a) {
        closure_a(j, k) = flux[k];
        residual_a(node, k) += flux[k];
      } else {
        closure_b(j, k) = flux[k];
        residual_b(node, k) += flux[k];
      }
    }
  }
};

/// The deterministic sum over both sides of the closure fluxes of the last closure kernel.
template <int Dim, class ExecSpace>
std::array<double, Dim + 2> closure_total(const CommonSurfaceInterface<Dim, ExecSpace>& c) {
  constexpr int nvar = Dim + 2;
  const auto closure_a = c.state_a;
  const auto closure_b = c.state_b;
  const Index na = c.side_a.entry_count;
  return c.totals(
      "chimera::interface_closure_total", 0, na + c.side_b.entry_count,
      KOKKOS_LAMBDA(const Index e, double(&out)[nvar]) {
        for (int k = 0; k < nvar; ++k) out[k] += e < na ? closure_a(e, k) : closure_b(e - na, k);
      });
}
}  // namespace detail

/// \brief Closure of the conservative interface where the sub-faces do not close a node's
///        control volume. The sub-faces are measured in side A's tangent planes, so for a
///        covered side-A entry i, sum_s n_s = n_a(i) exactly; for a side-B entry j on a curved
///        surface with non-matching points, -sum_s n_s differs from n_b(j) by a vector of
///        O(h/R) relative size (its length by O((h/R)^2), its direction by O(h/R)), and an entry
///        partly beyond the other side's end is only partly covered. A uniform state then has a
///        non-zero residual there: the interface breaks free-stream preservation (the geometric
///        conservation law). This adds, per entry, the exact flux of the entry's own state
///        through the part of its boundary face that the sub-faces miss:
///            side A: R_i += F(q_i; n_a(i) - sum_s n_s, w_a(i) - sum_s v_s),
///            side B: R_j += F(q_j; n_b(j) + sum_s n_s, w_b(j) + sum_s v_s),
///        F(q; m, w) = F(q).m - w q (kernels::euler_flux), n the entry's outward area vector,
///        w its swept normal speed (sum over its pieces of n_p . v(c_p) for the side's rigid
///        motion; 0 if fixed), v_s the sub-face speeds of add_sliding_interface_fluxes(). For a
///        uniform state the interface then adds exactly what the entries' own boundary faces
///        would, so every node's residual vanishes. The cost is conservation: the two sides' added
///        fluxes do not cancel; their sum, sum F(q_e; m_e, w_e), is zero for a uniform state (on
///        a closed surface sum_e m_e = 0) and of size (variation of F along the surface) x m,
///        i.e. O(h/R) x the flux variation, else. Uncovered parts act as extrapolation outflow.
///        Returns the sum over both sides of the added fluxes (the conservation defect rate;
///        zeros without the reduction if `measure` is false).
template <int Dim, class ExecSpace, class PrimitiveView, class ResidualView, class SpeedView>
std::array<double, Dim + 2> add_interface_closure_fluxes(
    const CommonSurfaceInterface<Dim, ExecSpace>& c, const PrimitiveView& prim_a,
    const PrimitiveView& prim_b, const kernels::IdealGas& gas, const SpeedView& face_speed,
    const SideMotion& motion_a, const SideMotion& motion_b, const ResidualView& residual_a,
    const ResidualView& residual_b, bool measure = true) {
  compat::ScopedRegion region(REDYN_LABEL("chimera::interface_closure_fluxes"));
  const detail::EntryClosureFlux<Dim, ExecSpace, PrimitiveView, SpeedView, ResidualView> closure(
      c, prim_a, prim_b, gas, face_speed, motion_a, motion_b, residual_a, residual_b);
  kernels::small_parallel_for<ExecSpace>(REDYN_LABEL("chimera::interface_closure"),
                                         c.side_a.entry_count + c.side_b.entry_count, closure);
  if (!measure) return {};
  return detail::closure_total(c);
}

/// \brief The conservative coupling's whole residual contribution of a stage:
///        add_sliding_interface_fluxes() followed by add_interface_closure_fluxes(), with the
///        sub-face gather and the closure of each entry in one kernel (a launch fewer per
///        stage). Every node gets the same two additions in the same order as from the two
///        calls (an entry's node is on one side only), so the residuals are the same bits.
///        Returns what add_interface_closure_fluxes() returns.
template <int Dim, class ExecSpace, class PrimitiveView, class ResidualView, class Flux,
          class SpeedView>
std::array<double, Dim + 2> add_conservative_interface_fluxes(
    const CommonSurfaceInterface<Dim, ExecSpace>& c, const PrimitiveView& prim_a,
    const PrimitiveView& prim_b, const Flux& flux, const kernels::IdealGas& gas,
    const SpeedView& face_speed, const SideMotion& motion_a, const SideMotion& motion_b,
    const ResidualView& residual_a, const ResidualView& residual_b, bool measure = true) {
  compat::ScopedRegion region(REDYN_LABEL("chimera::conservative_interface_fluxes"));
  detail::compute_sub_face_fluxes(c, prim_a, prim_b, flux, gas, face_speed);
  const auto a = compat::untracked_copy(c.side_a);
  const auto b = compat::untracked_copy(c.side_b);
  const auto o = compat::untracked_copy(c.overlap);
  const auto f = c.sub_flux;
  const Index na = a.entry_count;
  const detail::EntryClosureFlux<Dim, ExecSpace, PrimitiveView, SpeedView, ResidualView> closure(
      c, prim_a, prim_b, gas, face_speed, motion_a, motion_b, residual_a, residual_b);
  kernels::small_parallel_for<ExecSpace>(
      REDYN_LABEL("chimera::interface_gather_closure"), na + b.entry_count,
      KOKKOS_LAMBDA(const Index e) {
        detail::gather_entry_sub_face_fluxes<Dim>(a, b, o, f, na, e, residual_a, residual_b);
        closure(e);
      });
  if (!measure) return {};
  return detail::closure_total(c);
}

}  // namespace redyn::chimera
