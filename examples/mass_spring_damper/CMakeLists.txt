# the demo diagram; filled in with the simulator
