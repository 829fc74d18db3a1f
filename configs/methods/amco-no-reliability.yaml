# Ablation: ξ ≡ 1, vision trusted whatever the image looks like.
method: {name: amco-no-reliability, use_reliability: false, use_history: true, use_proprio_map: true, surface: true, gait: map}
