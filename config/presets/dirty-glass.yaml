# Grimy glass: strong pinning, large hysteresis and sticky patches; drops grow big before they
# go, stop and start, and leave beaded trails.
time: { fps: 24, substeps: 8 }
pane: { width_m: 0.6, height_m: 0.4, tilt_deg: 90 }
surface: { advancing_deg: 65, receding_deg: 20, aff: 8.0, roughness: 0.15, cell_mm: 5,
           heterogeneity: 0.35, meander: 0.45 }
rain: { rate_mm_h: 20 }
wind: { air_m_s: [0, 0, 3] }  # a breeze onto the window: about half the rain reaches it
environment: { humidity: 0.7, temperature_c: 12 }
