# Plate 1 of the 4-stop parallel indexer of parallel-4stop.yaml, milled on a FANUC control
# (book 11.2.2 (3): a list-curve cam fitted with G02/G03 arcs). The contour is the synthesised
# plate itself (docs/parallel.md); it is cut outside, climbing (G41), in two depth passes.
name: parallel indexer, 4 stops, plate 1
cam:
  kind: parallel
  stops: 4
  rollers_per_index: 2
  index_angle_deg: 180
  center_distance_mm: 100
  roller_pitch_radius_mm: 45
  roller_radius_mm: 8
  roller_width_mm: 10
  motion: {law: modified_sine}
  cam_rotation: ccw
machining:
  dialect: fanuc              # fanuc | bk211
  tolerance_mm: 0.01
  fit: arc_spline             # arc_spline (fewest G1 arcs) | biarc | lines (with compensation: none)
  cutter_diameter_mm: 16
  compensation: g41           # g41: climb | g42: conventional | none: program the tool-centre path
  cut: outside                # outside: disc cam | inside: pocket wall | groove: centre line, with groove_width_mm
  feed_mm_min: 200
  spindle_rpm: 1200
  depth_mm: 10
  depth_passes_mm: [6, 4]
  contour: {source: cam1}     # or points: [[x, y], ...], or start: [x, y] + elements: [...]
  program_number: 1002
  backlash_takeup_mm: {x: 2.0, y: 2.0}
