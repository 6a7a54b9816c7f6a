# The frontier peer instead of the thesis's vantage points for `--mission explore`
# (explore_lite's algorithm with its explore.launch values; README, Exploration).
explore:
  method: frontier
