"""The figures of tools/plot_run.py, one module per experiment; each figure function takes a run
directory and its traces and returns a matplotlib Figure, so tests can read what was drawn."""
