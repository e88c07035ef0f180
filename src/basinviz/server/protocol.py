"""Control messages of the WebSocket protocol (JSON, validated with pydantic).

Client → server messages carry a ``type`` field; every other field is checked against the
models below (unknown fields are rejected so typos do not pass silently). Geometry travels
server → client as binary frames in the codec's format (``docs/FORMAT.md``); everything else
server → client is JSON with a ``type`` field (``hello``, ``started``, ``catalog``,
``progress``, ``slice``, ``orbit``, ``orbit_part``, ``error``, ``state``).

Validation is strict (``"9"`` is not 9, ``true`` is not 1.0) and every number must be finite;
domains must have a usable extent on every axis, view directions must be non-zero (issue 14).
"""
from __future__ import annotations

from typing import Annotated, Literal, Union

import math

from .budget import MAX_TRIANGLES, MIN_TRIANGLES
from pydantic import AfterValidator, BaseModel, ConfigDict, Field, TypeAdapter, ValidationError

from ..systems.spec import MAX_COORD, check_domain

Vec3 = tuple[float, float, float]


def _domain(box):
    check_domain(box)  # the one domain rule of every front end (SpecError is a ValueError)
    return box


def _nonzero(v):
    if v is not None and math.hypot(*v) == 0.0:
        raise ValueError("must be a non-zero vector")
    return v


def _point(v):
    if max(abs(c) for c in v) > MAX_COORD:
        raise ValueError(f"coordinates must be within ±{MAX_COORD:g}")
    return v


def _name(v: str):
    bad = next((c for c in v if ord(c) < 32 or ord(c) == 127), None)
    if bad is not None:
        raise ValueError(f"control character {bad!r} not allowed in a name")
    return v


Domain = Annotated[tuple[Vec3, Vec3], AfterValidator(_domain)]
Direction = Annotated[Vec3, AfterValidator(_nonzero)]
Point = Annotated[Vec3, AfterValidator(_point)]


class _Msg(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False)


class Settings(_Msg):
    """Refinement settings; ``None`` keeps the current value."""

    max_level: int | None = Field(None, ge=3, le=16)
    curvature: float | None = Field(None, ge=0.0, le=180.0, description="degrees (§3.1.1)")
    smoothing: float | None = Field(None, ge=0.0, le=1.0, description="§2.3 factor, 0 = off")
    edge_search: int | None = Field(None, ge=0, le=5, description="bisection steps per edge")
    max_iter: int | None = Field(None, ge=1, description="iteration budget per point")
    check_every: int | None = Field(None, ge=1, le=4096, description="iterations between attractor checks")
    tol: float | None = Field(None, gt=0.0, le=1.0, description="fixed point / cycle tolerance")
    dt: float | None = Field(None, gt=0.0, le=10.0, description="flows: integration step")
    triangle_budget: int | None = Field(None, ge=MIN_TRIANGLES, le=MAX_TRIANGLES,
                                        description="triangles the session may draw (server/budget.py)")


class Custom(_Msg):
    """A user-defined system in the expression language."""

    kind: Literal["map", "flow"] = "map"
    equations: str = Field(..., max_length=20_000)
    params: dict[str, float] = Field(default_factory=dict)
    domain: Domain | None = None
    name: Annotated[str, AfterValidator(_name)] = Field("custom", max_length=64)


class Start(_Msg):
    type: Literal["start"]
    system: str | None = Field(None, max_length=64)
    custom: Custom | None = None
    params: dict[str, float] = Field(default_factory=dict)
    domain: Domain | None = None
    settings: Settings = Field(default_factory=Settings)
    view: Direction | None = None


class View(_Msg):
    type: Literal["view"]
    dir: Direction
    position: Vec3 | None = None


class Pause(_Msg):
    type: Literal["pause"]


class Resume(_Msg):
    type: Literal["resume"]


class SetSettings(Settings):
    type: Literal["settings"]


class SlicePreview(_Msg):
    type: Literal["slice_preview"]
    axis: Literal[0, 1, 2]
    at: float = Field(..., ge=0.0, le=1.0, description="position as a fraction of the domain")
    res: int = Field(256, ge=8, le=1024)


class SliceFull(_Msg):
    type: Literal["slice_full"]
    axis: Literal[0, 1, 2]
    at: float = Field(..., ge=0.0, le=1.0)
    res: int = Field(256, ge=8, le=2048)


class Pick(_Msg):
    type: Literal["pick"]
    point: Point
    steps: int = Field(500, ge=1, le=20_000)


class Ping(_Msg):
    type: Literal["ping"]


class Resync(_Msg):
    """The client lost track of the model (e.g. a frame it could not decode): send it afresh."""

    type: Literal["resync"]


class Ack(_Msg):
    """Flow control (server/flow.py, docs/PROTOCOL.md): the client has applied ``frames`` geometry
    frames of codec stream ``stream`` of ``generation`` (counted from that stream's first frame)."""

    type: Literal["ack"]
    generation: int = Field(..., ge=0)
    stream: int = Field(..., ge=0)
    frames: int = Field(..., ge=0)


ClientMessage = Annotated[
    Union[Start, View, Pause, Resume, SetSettings, SlicePreview, SliceFull, Pick, Ping, Resync, Ack],
    Field(discriminator="type"),
]
_adapter = TypeAdapter(ClientMessage)


class ProtocolError(ValueError):
    """A client message that cannot be accepted; ``str()`` names the problem."""


def parse_message(text: str | bytes):
    """Parse and validate one client message; raise :class:`ProtocolError` naming the problem."""
    try:
        return _adapter.validate_json(text)
    except ValidationError as e:
        problems = []
        for err in e.errors()[:5]:
            where = ".".join(str(p) for p in err.get("loc", ()))
            problems.append(f"{where}: {err['msg']}" if where else err["msg"])
        raise ProtocolError("invalid message: " + "; ".join(problems)) from None
