plan:
  methods:
  - amco
  - amco-no-history
  - ganav
  scenarios:
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-000.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-001.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-002.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-003.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-004.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-005.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-006.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-007.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-008.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-009.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-010.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-011.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-012.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-013.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-014.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-015.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-016.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-017.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-018.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-019.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-020.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-021.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-022.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-023.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-024.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-025.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-026.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-027.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-028.yaml
  - /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-029.yaml
  seeds:
  - 0
  overrides:
  - episode.time_limit_s=60
  config_files: []
  quick: false
  track_every: 5
  confidence: 0.95
  random:
    n: 30
    seed: 0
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
  scenarios:
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-000.yaml: 5acc09c103d79643
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-001.yaml: acebe52149ddf551
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-002.yaml: de07167770d3fd45
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-003.yaml: a9700241811ad753
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-004.yaml: 445ef27c24f3174b
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-005.yaml: 34da488a2cb743fd
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-006.yaml: eca1ed1a91c3a062
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-007.yaml: 83bb66f22e8619e7
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-008.yaml: 4008648e01efdc6f
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-009.yaml: 69b99dfee42649f3
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-010.yaml: 814fef654ae09548
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-011.yaml: 74ecd20d28884ac0
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-012.yaml: 91a13abd6a7da020
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-013.yaml: cbacf0aa91bb2758
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-014.yaml: c93b157a659a255a
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-015.yaml: ee61cfd1c2cdf152
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-016.yaml: e9ff70ed46b2fb3b
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-017.yaml: b76bd4ddc94700aa
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-018.yaml: 1bd816a0fac1f96a
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-019.yaml: 4ed7cb87797e30fe
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-020.yaml: d049cbfdd08ed66f
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-021.yaml: c7e7a894c00ce8b8
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-022.yaml: 9813d53fb74dfaf9
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-023.yaml: 31b2acef935c67ab
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-024.yaml: f4660f7309e8043e
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-025.yaml: f90bb648a28253e0
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-026.yaml: 8d90567e54feb3b4
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-027.yaml: b1744fbab47d99a3
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-028.yaml: ae0f3e3602a6d64e
    /work/main/runs/freeze_hunt_pass3/eval/scenarios/random-0-029.yaml: ec51dcd589afe114
runs:
- started: '2026-12-24T17:31:05'
  executor: process
  workers: 2
  address: null
  to_run: 90
  skipped: 0
  software:
    commit: 51edf1e413c9
    modified: []
    python: 3.11.7
    amco: 0.1.0
    numpy: 2.4.6
    pybullet: 3.2.7
    scikit-learn: 1.9.1
    torch: 2.13.0+cpu
    opencv-python-headless: 5.1.0.95
    machine: x86_64
  finished: '2026-12-24T17:46:08'
  wall_s: 902.16
  ran: 90
  errors: 0
  interrupted: false
