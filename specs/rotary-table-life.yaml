# Life of the rotary table of book 5.12 example 1 on a CF3 130P-6-150 indexer (book chapter 4).
# The load and timing are example 1's; the follower, bearing and oil data are typical values for
# this size, for illustration: replace them with the data sheets of your parts.
name: rotary table, follower and bearing life
indexer:
  kind: parallel
  stops: 6
  input_angle_deg: 150
timing:
  index_time_s: 0.21
  dwell_time_s: 0.294
load:
  bodies:
    - {name: table, shape: disc, mass_kg: 31, diameter_m: 0.5}
    - {name: fixtures, shape: point, mass_kg: 1, radius_m: 0.2, count: 6}
    - {name: parts, shape: point, mass_kg: 3, radius_m: 0.2, count: 6}
  friction: {normal_force_N: 55, radius_m: 0.1, mu: 0.03}
  external_dwell: {force_N: 70, radius_m: 0.2}
life_h: 16000
catalogue: cf3
life:
  reliability_pct: 95
  material: air_melted
  oil: {viscosity_40C_cSt: 68, viscosity_100C_cSt: 8.7}   # ISO VG 68 mineral oil
  operating_temperature_C: 50
  hardness_HRC: 60
  clearance: {a4: 1.2}            # the book's value with a backlash-adjusted reducer (4.4.6)
  follower:
    pitch_radius_mm: 58           # l, roller pitch radius of the turret
    pressure_angle_deg: 30        # largest pressure angle of the loaded flank
  contact:
    roller_radius_mm: 13
    cam_radius_mm: 40             # smallest convex curvature radius of the loaded flank
    length_mm: 14
  components:
    - {name: cam follower, kind: roller, dynamic_rating_N: 21000, speed_rpm: 300}
    - {name: output bearing, kind: tapered_roller, dynamic_rating_N: 60000, equivalent_load_N: 4000, speed_rpm: 20}
    - {name: input bearing, kind: ball, dynamic_rating_N: 14000, equivalent_load_N: 900, speed_rpm: 59.5}
