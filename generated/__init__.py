"""Generated evaluators (see sonine_gen/build.py). Import only numpy."""
