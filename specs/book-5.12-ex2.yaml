# Book 5.12, example 2: index table driven through gears, i = 1/6.
# Six stations on the table are one index of a 1-stop indexer (S = S1 i = 1). The dwell (5 s)
# is far longer than the index (1 s): the motor stops in the dwell (book 5.2), hence start_stop.
name: book 5.12 example 2, gear-driven index table
indexer:
  kind: parallel
  stops: 1
  input_angle_deg: 300
timing:
  input: start_stop
  index_time_s: 1
  dwell_time_s: 5
load:
  ratio: 1/6                   # i: the table turns once per 6 output turns
  bodies:
    # J1: the book computes m (De^2 - Di^2) i^2/8 = 1.01; the ring is m (De^2 + Di^2)/8 (Table 5-2)
    - {name: table, shape: ring, mass_kg: 173, outer_diameter_m: 1.5, inner_diameter_m: 0.75, side: driven}
    - {name: stations, shape: point, mass_kg: 30, radius_m: 0.65, count: 6, side: driven}    # J2 = S1 m R^2 i^2
    - {name: driven gear, shape: thin_ring, mass_kg: 87, radius_m: 0.5, side: driven}        # J3 = m Rc^2 i^2, Rc radius of gyration
    - {name: drive gear, shape: disc, mass_kg: 10, diameter_m: 0.17}                         # J4 = m Dr^2/8 (printed "Dr = 0.17 kg")
  friction: {normal_force_N: 432, radius_m: 0.45, mu: 0.03}
  external_dwell: {force_N: 100, radius_m: 0.65}
life_h: 16000
catalogue: cf3
reference:
  source: book 5.12 example 2
  printed: {J_T: 3.77, M_J: 18.96, M_D: 19.93, M_e: 17.8, P_kW: 0.91}
  coefficients: {Cv: 1.27, Ca: 8.01, k: 0.86}
  size: 105P
  notes:
    - "J3 = m Rc^2 i^2 = 0.604 kg*m^2 is printed 0.06; the printed total 3.77 uses 0.604"
    - "M_V is not printed"
