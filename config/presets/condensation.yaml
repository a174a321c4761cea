# Breath on a cold pane: many tiny drops condense on the near side, grow by merging and, once
# heavy enough, run down and clear tracks through the fog.
time: { fps: 24, substeps: 4, preroll_s: 20 }
pane: { width_m: 0.3, height_m: 0.3, tilt_deg: 90, drops_side: near }
surface: { advancing_deg: 55, receding_deg: 20, aff: 5.0, roughness: 0.0, cell_mm: 3,
           heterogeneity: 0.15 }
rain: { rate_mm_h: 0, condensation_mm_h: 2.0, condensation_volume_ul: 0.05 }
environment: { humidity: 1.0, temperature_c: 8 }
retire: { min_volume_ul: 0.001 }
