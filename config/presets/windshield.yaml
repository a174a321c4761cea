# A coated windshield at 30 degrees on a moving car: the air stream drives drops up and across
# the glass against gravity.
time: { fps: 24, substeps: 8 }
pane: { width_m: 1.4, height_m: 0.8, tilt_deg: 30, drops_side: near }
surface: { advancing_deg: 100, receding_deg: 75, aff: 2.5, roughness: 0.0, cell_mm: 8,
           heterogeneity: 0.05, friction_beta: 60, film_um: 2 }
rain: { rate_mm_h: 15 }
wind: { vector_m_s: [2, 12] }
environment: { humidity: 0.85, temperature_c: 10 }
