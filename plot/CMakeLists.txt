# plot: filled in by its issue.
