# The V-groove of Focchi et al.'s experiment: two 50° walls, mu 0.7, along +x, long enough for a
# 2.5 m walk with every foot inside.
#
# Geometry the paper does not give (shared/reference/hyq/FACTS.md §8.2), chosen here:
# - bottom_width 0.30 m: HyQ's nominal stance puts the foot centres at y = ±0.323 m (FACTS §5.1),
#   0.173 m (horizontally) beyond each bottom edge, so every foot stands on a wall, not on the
#   bottom, with room for a ±0.1 m foothold error. On 50° walls a foot of radius 0.02175 m then
#   touches at ≈0.23 m above the bottom and the base stands ≈0.24 m higher than on flat ground.
# - wall_height 0.6 m: well above those footholds (the walls end at y = ±0.65 m).
# - start_x −0.6 m: a robot standing at the origin has its hind feet (x = −0.37 m) 0.23 m
#   inside the groove's entry; length 3.8 m: the groove ends at x = 3.2 m, so after 2.5 m of CoM
#   travel the front feet (0.37 m ahead, plus a 0.15 m step) are still 0.18 m inside.
surfaces:
  - type: vgroove
    name: groove
    length: 3.8
    start_x: -0.6
    centre_y: 0.0
    bottom_height: 0.0
    bottom_width: 0.30
    bottom_mu: 0.7
    wall_height: 0.6
    left_wall: {angle_deg: 50, mu: 0.7}
    right_wall: {angle_deg: 50, mu: 0.7}
