# groove-exchange: the two-process DDS delivery check.
exchange:
  messages: 10000            # hal/state samples, each answered by one wbc/command
  subscribers: 1             # hal/state readers to wait for before tick 0 (2 with a recorder)
  reply_timeout_s: 5.0       # s, longest wait for one answer before the run fails
  discovery_timeout_s: 15.0  # s, longest wait for the peer process to be discovered
