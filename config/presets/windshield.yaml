# A car windshield at 30 degrees, its coating worn (80/45 degrees), driving at about 75 km/h
# through 20 mm/h of rain in a 6 m/s crosswind. The camera frame's forward-and-level direction
# for a 30 degree pane with the water on the near face is (0, -cos 30, sin 30): the pane moves at
# 20.8 m/s along it. The glass meets the rain at speed (it catches about 2.5 times what a flat
# surface at rest would), and the air along it, half the car's speed at drop height, with the
# crosswind drives every bead above ~2.5 uL up and across: they run in diagonal streaks that
# leave wet tracks and gather at the top of the glass, among beads of every smaller size.
time: { fps: 24, substeps: 8 }
pane: { width_m: 1.4, height_m: 0.8, tilt_deg: 30, drops_side: near,
        velocity_m_s: [0, -18, 10.4] }
surface: { advancing_deg: 80, receding_deg: 45, aff: 2.5, roughness: 0.0, cell_mm: 8,
           heterogeneity: 0.05, friction_beta: 60, film_um: 6 }
rain: { rate_mm_h: 20 }
wind: { air_m_s: [6, 0, 0], boundary_factor: 0.5 }
environment: { humidity: 0.85, temperature_c: 10 }
