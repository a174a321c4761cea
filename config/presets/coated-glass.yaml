# Hydrophobic coating (rain repellent): round beads at ~105/80 degrees that roll off fast and
# leave almost nothing behind.
time: { fps: 24, substeps: 8 }
pane: { width_m: 0.6, height_m: 0.4, tilt_deg: 90 }
surface: { advancing_deg: 105, receding_deg: 80, aff: 2.0, roughness: 0.0, cell_mm: 5,
           heterogeneity: 0.05, friction_beta: 60, film_um: 1 }
rain: { rate_mm_h: 28 }
wind: { air_m_s: [0, 0, 3] }  # a breeze onto the window: about half the rain reaches it
environment: { humidity: 0.8, temperature_c: 15 }
