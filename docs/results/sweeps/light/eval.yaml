plan:
  methods:
  - amco
  - amco-no-reliability
  - ganav
  - pronav
  scenarios:
  - /work/runs/sweep-light/scenarios/mech_dusk_deep@1000.yaml
  - /work/runs/sweep-light/scenarios/mech_dusk_deep@200.yaml
  - /work/runs/sweep-light/scenarios/mech_dusk_deep@50.yaml
  - /work/runs/sweep-light/scenarios/mech_dusk_deep@20.yaml
  - /work/runs/sweep-light/scenarios/mech_dusk_deep@5.yaml
  - /work/runs/sweep-light/scenarios/mech_dusk_deep@1.yaml
  seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  overrides: []
  config_files: []
  quick: false
  track_every: 5
  confidence: 0.95
inputs:
  methods:
    amco: {}
    amco-no-reliability:
      method.name: amco-no-reliability
      method.use_reliability: false
    ganav:
      method.name: ganav
      method.use_reliability: false
      method.maps:
      - general
      method.gait: trot
    pronav:
      method.name: pronav
      method.use_reliability: false
      method.maps: []
      method.surface: false
      method.gait: pca
  scenarios:
    /work/runs/sweep-light/scenarios/mech_dusk_deep@1000.yaml: baadf27a37931beb
    /work/runs/sweep-light/scenarios/mech_dusk_deep@200.yaml: 31f178616fa42f58
    /work/runs/sweep-light/scenarios/mech_dusk_deep@50.yaml: 36e5710694bb2062
    /work/runs/sweep-light/scenarios/mech_dusk_deep@20.yaml: 045fe41910b25453
    /work/runs/sweep-light/scenarios/mech_dusk_deep@5.yaml: f197eff38038b3d9
    /work/runs/sweep-light/scenarios/mech_dusk_deep@1.yaml: dc3ef8df70da7029
runs:
- started: '2026-12-23T18:10:57'
  executor: process
  workers: 2
  address: null
  to_run: 120
  skipped: 0
  software:
    commit: null
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-23T18:58:00'
  wall_s: 2823.12
  ran: 120
  errors: 0
  interrupted: false
- started: '2026-12-23T19:08:27'
  executor: process
  workers: 2
  address: null
  to_run: 0
  skipped: 120
  software:
    commit: 061dc8fb39b0
    modified:
    - amco_cli/evaluation/figures.py
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-23T19:08:28'
  wall_s: 0.0
  ran: 0
  errors: 0
  interrupted: false
