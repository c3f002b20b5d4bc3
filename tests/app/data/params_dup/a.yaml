sim:
  gravity_m_s2: 9.81
