# A window that has seen weather: 45/15 degrees, patchy affinity, meandering runs that follow
# earlier trails.
time: { fps: 24, substeps: 8 }
pane: { width_m: 0.6, height_m: 0.4, tilt_deg: 90 }
surface: { advancing_deg: 45, receding_deg: 15, aff: 5.0, roughness: 0.05, cell_mm: 5,
           heterogeneity: 0.2 }
rain: { rate_mm_h: 20 }
wind: { air_m_s: [0, 0, 3] }  # a breeze onto the window: about half the rain reaches it
environment: { humidity: 0.75, temperature_c: 12 }
