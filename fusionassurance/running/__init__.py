"""Running agents in the world: one episode (the agent step loop), batches
on local processes or Ray, resume and reproduce, cost estimates, the
benchmarks that drive, and the expert's data collection for training."""
