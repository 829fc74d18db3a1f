# Ablation: ξ ≡ 1, vision always trusted.
method: {name: amco-no-reliability, use_reliability: false, use_history: true, use_proprio_map: true}
