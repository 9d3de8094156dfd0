launch: {name: x}
processes:
  - name: a
    executable: b
    environment: {? [k] : v}
