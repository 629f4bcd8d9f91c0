"""Simulation: DSMC of the Enskog-Lorentz equation in the homogeneous steady state, the
paper's own check.  Numpy (numba optional); its parameters come from the generated scene."""
