# Chimera tests: common-surface overlap weights and eq. (1) coupling, sliding-interface fluxes,
# hole cutting, fringe layers, donor search and interpolation.
redyn_add_test(NAME test_chimera_interface SOURCES test_chimera_interface.cpp LABELS unit
  LINK redyn::chimera)
redyn_add_test(NAME test_chimera_overset SOURCES test_chimera_overset.cpp LABELS unit
  LINK redyn::chimera)
redyn_add_test(NAME test_shared_wall_loads SOURCES test_shared_wall_loads.cpp LABELS unit
  LINK redyn::chimera)
