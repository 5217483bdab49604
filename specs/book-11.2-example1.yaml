# Book 11.2, example 1 (Fig 11-23, Table 11-3): a grooved plate cam whose groove centre line is
# made of tangent lines and arcs, milled with cutter compensation on a FANUC control. Circles: R150
# and R69 about (0, 0), R93 about (65, 17), R90 about (57, 12); fillets R72 (R150-R93) and R95
# (R90-R150); two tangent lines. The tangent points below are exact (camtool/fitting/circles.py,
# tests/test_gcode.py); Table 11-3 prints them to 0.001 mm.
# The centre line is the programmed path (11.2.2 (3) item 4); climbing (顺铣) runs it clockwise
# from P (150, 0), and one path cut twice, with G42 and then G41, makes the inner and the outer
# wall (Table 11-3 N008-N016, N019-N027). The book's cutter is 18 mm; it prints no groove width,
# so 24 mm is assumed here: the offset registers then hold 24/2 - 18/2 = 3 mm.
name: book 11.2 example 1, grooved line-arc plate cam
machining:
  dialect: fanuc
  tolerance_mm: 0.01
  fit: biarc
  cutter_diameter_mm: 18
  compensation: g41          # climb milling: clockwise, the inner wall with G42, the outer with G41
  cut: groove
  groove_width_mm: 24
  feed_mm_min: 200            # Table 11-3's F200
  spindle_rpm: 450            # 11.2 example 1: 235-450 r/min for cast iron
  depth_mm: 14
  depth_passes_mm: [8, 5, 1]
  program_number: 1001
  contour:
    start: [149.996840, 0.973620]
    elements:
      - {to: [122.564152, -56.043606], center: [77.998357, 0.506282], dir: cw}   # R72 fillet
      - {to: [54.839003, -75.443248], center: [65, 17], dir: cw}                 # R93
      - {to: [-7.538804, -68.586926]}                                           # tangent R93-R69
      - {to: [-37.600988, 57.854695], center: [0, 0], dir: cw}                   # R69
      - {to: [7.955233, 87.462645]}                                             # tangent R69-R90
      - {to: [102.733909, 89.513931], center: [57, 12], dir: cw}                 # R90
      - {to: [148.525165, 20.982738], center: [54.459227, 7.693670], dir: cw}    # R95 fillet
      - {to: [149.996840, 0.973620], center: [0, 0], dir: cw}                    # R150
