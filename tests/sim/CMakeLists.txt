# Cohesion: linear (EDEM V1) and capillary bridges.
graintwin_add_test(test_sim_cohesion
  SOURCES test_cohesion.cpp
  LIBS graintwin::sim)

# Clumped-sphere particles.
graintwin_add_test(test_sim_clumps
  SOURCES test_clumps.cpp
  LIBS graintwin::sim)
