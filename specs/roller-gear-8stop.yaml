# An 8-stop roller-gear (globoidal) cam indexer with a single rib (book 3.3.5-3.3.6):
#   camtool profile specs/roller-gear-8stop.yaml --json
# Frames (Fig 3-27): the cam axis is x; the turret axis is z through (0, -c1, 0); the rollers
# stand radially on the turret.
name: roller-gear cam, 8 stops
cam:
  kind: roller_gear
  stops: 8                    # n: tau_h = 45 deg (Eq 3-32)
  threads: 1                  # Gm: 8 rollers
  index_angle_deg: 120        # theta_h: the turret indexes while the cam turns 120 deg, and dwells for 240
  center_distance_mm: 130     # c1, cam axis to turret axis
  roller_pitch_radius_mm: 65  # l, turret axis to the rollers' pitch points: l/c1 = 0.5 (Eq 3-30: 33.4 deg)
  roller_radius_mm: 12        # b6
  roller_length_mm: 14        # centred on the pitch point: the rollers span 58 .. 72 mm from the turret axis
  motion: {law: modified_sine}
  hand: right
  pressure_angle_limit_deg: 50
# The cam generated on a 4-axis machine, the cutter playing the roller (docs/roller-gear.md):
#   camtool gcode specs/roller-gear-8stop.yaml
machining:
  dialect: fanuc
  cutter_diameter_mm: 24      # the rollers' diameter: one pass cuts both flanks
  feed_mm_min: 300
  spindle_rpm: 800
  program_number: 15
  tolerance_mm: 0.01          # the cut on the pitch surface, and the flanks it leaves
  backlash_takeup_mm: {rotary_deg: 0.5}   # A
  takeup_b_deg: 0.5
  roller_gear:
    node_step: chord
    a_pulses_per_deg: 1000
    b_pulses_per_deg: 1000
