"""Generated evaluators (see derivations/build.py). Import only numpy."""
