"""Compiling a system's kernels in a separate, killable process (issue 14).

numba compiles on first call, holding the GIL for most of the time and one process-wide
compiler lock, and cannot be interrupted: a large custom system would slow every session and
keep compiling after its client left. :func:`compile_isolated` instead runs
``python -m basinviz.classify.compile_worker`` on the spec (JSON on stdin): the child compiles
the classification kernel and the orbit kernel into numba's disk cache (``cache=True``, same
files as this process: ``systems.codegen.load_module``), and this process then only loads them.
The child is killed when ``cancel`` is set or its time budget runs out.
"""
from __future__ import annotations

import subprocess
import sys
import threading
import time
from pathlib import Path

COMPILE_SECONDS = 300.0  #: default time budget of one compilation
_children: set = set()  # running compile processes (killed by ``kill_children`` at shutdown)


class CompileError(ValueError):
    """A system's kernels could not be compiled (budget exceeded, compiler error)."""


class CompileCancelled(RuntimeError):
    """Compilation was given up because the caller's cancel event was set."""


def compiled_on_disk(spec) -> bool:
    """Whether numba's disk cache already holds the classification and orbit kernels of ``spec``."""
    from ..systems import codegen
    from .kernels import module_source

    cached = codegen.cache_dir() / "__pycache__"
    return all(any(cached.glob(f"{Path(codegen.module_path(src)).stem}.{fn}-*.nbi"))
               for src, fn in ((module_source(spec), "run_points"), (codegen.module_source(spec), "orbit")))


def compile_isolated(spec, *, cancel: threading.Event | None = None, seconds: float = COMPILE_SECONDS) -> bool:
    """Compile the kernels of ``spec`` in a child process unless they are on disk already;
    returns whether a child ran. Raises :class:`CompileCancelled` / :class:`CompileError`."""
    from .engine import prepare

    if spec.kind == "field" or compiled_on_disk(spec):
        return False
    prepare(spec)  # writes the kernel module file here first: the child must not rewrite it
    proc = subprocess.Popen([sys.executable, "-m", "basinviz.classify.compile_worker"], stdin=subprocess.PIPE,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _children.add(proc)
    try:
        proc.stdin.write(spec.to_json().encode())
        proc.stdin.close()
        deadline = time.monotonic() + seconds
        while proc.poll() is None:
            if cancel is not None and cancel.is_set():
                raise CompileCancelled("compilation cancelled")
            if time.monotonic() > deadline:
                raise CompileError(f"{spec.name}: compiling its kernels took longer than {seconds:g} s")
            time.sleep(0.05)
        if proc.returncode != 0:
            err = proc.stderr.read().decode(errors="replace").strip().splitlines()
            raise CompileError(f"{spec.name}: compiling its kernels failed: {err[-1] if err else proc.returncode}")
        return True
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stderr.close()
        _children.discard(proc)


def kill_children() -> None:
    """Kill every compile process still running (the server is shutting down)."""
    for proc in list(_children):
        if proc.poll() is None:
            proc.kill()


def _compile_here(spec) -> None:
    """Compile (into the disk cache) what a session calls: the classification kernel, the orbit kernel."""
    import numpy as np

    from ..systems.codegen import orbit_kernel
    from .detect import analyse
    from .engine import prepare

    prep = prepare(spec)
    lo, hi = (np.asarray(v, np.float64) for v in spec.domain)
    mid = np.ascontiguousarray(((lo + hi) / 2)[None])
    cat = prep.empty_catalog()
    _, state, _, tries = prep.run(cat, mid, max_iter=1)
    analyse(prep.mod, state[0], prep.p, prep.settings, cat)  # what attractor discovery calls
    prep.mod._perturb(mid[0, 0], mid[0, 1], mid[0, 2], tries[0] + 1, prep.settings.delta)
    flow = spec.kind == "flow"
    orbit_kernel(spec)(np.asarray((lo + hi) / 2), np.ascontiguousarray(spec.param_array(), np.float64), 1, flow,
                       float(spec.settings.dt) if flow else 0.0, int(spec.settings.sample_steps) if flow else 1, 1e6)


def main() -> int:
    from ..systems import SystemSpec

    _compile_here(SystemSpec.from_json(sys.stdin.read()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
