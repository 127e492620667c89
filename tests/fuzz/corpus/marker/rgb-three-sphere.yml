name: rgb-three-sphere
spheres:
  - color: red
    diameter_mm: 40
    center_mm: [-60, 0, 0]
  - color: green
    diameter_mm: 40
    center_mm: [0, -60, -20]
  - color: blue
    diameter_mm: 40
    center_mm: [60, 0, 0]
colors:
  red: {hue_deg: [340, 20], sat_min: 0.35, val_min: 0.15}
  green: {hue_deg: [80, 160], sat_min: 0.35, val_min: 0.15}
  blue: {hue_deg: [190, 260], sat_min: 0.35, val_min: 0.15}
