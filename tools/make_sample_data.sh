#!/usr/bin/env bash
# Regenerate the sample data and the default ellipse model from the PyBullet simulator (seeded,
# deterministic on one machine). About 6 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."

# Labelled proprio logs: one material per AMCO terrain type × the three gaits × seeds 0–9, 30 s each after a 6 s
# warm-up, each walk driven by the planner toward a goal ahead at the gait's navigation speed (configs/default.yaml
# planner.v_max, v_max_amble, v_max_crawl): the recipe of issue 41 (docs/method.md "The reference's recipe").
rm -rf datasets/sim_proprio
amco collect --terrain concrete --terrain sand --terrain rocks --terrain grass \
  --gait trot --gait crawl --gait amble --seconds 30 --seeds 0-9 --steer nav --features-only --out datasets/sim_proprio

# The default gait–terrain ellipses (configs/default.yaml: perception.ellipses), pooled over the 120 logs, and
# their leave-one-seed-out stability table (models/ellipses/default.stability.md).
amco fit-ellipses --data datasets/sim_proprio --out models/ellipses/default.yaml --force

# A 30 s walk through scenario 1 (concrete, sand, wet sand, grass): a frame every 3 s with its
# label mask, and the walk's proprio log.
tmp=$(mktemp -d)
amco collect-images --scenario scenario1 --seconds 30 --every 3 --seed 0 --features-only --out "$tmp/walk"
rm -rf datasets/sample_scenes
mv "$tmp/walk/scenario1" datasets/sample_scenes
rm -rf "$tmp"
