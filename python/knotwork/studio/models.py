"""The studio's JSON API: request and response models (they are its OpenAPI schema).

Requests are strict: numbers must be finite JSON numbers (``NaN`` and ``Infinity``,
which Python's ``json`` accepts, are refused), integers must be integers, booleans
booleans, and unknown fields are an error. Sizes are bounded so that one request
cannot make the server compute for long.

This module does not use ``from __future__ import annotations``: pydantic reads the
annotations at run time, and ``X | None`` would not evaluate on Python 3.9.
"""

from typing import Annotated, Any, Literal, Optional

from pydantic import BaseModel, ConfigDict, Field

__all__ = [
    "MAX_DEGREE",
    "MAX_POINTS",
    "CurveResponse",
    "CurveSpec",
    "EditRequest",
    "ErrorResponse",
    "Health",
    "InitialResponse",
    "KnotType",
    "LoadRequest",
    "Preset",
    "PresetList",
    "SaveResponse",
    "SymbolicResponse",
]

#: The most control points (and weights) one request may carry.
MAX_POINTS = 2000
#: The most knots one request may carry.
MAX_KNOTS = MAX_POINTS + 2 * 64 + 1
#: The highest degree the studio draws (the core has no such limit).
MAX_DEGREE = 64

_STRICT = ConfigDict(strict=True, extra="forbid", allow_inf_nan=False)
_OUT = ConfigDict(extra="forbid")

#: The knot types of the page (the notes' uniform kinds, and any vector).
KnotType = Literal["clamped", "unclamped", "closed", "custom"]

Finite = Annotated[float, Field(allow_inf_nan=False)]
Point = Annotated[list[Finite], Field(min_length=2, max_length=2, description="[x, y]")]
Interval = Annotated[list[float], Field(min_length=2, max_length=2, description="[a, b]")]
Range = Annotated[
    list[int],
    Field(min_length=2, max_length=2, description="[start, stop): indices into curve.u"),
]


class CurveSpec(BaseModel):
    """What the page edits: one 2D curve, the parameter ``u`` and the selection."""

    model_config = _STRICT

    kind: Literal["bezier", "bspline"] = Field(
        default="bspline", description="a Bezier curve (degree = points - 1) or a B-spline"
    )
    knot_type: KnotType = Field(
        default="clamped",
        description=(
            "B-spline knots: clamped (the notes' open uniform, eq. 1.3), unclamped "
            "(periodic uniform 0, 1, 2, ...), closed (the notes' closed periodic curve "
            "on the distinct points, with the `knots` given or uniform), or custom "
            "(the `knots` given)"
        ),
    )
    degree: int = Field(
        default=3, ge=0, le=MAX_DEGREE, description="the degree p (order k = p + 1)"
    )
    control_points: list[Point] = Field(
        default=..., min_length=1, max_length=MAX_POINTS, description="the control points [x, y]"
    )
    knots: Optional[list[Finite]] = Field(
        default=None,
        max_length=MAX_KNOTS,
        description="the knots: custom, or closed (n + 2 p + 1 of them, periodic spacing)",
    )
    periodic: bool = Field(
        default=False, description="custom knots only: a periodic curve on the points as given"
    )
    weights: Optional[list[Finite]] = Field(
        default=None,
        max_length=MAX_POINTS,
        description="NURBS weights, one per control point (a knotwork.NURBS)",
    )
    t: Finite = Field(
        default=0.5,
        ge=0.0,
        le=1.0,
        description="the parameter as a fraction of the domain: u = a + t (b - a)",
    )
    selected: Optional[int] = Field(
        default=None, ge=0, description="the selected control point (its influence is returned)"
    )
    samples: int = Field(default=400, ge=16, le=20000, description="about how many curve samples")
    basis: bool = Field(default=True, description="whether to return the basis functions")
    name: Optional[str] = Field(default=None, max_length=200, description="the curve's name")
    notation: Literal["degree", "order"] = Field(
        default="degree", description="N_{i,p} by degree, or the notes' N_{i,k} by order k = p + 1"
    )


class ErrorResponse(BaseModel):
    """Every error: a message, the error's class and the field it concerns."""

    model_config = _OUT

    error: str = Field(..., description="what is wrong, with the values")
    type: str = Field(..., description="e.g. KnotError, DegreeError, ValidationError")
    field: Optional[str] = Field(default=None, description="the request field at fault, if known")
    rule: Optional[str] = Field(
        default=None, description="knotwork's name of the rule broken, e.g. non_decreasing"
    )
    value: Any = Field(default=None, description="the offending value, where one is at fault")
    detail: Optional[list[dict[str, Any]]] = Field(default=None, description="validation details")


class Health(BaseModel):
    model_config = _OUT

    status: Literal["ok"]
    version: str


class Polyline(BaseModel):
    model_config = _OUT

    u: list[float] = Field(..., description="the parameters, increasing; every knot included")
    points: list[list[float]] = Field(..., description="P(u) for each u")


class Segment(BaseModel):
    model_config = _OUT

    interval: Interval
    range: Range
    control_points: list[list[float]] = Field(..., description="its Bezier control points")


class Piece(BaseModel):
    """A run of spans on which the curve is continuous (it jumps between two pieces)."""

    model_config = _OUT

    interval: Interval
    range: Range
    start: list[float] = Field(..., description="P(a+) = P(a), the value at its start")
    end: list[float] = Field(..., description="P(b-), the left limit at its end")
    isolated: bool = Field(..., description="the piece is one point (degree 0, say)")


class Jump(BaseModel):
    """A breakpoint where the curve jumps: a knot of multiplicity degree + 1."""

    model_config = _OUT

    u: float
    left: list[float] = Field(..., description="P(u-), the limit from the left")
    right: list[float] = Field(..., description="P(u+) = P(u), the value there")


class Continuity(BaseModel):
    model_config = _OUT

    u: float
    multiplicity: int
    order: int = Field(..., description="p - r: the curve is C^(p - r) there (-1: it may jump)")


class Frame(BaseModel):
    model_config = _OUT

    tangent: list[float] = Field(..., description="the unit tangent P'/|P'|")
    normal: list[float] = Field(..., description="the unit normal (tangent turned left)")
    curvature: float = Field(..., description="signed curvature (positive: turning left)")


class KnotInfo(BaseModel):
    model_config = _OUT

    values: list[float] = Field(..., description="the knots (for a Bezier curve: implied)")
    distinct: list[float]
    multiplicities: list[int]
    domain: Interval
    breakpoints: list[float] = Field(..., description="the distinct knots in the domain")
    knot_points: list[list[float]] = Field(..., description="P(breakpoint) for each")
    as_open: list[float] = Field(
        default=..., description="knots for the same points as a non-periodic (custom) curve"
    )
    implied: bool = Field(..., description="true for a Bezier curve's implied knots")
    erratum: Optional[str] = Field(
        default=None, description="the knots are a vector the notes misprint: what is right"
    )
    closed_rule: Optional[str] = Field(
        default=None, description="a closed curve: which knots and wrapped points close it"
    )


class Construction(BaseModel):
    model_config = _OUT

    algorithm: Literal["de_casteljau", "de_boor"]
    u: float
    t: float
    span: int = Field(..., description="knot span index j: u in [u_j, u_{j+1})")
    interval: Interval
    levels: list[list[list[float]]] = Field(
        default=..., description="every level; level 0 the span's control points, the last P(u)"
    )
    point: list[float]
    active: list[int] = Field(..., description="the control points acting on the span")
    active_functions: list[int] = Field(
        default=..., description="the basis functions non-zero on the span: j - p .. j"
    )
    hull: list[list[float]] = Field(..., description="their convex hull, counter-clockwise")
    basis_values: list[float] = Field(
        default=..., description="N_{j-p,p}(u) .. N_{j,p}(u) (R_{i,p} with weights)"
    )
    function_points: list[int] = Field(
        default=..., description="the control point each basis value multiplies"
    )
    basis_sum: float = Field(..., description="their sum (partition of unity: 1)")
    derivative: list[float] = Field(..., description="P'(u)")


class Influence(BaseModel):
    model_config = _OUT

    point: int
    intervals: list[Interval] = Field(..., description="where moving the point moves the curve")
    ranges: list[Range]


class BasisFunctionSamples(BaseModel):
    model_config = _OUT

    index: int = Field(..., description="i of N_{i,p}")
    point: int = Field(..., description="the control point it multiplies")
    start: int = Field(..., description="index into basis.u of values[0]")
    values: list[float]


class BasisSamples(BaseModel):
    model_config = _OUT

    u: list[float] = Field(..., description="parameters over the whole knot range")
    range: Interval
    degree: int
    rational: bool = Field(..., description="R_{i,p} = w_i N_{i,p} / sum w_j N_{j,p}")
    functions: list[BasisFunctionSamples]


class CurveResponse(BaseModel):
    """Everything the page draws, computed by knotwork."""

    model_config = _OUT

    kind: Literal["bezier", "bspline"]
    knot_type: KnotType
    degree: int
    periodic: bool
    control_points: list[list[float]] = Field(..., description="as edited (closed: distinct)")
    weights: Optional[list[float]]
    curve: Polyline
    pieces: list[Piece] = Field(..., description="one per continuous run of the polyline")
    jumps: list[Jump]
    knots: KnotInfo
    segments: list[Segment]
    construction: Construction
    continuity: list[Continuity] = Field(..., description="at each interior knot")
    split: Optional[list[list[list[float]]]] = Field(
        default=None, description="the control points of the two halves split at u"
    )
    frame: Optional[Frame] = Field(default=None, description="none where P'(u) = 0")
    influence: Optional[Influence]
    basis: Optional[BasisSamples]
    server_ms: float = Field(..., description="time spent computing, in milliseconds")


class SymbolicResponse(BaseModel):
    model_config = _OUT

    span: int
    interval: Interval
    exact: bool = Field(..., description="false when shown for the knots' decimal values")
    available: bool = Field(..., description="false when skipped (see note)")
    note: Optional[str]
    text: str = Field(..., description="P(u) on the span and its basis functions, plain text")
    latex: str
    mathml: Optional[dict[str, str]] = Field(
        default=None,
        description="MathML: global (in u), local (in t in [0, 1]), matrix ([t^p .. 1] M)",
    )


class SaveResponse(BaseModel):
    model_config = _OUT

    filename: str
    document: dict[str, Any] = Field(..., description="the knotwork save format")
    text: str = Field(..., description="the document as JSON text")


class LoadRequest(BaseModel):
    """The text of a saved curve (``knotwork`` JSON save format)."""

    model_config = _STRICT

    text: str = Field(..., max_length=900_000)


class EditRequest(BaseModel):
    """An operation that returns the same curve in a new form."""

    model_config = _STRICT

    op: Literal["elevate", "insert_knot"] = Field(
        default=..., description="elevate the degree by one, or insert a knot at u (same curve)"
    )
    curve: CurveSpec


class Preset(BaseModel):
    """One of the notes' examples or exercises, opened by ``/#preset=NAME``."""

    model_config = _OUT

    name: str
    title: str
    notes: str = Field(..., description="what the notes say of it")
    curve: CurveSpec


class PresetList(BaseModel):
    model_config = _OUT

    presets: list[Preset]


class InitialResponse(BaseModel):
    model_config = _OUT

    curve: CurveSpec
    source: Optional[str] = Field(default=None, description="the file it was loaded from")
