sweep:
  scenario: mech_dusk_deep
  file: /work/main/configs/scenarios/mech_dusk_deep.yaml
  digest: 417649c4962e407c
  params:
  - lighting.profile.1.1
  - lighting.profile.2.1
  values:
  - 1000
  - 200
  - 50
  - 20
  - 5
  - 1
  scenarios:
  - value: 1000
    text: '1000'
    name: mech_dusk_deep@1000
    file: scenarios/mech_dusk_deep@1000.yaml
  - value: 200
    text: '200'
    name: mech_dusk_deep@200
    file: scenarios/mech_dusk_deep@200.yaml
  - value: 50
    text: '50'
    name: mech_dusk_deep@50
    file: scenarios/mech_dusk_deep@50.yaml
  - value: 20
    text: '20'
    name: mech_dusk_deep@20
    file: scenarios/mech_dusk_deep@20.yaml
  - value: 5
    text: '5'
    name: mech_dusk_deep@5
    file: scenarios/mech_dusk_deep@5.yaml
  - value: 1
    text: '1'
    name: mech_dusk_deep@1
    file: scenarios/mech_dusk_deep@1.yaml
