target_range: 2
