# calib: filled in by its issue.
