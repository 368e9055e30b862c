name: broken
duration_s: [1.0
  - x: {
