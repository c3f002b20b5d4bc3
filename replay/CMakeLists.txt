# replay: see its issue
