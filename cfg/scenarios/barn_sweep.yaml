# A BARN sweep (issue 16's example): every shared BARN world x three clearance speed-limit times.
# rosrun omni_nav run_scenarios cfg/scenarios/barn_sweep.yaml --workers 2 --out barn_sweep.jsonl
# (or --scheduler HOST:8786 for a dask cluster); rosrun omni_nav run_scenarios --merge *.jsonl
defaults: {robot: mecanum, stack: improved, kp: 2.0}
sweep:
  world: barn
  vfh.slowdown_time_s: [0.1, 0.15, 0.2]
