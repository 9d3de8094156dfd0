# A 30° incline rising towards +x through the origin, mu 0.7 (tan 30° = 0.577 < 0.7: a robot
# standing on it with its weight shared by all feet is held by static friction).
surfaces:
  - type: incline
    name: slope
    angle_deg: 30
    uphill_azimuth_deg: 0
    point: [0, 0, 0]
    mu: 0.7
