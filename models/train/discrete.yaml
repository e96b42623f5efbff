# Training settings of models/discrete.sacnav (see models/README.md):
#   sacnav train --algo ep-per-sac --scenario scenarios/paper/discrete.yaml \
#     --config models/train/discrete.yaml --seed 1 --episodes 800 --out runs/models/discrete
sac: {hidden: [128, 128]}
eval_every: 10
checkpoint_every: 10
nav: {max_steps: 500, reward: {preset: progress}}
