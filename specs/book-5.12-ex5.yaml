# Book 5.12, example 5: tilter on a horizontal axis, 2 stops.
name: book 5.12 example 5, horizontal-axis tilter
indexer:
  kind: parallel
  stops: 2
  input_angle_deg: 180
timing:
  index_time_s: 1
  dwell_time_s: 1
load:
  bodies:
    - {name: workpiece, shape: point, mass_kg: 80, radius_m: 0.275}                 # J1 = m R^2
    - {name: tilting arm, shape: plate, mass_kg: 50, length_m: 0.75, width_m: 0.1}  # J2 = m (a^2 + b^2)/12
    - {name: shaft, shape: disc, mass_kg: 40, diameter_m: 0.15}                     # J3 = m D^2/8
  external_index: {force_N: 78.5, radius_m: 0.275}
life_h: 8000
catalogue: cf3
reference:
  source: book 5.12 example 5
  printed: {J_T: 8.54, M_J: 17.75, M_D: 39.35, M_V: 39.35, M_e: 44.286, P_kW: 1.36}
  coefficients: {Cv: 1.4, Ca: 6.62, k: 0.79}
  size: 130P
  notes:
    - "M_L = F_L r_L = 21.5875 N*m is printed 21.6 and used so in M_D = 17.75 + 21.6 = 39.35, M_V and M_e"
