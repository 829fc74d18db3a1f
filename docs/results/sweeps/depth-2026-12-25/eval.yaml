plan:
  methods:
  - inbuilt
  - amco
  - ganav
  - pronav
  scenarios:
  - /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.05.yaml
  - /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.1.yaml
  - /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.15.yaml
  - /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.2.yaml
  - /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.25.yaml
  - /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.35.yaml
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
    inbuilt:
      method.name: inbuilt
      method.use_reliability: false
      method.maps: []
      method.surface: false
      method.gait: trot
      method.obstacles: stereo
    amco: {}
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
    /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.05.yaml: ade7abed4b6c854b
    /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.1.yaml: 1ab5a74f3b8ab9e5
    /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.15.yaml: a283ca5482adead5
    /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.2.yaml: 98d2471955871358
    /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.25.yaml: 75923598753b029b
    /work/main/docs/results/sweeps/depth-2026-12-25/scenarios/mech_dusk@0.35.yaml: a53c035193bb112a
runs:
- started: '2026-12-25T10:18:52'
  executor: process
  workers: 2
  address: null
  to_run: 120
  skipped: 0
  software:
    commit: dae88da25448
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-25T10:27:41'
  wall_s: 529.19
  ran: 120
  errors: 0
  interrupted: false
