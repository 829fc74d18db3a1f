sweep:
  scenario: mech_crossclass
  file: /work/main/configs/scenarios/mech_crossclass.yaml
  digest: cdca558b5a17bcb2
  params:
  - patches.bog-1.physics.soil_depth
  - patches.bog-2.physics.soil_depth
  values:
  - 0.02
  - 0.05
  - 0.08
  - 0.12
  - 0.16
  scenarios:
  - value: 0.02
    text: '0.02'
    name: mech_crossclass@0.02
    file: scenarios/mech_crossclass@0.02.yaml
  - value: 0.05
    text: '0.05'
    name: mech_crossclass@0.05
    file: scenarios/mech_crossclass@0.05.yaml
  - value: 0.08
    text: '0.08'
    name: mech_crossclass@0.08
    file: scenarios/mech_crossclass@0.08.yaml
  - value: 0.12
    text: '0.12'
    name: mech_crossclass@0.12
    file: scenarios/mech_crossclass@0.12.yaml
  - value: 0.16
    text: '0.16'
    name: mech_crossclass@0.16
    file: scenarios/mech_crossclass@0.16.yaml
