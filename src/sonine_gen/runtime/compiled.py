"""Compiled evaluators: the C99 source of :mod:`sonine_gen.engine.printers.c_module`, built with the system C
compiler and called through ctypes (issue 7; no dependency beyond numpy and a C compiler).

``load("tracer_d3")`` takes the committed ``generated/tracer_d3.c`` (printed by `make` from
the same evaluation plan as the numpy module; no SymPy here), compiles it (or reuses the
cached library) and returns an
``evaluate`` with the contract of the generated numpy ``evaluate``: the same input
validation (``_prepare`` of the generated runtime: ValueError naming the parameter), numpy
broadcasting, a dict of float64 arrays in ``OUTPUT_KEYS`` order.  ``load_source(text)`` does
the same from a C source string.

Flags: ``-std=c99 -O3 -ffp-contract=off -fPIC -shared ... -lm``; never ``-ffast-math``, and no
contraction of a*b + c into an FMA (GCC contracts by default in its GNU modes, notably with
``-march=native``), so every operation is the IEEE double operation the source says.
Libraries are cached under ``$SONINE_GEN_CACHE`` (default ``~/.cache/sonine_gen``) by the
hash of the source and of the compile command, and written atomically.
"""

from __future__ import annotations

import ctypes
import hashlib
import json
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from sonine_gen.runtime.c_abi import META_SYMBOL
from sonine_gen.generated._runtime import _prepare

CACHE_ENV = "SONINE_GEN_CACHE"
BASE_FLAGS = ("-std=c99", "-O3", "-ffp-contract=off", "-fPIC", "-shared")


def cache_dir() -> Path:
    """Where compiled libraries live: ``$SONINE_GEN_CACHE`` or ``~/.cache/sonine_gen``."""
    env = os.environ.get(CACHE_ENV)
    return Path(env).expanduser() if env else Path.home() / ".cache" / "sonine_gen"


def find_compiler() -> str:
    """``$CC``, else ``cc``, else ``gcc`` on PATH; RuntimeError when there is none."""
    for cand in filter(None, (os.environ.get("CC"), "cc", "gcc")):
        path = shutil.which(cand)
        if path:
            return path
    raise RuntimeError("no C compiler found (tried $CC, cc, gcc): install gcc to use sonine_gen.runtime.compiled")


def compile_command(source_path: Path, lib_path: Path, *, native: bool = False,
                    compiler: str | None = None) -> list[str]:
    flags = [*BASE_FLAGS, *(["-march=native"] if native else [])]
    return [compiler or find_compiler(), *flags, "-o", str(lib_path), str(source_path), "-lm"]


def build(source: str, *, native: bool = False, cache: str | Path | None = None) -> tuple[Path, float]:
    """Compile ``source`` into a shared library in the cache; returns (path, compile seconds,
    0 when the library was cached).  RuntimeError naming the command and the compiler's
    stderr when compilation fails."""
    meta = _meta_from_source(source)
    if not str(meta.get("scene", "")).isidentifier():
        raise ValueError(f"scene name {meta.get('scene')!r} in the source is not an identifier")
    cache = Path(cache) if cache is not None else cache_dir()
    compiler = find_compiler()
    probe = compile_command(Path("x.c"), Path("x.so"), native=native, compiler=compiler)
    key = hashlib.sha256(("\0".join(probe) + "\0" + source).encode()).hexdigest()[:20]
    lib = cache / f"{meta['scene']}-{key}.so"
    if lib.exists():
        return lib, 0.0
    cache.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=cache, prefix=".build-") as tmp:
        src, out = Path(tmp) / f"{meta['scene']}.c", Path(tmp) / "lib.so"
        src.write_text(source)
        cmd = compile_command(src, out, native=native, compiler=compiler)
        t = time.perf_counter()
        res = subprocess.run(cmd, capture_output=True, text=True)
        seconds = time.perf_counter() - t
        if res.returncode != 0 or not out.exists():
            raise RuntimeError(f"C compilation failed (exit {res.returncode}): {' '.join(cmd)}\n{res.stderr.strip()}")
        os.replace(src, lib.with_suffix(".c"))  # kept next to the library, for reading
        os.replace(out, lib)  # atomic: concurrent builders of the same key write the same bytes
    return lib, seconds


def _meta_from_source(source: str) -> dict:
    """The scene description that ccodegen embeds in the source (also exported as a symbol)."""
    marker = f"const char {META_SYMBOL}[] = "
    start = source.find(marker)
    if start < 0:
        raise ValueError(f"not a sonine_gen C source: no {META_SYMBOL} definition")
    line = source[start + len(marker):].split("\n", 1)[0].rstrip(";")
    return json.loads(json.loads(line))  # a C string literal of JSON is a JSON string of JSON


class CompiledEvaluator:
    """``evaluate(**params)`` (or positional, in the scene's input order) of one compiled
    scene: the contract of the generated numpy ``evaluate``."""

    def __init__(self, lib_path: Path, compile_seconds: float = 0.0):
        self.path = Path(lib_path)
        self.compile_seconds = compile_seconds
        self._lib = ctypes.CDLL(str(self.path))
        meta_array = ctypes.c_char.in_dll(self._lib, META_SYMBOL)  # a char[], not a char *
        meta = json.loads(ctypes.string_at(ctypes.addressof(meta_array)).decode())
        self.SCENE = meta["scene"]
        self.OUTPUT_KEYS = tuple(meta["outputs"])
        self.ROOTS = tuple(meta["roots"])
        self.PARAMS = {p[0]: (p[1], p[2], "") for p in meta["inputs"]}  # (low, high, doc) as generated
        self.INTERVALS = {p[0]: p[5] for p in meta["inputs"]}
        self._fn = self._lib[meta["entry"]]
        self._fn.argtypes = [ctypes.c_long, ctypes.c_void_p, ctypes.c_void_p]
        self._fn.restype = ctypes.c_int

    def __repr__(self):
        return f"<compiled scene {self.SCENE!r} from {self.path}>"

    def __call__(self, *args, **kwargs):
        names = list(self.PARAMS)
        if len(args) > len(names):
            raise TypeError(f"evaluate() takes {len(names)} arguments ({', '.join(names)}), got {len(args)}")
        given = dict(zip(names, args))
        for k, v in kwargs.items():
            if k not in self.PARAMS:
                raise TypeError(f"evaluate() got an unexpected argument {k!r} (inputs: {', '.join(names)})")
            if k in given:
                raise TypeError(f"evaluate() got multiple values for {k!r}")
            given[k] = v
        missing = [k for k in names if k not in given]
        if missing:
            raise TypeError(f"evaluate() missing argument(s): {', '.join(missing)}")
        return self._run(*_prepare(self.PARAMS, self.INTERVALS, given))

    evaluate = __call__

    def unchecked(self, **arrays):
        """As :meth:`__call__` (keywords only, all inputs) for inputs validated upstream: no
        range checks (the runtime passes the generated steady state, infinite at its poles, as
        it is)."""
        missing = [k for k in self.PARAMS if k not in arrays]
        if missing or len(arrays) != len(self.PARAMS):
            raise TypeError(f"unchecked() needs exactly the inputs {', '.join(self.PARAMS)}")
        shape = np.broadcast_shapes(*(np.shape(v) for v in arrays.values()))
        return self._run({k: np.broadcast_to(np.asarray(v, dtype=float), shape) for k, v in arrays.items()}, shape)

    def _run(self, arrays: dict, shape: tuple) -> dict:
        names = list(self.PARAMS)
        n = int(np.prod(shape, dtype=np.int64))
        ins = [np.ascontiguousarray(arrays[k], dtype=np.float64).reshape(-1) for k in names]
        outs = [np.empty(n, dtype=np.float64) for _ in self.OUTPUT_KEYS]
        in_ptrs = np.array([a.ctypes.data for a in ins], dtype=np.uintp)
        out_ptrs = np.array([a.ctypes.data for a in outs], dtype=np.uintp)
        rc = self._fn(n, in_ptrs.ctypes.data, out_ptrs.ctypes.data)
        if rc != 0:
            what = self.ROOTS[rc - 1] if 0 < rc <= len(self.ROOTS) else f"code {rc}"
            raise RuntimeError(f"Newton iteration did not converge ({what})")
        return {k: a.reshape(shape) for k, a in zip(self.OUTPUT_KEYS, outs)}


def load_source(source: str, *, native: bool = False, cache: str | Path | None = None) -> CompiledEvaluator:
    """Compile (or reuse from the cache) a C source of :func:`sonine_gen.engine.printers.c_module.c_source`."""
    lib, seconds = build(source, native=native, cache=cache)
    return CompiledEvaluator(lib, seconds)


def generated_source(scene_name: str) -> str | None:
    """The committed C source ``generated/<scene>.c`` (written by `make` next to the numpy
    module, from the same plan), or None if the scene has none."""
    from importlib import resources

    f = resources.files("sonine_gen.generated") / f"{scene_name}.c"
    return f.read_text() if f.is_file() else None


def load(scene_name: str, *, native: bool = False, cache: str | Path | None = None) -> CompiledEvaluator:
    """Compiled ``evaluate`` of the scene ``scene_name`` (e.g. "tracer_d3", "segregation_d3"):
    the committed ``generated/<scene>.c`` (no SymPy needed), compiled on first use and cached.
    Other printings of a scene (``c_module.c_source(scene, ..., expand_powers=False)``) go
    through :func:`load_source`."""
    src = generated_source(scene_name)
    if src is None:
        raise ValueError(f"scene {scene_name!r} has no committed C source; scenes with one: "
                         f"{', '.join(sorted(c_scenes()))}")
    return load_source(src, native=native, cache=cache)


def c_scenes() -> list[str]:
    """The scenes with a committed C source under generated/."""
    from importlib import resources

    return [f.name[:-2] for f in resources.files("sonine_gen.generated").iterdir() if f.name.endswith(".c")]
