value: [0, -9.81]           # gravity [m/s^2]; 2D: (x, y)
