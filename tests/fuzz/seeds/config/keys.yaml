seed: 7
pane:
  tilt_deg: 45
  drops_side: near
surface:
  receding_deg: 12.5
wind:
  velocity_m_s: [[0, [1, 2]], [10, [3, 4]]]
rain:
  rate_mm_h: [[0, 5], [48, 20]]
drops:
  - { volume_ul: 10, position_m: [0.05, 0.05] }
  - &d { volume_ul: 2, position_m: [0.1, 0.02] }
  - *d
