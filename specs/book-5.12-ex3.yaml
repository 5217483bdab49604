# Book 5.12, example 3: horizontal chain conveyor.
# S1 = z1 pc / c = 60 x 12.7 / 254 = 3 stops; conveyed masses move at the sprocket pitch radius.
name: book 5.12 example 3, horizontal chain conveyor
indexer:
  kind: parallel
  stops: 3
  input_angle_deg: 120
timing:
  index_time_s: 0.28
  dwell_time_s: 0.56
load:
  bodies:
    - {name: conveyed parts, shape: point, mass_kg: 80, radius_m: 0.121}                  # J1 = m D1^2/4
    - {name: chain and attachments, shape: point, mass_kg: 45, radius_m: 0.121}           # J2 = m D1^2/4
    - {name: drive sprockets, shape: disc, mass_kg: 6, diameter_m: 0.242, count: 2}       # J3 = Nc m D^2/8
    - {name: idler sprockets, shape: disc, mass_kg: 6, diameter_m: 0.242, count: 2}       # J4 (printed "D2 = 0.242 mm")
  friction: {normal_force_N: 125, radius_m: 0.121, mu: 0.1}
life_h: 12000
catalogue: cf3
reference:
  source: book 5.12 example 3
  printed: {J_T: 2.006, M_J: 35.458, M_D: 36.971, M_V: 41.78, M_e: 30.32, P_kW: 2.21}
  coefficients: {Cv: 1.4, Ca: 6.62, k: 0.79}
  size: 130P
  notes:
    - "index rate 71.43 /min, printed 71; the book's P uses n_e = 71 r/min"
