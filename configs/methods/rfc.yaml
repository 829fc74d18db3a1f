# RFC: a random forest on proprioceptive features classifies the terrain type; its best gait is walked.
method: {name: rfc, use_reliability: false, use_history: false, use_proprio_map: false, surface: false, gait: rfc}
