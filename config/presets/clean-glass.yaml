# Clean float glass: water wets it well (small angles, little hysteresis); drops run early and
# leave thin, even films rather than beads.
time: { fps: 24, substeps: 8 }
pane: { width_m: 0.6, height_m: 0.4, tilt_deg: 90 }
surface: { advancing_deg: 30, receding_deg: 12, aff: 4.0, roughness: 0.0, cell_mm: 5,
           heterogeneity: 0.05 }
rain: { rate_mm_h: 18 }
wind: { air_m_s: [0, 0, 3] }  # a breeze onto the window: about half the rain reaches it
environment: { humidity: 0.7, temperature_c: 15 }
