# Breath or steam on a cold pane, as a breath figure (Beysens): 20 mm/h of water condenses on the
# near side. 40 % of it is fog, film standing for the drops too small to simulate (the compositor
# blurs the view through it); 5 % nucleates new 0.02 uL drops on bare glass; the rest grows the
# drops, which coalesce towards ~55 % coverage. After the 40 s preroll the largest have reached
# the sliding size and run, sweeping up drops and fog in clear tracks.
time: { fps: 24, substeps: 4, preroll_s: 40 }
pane: { width_m: 0.3, height_m: 0.3, tilt_deg: 90, drops_side: near }
surface: { advancing_deg: 50, receding_deg: 25, aff: 5.0, roughness: 0.0, cell_mm: 3,
           heterogeneity: 0.15 }
rain: { rate_mm_h: 0, condensation_mm_h: 20, condensation_volume_ul: 0.02,
        condensation_nucleation: 0.05, condensation_fog: 0.4 }
environment: { humidity: 1.0, temperature_c: 8 }
retire: { min_volume_ul: 0.001 }
