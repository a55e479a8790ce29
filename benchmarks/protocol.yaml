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
rows:
  square: {task: square}
  square-broad: {task: square, variant: broad}
  coffee: {task: coffee}
  coffee-broad: {task: coffee, variant: broad}
  three_piece: {task: three_piece}
  three_piece-broad: {task: three_piece, variant: broad}
  tool_hang: {task: tool_hang}
  tool_hang-broad: {task: tool_hang, variant: broad}
  coffee_preparation: {task: coffee_preparation}
