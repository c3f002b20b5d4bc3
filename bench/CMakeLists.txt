# bench: see its issue
