# Book 5.12, example 1: rotary index table on a CF3 parallel indexer. Inputs as printed; camtool
# computes in SI (docs/sizing.md explains every difference).
name: book 5.12 example 1, rotary index table   # required, free text

indexer:                       # what the indexer must do (book 5.1)
  kind: parallel               # parallel | barrel | roller_gear | oscillator
  stops: 6                     # S, stations per output turn; an oscillator gives stroke_deg and rise_angle_deg
  input_angle_deg: 150         # beta = 360 t1 / (t1 + t2), the input angle of one index, < 360
  # motion: optional, any law of `camtool laws` with its parameters, e.g. {law: msc, F: 0.3333};
  # here it comes from the catalogue: CF3 ...P-6-150 is msc F = 1/3 (Cv 1.40, Ca 6.62)
  # size: optional, fix a catalogue size instead of selecting one

timing:                        # index_time_s + dwell_time_s, or input_speed_rpm, or index_rate_per_min
  index_time_s: 0.21           # t1
  dwell_time_s: 0.29           # t2, "about 0.29 s"; checked against the index angle (Eq 5-1): 150 deg makes it 0.294 s
  # input: continuous (default), or start_stop: the motor stops in the dwell, which is then free

load:                          # what the output drives (book 5.1-5.8, Table 5-2)
  ratio: 1                     # i = speed of the driven member / speed of the output; 1/6 is allowed
  bodies:                      # each: shape, its dimensions in m and kg, count (1), side: output | driven
    - {name: table, shape: disc, mass_kg: 31, diameter_m: 0.5}                  # J1 = m D^2/8
    - {name: fixtures, shape: point, mass_kg: 1, radius_m: 0.2, count: 6}       # J2 = S m R^2
    - {name: parts, shape: point, mass_kg: 3, radius_m: 0.2, count: 6}          # J3 = S m R^2
  friction: {normal_force_N: 55, radius_m: 0.1, mu: 0.03}
  external_index: {force_N: 0, radius_m: 0}      # tangential force during the index
  external_dwell: {force_N: 70, radius_m: 0.2}   # tangential force during the dwell

life_h: 16000                  # required life (Table 5-1)
catalogue: cf3                   # built-in catalogue (estimated ratings), or a path to a vendor catalogue YAML

reference:                     # optional: where the spec comes from and what the source prints
  source: book 5.12 example 1
  printed: {J_T: 1.929, M_J: 30.308, M_D: 30.473, M_V: 37.5, M_e: 19.32, P_kW: 1.19}
  coefficients: {Cv: 1.40, Ca: 6.62, k: 0.63}
  size: 130P
  notes:
    - "index rate beta/(6 t1) = 119.05 /min, printed 120 (rounded); the book's P uses n_e = 60 r/min, exact 59.5"
