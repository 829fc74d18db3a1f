# amco eval sweep: /work/main/configs/scenarios/mech_dusk.yaml with patches.deep-mud.physics.soil_depth = 0.1
name: mech_dusk@0.1
description: concrete; the light falls to dusk and a deep-mud patch lies on the direct line in the dark
bounds: [-3, 20, -5, 5]
base: concrete
start: [0, 0, 0]
goal: [16, 0]
time_limit_s: 120
stuck_s: 10
lighting:
  profile:
  - [0, 10000]
  - [4, 20]
  - [16, 20]
patches:
- material: mud
  rect: [8, 11, -2, 2]
  name: deep-mud
  physics: {soil_depth: 0.1, drag: 150.0, friction: 0.35}
obstacles: []
