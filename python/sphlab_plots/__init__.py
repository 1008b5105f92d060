"""sphlab's plotting package: one place for every figure and page sphlab draws.

- profiles: a run's profiles.png (drawn at the end of `sphlab run`)
- run_plots: `sphlab plot RUN_DIR` (mu/mu0 vs time with window and prediction, profiles,
  wall forces, density deviation)
- study_plots: `sphlab plot STUDY_DIR` (results.csv against the shipped curves of data/)
- report: `sphlab report RUN_DIR|STUDY_DIR` (one self-contained HTML page)
- paper: `sphlab paper` (the paper's Figs. 3-7 and their tables)

Run as `python3 -m sphlab_plots plot|report DIR [...]`. Needs matplotlib (Debian's
python3-matplotlib); numpy and pandas are not required. Every reader tolerates extra and
missing columns and keys: a figure whose data are absent says so instead of failing.
"""
