# GA-Nav-like vision only: the segmentation's cost map (C_g, ξ ≡ 1, no history, no felt cost), fixed trot.
method: {name: ganav, use_reliability: false, use_history: false, use_proprio_map: false, surface: true, gait: trot}
