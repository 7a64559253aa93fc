#pragma once
/// \file
/// \brief Polar lattice generators (2-D): a disc with a square core and an annulus, both of
///        quadrilaterals, whose circles carry the same points so that a disc grid and an
///        annulus grid meet on a common circle (a rotating inner grid for common-surface
///        Chimera) and a disc with polar outer rings is node for node the union of the two.

#include "mesh/zone.hpp"

namespace redyn::mesh {

/// \brief Disc of `radius` about the origin, optionally continued by polar rings to
///        `outer_radius`.
///
/// Core: a square [-a, a]^2, a = core * radius / sqrt(2) (its corners at `core` times the
/// radius), of (surface_cells / 4)^2 quadrilaterals. Its perimeter points, counter-clockwise
/// from (a, 0), are joined to the circle points (radius cos t_i, radius sin t_i),
/// t_i = 2 pi i / surface_cells, by `rings` layers of linear blending (layer k at k / rings of
/// the way). With outer_rings > 0, polar layers at r_k = radius + (outer_radius - radius) k /
/// outer_rings follow, each with the circle's angles. Patch `farfield`: the outermost circle.
struct DiscParameters {
  double radius = 1.0;     ///< [m]
  int surface_cells = 64;  ///< points on every circle; a multiple of 8, >= 8
  int rings = 8;           ///< blending layers from the core to the circle, >= 1
  double core = 0.5;       ///< core corner radius over `radius`, in (0, 0.9]
  double outer_radius = 0.0;
  int outer_rings = 0;  ///< 0: the disc ends at `radius`
};

/// \brief The disc; throws MeshError("disc", ...) for inconsistent parameters.
Zone generate_disc(const DiscParameters& parameters);

/// \brief Annulus inner_radius < r < outer_radius about the origin: `rings` polar layers at
///        r_k = inner_radius + (outer_radius - inner_radius) k / rings, each with the angles
///        t_i = 2 pi i / surface_cells (the points of generate_disc's circles, bit for bit).
///        Patches `inner` and `outer`.
struct AnnulusParameters {
  double inner_radius = 0.5;  ///< [m]
  double outer_radius = 1.0;  ///< [m]
  int surface_cells = 64;     ///< points on every circle, >= 3
  int rings = 8;              ///< >= 1
};

/// \brief The annulus; throws MeshError("annulus", ...) for inconsistent parameters.
Zone generate_annulus(const AnnulusParameters& parameters);

}  // namespace redyn::mesh
