# camtool built-in catalogue "cf3": CF3-series parallel indexers (P) and oscillators (H).
#
# THESE RATINGS ARE ESTIMATES, NOT VENDOR DATA. Check any selection against the maker's
# catalogue, or give that catalogue to camtool instead (`catalogue: path/to/vendor.yaml`, same format).
#
# Provenance
# - Sizes and output-shaft inertia Ja: book Table 5-3, all three rows.
# - Centre distance: the size number in mm (65P = 65 mm), the series of book 3.5.
# - Rated output torque M_u at 50 index/min and B10 = 8000 h (book 3.5): estimated by
#   geometric similarity. Scaling every part of a cam and its rollers with the centre distance
#   c at the same Hertz contact stress scales the roller load with c^2 and its lever with c,
#   so M_u = K (c / 100 mm)^3. K = 300 N*m was calibrated so that the SI design torques of the
#   book's examples 1, 2 and 3 (5.12) select the book's sizes 130P, 105P and 130P: those three
#   selections bound K to 239..387 N*m, and 300 lies near the middle of that band.
#   The values below are K (c/100)^3 rounded to three significant digits.
# - Other index rates n: M_u(n) = M_u(50) (50/n)^0.3, the life rule of book 3.5 and Table 5-1
#   (life proportional to (C/P)^(10/3), i.e. torque to (revolutions)^-0.3), never above the
#   static limit.
# - Static torque limit M_s (starting torque, book 5.9): estimated as 2 M_u(50), a typical ratio
#   of static to dynamic capacity of rolling contacts.
# - Configurations and motion laws: the book's examples give msc with F = 1/3 (Cv 1.40,
#   Ca 6.62) for 120..180 deg, msc with F = 1/2 (Cv 1.27, Ca 8.01) for 300 deg, and the modified
#   sine for the oscillator (Cv 1.76, Ca 5.53). The bands below extend that pattern.
#
# Format: see docs/sizing.md, "Catalogue files".
series: CF3
title: CF3 parallel indexers and oscillators (camtool estimate)
estimated: true
rating:
  reference_rate_per_min: 50
  rate_exponent: 0.3
  rated_life_h: 8000
designation:
  indexer: "{series} {size}-{stops}-{angle}"
  oscillator: "{series} H{stroke}-{size}-{angle}"
sizes:
  - {size: 65P,  center_distance_mm: 65,  rated_torque_Nm: 82.4, static_torque_Nm: 165,
     output_inertia_kgm2: {indexer: 0.0003218, indexer_2_4_8: 0.0003473, oscillator: 0.0002158}}
  - {size: 80P,  center_distance_mm: 80,  rated_torque_Nm: 154,  static_torque_Nm: 307,
     output_inertia_kgm2: {indexer: 0.0011164, indexer_2_4_8: 0.0012007, oscillator: 0.0009123}}
  - {size: 105P, center_distance_mm: 105, rated_torque_Nm: 347,  static_torque_Nm: 695,
     output_inertia_kgm2: {indexer: 0.0038828, indexer_2_4_8: 0.0042222, oscillator: 0.00413}}
  - {size: 130P, center_distance_mm: 130, rated_torque_Nm: 659,  static_torque_Nm: 1320,
     output_inertia_kgm2: {indexer: 0.0134711, indexer_2_4_8: 0.0144756, oscillator: 0.0103496}}
  - {size: 165P, center_distance_mm: 165, rated_torque_Nm: 1350, static_torque_Nm: 2700,
     output_inertia_kgm2: {indexer: 0.0364932, indexer_2_4_8: 0.0395539, oscillator: 0.0345995}}
  - {size: 200P, center_distance_mm: 200, rated_torque_Nm: 2400, static_torque_Nm: 4800,
     output_inertia_kgm2: {indexer: 0.0909681, indexer_2_4_8: 0.0976193, oscillator: 0.0986003}}
  - {size: 250P, center_distance_mm: 250, rated_torque_Nm: 4690, static_torque_Nm: 9380,
     output_inertia_kgm2: {indexer: 0.2409218, indexer_2_4_8: 0.2580815, oscillator: 0.295065}}
  - {size: 315P, center_distance_mm: 315, rated_torque_Nm: 9380, static_torque_Nm: 18800,
     output_inertia_kgm2: {indexer: 1.0243406, indexer_2_4_8: 1.0777462, oscillator: 1.2272114}}
configurations:
  # Table 5-3 row 1: indexers; row 2: indexers with 2, 4 or 8 stops.
  - {kind: parallel, stops: [1, 3, 6], input_angles_deg: [90],
     motion: {law: modified_sine}, inertia: indexer}
  - {kind: parallel, stops: [1, 3, 6], input_angles_deg: [120, 150, 180, 210, 240],
     motion: {law: msc, F: 1/3}, inertia: indexer}
  - {kind: parallel, stops: [1, 3, 6], input_angles_deg: [270, 300, 330],
     motion: {law: msc, F: 1/2}, inertia: indexer}
  - {kind: parallel, stops: [2, 4, 8], input_angles_deg: [90],
     motion: {law: modified_sine}, inertia: indexer_2_4_8}
  - {kind: parallel, stops: [2, 4, 8], input_angles_deg: [120, 150, 180, 210, 240],
     motion: {law: msc, F: 1/3}, inertia: indexer_2_4_8}
  - {kind: parallel, stops: [2, 4, 8], input_angles_deg: [270, 300, 330],
     motion: {law: msc, F: 1/2}, inertia: indexer_2_4_8}
  # Table 5-3 row 3: oscillators, strokes 15, 20, 30, 45 deg.
  - {kind: oscillator, strokes_deg: [15, 20, 30, 45], input_angles_deg: [60, 90, 120, 150, 180],
     motion: {law: modified_sine}, inertia: oscillator}
