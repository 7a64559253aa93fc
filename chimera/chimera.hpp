#pragma once
/// \file
/// \brief Everything the flow integration needs from the Chimera layer (docs/chimera.md):
///        common-surface interfaces (overlap weights, eq. (1) coupling, conservative sliding
///        fluxes) and classical overlapping assemblies (hole cut, fringes, donors,
///        interpolation).

#include "chimera/chimera_report.hpp"
#include "chimera/common_surface_interface.hpp"
#include "chimera/interface_coupling.hpp"
#include "chimera/overset_assembly.hpp"
#include "chimera/partner_weights.hpp"
#include "chimera/shared_wall_loads.hpp"
#include "chimera/sliding_interface_flux.hpp"
