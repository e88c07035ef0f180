"""REST routes of the web client's Analysis panel (docs/ANALYSIS.md): one model's measures
(``POST /api/analysis``; ``region``, ``min_level``, ``box_level`` as in ``analyze``) and a parameter sweep (``POST /api/sweep``), computed in the app's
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
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    start: Start
    level: int = Field(6, ge=4, le=7)
    samples: int = Field(20000, ge=100, le=200000)
    pairs: int = Field(20000, ge=1000, le=200000)
    region: tuple[tuple[float, float, float], tuple[float, float, float]] | None = None
    min_level: int = Field(3, ge=1, le=4)
    box_level: int | None = Field(None, ge=3, le=7)


def check_options(req: AnalysisRequest, spec) -> None:
    """The options that depend on the model's level and the system's domain, checked before any
    refinement (a bad region costs nothing): 400 naming the problem."""
    from ..analysis.dimension import region_lattice

    if "min_level" in req.model_fields_set and req.min_level > req.level - 3:  # the default: a note if too few
        raise HTTPException(400, f"min_level {req.min_level}: box counting needs at least 4 levels from it to the "
                                 f"model's level {req.level}; use at most {req.level - 3}")
    if req.box_level is not None and req.box_level > req.level:
        raise HTTPException(400, f"box_level {req.box_level}: the entropy boxes cannot be finer than the model's "
                                 f"level {req.level}")
    if req.region is not None:
        try:
            region_lattice(spec.domain, req.level, req.region, req.min_level)
        except ValueError as e:
            raise HTTPException(400, str(e)) from None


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
        check_options(req, spec)

        def run():
            from ..analysis import analyze
            from ..octree import Refiner

            e = ex()
            r = Refiner(spec, max_level=req.level, curvature=0.0, executor=e).run(emit=False)
            d = analyze(r, samples=req.samples, pairs=req.pairs, region=req.region, min_level=req.min_level,
                        box_level=req.box_level, executor=e).to_dict()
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
