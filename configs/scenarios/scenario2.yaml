# Paper §V-E scenario 2: concrete, then a densely vegetated region; a concrete strip runs along
# one side of the vegetation.
name: scenario2
description: concrete then dense vegetation, with a concrete strip along its left side
bounds: [-3, 20, -5, 6]
base: concrete
start: [0, 0, 0]
goal: [16, 1.5]
time_limit_s: 120
stuck_s: 10
patches:
  - {material: bush, rect: [5, 13, -5, 3.5], name: dense-vegetation}
  - {material: grass, rect: [13, 20, -5, 3.5], name: grass}
  - {material: bush, rect: [8, 10, 3.5, 4.25], name: bush-spill}
obstacles:
  - {kind: tree, at: [6.5, -3.5]}
  - {kind: tree, at: [10.5, -1.5]}
  - {kind: bush, at: [12.0, 2.0]}
  - {kind: pole, at: [4.0, 4.5]}
