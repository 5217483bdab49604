# The groove of the 6-stop barrel cam of specs/barrel-6stop.yaml cut exactly on a 4-axis mill:
# X along the cam axis, Y across it and the cam on A, the cutter (the roller's diameter) on the
# roller's axis (Eq 3-13, 3-14; docs/barrel.md):
#   camtool gcode specs/barrel-6stop-groove.yaml -o groove.ngc --table nodes.csv
# The rollers stand 10.7 mm beside the cam axis at the dwell (b2 cos 30 deg - c), so the book's
# X-A program (axes: xa) would leave its flanks millimetres off; camtool gcode measures both.
name: barrel cam groove, 6 stops
cam:
  kind: barrel
  stops: 6
  threads: 1
  index_angle_deg: 150
  center_distance_mm: 80
  roller_pitch_radius_mm: 80
  roller_radius_mm: 10
  roller_length_mm: 16
  effective_radius_mm: 64
  motion: {law: modified_sine}
  hand: right
machining:
  dialect: fanuc
  cutter_diameter_mm: 20          # the roller's diameter
  feed_mm_min: 150
  spindle_rpm: 1500
  tolerance_mm: 0.01              # the straight X-Y-A blocks within 0.008 mm of the roller's axis
  backlash_takeup_mm: {x: 2.0, rotary_deg: 1.0}
  barrel:
    axes: xya
    groove_tolerance_mm: [0.0, 0.021]   # 20H7
    dwell_deg: 210                # the dwell grooves either side of the index
