# The robot's inbuilt behaviour: obstacle avoidance toward the goal, always trotting.
method: {name: inbuilt, use_reliability: false, use_history: false, use_proprio_map: false, surface: false, gait: trot}
