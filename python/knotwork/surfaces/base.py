"""What every surface class shares, written once: :class:`Surface`.

A surface is an immutable value over a compiled core (``knotwork._core.SurfaceCore``):
evaluation on grids and at scattered pairs, partial derivatives, the differential
geometry that follows from them (normals, fundamental forms, curvatures), equality,
hash, repr, pickling and an SVG picture. :class:`~knotwork.BSplineSurface`,
:class:`~knotwork.NURBSSurface` and :class:`~knotwork.BezierSurface` add only how
they are built and which arguments rebuild them (:meth:`Surface._state`).

Shapes follow numpy's outer product: on a grid (``grid=True``, the default) ``u`` of
shape ``s`` and ``v`` of shape ``t`` give ``s + t + (dim,)``; with ``grid=False`` they
are broadcast together and give ``broadcast(s, t) + (dim,)``; ``dim`` is dropped for a
scalar-valued surface (a control net of shape ``(n_u, n_v)``).
"""

from __future__ import annotations

from typing import Any, ClassVar, NamedTuple, TypeVar

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from .._arrays import Floats, as_count, as_flag, as_float_array, frozen, shape_error
from ..errors import ParameterError, ShapeError
from ._mesh import SurfaceMesh, tessellate
from ._queries import SurfaceClosestPoint, closest_point
from ._svg import surface_svg

__all__ = ["Curvatures", "FundamentalForms", "Surface", "SurfaceClosestPoint", "SurfaceMesh"]

S = TypeVar("S", bound="Surface")


class FundamentalForms(NamedTuple):
    """The coefficients of the first (``E, F, G``) and second (``L, M, N``) fundamental
    forms, each of the parameters' shape: ``E = S_u . S_u``, ``F = S_u . S_v``,
    ``G = S_v . S_v``, ``L = S_uu . n``, ``M = S_uv . n``, ``N = S_vv . n`` with the unit
    normal ``n = S_u x S_v / |S_u x S_v|``."""

    E: Floats
    F: Floats
    G: Floats
    L: Floats
    M: Floats
    N: Floats


class Curvatures(NamedTuple):
    """Gaussian ``K = (LN - M^2) / (EG - F^2)``, mean ``H = (EN - 2FM + GL) / (2 (EG -
    F^2))`` and principal curvatures ``k1 = H + sqrt(H^2 - K) >= k2 = H - sqrt(H^2 -
    K)``, signed with the normal ``n = S_u x S_v / |S_u x S_v|`` (a sphere whose normal
    points outwards has ``H = -1/r``)."""

    gaussian: Floats
    mean: Floats
    k1: Floats
    k2: Floats


def _as_uv(value: ArrayLike, argument: str) -> Floats:
    return as_float_array(value, argument, ParameterError)


class Surface:
    """The base of the surface classes: evaluation, geometry and value semantics.

    Subclasses keep their compiled surface in ``_core``, whether it is scalar-valued in
    ``_scalar``, the read-only net in ``_net``, and say in :meth:`_state` which
    constructor arguments rebuild them.
    """

    __slots__ = ("_core", "_net", "_scalar")
    _core: Any
    _net: Floats
    _scalar: bool

    # Every concrete class by name, so that an operation can make a surface of another
    # kind (a Bezier patch's knot insertion) without importing the module that imports it.
    _kinds: ClassVar[dict[str, type[Surface]]] = {}

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if cls.__module__.startswith(__package__ or "knotwork.surfaces"):
            Surface._kinds[cls.__name__] = cls

    def _init(self, core: Any, scalar: bool) -> None:
        self._core = core
        self._scalar = scalar
        self._net = frozen(core.control_net)

    @classmethod
    def _wrap(cls: type[S], core: Any, scalar: bool = False) -> S:
        """A surface of this class around ``core`` (already validated by the core)."""
        surface = cls.__new__(cls)
        surface._init(core, scalar)
        return surface

    def _state(self) -> dict[str, Any]:
        """The constructor's keyword arguments that rebuild this surface."""
        raise NotImplementedError

    # --- properties ---------------------------------------------------------------------

    @property
    def degree(self) -> tuple[int, int]:
        """The degrees ``(p, q)`` in u and v."""
        return int(self._core.degree("u")), int(self._core.degree("v"))

    @property
    def degree_u(self) -> int:
        """The degree ``p`` in u."""
        return int(self._core.degree("u"))

    @property
    def degree_v(self) -> int:
        """The degree ``q`` in v."""
        return int(self._core.degree("v"))

    @property
    def dim(self) -> int:
        """The dimension of the points (1 for a scalar-valued surface)."""
        return int(self._core.dim)

    @property
    def shape(self) -> tuple[int, int]:
        """The number of control points ``(n_u, n_v)``."""
        return int(self._net.shape[0]), int(self._net.shape[1])

    @property
    def control_net(self) -> Floats:
        """The control points, read-only, ``(n_u, n_v, dim)`` (``(n_u, n_v)`` if scalar)."""
        return self._net[:, :, 0] if self._scalar else self._net

    @property
    def knots_u(self) -> Floats:
        """The knots in u, read-only."""
        return frozen(self._core.knots("u").values)

    @property
    def knots_v(self) -> Floats:
        """The knots in v, read-only."""
        return frozen(self._core.knots("v").values)

    @property
    def domain_u(self) -> tuple[float, float]:
        """The domain ``[knots_u[p], knots_u[n_u]]``."""
        a, b = self._core.domain("u")
        return float(a), float(b)

    @property
    def domain_v(self) -> tuple[float, float]:
        """The domain ``[knots_v[q], knots_v[n_v]]``."""
        a, b = self._core.domain("v")
        return float(a), float(b)

    @property
    def periodic_u(self) -> bool:
        """Whether the surface is closed in u (evaluation then wraps ``u``)."""
        return bool(self._core.periodic("u"))

    @property
    def periodic_v(self) -> bool:
        """Whether the surface is closed in v (evaluation then wraps ``v``)."""
        return bool(self._core.periodic("v"))

    # --- evaluation ---------------------------------------------------------------------

    def _raw(
        self, u: ArrayLike, v: ArrayLike, nu: int, grid: bool
    ) -> tuple[Floats, tuple[int, ...]]:
        """Every derivative ``k, l <= nu``, ``shape + (nu + 1, nu + 1, dim)``, with the
        parameters' shape."""
        k, dim = nu + 1, self.dim
        if as_flag(grid, "grid"):
            fu, fv = _as_uv(u, "u"), _as_uv(v, "v")
            shape = fu.shape + fv.shape
            raw = self._core.grid(fu.reshape(-1), fv.reshape(-1), nu)
        else:
            pairs, shape = _pairs(u, v)
            raw = self._core.pairs(pairs.reshape(-1), nu)
        return raw.reshape((*shape, k, k, dim)), shape

    def _shaped(self, values: Floats) -> Floats:
        return values[..., 0] if self._scalar else values

    def __call__(
        self, u: ArrayLike, v: ArrayLike, du: int = 0, dv: int = 0, *, grid: bool = True
    ) -> Floats:
        """The points ``S(u, v)``, or with ``du, dv`` the partial derivative
        ``d^(du + dv) S / du^du dv^dv``.

        On a grid (``grid=True``) ``u`` of shape ``s`` and ``v`` of shape ``t`` give
        ``s + t + (dim,)``: ``(len(u), len(v), dim)`` for two 1-d arrays, as scipy's
        ``RectBivariateSpline`` does; with ``grid=False`` ``u`` and ``v`` are broadcast
        together, pair by pair. A parameter outside its domain raises
        :class:`~knotwork.DomainError` naming ``u`` or ``v`` (a closed direction wraps).

        Examples
        --------
        >>> from knotwork import BezierSurface
        >>> s = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])
        >>> s(0.5, 0.5).tolist()
        [0.5, 0.5, 0.25]
        >>> s([0, 1], [0, 0.5, 1]).shape
        (2, 3, 3)
        >>> s(0.5, 0.5, 1, 1).tolist()
        [0.0, 0.0, 1.0]
        >>> s([0, 1], [0, 1], grid=False).tolist()
        [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]
        """
        ku, kv = as_count(du, "du"), as_count(dv, "dv")
        raw, _ = self._raw(u, v, max(ku, kv), grid)
        return self._shaped(np.ascontiguousarray(raw[..., ku, kv, :]))

    def points(self, uv: ArrayLike) -> Floats:
        """The points at the scattered pairs ``uv``, shape ``(..., 2)`` to ``(..., dim)``.

        Examples
        --------
        >>> from knotwork import BezierSurface
        >>> s = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])
        >>> s.points([[0.5, 0.5], [1, 1]]).tolist()
        [[0.5, 0.5, 0.25], [1.0, 1.0, 1.0]]
        """
        pairs = _as_uv(uv, "uv")
        if pairs.ndim == 0 or pairs.shape[-1] != 2:
            raise shape_error("uv", "(..., 2): pairs (u, v)", pairs.shape)
        return self(pairs[..., 0], pairs[..., 1], grid=False)

    def derivatives(self, u: ArrayLike, v: ArrayLike, nu: int, *, grid: bool = True) -> Floats:
        """Every partial derivative ``d^(k + l) S / du^k dv^l`` with ``k, l <= nu`` in one
        pass (The NURBS Book, A3.6; A4.4 for a rational surface).

        Returns ``(nu + 1, nu + 1) + shape + (dim,)`` (``dim`` dropped if scalar), where
        ``shape`` is that of :meth:`__call__`; entry ``[k, l]`` is ``S_{u^k v^l}``, and
        ``[0, 0]`` the points, bit for bit.

        Examples
        --------
        >>> from knotwork import BezierSurface
        >>> s = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])
        >>> d = s.derivatives(0.5, 0.5, 1)
        >>> d.shape, d[1, 0].tolist(), d[0, 1].tolist()
        ((2, 2, 3), [1.0, 0.0, 0.5], [0.0, 1.0, 0.5])
        """
        k = as_count(nu, "nu")
        if k > _core.MAX_SURFACE_ORDER:
            raise ParameterError(
                f"nu must be at most {_core.MAX_SURFACE_ORDER}, got {k}",
                argument="nu",
                rule="size_limit",
                value=k,
            )
        raw, _ = self._raw(u, v, k, grid)
        moved = np.moveaxis(raw, (-3, -2), (0, 1))
        return self._shaped(np.ascontiguousarray(moved))

    # --- differential geometry ----------------------------------------------------------

    def _frame(
        self, u: ArrayLike, v: ArrayLike, grid: bool, nu: int
    ) -> tuple[Floats, Floats, Floats]:
        """The derivatives up to ``nu`` and the unit normal, for a 3-d surface; a point
        where ``S_u x S_v = 0`` (no tangent plane) is a ParameterError naming it."""
        if self.dim != 3:
            raise ShapeError(
                f"surface must be 3-d for normals and curvatures, got dimension {self.dim}",
                argument="surface",
                rule="dimension",
                value=self.dim,
            )
        raw, shape = self._raw(u, v, nu, grid)
        cross = np.cross(raw[..., 1, 0, :], raw[..., 0, 1, :])
        length = np.sqrt(np.einsum("...i,...i->...", cross, cross))
        bad = ~(length > 0) | ~np.isfinite(length)
        if np.any(bad):
            where = np.unravel_index(int(np.argmax(bad)), shape) if shape else ()
            uu, vv = _parameters_at(u, v, grid, where)
            raise ParameterError(
                f"(u, v) must be a regular point (S_u x S_v != 0) for a normal, got "
                f"(u, v) = ({uu}, {vv}), where |S_u x S_v| = {float(length[where])}",
                argument="(u, v)",
                rule="regular",
                value=(uu, vv),
            )
        return raw, cross / length[..., None], length

    def normals(self, u: ArrayLike, v: ArrayLike, *, grid: bool = True) -> Floats:
        """The unit normals ``S_u x S_v / |S_u x S_v|`` of a 3-d surface, ``shape + (3,)``.

        Raises :class:`~knotwork.ParameterError` (rule ``"regular"``) where ``S_u x S_v``
        vanishes (a sphere's poles, a collapsed edge).

        Examples
        --------
        >>> from knotwork import BezierSurface
        >>> s = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])
        >>> s.normals(0.5, 0.5).tolist()
        [0.0, 0.0, 1.0]
        """
        return self._frame(u, v, grid, 1)[1]

    def fundamental_forms(
        self, u: ArrayLike, v: ArrayLike, *, grid: bool = True
    ) -> FundamentalForms:
        """The first and second fundamental forms' coefficients ``E, F, G, L, M, N``.

        Examples
        --------
        >>> from knotwork import BezierSurface
        >>> s = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])
        >>> [float(x) for x in s.fundamental_forms(0, 0)]
        [1.0, 0.0, 1.0, 0.0, 1.0, 0.0]
        """
        raw, n, _ = self._frame(u, v, grid, 2)
        dot = np.einsum
        su, sv = raw[..., 1, 0, :], raw[..., 0, 1, :]
        return FundamentalForms(
            dot("...i,...i->...", su, su),
            dot("...i,...i->...", su, sv),
            dot("...i,...i->...", sv, sv),
            dot("...i,...i->...", raw[..., 2, 0, :], n),
            dot("...i,...i->...", raw[..., 1, 1, :], n),
            dot("...i,...i->...", raw[..., 0, 2, :], n),
        )

    def curvatures(self, u: ArrayLike, v: ArrayLike, *, grid: bool = True) -> Curvatures:
        """Gaussian, mean and principal curvatures (see :class:`Curvatures`).

        Examples
        --------
        >>> from knotwork import BezierSurface
        >>> s = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])
        >>> c = s.curvatures(0, 0)  # the saddle z = x y at its centre
        >>> [float(x) for x in c]
        [-1.0, 0.0, 1.0, -1.0]
        """
        e, f, g, ll, m, n = self.fundamental_forms(u, v, grid=grid)
        det = e * g - f * f
        gaussian = (ll * n - m * m) / det
        mean = (e * n - 2 * f * m + g * ll) / (2 * det)
        root = np.sqrt(np.maximum(mean * mean - gaussian, 0.0))
        return Curvatures(gaussian, mean, mean + root, mean - root)

    # --- queries ------------------------------------------------------------------------

    def closest_point(self, points: ArrayLike, *, tol: float = 1e-12) -> SurfaceClosestPoint:
        """The closest point of the surface to each query point (point inversion).

        The NURBS Book, 6.1: the surface is sampled at ``2 p + 3`` by ``2 q + 3``
        parameters inside every knot span; Newton's iteration on ``S_u . (S - P) = 0``,
        ``S_v . (S - P) = 0`` (eqs. (6.6)-(6.8)) starts from the nearest sample of each
        patch whose control points' box may hold a nearer point (16 patches at most)
        and from the nearest sample of each edge, clamped to the domain (a closed
        direction wraps; on an edge the iteration follows the edge), a step that moves
        away from the query halved, until the point moves by at most ``tol``; the
        nearest point reached is returned.

        Parameters
        ----------
        points : array_like, shape ``(..., dim)`` (``(...)`` for a scalar surface)
        tol : float, optional

        Returns
        -------
        SurfaceClosestPoint
            ``(u, v, point, distance)``, in the queries' shape.

        Examples
        --------
        >>> from knotwork.surfaces import sphere
        >>> r = sphere([0, 0, 0], 2).closest_point([3, 0, 4])
        >>> (r.point.round(12) + 0.0).tolist(), round(float(r.distance), 12)
        ([1.2, 0.0, 1.6], 3.0)
        """
        return closest_point(self, points, tol)

    def tessellate(self, tol: float = 1e-3) -> SurfaceMesh:
        """A triangle mesh within ``tol`` of the surface (chordal deviation).

        Each knot span (a patch) is halved in u and in v until every quad of the grid
        is within ``tol`` of its bilinear interpolant at its centre and at its edges'
        midpoints (a measured deviation, not a bound); a span row or column takes the
        finest level any of its patches needs, so the mesh is one grid and has no
        cracks. Two triangles per quad, zero-area ones (at a collapsed edge) left out;
        vertex normals ``S_u x S_v / |S_u x S_v|``, at a pole the mean of the faces'.

        Returns
        -------
        SurfaceMesh
            ``(vertices, faces, normals, uv)``; ``.export(path)`` writes OBJ, STL, PLY
            or glTF through trimesh (``knotwork[mesh]``).

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork.surfaces import sphere
        >>> mesh = sphere([0, 0, 0], 1).tessellate(1e-3)
        >>> mesh.faces.shape[1], bool(np.allclose(np.linalg.norm(mesh.vertices, axis=1), 1))
        (3, True)
        """
        return tessellate(self, tol)

    # --- value semantics ----------------------------------------------------------------

    def _key(self) -> tuple[Any, ...]:
        """What equality and the hash compare: the class, scalar-ness and every
        constructor argument's shape and values (``-0.0`` counted as ``0.0``)."""
        fields = [np.asarray(value, dtype=float) + 0.0 for value in self._state().values()]
        return (type(self).__name__, self._scalar, *((f.shape, f.tobytes()) for f in fields))

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        assert isinstance(other, Surface)
        return self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())

    def __repr__(self) -> str:
        (a, b), (c, d) = self.domain_u, self.domain_v
        return (
            f"<{type(self).__name__} degree={self.degree} dim={self.dim} "
            f"n_control={self.shape} domain=[{a:g}, {b:g}] x [{c:g}, {d:g}]>"
        )

    def __reduce__(self) -> tuple[Any, ...]:
        return (_rebuild, (type(self), self._state()))

    def _repr_svg_(self) -> str:
        return surface_svg(self)


def _pairs(u: ArrayLike, v: ArrayLike) -> tuple[Floats, tuple[int, ...]]:
    """``u`` and ``v`` broadcast together as ``(m, 2)`` pairs, with their shape."""
    fu, fv = _as_uv(u, "u"), _as_uv(v, "v")
    try:
        bu, bv = np.broadcast_arrays(fu, fv)
    except ValueError:
        raise ShapeError(
            f"u and v must broadcast together for grid=False, got shapes {fu.shape} and {fv.shape}",
            argument="v",
            rule="broadcast",
            value=fv.shape,
        ) from None
    if bu.size > _core.MAX_VALUES // 2:
        raise ParameterError(
            f"u and v must give at most {_core.MAX_VALUES // 2} pairs, got {bu.size}",
            argument="u",
            rule="size_limit",
            value=bu.size,
        )
    return np.stack([bu.reshape(-1), bv.reshape(-1)], axis=1), bu.shape


def _parameters_at(
    u: ArrayLike, v: ArrayLike, grid: bool, where: tuple[Any, ...]
) -> tuple[float, float]:
    """The ``(u, v)`` of the result's entry ``where``."""
    fu, fv = _as_uv(u, "u"), _as_uv(v, "v")
    if grid:
        return float(fu[where[: fu.ndim]]), float(fv[where[fu.ndim :]])
    bu, bv = np.broadcast_arrays(fu, fv)
    return float(bu[where]), float(bv[where])


def _rebuild(cls: type[Surface], state: dict[str, Any]) -> Surface:
    """Unpickles a surface: its class called with the keyword arguments of ``_state``."""
    return cls(**state)
