"""``Model.compile``: generated C for one robot, compiled by the system C compiler and loaded.

The C source comes from urdyn's code generator (``urdyn codegen --lang c``); it is compiled
once into a cache directory, keyed by the SHA-256 of the source (which names the URDF's hash
and the urdyn version) and of the compiler command, and loaded with ``ctypes``.

A library is loaded only from a cache that nobody else can write: the cache root and the
entry must be real directories (not symbolic links) owned by the user and writable by nobody
else, every directory above the root owned by the user or root and writable by others only
with the sticky bit (as /tmp), and the library a regular file owned by the user and writable
by nobody else, opened without following links before it is loaded.
Builds happen in a private (0700) temporary directory inside the root and are renamed into
place. After loading, every function is called once with a NaN input and must refuse it: a
compiler or flag that breaks the NaN tests (``-ffast-math``, ``-ffinite-math-only``, …) is
an error, not silently wrong results.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import pathlib
import shlex
import shutil
import stat
import subprocess
import tempfile
from typing import Any, Optional, Sequence

import numpy as np

__all__ = [
    "CompilerNotFoundError",
    "CompiledModel",
    "UnsafeCacheError",
    "compile",
    "default_cache_dir",
]

#: Flags of the default compilation: optimised, ISO C (no contraction into fused
#: multiply-adds, so results match the generic path's), position-independent.
DEFAULT_FLAGS = ("-O3", "-std=c99", "-fPIC", "-shared")


class CompilerNotFoundError(RuntimeError):
    """No C compiler was found (``compiler=``, else ``$CC``, else ``cc``, ``gcc``, ``clang``)."""


class UnsafeCacheError(RuntimeError):
    """The cache directory or a library in it could be written by someone else (or is a
    symbolic link): nothing is loaded from it."""


def default_cache_dir() -> pathlib.Path:
    """``$URDYN_CACHE_DIR``, else ``$XDG_CACHE_HOME/urdyn/codegen``, else
    ``~/.cache/urdyn/codegen``."""
    if os.environ.get("URDYN_CACHE_DIR"):
        return pathlib.Path(os.environ["URDYN_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return pathlib.Path(base) / "urdyn" / "codegen"


def _find_compiler(compiler: Optional[str]) -> list:
    """The compiler command as a list: ``compiler=``, else ``$CC``, else the first of cc, gcc,
    clang on PATH. ``compiler=`` and ``$CC`` may be command lines (``ccache gcc``); when one
    is given and its program is not found, that is an error, never a silent fallback."""
    for what, value in (("compiler=", compiler), ("$CC", os.environ.get("CC"))):
        if value is None or (what == "$CC" and not value.strip()):
            continue
        words = shlex.split(str(value))
        if not words:
            raise CompilerNotFoundError(f"{what} is empty")
        found = shutil.which(words[0])
        if not found:
            raise CompilerNotFoundError(
                f"{what} names '{words[0]}', which is not an executable on PATH: install it, "
                "or pass compiler= (a program or a command line such as 'ccache gcc')"
            )
        return [found, *words[1:]]
    for c in ("cc", "gcc", "clang"):
        found = shutil.which(c)
        if found:
            return [found]
    raise CompilerNotFoundError(
        "no C compiler found ($CC, cc, gcc or clang): install one (apt-get install gcc) or "
        "pass compiler="
    )


#: Flags refused outright: each lets the compiler assume there is no NaN or infinity (or
#: reorder the arithmetic), so the input checks vanish and results change. Whatever else a
#: flag does, the NaN self-test after loading catches it too.
_REFUSED_FLAGS = (
    "fast-math",
    "finite-math",
    "honor-nans",
    "honor-infinities",
    "unsafe-math",
    "associative-math",
    "reciprocal-math",
    "ffp-model=fast",
    "ffp-model=aggressive",
    "Ofast",
)


def _check_flags(flags: Sequence[str]) -> list:
    out = []
    for f in flags:
        if not isinstance(f, str):
            raise ValueError(f"flags: each flag must be a str, got {f!r}")
        if any(bad in f for bad in _REFUSED_FLAGS):
            raise ValueError(
                f"flags: '{f}' lets the compiler assume no NaN/infinity or reorder arithmetic, "
                "which breaks the input checks and changes results; leave it out"
            )
        out.append(f)
    return out


def _private_dir(path: pathlib.Path, what: str) -> None:
    """Raises UnsafeCacheError unless ``path`` is a real directory owned by the user and
    writable by nobody else."""
    st = os.lstat(path)
    if stat.S_ISLNK(st.st_mode):
        raise UnsafeCacheError(f"{what} {path} is a symbolic link: refusing to use it")
    if not stat.S_ISDIR(st.st_mode):
        raise UnsafeCacheError(f"{what} {path} is not a directory")
    if st.st_uid != os.getuid():
        raise UnsafeCacheError(f"{what} {path} is owned by uid {st.st_uid}, not by you")
    if st.st_mode & 0o022:
        raise UnsafeCacheError(
            f"{what} {path} is writable by others (mode {stat.S_IMODE(st.st_mode):o}): "
            "chmod go-w it, or pass cache_dir= a private directory"
        )


def _checked_root(root: pathlib.Path) -> pathlib.Path:
    """Makes the cache root (0700) if missing and checks it and the directories above it."""
    root = pathlib.Path(os.path.abspath(root))
    if not os.path.lexists(root):
        root.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
        try:
            root.mkdir(mode=0o700)
        except FileExistsError:
            pass
    _private_dir(root, "the cache directory")
    for parent in root.parents:
        st = os.stat(parent)
        if st.st_uid not in (0, os.getuid()):
            raise UnsafeCacheError(
                f"{parent}, above the cache directory, is owned by uid {st.st_uid}: another "
                "user could replace the cache; pass cache_dir= a private directory"
            )
        if st.st_mode & 0o002 and not st.st_mode & stat.S_ISVTX:
            raise UnsafeCacheError(
                f"{parent}, above the cache directory, is writable by everyone without the "
                "sticky bit; pass cache_dir= a private directory"
            )
    return root


def _open_library(library: pathlib.Path) -> int:
    """Opens the library without following links and checks what was opened: a regular file
    owned by the user, writable by nobody else. Returns the descriptor."""
    try:
        fd = os.open(library, os.O_RDONLY | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0))
    except OSError as e:
        if os.path.islink(library):
            raise UnsafeCacheError(f"{library} is a symbolic link: refusing to load it") from e
        raise
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise UnsafeCacheError(f"{library} is not a regular file")
        if st.st_uid != os.getuid() or st.st_mode & 0o022:
            raise UnsafeCacheError(
                f"{library} is owned by uid {st.st_uid} with mode {stat.S_IMODE(st.st_mode):o}: "
                "only a library you own and nobody else can write is loaded"
            )
    except BaseException:
        os.close(fd)
        raise
    return fd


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
        self._frame_index: dict = dict(layout["frame_index"])
        self.convention: str = layout["convention"]
        self._layout = layout["functions"]
        self.algorithms = tuple(self._layout)
        fd = _open_library(library)
        try:
            # Loaded by its path while the checked file is held open: nobody else can write
            # the folders on that path (checked), so it is the same file. (Not through
            # /proc/self/fd/N: the loader would take a later library at a reused descriptor
            # number for one it already loaded.)
            self._lib = ctypes.CDLL(str(library))
        finally:
            os.close(fd)
        self._fns = {}
        pointer = ctypes.POINTER(ctypes.c_double)
        for name, spec in self._layout.items():
            fn = getattr(self._lib, f"{prefix}_{name}")
            fn.restype = ctypes.c_int
            fn.argtypes = [pointer] * (len(spec["inputs"]) + len(spec["outputs"]))
            self._fns[name] = fn
        self._self_test()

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
        # The Model's resolution (a link before a joint of the same name), made when compiled.
        k = self._frame_index.get(frame)
        if k is None:
            shown = ", ".join(sorted(self._frame_index))
            raise ValueError(f"frame '{frame}' was not compiled (compiled: {shown})")
        return k

    def _self_test(self) -> None:
        """Every function must refuse a NaN input (status 1): flags or a compiler that assume
        finite math would return numbers instead."""
        for name, spec in self._layout.items():
            args = []
            for k, (arg, size) in enumerate(spec["inputs"]):
                a = np.zeros(size) if arg != "q" else np.asarray(self.model.neutral(), float)
                if k == 0:
                    a = a.copy()
                    a[0] = np.nan
                args.append(a)
            outs = [np.empty(tuple(shape)) for _, shape in spec["outputs"]]
            pointer = ctypes.POINTER(ctypes.c_double)
            status = self._fns[name](*[x.ctypes.data_as(pointer) for x in args + outs])
            if status != 1:
                raise RuntimeError(
                    f"the compiled {name} did not refuse a NaN input (status {status}): the "
                    "compiler or its flags assume finite math; compile without such flags"
                )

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
    libraries are kept (default ``default_cache_dir()``; it and each entry must be private to
    you, see the module notes); ``compiler``: the C compiler, a program or a command line
    (default ``$CC``, then cc, gcc, clang; a given one that is not found is an error);
    ``flags``: flags added to ``-std=c99 -fPIC -shared`` (a list, or one string split as a
    shell would); flags that assume finite math or reorder arithmetic (``-ffast-math``,
    ``-Ofast``, ``-ffinite-math-only``, ``-fno-honor-nans``, ``-funsafe-math-optimizations``,
    …) are refused, and the loaded library must refuse a NaN input; ``max_ops``: the
    generator's size limit (operations per function, at most 20000000).
    Raises ValueError for bad arguments or a model the generator refuses,
    CompilerNotFoundError without a compiler, UnsafeCacheError for a cache others could
    write, RuntimeError when compilation fails, the library does not refuse NaN, or the
    cache cannot be read or written.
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
    if isinstance(flags, str):
        flags = shlex.split(flags)
    flags = _check_flags(list(flags))
    prefix, header, source, layout = model._generate_c(algorithms, frames, convention, max_ops)
    command = [*_find_compiler(compiler), *DEFAULT_FLAGS, *flags]
    key = hashlib.sha256(("\0".join(command) + "\0" + header + source).encode()).hexdigest()
    asked = pathlib.Path(cache_dir) if cache_dir is not None else default_cache_dir()
    try:
        root = _checked_root(asked)
        directory = root / f"{prefix}-{key[:20]}"
        library = directory / f"lib{prefix}.so"
        if os.path.lexists(directory):
            _private_dir(directory, "the cache entry")
        if not os.path.lexists(library):
            _build(command, prefix, header, source, root, directory, library)
        return CompiledModel(model, library, prefix, layout)
    except OSError as e:
        raise RuntimeError(f"compile: {e.strerror or e} ({e.filename or asked})") from e


def _build(
    command: list,
    prefix: str,
    header: str,
    source: str,
    root: pathlib.Path,
    directory: pathlib.Path,
    library: pathlib.Path,
) -> None:
    # Built in a fresh private directory, then renamed into place: a concurrent or
    # interrupted build never leaves a half-written library under the key.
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
        os.chmod(work / f"lib{prefix}.so", 0o700)
        try:
            work.rename(directory)
        except OSError:
            if not os.path.lexists(library):  # not another process's build of the same key
                raise
    finally:
        if work.exists():
            shutil.rmtree(work, ignore_errors=True)
