# The frontier peer instead of the thesis's vantage points for `--mission explore`
# (explore_lite's algorithm with its explore.launch values; docs/algorithms.md, Exploration).
explore:
  method: frontier
