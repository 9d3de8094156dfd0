# The 30° incline of terrain_slope30.yaml with mu 0.3 (< tan 30° = 0.577): nothing can stand on
# it, a standing robot slides down with a = g (sin 30° − 0.3 cos 30°) = 2.36 m/s².
surfaces:
  - type: incline
    name: slope
    angle_deg: 30
    uphill_azimuth_deg: 0
    point: [0, 0, 0]
    mu: 0.3
