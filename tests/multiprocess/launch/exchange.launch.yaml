# Test launch: the two groove-exchange roles as a supervised deployment on two host groups.
launch:
  name: exchange
  dds_profile: groove_shm
  stop_grace_s: 3
processes:
  - name: commander
    executable: groove-exchange
    arguments: [--role, command]
    config: ../../../deploy/config/exchange.yaml
    host: control
  - name: state
    executable: groove-exchange
    arguments: [--role, state]
    config: ../../../deploy/config/exchange.yaml
    host: robot
    ends_launch: true
