plan:
  methods:
  - amco
  - amco-no-reliability
  - ganav
  - pronav
  scenarios:
  - /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@1000.yaml
  - /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@200.yaml
  - /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@50.yaml
  - /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@20.yaml
  - /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@5.yaml
  - /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@1.yaml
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
    /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@1000.yaml: baadf27a37931beb
    /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@200.yaml: 31f178616fa42f58
    /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@50.yaml: 36e5710694bb2062
    /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@20.yaml: 045fe41910b25453
    /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@5.yaml: f197eff38038b3d9
    /work/main/docs/results/sweeps/light-2026-12-25/scenarios/mech_dusk_deep@1.yaml: dc3ef8df70da7029
runs:
- started: '2026-12-25T10:40:24'
  executor: process
  workers: 2
  address: null
  to_run: 120
  skipped: 0
  software:
    commit: a7711b981a96
    modified:
    - README.md
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-25T10:48:53'
  wall_s: 508.53
  ran: 120
  errors: 0
  interrupted: false
