sweep:
  scenario: mech_dusk
  file: /work/main/configs/scenarios/mech_dusk.yaml
  digest: a0f503f71a3ee583
  params:
  - patches.deep-mud.physics.soil_depth
  values:
  - 0.05
  - 0.1
  - 0.15
  - 0.2
  - 0.25
  - 0.35
  scenarios:
  - value: 0.05
    text: '0.05'
    name: mech_dusk@0.05
    file: scenarios/mech_dusk@0.05.yaml
  - value: 0.1
    text: '0.1'
    name: mech_dusk@0.1
    file: scenarios/mech_dusk@0.1.yaml
  - value: 0.15
    text: '0.15'
    name: mech_dusk@0.15
    file: scenarios/mech_dusk@0.15.yaml
  - value: 0.2
    text: '0.2'
    name: mech_dusk@0.2
    file: scenarios/mech_dusk@0.2.yaml
  - value: 0.25
    text: '0.25'
    name: mech_dusk@0.25
    file: scenarios/mech_dusk@0.25.yaml
  - value: 0.35
    text: '0.35'
    name: mech_dusk@0.35
    file: scenarios/mech_dusk@0.35.yaml
