"""`make accuracy`: worst error of the generated evaluators against the mpmath reference.

Same points and error measure as the tests (tests/conftest.py, sonine_gen.validation.accuracy): 2000
seeded points of the box of the core-toolkit issue for the general scene.  Prints one line
per output key.  (The maps over the limits are `make maps`.)
"""

import numpy as np

import sonine_gen
from sonine_gen.validation import accuracy
from sonine_gen.runtime.sweep import sample_box


def main():
    pts = sample_box(2000, seed=20261213)
    got = sonine_gen.evaluate(**pts)
    ref = accuracy.reference_arrays(pts, progress="mpmath")
    print("general scene, 2000 box points: max error (sonine_gen.validation.accuracy: relative; outputs that change sign "
          "against the size of their terms)")
    for k in got:
        e = accuracy.error(k, got[k], ref)
        i = int(np.argmax(e))
        print(f"  {k:<11} {e[i]:.2e}   at " + ", ".join(f"{n}={v[i]:.3g}" for n, v in pts.items()))


if __name__ == "__main__":
    main()
