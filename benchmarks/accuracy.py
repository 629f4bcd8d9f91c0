"""`make accuracy`: worst error of the generated evaluators against the mpmath reference.

Same points and error measure as the tests (tests/conftest.py, tests/_tolerance.py):
2000 seeded points of the box of the core-toolkit issue for the general scene, 200 for the
dilute scene.  Prints one line per output key.
"""

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from _tolerance import error  # noqa: E402
from conftest import KEYS, sample_box  # noqa: E402
from tqdm import tqdm  # noqa: E402

import sonine_gen  # noqa: E402
from sonine_gen import reference  # noqa: E402


def main():
    pts = sample_box(2000, seed=20261213)
    got = sonine_gen.evaluate(**pts)
    rows = [reference.reference(**{k: float(v[i]) for k, v in pts.items()}) for i in tqdm(range(2000), desc="mpmath")]
    ref = {k: np.array([float(r[k]) for r in rows]) for k in KEYS}
    mu_pstar = np.array([float(pts["mu"][i] * reference.pstar(pts["phi"][i], pts["alpha"][i])) for i in range(2000)])
    print("general scene, 2000 box points: max error (relative; D^T*, D*, D_U*, zeta*, zeta0* against term size)")
    for k in KEYS:
        e = error(k, got[k], ref, mu_pstar)
        i = int(np.argmax(e))
        print(f"  {k:<7} {e[i]:.2e}   at " + ", ".join(f"{n}={v[i]:.3g}" for n, v in pts.items()))


if __name__ == "__main__":
    main()
