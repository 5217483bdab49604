# A 6-stop barrel (cylindrical) cam indexer with a single groove (book 3.3.2-3.3.4):
#   camtool profile specs/barrel-6stop.yaml --dxf groove.dxf --csv groove.csv --plot groove.png
# Frames (Fig 3-23): the cam axis is x; the turret axis is parallel to z through (0, -c, 0).
name: barrel cam, 6 stops
cam:
  kind: barrel
  stops: 6                    # n: tau_h = 60 deg (Eq 3-8)
  threads: 1                  # Gm: 6 rollers (Eq 3-9)
  index_angle_deg: 150        # theta_h: the turret indexes while the cam turns 150 deg, and dwells for 210
  center_distance_mm: 80      # c, cam axis to turret axis
  roller_pitch_radius_mm: 80  # b2 = R_r, turret axis to the roller axes
  roller_radius_mm: 10        # b6: the groove is 20 mm wide
  roller_length_mm: 16
  effective_radius_mm: 64     # R_c, at the roller's mid-length: kp = 0.5 (Eq 3-10)
  motion: {law: modified_sine}
  hand: right
  pressure_angle_limit_deg: 50
