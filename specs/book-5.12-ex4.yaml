# Book 5.12, example 4: vertical chain conveyor driven through gears, i = 1/3.
# S1 = z1 pc i / c = 1 stop; the dwell (4 s) is independent of the index (1 s): start_stop.
name: book 5.12 example 4, gear-driven vertical conveyor
indexer:
  kind: parallel
  stops: 1
  input_angle_deg: 300
timing:
  input: start_stop
  index_time_s: 1
  dwell_time_s: 4
load:
  ratio: 1/3
  bodies:
    - {name: conveyed parts, shape: point, mass_kg: 160, radius_m: 0.2425, side: driven}      # J1 = m D1^2 i^2/4
    - {name: chain and attachments, shape: point, mass_kg: 82, radius_m: 0.2425, side: driven} # J2
    - {name: drive sprocket, shape: disc, mass_kg: 46, diameter_m: 0.485, side: driven}       # J3 = m D1^2 i^2/8
    - {name: idler sprocket, shape: disc, mass_kg: 46, diameter_m: 0.485, side: driven}       # J4
    - {name: driven gear, shape: disc, mass_kg: 28, diameter_m: 0.3, side: driven}            # J5 = m D3^2 i^2/8
    - {name: drive gear, shape: disc, mass_kg: 4, diameter_m: 0.1}                            # J6 = m D4^2/8
  external_index: {force_N: 157, radius_m: 0.254}
  external_dwell: {force_N: 157, radius_m: 0.254}
life_h: 16000
catalogue: cf3
reference:
  source: book 5.12 example 4
  printed: {J_T: 1.922, M_J: 9.668, M_D: 22.961, M_V: 28.24, M_e: 28.631, P_kW: 1.47}
  coefficients: {Cv: 1.27, Ca: 8.01, k: 0.86}
  size: 130P
  notes:
    - "M_e is printed \"28631 N*m\": 28.631"
    - "the designation is printed CF3...P-1-30: P-1-300"
