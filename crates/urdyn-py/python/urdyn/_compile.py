"""``Model.compile``: generated C for one robot, compiled by the system C compiler and loaded.

The C source comes from urdyn's code generator (``urdyn codegen --lang c``); it is compiled
once into a cache directory, keyed by the SHA-256 of the source (which names the URDF's hash
and the urdyn version) and of the compiler command, and loaded with ``ctypes``.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import pathlib
import shutil
import subprocess
import tempfile
from typing import Any, Optional, Sequence

import numpy as np

__all__ = ["CompilerNotFoundError", "CompiledModel", "compile", "default_cache_dir"]

#: Flags of the default compilation: optimised, ISO C (no contraction into fused
#: multiply-adds, so results match the generic path's), position-independent.
DEFAULT_FLAGS = ("-O3", "-std=c99", "-fPIC", "-shared")


class CompilerNotFoundError(RuntimeError):
    """No C compiler was found (``compiler=``, ``$CC``, then ``cc``, ``gcc``, ``clang``)."""


def default_cache_dir() -> pathlib.Path:
    """``$URDYN_CACHE_DIR``, else ``$XDG_CACHE_HOME/urdyn/codegen``, else
    ``~/.cache/urdyn/codegen``."""
    if os.environ.get("URDYN_CACHE_DIR"):
        return pathlib.Path(os.environ["URDYN_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return pathlib.Path(base) / "urdyn" / "codegen"


def _find_compiler(compiler: Optional[str]) -> str:
    candidates = [compiler] if compiler else [os.environ.get("CC"), "cc", "gcc", "clang"]
    for c in candidates:
        if c and shutil.which(c):
            return shutil.which(c)  # type: ignore[return-value]
    asked = compiler or "$CC, cc, gcc or clang"
    raise CompilerNotFoundError(
        f"no C compiler found ({asked}): install one (apt-get install gcc) or pass compiler="
    )


_STATUS = {
    1: "an input is NaN or infinite",
    2: "a quaternion of q has a norm farther than 1e-3 from 1",
}


class CompiledModel:
    """The methods of a ``Model`` computed by code generated and compiled for its robot.

    Same names, arguments and results as the ``Model`` methods (float64 numpy arrays in and
    out), for the algorithms it was compiled with; ``model`` is the ``Model`` it came from,
    ``library`` the path of the shared library, ``algorithms`` what it computes.
    """

    def __init__(self, model: Any, library: pathlib.Path, prefix: str, layout: dict) -> None:
        self.model = model
        self.library = library
        self.nq: int = layout["nq"]
        self.nv: int = layout["nv"]
        self.frames: list = list(layout["frames"])
        self.convention: str = layout["convention"]
        self._layout = layout["functions"]
        self.algorithms = tuple(self._layout)
        self._lib = ctypes.CDLL(str(library))
        self._fns = {}
        pointer = ctypes.POINTER(ctypes.c_double)
        for name, spec in self._layout.items():
            fn = getattr(self._lib, f"{prefix}_{name}")
            fn.restype = ctypes.c_int
            fn.argtypes = [pointer] * (len(spec["inputs"]) + len(spec["outputs"]))
            self._fns[name] = fn

    def __repr__(self) -> str:
        return f"<urdyn.CompiledModel {self.model.name!r}: {', '.join(self.algorithms)}>"

    def _call(self, name: str, *args: Any) -> list:
        if name not in self._fns:
            raise AttributeError(
                f"'{name}' was not compiled (compiled: {', '.join(self.algorithms)}); "
                f"pass algorithms=[..., '{name}'] to compile"
            )
        spec = self._layout[name]
        arrays = []
        for (arg, size), value in zip(spec["inputs"], args):
            a = np.ascontiguousarray(value, dtype=np.float64)
            if a.shape != (size,):
                raise ValueError(f"{arg} must have shape ({size},), got {a.shape}")
            arrays.append(a)
        outs = [np.empty(tuple(shape), dtype=np.float64) for _, shape in spec["outputs"]]
        pointer = ctypes.POINTER(ctypes.c_double)
        status = self._fns[name](*[x.ctypes.data_as(pointer) for x in arrays + outs])
        if status == 3:
            from . import SingularError  # the package's (imported once it is initialised)

            raise SingularError(
                "the mass matrix is singular at this configuration (a pivot failed its test in "
                f"the compiled {name}); forward dynamics is undefined"
            )
        if status != 0:
            bad = ""
            for (arg, _), a in zip(spec["inputs"], arrays):
                idx = np.flatnonzero(~np.isfinite(a))
                if idx.size:
                    bad = f": {arg}[{idx[0]}] = {a[idx[0]]}"
                    break
            raise ValueError(f"{name}: {_STATUS.get(status, f'status {status}')}{bad}")
        return outs

    def rnea(self, q: Any, qd: Any, qdd: Any) -> np.ndarray:
        """Inverse dynamics tau = M qdd + C qd + g, (nv,)."""
        return self._call("rnea", q, qd, qdd)[0]

    def nonlinear_effects(self, q: Any, qd: Any) -> np.ndarray:
        """h(q, qd) = C qd + g, (nv,)."""
        return self._call("nle", q, qd)[0]

    nle = nonlinear_effects

    def gravity_torques(self, q: Any) -> np.ndarray:
        """g(q), (nv,)."""
        return self._call("gravity", q)[0]

    gravity_torque = gravity_torques

    def mass_matrix(self, q: Any) -> np.ndarray:
        """M(q), (nv, nv)."""
        return self._call("crba", q)[0]

    def forward_dynamics(self, q: Any, qd: Any, tau: Any) -> np.ndarray:
        """qdd = M^-1 (tau - h), (nv,); SingularError where M is singular."""
        return self._call("aba", q, qd, tau)[0]

    aba = forward_dynamics

    def Minv(self, q: Any) -> np.ndarray:  # noqa: N802 (the Model's name)
        """M(q)^-1, (nv, nv); SingularError where M is singular."""
        return self._call("minv", q)[0]

    def rnea_derivatives(self, q: Any, qd: Any, qdd: Any) -> tuple:
        """(dtau/dq, dtau/dqd), each (nv, nv)."""
        return tuple(self._call("rnea_derivatives", q, qd, qdd))

    def aba_derivatives(self, q: Any, qd: Any, tau: Any) -> tuple:
        """(dqdd/dq, dqdd/dqd, M^-1), each (nv, nv)."""
        return tuple(self._call("aba_derivatives", q, qd, tau))

    def _frame(self, frame: str) -> int:
        try:
            return self.frames.index(frame)
        except ValueError:
            raise ValueError(
                f"frame '{frame}' was not compiled (compiled: {', '.join(self.frames)})"
            ) from None

    def fk(self, q: Any, frame: str) -> np.ndarray:
        """World placement of a frame, 4 x 4."""
        k = self._frame(frame)
        return self._call("fk", q)[0][k]

    def jacobian(self, q: Any, frame: str, convention: str = "world_aligned") -> np.ndarray:
        """Geometric Jacobian of a frame, (6, nv), in the compiled convention."""
        if convention != self.convention:
            raise ValueError(
                f"compiled with convention '{self.convention}', asked '{convention}': "
                f"compile(..., convention='{convention}')"
            )
        k = self._frame(frame)
        return self._call("jacobian", q)[0][k]


def compile(
    model: Any,
    algorithms: Optional[Sequence[str]] = None,
    *,
    frames: Optional[Sequence[str]] = None,
    convention: str = "world_aligned",
    cache_dir: Optional[os.PathLike] = None,
    compiler: Optional[str] = None,
    flags: Sequence[str] = ("-O3",),
    max_ops: int = 1_000_000,
) -> CompiledModel:
    """Generates C for ``model``, compiles it (once: cached) and loads it.

    ``algorithms``: names among rnea, nle, gravity, crba, aba, minv, rnea_derivatives,
    aba_derivatives, fk, jacobian (default: all); ``frames``: the frames of fk and jacobian
    (default: every frame); ``convention``: that of jacobian; ``cache_dir``: where compiled
    libraries are kept (default ``default_cache_dir()``); ``compiler``: the C compiler
    (default ``$CC``, then cc, gcc, clang); ``flags``: optimisation flags added to
    ``-std=c99 -fPIC -shared`` (never ``-ffast-math``: the input checks test for NaN);
    ``max_ops``: the generator's size limit (operations per function, at most 20000000).
    Raises ValueError for bad arguments or a model the generator refuses,
    CompilerNotFoundError without a compiler, RuntimeError when compilation fails.
    """
    if algorithms is not None:
        if isinstance(algorithms, str):
            algorithms = [algorithms]
        algorithms = [str(a) for a in algorithms]
    if frames is not None:
        if isinstance(frames, str):
            frames = [frames]
        frames = [str(f) for f in frames]
    if not isinstance(max_ops, int) or not 1 <= max_ops <= 20_000_000:
        raise ValueError(f"max_ops must be an integer in 1..=20000000, got {max_ops!r}")
    flags = [str(f) for f in flags]
    if any("fast-math" in f or f == "-Ofast" for f in flags):
        raise ValueError("flags: -ffast-math / -Ofast break the input checks (NaN tests)")
    prefix, header, source, layout = model._generate_c(algorithms, frames, convention, max_ops)
    cc = _find_compiler(compiler)
    command = [cc, *DEFAULT_FLAGS, *flags]
    key = hashlib.sha256(("\0".join(command) + "\0" + header + source).encode()).hexdigest()
    root = pathlib.Path(cache_dir) if cache_dir is not None else default_cache_dir()
    directory = root / f"{prefix}-{key[:20]}"
    library = directory / f"lib{prefix}.so"
    if not library.is_file():
        root.mkdir(parents=True, exist_ok=True)
        # Built in a fresh directory, then renamed into place: a concurrent or interrupted
        # build never leaves a half-written library under the key.
        work = pathlib.Path(tempfile.mkdtemp(prefix=f".{prefix}-", dir=root))
        try:
            (work / f"{prefix}.h").write_text(header)
            (work / f"{prefix}.c").write_text(source)
            out = subprocess.run(
                [*command, "-o", str(work / f"lib{prefix}.so"), str(work / f"{prefix}.c"), "-lm"],
                capture_output=True,
                text=True,
            )
            if out.returncode != 0:
                raise RuntimeError(
                    f"compiling the generated code failed ({' '.join(command)}):\n{out.stderr[-4000:]}"
                )
            try:
                work.rename(directory)
            except OSError:
                if not library.is_file():  # not another process's build of the same key
                    raise
        finally:
            if work.exists():
                shutil.rmtree(work, ignore_errors=True)
    return CompiledModel(model, library, prefix, layout)
