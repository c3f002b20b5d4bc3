other: 1
sim.gravity_m_s2: 9.80
