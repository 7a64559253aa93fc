#pragma once
// Shared set-up of the flow-solver tests on the generator's NACA 0012 O-grids.

#include "dynamics/flow_case.hpp"

namespace redyn::dynamics::test {

/// The flow case of an airfoil O-grid (patches `wall` and `farfield`): slip wall, far field,
/// the loads over the wall, second order; the tests add their own numerics and time settings.
inline FlowCase airfoil_flow_case(double mach, double alpha_deg) {
  FlowCase c;
  c.source = "test";
  c.freestream.mach = mach;
  c.freestream.alpha_deg = alpha_deg;
  c.boundaries["wall"].kind = BoundarySettings::Kind::SlipWall;
  c.boundaries["farfield"].kind = BoundarySettings::Kind::Farfield;
  c.loads.patches = {"wall"};
  c.numerics.order = 2;
  return c;
}

}  // namespace redyn::dynamics::test
