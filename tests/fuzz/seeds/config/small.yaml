seed: 1
pane: { width_m: 0.16, height_m: 0.09 }
