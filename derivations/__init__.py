"""The physics of the paper in SymPy: closures, steady state, collision moments, the
tracer's moment systems and the scenes.  Reads like Secs. II-V and Appendices A-D; imports
only SymPy and :mod:`sonine_gen.engine`.  ``python -m sonine_gen.build`` prints its scenes
to generated/."""
