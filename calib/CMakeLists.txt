# calib: see its issue
