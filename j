{"success_rate":0.85,"episodes":250}
