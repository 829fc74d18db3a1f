# AMCO: vision and proprioception coupled by image reliability (eq. 6).
method: {name: amco, use_reliability: true, use_history: true, use_proprio_map: true, surface: true, gait: map}
