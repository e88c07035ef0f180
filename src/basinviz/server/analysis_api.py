"""REST routes of the web client's Analysis panel (docs/ANALYSIS.md): one model's measures
(``POST /api/analysis``) and a parameter sweep (``POST /api/sweep``), computed in the app's
thread pool, their classifications on the app's Dask executor when it has one (``serve
--scheduler``); bad input → 400 with the problem named."""
from __future__ import annotations

import asyncio

import numpy as np
from fastapi import HTTPException
from pydantic import BaseModel, ConfigDict, Field

from .engines import EngineError
from .protocol import Start
from .refiner_engine import build_spec

MAX_HIGHLIGHT = 20000  # general-cell centres sent for the 3D highlight


class AnalysisRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    start: Start
    level: int = Field(6, ge=4, le=7)
    samples: int = Field(20000, ge=100, le=200000)
    pairs: int = Field(20000, ge=1000, le=200000)


class SweepRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    start: Start
    param: str = Field(..., max_length=64)
    lo: float
    hi: float
    count: int = Field(..., ge=1, le=41)
    level: int = Field(5, ge=3, le=6)


def general_cells(refiner) -> list:
    """Domain-coordinate centres of the general leaves (three or more basins meet, §2.2)."""
    from ..analysis import LeafSet

    lv = LeafSet.from_refiner(refiner)
    g = np.flatnonzero(lv.kind == 2)[:MAX_HIGHLIGHT]
    lo, hi = (np.asarray(v, np.float64) for v in refiner.spec.domain)
    c = (lv.origin[g] + lv.edge()[g, None] / 2.0) / float(1 << lv.max_level)
    return np.round(lo + c * (hi - lo), 6).tolist()


def _spec(start: Start):
    try:
        return build_spec(start)
    except EngineError as e:
        raise HTTPException(400, str(e)) from None


def add_analysis_routes(app, *, pool, store, executor=None) -> None:
    """Register the two routes on ``app`` (their work runs on ``pool``; sweeps use ``store``;
    ``executor``: None, or an object whose ``get()`` gives the classification executor)."""

    def ex():
        return None if executor is None else executor.get()

    @app.post("/api/analysis")
    async def analysis(req: AnalysisRequest):
        spec = _spec(req.start)

        def run():
            from ..analysis import analyze
            from ..octree import Refiner

            e = ex()
            r = Refiner(spec, max_level=req.level, curvature=0.0, executor=e).run(emit=False)
            d = analyze(r, samples=req.samples, pairs=req.pairs, executor=e).to_dict()
            d["general_cells"] = general_cells(r)
            return d
        try:
            return await asyncio.get_running_loop().run_in_executor(pool, run)
        except ValueError as e:
            raise HTTPException(400, str(e)) from None

    @app.post("/api/sweep")
    async def sweep_route(req: SweepRequest):
        spec = _spec(req.start)

        def run():
            from ..analysis.sweep import sweep

            return sweep(spec, req.param, np.linspace(req.lo, req.hi, req.count), level=req.level,
                         store=store, executor=ex()).to_dict()
        try:
            return await asyncio.get_running_loop().run_in_executor(pool, run)
        except ValueError as e:
            raise HTTPException(400, str(e)) from None
