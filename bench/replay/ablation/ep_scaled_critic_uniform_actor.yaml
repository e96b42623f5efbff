# EP-PER-SAC, critic-only priority, actor and alpha losses on a separate uniform batch.
replay:
  per:
    uniform_actor_batch: true
  td_priority:
    mode: critic
  pool:
    min_capacity: 2000
    max_capacity: 20000
    interval: 500
