"""Learning skills per action: demonstration datasets, behaviour cloning, RL finetuning and the
multi-worker TAMP scheduler that feeds them."""
