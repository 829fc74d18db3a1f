plan:
  methods:
  - amco
  - amco-no-history
  - ganav
  - pronav
  scenarios:
  - /work/main/docs/results/sweeps/lookalike-2026-12-25/scenarios/mech_crossclass@0.02.yaml
  - /work/main/docs/results/sweeps/lookalike-2026-12-25/scenarios/mech_crossclass@0.05.yaml
  - /work/main/docs/results/sweeps/lookalike-2026-12-25/scenarios/mech_crossclass@0.08.yaml
  - /work/main/docs/results/sweeps/lookalike-2026-12-25/scenarios/mech_crossclass@0.12.yaml
  - /work/main/docs/results/sweeps/lookalike-2026-12-25/scenarios/mech_crossclass@0.16.yaml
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
    amco-no-history:
      method.name: amco-no-history
      method.maps:
      - general
      - proprio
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
    /work/main/docs/results/sweeps/lookalike-2026-12-25/scenarios/mech_crossclass@0.02.yaml: 46d6670894458d30
    /work/main/docs/results/sweeps/lookalike-2026-12-25/scenarios/mech_crossclass@0.05.yaml: e3a080211736c8d8
    /work/main/docs/results/sweeps/lookalike-2026-12-25/scenarios/mech_crossclass@0.08.yaml: 339e3b19e64fac52
    /work/main/docs/results/sweeps/lookalike-2026-12-25/scenarios/mech_crossclass@0.12.yaml: 025c6ccb91cabc0a
    /work/main/docs/results/sweeps/lookalike-2026-12-25/scenarios/mech_crossclass@0.16.yaml: cefa63acfe5e64eb
runs:
- started: '2026-12-25T10:27:52'
  executor: process
  workers: 2
  address: null
  to_run: 100
  skipped: 0
  software:
    commit: 906214db27b0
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
  finished: '2026-12-25T10:40:18'
  wall_s: 746.17
  ran: 100
  errors: 0
  interrupted: false
