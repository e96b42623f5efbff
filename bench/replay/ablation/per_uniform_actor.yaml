# PER-SAC with the actor and alpha losses on a separate uniform batch (LA3P-style ablation).
replay:
  per:
    uniform_actor_batch: true
