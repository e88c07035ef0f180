"""Control messages of the WebSocket protocol (JSON, validated with pydantic).

Client → server messages carry a ``type`` field; every other field is checked against the
models below (unknown fields are rejected so typos do not pass silently). Geometry travels
server → client as binary frames in the codec's format (``docs/FORMAT.md``); everything else
server → client is JSON with a ``type`` field (``hello``, ``started``, ``catalog``,
``progress``, ``slice``, ``orbit``, ``error``, ``state``).
"""
from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError

Vec3 = tuple[float, float, float]


class _Msg(BaseModel):
    model_config = ConfigDict(extra="forbid")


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


class Custom(_Msg):
    """A user-defined system in the expression language."""

    kind: Literal["map", "flow"] = "map"
    equations: str = Field(..., max_length=20_000)
    params: dict[str, float] = Field(default_factory=dict)
    domain: tuple[Vec3, Vec3] | None = None
    name: str = "custom"


class Start(_Msg):
    type: Literal["start"]
    system: str | None = Field(None, max_length=64)
    custom: Custom | None = None
    params: dict[str, float] = Field(default_factory=dict)
    domain: tuple[Vec3, Vec3] | None = None
    settings: Settings = Field(default_factory=Settings)
    view: Vec3 | None = None


class View(_Msg):
    type: Literal["view"]
    dir: Vec3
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
    point: Vec3
    steps: int = Field(500, ge=1, le=20_000)


class Ping(_Msg):
    type: Literal["ping"]


class Resync(_Msg):
    """The client lost track of the model (e.g. a frame it could not decode): send it afresh."""

    type: Literal["resync"]


ClientMessage = Annotated[
    Union[Start, View, Pause, Resume, SetSettings, SlicePreview, SliceFull, Pick, Ping, Resync],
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
