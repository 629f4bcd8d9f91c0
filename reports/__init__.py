"""Report scripts: thin ``python -m reports.<name>`` entry points (run by the make targets)
that turn library calls into the tables and figures under docs/.  May import everything."""
