# Mechanism 4 (docs/results/mechanisms/README.md, issue 28 item 5): the history map steering between classes.
# A 4 m wide lane of grass on the direct line, sand on both sides of it; two boggy patches in the lane that look
# like the grass around them (grass's look, the wet sandy loam of mech_lookalike: 32 % moisture, Wong 2008, 8 cm
# over the firm layer — the depth and the 0.45 friction have no published source, as in mech_lookalike: issue 29
# sweeps them), each spanning the lane's width, the second beyond the first. By vision the lane is the
# cheaper class (grass: high resistance, 67.0 for GA-Nav; sand: granular, 97.5), so a method that only looks keeps
# to it; eq. 3 raises every grass cell after the first bog is felt, which can turn a route onto the sand (a class
# the robot has not felt) — never round one bog inside the grass (docs/method.md "What the history map can steer").
# Fixed 2026-12-23 before any run; not to be tuned after seeing results.
name: mech_crossclass
description: a grass lane with two look-alike bogs on the direct line, sand on both sides
bounds: [-3, 24, -5, 5]
base: concrete
start: [0, 0, 0]
goal: [21, 0]
time_limit_s: 180
stuck_s: 10
patches:
  - {material: sand, rect: [2, 19, -5, 5], name: sand}
  - {material: grass, rect: [2, 19, -2, 2], name: grass-lane}
  - {material: grass, rect: [5, 8, -2, 2], name: bog-1,
     physics: {soil: sandy_loam_32, soil_depth: 0.08, friction: 0.45}}
  - {material: grass, rect: [12, 15, -2, 2], name: bog-2,
     physics: {soil: sandy_loam_32, soil_depth: 0.08, friction: 0.45}}
obstacles: []
