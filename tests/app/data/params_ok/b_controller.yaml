# Fixture for config_test: nested mappings, flow lists, comments.
controller:
  stabilizer:
    k: 5
    damping_nms_rad: 300.0
    zmp_gains: [-1.41, -0.40, -0.18]
  pattern:
    com_height_m: 0.814
    mode: online
    label: "true"
