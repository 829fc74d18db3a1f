# The ground and light of mech_dusk with the deep-mud patch's firm layer 25 cm down instead of 9: a patch that a
# walking A1 does not get across (tools/probe_terrain.py --trunk, seeds 0-1: trot, crawl and amble all fall
# within 1-2 m of entering mud 25 cm deep; docs/scenarios.md "What the law predicts in deep mud"), with
# concrete round it. The base of issue 29's light sweep (docs/results/sweeps/light/): there crossing is a
# failure, not a cost, so success can tell a method that routes round it from one that does not.
# Fixed 2026-12-23 before any run, its depth from the method-free probe; not to be tuned after seeing results.
name: mech_dusk_deep
description: mech_dusk with a deep-mud patch the robot does not get across (firm layer 25 cm down)
bounds: [-3, 20, -5, 5]
base: concrete
start: [0, 0, 0]
goal: [16, 0]
time_limit_s: 120
stuck_s: 10
lighting:
  profile: [[0, 10000], [4, 20], [16, 20]]
patches:
  - {material: mud, rect: [8, 11, -2, 2], name: deep-mud, physics: {soil_depth: 0.25, drag: 150.0, friction: 0.35}}
obstacles: []
