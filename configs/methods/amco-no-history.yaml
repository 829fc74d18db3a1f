# Ablation: C_h ≡ 0, no memory of how each terrain felt.
method: {name: amco-no-history, use_reliability: true, use_history: false, use_proprio_map: true, surface: true, gait: map}
