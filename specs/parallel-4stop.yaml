# A 4-stop one-turn parallel indexer (book 3.3.1, Fig 3-6 and 3-14; chapter 8.3):
# two conjugate plate cams, two rollers per index (Gm = 2), index over 180 deg of cam.
name: parallel indexer, 4 stops, one-turn type
cam:
  kind: parallel
  stops: 4                     # n
  rollers_per_index: 2         # Gm: the one-turn type
  index_angle_deg: 180         # theta_h
  center_distance_mm: 100      # c
  roller_pitch_radius_mm: 45   # l, l/c = 0.45 (Table 3-3: 0.40-0.51 for the modified sine)
  roller_radius_mm: 8
  roller_width_mm: 10
  motion: {law: modified_sine}
  cam_rotation: ccw
  chord_tolerance_mm: 0.001
  # the plates' bore and keyway on the drawing (camtool profile --dxf): a 30 mm bore with an
  # 8 x 3.3 mm keyway (a shaft key of 8 x 7), its centre line 90 deg from the phase mark
  hub: {bore_diameter_mm: 30, keyway_width_mm: 8, keyway_depth_mm: 3.3, keyway_angle_deg: 90}
