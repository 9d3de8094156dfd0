surfaces:
  - type: flat
    ? [a]
    : 1
