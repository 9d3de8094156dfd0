launch:
  name: x
? [a]
: 1
