# The thesis's tropical rainforest (22.1): warm heavy rain behind a pane whose affinity runs in
# a diagonal gradient from dark grey (sticky, top left) to white (slick, bottom right).
time: { fps: 24, substeps: 8, preroll_s: 4 }
pane: { width_m: 0.8, height_m: 0.45, tilt_deg: 90 }
surface: { advancing_deg: 50, receding_deg: 20, aff: 5.0, roughness: 0.05, cell_mm: 5,
           affinity_gradient: diagonal, gradient_codes: [64, 255], heterogeneity: 0.1 }
rain: { rate_mm_h: 50, start: row, start_count: 60, start_volume_ul: [4, 12] }
wind: { air_m_s: [0, 0, 3] }  # a breeze onto the window: about half the rain reaches it
environment: { humidity: 0.9, temperature_c: 28 }
