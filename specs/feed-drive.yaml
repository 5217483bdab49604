# The X feed drive of the mill that cuts plate 1 of the 4-stop parallel indexer (the cam and
# machining sections of parallel-4stop-plate1.yaml), analysed as book chapter 6 does: a DC
# servo motor, a 2:1 gear pair and a 10 mm ball screw under a 150 kg table, the position loop
# closed on the motor's encoder. `camtool servo` reports the drive's models and errors, the
# matching checks of 6.5 and Table 6-1, and the contour error its following error leaves on the
# program's tightest arc.
name: feed drive of the plate-1 program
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
  dialect: fanuc
  tolerance_mm: 0.01
  fit: arc_spline
  cutter_diameter_mm: 16
  compensation: g41
  cut: outside
  feed_mm_min: 200
  spindle_rpm: 1200
  depth_mm: 10
  contour: {source: cam1}
  program_number: 1002
servo:
  motor: {inertia_kgm2: 0.0012, torque_constant_Nm_per_A: 0.6, resistance_ohm: 1.2, inductance_H: 0.004,
          rated_torque_Nm: 6, rated_speed_rpm: 2000}
  stages:
    - {kind: gear, ratio: 2, inertia_kgm2: 0.0002, stiffness_Nm_per_rad: 50000}
    - {kind: screw, lead_mm: 10, inertia_kgm2: 0.0008, stiffness_N_per_um: 300}
  table_mass_kg: 150
  guide_damping_N_s_per_m: 2000   # C_r of the guideways (Eq 6-15)
  friction_N: 150                 # f_c, solid friction of the guideways (Eq 6-24)
  friction_torque_Nm: 0.05        # T_c of the transmission at the motor shaft
  position_gain_1_s: 17           # k_s (Eq 6-40); Table 6-1's value for a DC servo
  velocity_loop: {amplifier_gain: 1000, tacho_V_s_per_rad: 0.005}
  loop: semi_closed
  encoder_resolution_um: 1
  working_band_rad_s: [0, 200]    # what the cutting excites
  required: [inertia_match, contour_error]
