value: [0, 0, -9.81]        # z is up
