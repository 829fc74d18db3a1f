# amco eval sweep: /work/main/configs/scenarios/mech_dusk_deep.yaml with lighting.profile.1.1, lighting.profile.2.1 = 1
name: mech_dusk_deep@1
description: mech_dusk with a deep-mud patch the robot does not get across (firm layer 25 cm down)
bounds: [-3, 20, -5, 5]
base: concrete
start: [0, 0, 0]
goal: [16, 0]
time_limit_s: 120
stuck_s: 10
lighting:
  profile:
  - [0, 10000]
  - [4, 1]
  - [16, 1]
patches:
- material: mud
  rect: [8, 11, -2, 2]
  name: deep-mud
  physics: {soil_depth: 0.25, drag: 150.0, friction: 0.35}
obstacles: []
