# amco eval sweep: /work/main/configs/scenarios/mech_crossclass.yaml with patches.bog-1.physics.soil_depth, patches.bog-2.physics.soil_depth = 0.05
name: mech_crossclass@0.05
description: a grass lane with two look-alike bogs on the direct line, sand on both sides
bounds: [-3, 24, -5, 5]
base: concrete
start: [0, 0, 0]
goal: [21, 0]
time_limit_s: 180
stuck_s: 10
patches:
- material: sand
  rect: [2, 19, -5, 5]
  name: sand
- material: grass
  rect: [2, 19, -2, 2]
  name: grass-lane
- material: grass
  rect: [5, 8, -2, 2]
  name: bog-1
  physics: {soil: sandy_loam_32, soil_depth: 0.05, friction: 0.45}
- material: grass
  rect: [12, 15, -2, 2]
  name: bog-2
  physics: {soil: sandy_loam_32, soil_depth: 0.05, friction: 0.45}
obstacles: []
