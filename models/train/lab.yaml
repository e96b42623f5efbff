# Training settings of models/lab.sacnav (see models/README.md):
#   sacnav train --algo ep-per-sac --scenario scenarios/paper/lab.yaml --config models/train/lab.yaml \
#     --seed 1 --episodes 800 --out runs/models/lab
sac: {hidden: [128, 128]}
eval_every: 10
checkpoint_every: 10
nav: {max_steps: 600, reward: {preset: progress}}
