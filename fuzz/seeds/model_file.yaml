model:
  file: ../../data/models/lynx.yaml
  interpolate: true
trajectory: {kind: side_step, duration: 12}
constraint: {heading_deg: 0}
