# The paper study on one GPU: overlays config/config.yaml (make study EXTRAS=warp CONFIG=config/gpu.yaml).
# Needs the warp extra (pip install -e '.[warp]') and a CUDA device; without one, MuJoCo Warp
# falls back to its CPU device, which is far slower than the C backend (docs/scaling.md, "Running on a GPU").
physics:
  backend: warp                 # MuJoCo Warp: a batch of rollouts is a batch of worlds, float32; agrees within docs/scaling.md's tolerance
threads: 1                      # a job's host work (PSO, RRT-MP) is one core; Snakemake then runs a job per core, all feeding the GPU
