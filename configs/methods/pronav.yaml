# ProNav-like proprioception only: gait from the present PCA point and its ellipses; goal-directed velocity.
method: {name: pronav, use_reliability: false, use_history: false, use_proprio_map: false, surface: false, gait: pca}
