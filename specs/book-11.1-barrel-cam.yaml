# Book 11.1: the barrel (cylindrical) cam milled on an XK5040 vertical mill with an NC rotary
# table, programmed for the BK211 control (Table 11-1 nodes, Table 11-2 program).
#   camtool gcode specs/book-11.1-barrel-cam.yaml -o groove.bk --table nodes.csv
#   camtool profile specs/book-11.1-barrel-cam.yaml
name: book 11.1 barrel cam
cam:
  kind: barrel
  stops: 18                       # z = 18 rollers: tau_h = 20 deg
  index_angle_deg: 80             # phi0, the cam angle of the lift
  motion: {law: simple_harmonic}  # the book's "cosine acceleration" law
  roller_pitch_radius_mm: 158.366 # R0: the lift h0 = 2 R0 sin 10 deg = 55 mm
  center_distance_mm: 155.960     # R0 cos 10 deg: the rollers stand radial at the dwell, as Eq 11-1 takes them
  roller_radius_mm: 11            # the groove is 22 mm wide (22F8)
  roller_length_mm: 16
  outer_radius_mm: 75             # the cam's diameter 150 mm
  groove_depth_mm: 16
  effective_radius_mm: 67         # the roller's mid-length in the groove
machining:
  dialect: bk211
  cutter_diameter_mm: 22          # the finishing cutter, R_f = 11 mm
  cutter_radius_offset_mm: 0.02   # delta of the micro compensation (11.1.7 item 4)
  feed_mm_min: 60
  backlash_takeup_mm: {x: 5.37, rotary_deg: 2.0}
  barrel:
    # the book's method: X and the rotary table, the roller's arc corrected at the cam's diameter
    # (Eq 11-1). Its rollers stand radial at the dwell but 2.4 mm beside the cam axis at mid-index
    # (b2 cos tau - c), so its flanks are up to 0.38 mm off at the groove bottom (0.19 mm at R_c):
    # camtool gcode warns. A control with a Y axis cuts them exactly: dialect fanuc, axes xya.
    axes: xa
    groove_tolerance_mm: [0.020, 0.053]   # 22F8
    step_deg: 1
    linear_unit_mm: 0.01
    rotary_pulses_per_deg: 80
    chord_tolerance_mm: 0.02      # delta of the chord approximation of the guide arcs
    track_x_mm: -21.50            # the first dwell groove (C - D1)
    dwell_deg: 292                # C - D1 and F - G1 (Table 11-1: -68 -> -360 and -440 -> -732 deg)
    approach_mm: 20               # Q -> A1 (Table 11-2 N003: 2000 pulses less R_f)
    guide_arcs:
      radii_mm: [96, 44]          # entry R96 then R44; the exit mirrors them
      axial_mm: 36.13             # A1 at X +14.63 to C at X -21.50
      angle_deg: 68               # A1 at 0 deg to C at -68 deg
