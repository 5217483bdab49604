# Book 5.12, example 6: vertical oscillator, stroke H = 45 deg over 60 deg of cam.
# A linear stroke c = 250 mm on an arm R = c / (2 sin(H/2)) = 0.32664 m; cycle 0.4/0.8/0.4/0.8 s.
name: book 5.12 example 6, vertical oscillator
indexer:
  kind: oscillator
  stroke_deg: 45               # H
  rise_angle_deg: 60           # T_A = 360 t1 / T_t
timing:
  index_time_s: 0.4            # t1, forward stroke
  input_speed_rpm: 25          # n_e = 60 / T_t
load:
  bodies:
    - {name: line and workpiece, shape: point, mass_kg: 91, radius_m: 0.32664}   # J1 = m1 R^2
    - {name: link, shape: point, mass_kg: 7, radius_m: 0.32664}                  # J2 = m2 R^2
    # J3 = m3 R^2/4: the book lumps the arm's mass at mid-length (a uniform arm would be m R^2/3)
    - {name: swing arm, shape: point, mass_kg: 9, radius_m: 0.16332}
  external_index: {force_N: 99, radius_m: 0.32664}
  external_dwell: {force_N: 99, radius_m: 0.32664}
life_h: 16000
catalogue: cf3
reference:
  source: book 5.12 example 6
  printed: {J_T: 10.696, M_J: 29.038, M_D: 61.375, M_V: 75.49, M_e: 64.2, P_kW: 1.65}
  coefficients: {Cv: 1.76, Ca: 5.53, k: 0.75}
  size: 130P
  notes:
    - "M_F is printed 29.038, a repeat of M_J; no friction is given and the printed M_D uses M_F = 0"
    - "the printed M_e = 64.2 corresponds to Cv = 1.75; with 1.76 the book's formula gives 64.5"
