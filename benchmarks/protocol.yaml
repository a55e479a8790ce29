# The learned-skill table under the seed protocol (issue 46), written down before any of its
# evaluations ran. Every row trains with the same recipe, the stack's defaults: nothing in it was
# chosen by looking at evaluation seeds (1000-1999). A change to a row's recipe is a new row
# name, never an edit of one whose results exist: benchmarks/protocol.py refuses a result file
# whose recorded recipe differs from the one here.
#
# Seeds (learning/seeds.py): demonstrations 0-999, evaluation 1000-1999, validation 2000-2999,
# RL training episodes from 1,000,000 (each TAMP worker its own range).
recipe:
  observation: state        # object poses relative to the gripper (skills/observation.py)
  demos: 200                # episodes collected on demonstration seeds 0-199, budgets counted
  bc_steps: 10000           # BCConfig defaults otherwise (cosine schedule, one candidate)
  rl_frames: 20000          # per learned action, each finetuned from its BC policy
  rl_workers: 2             # TAMP workers, budgets counted; AgentConfig defaults otherwise
  eval_episodes: 50         # seeds 1000-1049, one attempt per section (`tamp eval`)
  training_seeds: [0, 1, 2]
paper:
  setting: one 84x84 RGB image (wrist camera; front for Tool Hang), proprioception added on the harder tasks; 5 training seeds, 50 rollouts each
  source: docs/tasks.md (success the mean over 5 seeds, steps its best seed's)
before:
  setting: the table of stop 42 (5a592d5), one training seed per row, recipes that differed by row (four with --with-demos), some chosen after evaluation seeds were seen; RL workers played seeds that reached 1000-1149
  source: git show 5a592d5:benchmarks/results/rl-summary.md
# Per row: the task and variant, the paper's figures (success %, steps; null where the paper
# gives none) and the stop-42 figures, each [BC, RL from scratch, SPIRE].
rows:
  square:
    task: square
    paper: {success: [92.4, 83.6, 99.2], steps: [18.1, 8.3, 11.6]}
    before: {success: [98, 34, 100], steps: [23.1, 7.9, 19.2]}
  square-broad:
    task: square
    variant: broad
    paper: {success: [96.4, 100.0, 96.4], steps: [24.5, 8.4, 13.6]}
    before: {success: [98, 46, 100], steps: [19.3, 13.2, 16.5]}
  coffee:
    task: coffee
    paper: {success: [96.8, 40.0, 88.0], steps: [63.1, 15.0, 38.4]}
    before: {success: [98, 12, 100], steps: [69.4, 18.8, 53.7]}
  coffee-broad:
    task: coffee
    variant: broad
    paper: {success: [41.6, 23.2, 84.4], steps: [80.6, 25.7, 61.3]}
    before: {success: [100, 0, 100], steps: [69.9, null, 54.8]}
  three_piece:
    task: three_piece
    paper: {success: [63.6, 0.0, 84.0], steps: [58.7, null, 34.0]}
    before: {success: [90, 32, 96], steps: [25.9, 2.8, 20.7]}
  three_piece-broad:
    task: three_piece
    variant: broad
    paper: {success: [25.2, 0.0, 78.4], steps: [62.2, null, 38.1]}
    before: {success: [78, 26, 94], steps: [28.1, 2.4, 23.2]}
  tool_hang:
    task: tool_hang
    paper: {success: [9.2, 0.0, 54.0], steps: [81.8, null, 61.7]}
    before: {success: [90, 0, 92], steps: [36.2, null, 29.2]}
  tool_hang-broad:
    task: tool_hang
    variant: broad
    paper: {success: [null, null, null], steps: [130.5, null, 109.8]}
    before: {success: [96, 0, 100], steps: [36.7, null, 32.4]}
  coffee_preparation:
    task: coffee_preparation
    paper: {success: [null, null, null], steps: [193.3, null, 168.5]}
    before: {success: [46, 2, 92], steps: [190.1, 46.0, 154.3]}
