"""Knot vectors and B-spline basis functions.

The notes' names map onto knotwork's as follows (the word "open" is avoided: some books
mean clamped by it, others unclamped):

=========================================  =========================================
the notes                                  knotwork
=========================================  =========================================
non-periodic / open uniform, eq. (1.3)     :meth:`KnotVector.clamped`
periodic / non-open uniform, ``u_i=i-k``   :meth:`KnotVector.unclamped` (``0, 1, ...``)
closed periodic                            :meth:`KnotVector.closed`, ``BSpline.closed``
non-uniform                                ``KnotVector(values)``
=========================================  =========================================
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._arrays import (
    Floats,
    as_count,
    as_degree,
    as_domain,
    as_finite_scalar,
    as_flag,
    as_knots,
    as_params,
    as_scalar,
    frozen,
    renamed_keyword,
)
from ._evaluation import Extrapolation, extrapolation_name, wrapped

__all__ = [
    "KnotVector",
    "SparseBasis",
    "Triangle",
    "basis",
    "basis_derivatives",
    "basis_function",
    "basis_sparse",
    "basis_triangle",
]


class KnotVector:
    """A validated knot vector: finite, non-decreasing, at least two distinct values.

    Parameters
    ----------
    values : array_like
        The knots ``u_0 .. u_m``. They are checked, never repaired: unsorted knots
        are an error, not sorted for you.

    Examples
    --------
    >>> from knotwork import KnotVector
    >>> kv = KnotVector.clamped(5, 3)
    >>> kv.values.tolist()
    [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0, 2.0]
    >>> len(kv), kv.multiplicity(2.0), kv.span(1.5, 3)
    (9, 4, 4)
    """

    __slots__ = ("_core", "_values")

    def __init__(self, values: ArrayLike | KnotVector) -> None:
        if isinstance(values, KnotVector):
            self._core: _core.KnotVectorCore = values._core
        else:
            self._core = _core.KnotVectorCore(as_knots(values))
        self._values = frozen(self._core.values)

    @classmethod
    def _wrap(cls, core: _core.KnotVectorCore) -> KnotVector:
        kv = cls.__new__(cls)
        kv._core = core
        kv._values = frozen(core.values)
        return kv

    @classmethod
    def clamped(
        cls, n_control: int, degree: int, *, domain: tuple[float, float] | None = None
    ) -> KnotVector:
        """The notes' non-periodic ("open") uniform knots, equation (1.3).

        The integers ``0 .. n_control - degree`` with both ends repeated ``degree + 1``
        times; ``domain=(a, b)`` maps them affinely onto ``[a, b]``.

        Examples
        --------
        >>> KnotVector.clamped(4, 1).values.tolist()
        [0.0, 0.0, 1.0, 2.0, 3.0, 3.0]
        >>> KnotVector.clamped(4, 1, domain=(0, 1)).values.tolist()
        [0.0, 0.0, 0.3333333333333333, 0.6666666666666666, 1.0, 1.0]
        """
        degree = as_degree(degree)
        core = _core.KnotVectorCore.clamped(as_count(n_control, "n_control"), degree)
        return cls._mapped(core, degree, domain)

    @classmethod
    def unclamped(
        cls, n_control: int, degree: int, *, domain: tuple[float, float] | None = None
    ) -> KnotVector:
        """The notes' periodic ("non-open") uniform knots ``0, 1, ..., n_control + degree``.

        The notes write ``u_i = i - k``: any shift gives the same curve. With
        ``domain=(a, b)`` the curve's domain ``[u_degree, u_n_control]`` becomes ``[a, b]``.

        Examples
        --------
        >>> KnotVector.unclamped(4, 3).values.tolist()
        [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
        """
        degree = as_degree(degree)
        core = _core.KnotVectorCore.unclamped(as_count(n_control, "n_control"), degree)
        return cls._mapped(core, degree, domain)

    @classmethod
    def closed(cls, n_points: int, degree: int) -> KnotVector:
        """Knots of the notes' closed periodic curve on ``n_points`` points.

        The integers ``-degree .. n_points + degree``: the domain is ``[0, n_points]``.

        Examples
        --------
        >>> KnotVector.closed(4, 2).values.tolist()
        [-2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
        """
        return cls._wrap(
            _core.KnotVectorCore.closed(as_count(n_points, "n_points"), as_degree(degree))
        )

    @classmethod
    def _mapped(
        cls, core: _core.KnotVectorCore, degree: int, domain: tuple[float, float] | None
    ) -> KnotVector:
        pair = as_domain(domain)
        if pair is not None:
            core = core.mapped_to(degree, pair[0], pair[1])
        return cls._wrap(core)

    @property
    def values(self) -> Floats:
        """The knots as a read-only float64 array."""
        return self._values

    def __len__(self) -> int:
        return len(self._values)

    def __getitem__(self, index: Any) -> Any:
        return self._values[index]

    def __array__(self, dtype: Any = None, copy: Any = None) -> Floats:
        return np.asarray(self._values, dtype=dtype)

    def multiplicity(self, u: float) -> int:
        """How many knots equal ``u`` exactly.

        Examples
        --------
        >>> KnotVector([0, 0, 1, 2, 3, 3]).multiplicity(3)
        2
        """
        return int(self._core.multiplicity(as_finite_scalar(u, "u")))

    def span(self, u: float, degree: int) -> int:
        """The index ``i`` of the span ``[u_i, u_{i+1})`` of a degree-``degree`` curve with ``u``.

        Spans are half-open; the last non-empty span is closed on the right, so the end
        of the domain belongs to it. ``u`` must lie in the domain.

        Examples
        --------
        >>> kv = KnotVector([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5])  # The NURBS Book, Ex. 2.3
        >>> kv.span(2.5, 2), kv.span(5, 2)
        (4, 7)
        """
        return int(self._core.span(as_scalar(u, "u"), as_degree(degree)))

    def distinct(self) -> Floats:
        """The distinct knot values, increasing.

        Examples
        --------
        >>> KnotVector([0, 0, 1, 2, 2]).distinct().tolist()
        [0.0, 1.0, 2.0]
        """
        return np.array([v for v, _ in self._core.distinct()], dtype=np.float64)

    def multiplicities(self) -> NDArray[np.int64]:
        """The multiplicity of each distinct value, aligned with :meth:`distinct`.

        Examples
        --------
        >>> KnotVector([0, 0, 1, 2, 2]).multiplicities().tolist()
        [2, 1, 2]
        """
        return np.array([m for _, m in self._core.distinct()], dtype=np.int64)

    def domain(self, degree: int) -> tuple[float, float]:
        """The domain ``[u_degree, u_(m - degree)]`` of a degree-``degree`` curve on these knots."""
        a, b = self._core.domain(as_degree(degree))
        return float(a), float(b)

    def n_basis(self, degree: int) -> int:
        """The number of degree-``degree`` basis functions: ``len(knots) - degree - 1``."""
        degree = as_degree(degree)
        self._core.domain(degree)
        return len(self) - degree - 1

    def check_for(self, degree: int, n_control: int) -> None:
        """Checks these knots for a curve of ``n_control`` points of degree ``degree``:
        ``n_control + degree + 1`` of them, each repeated at most ``degree + 1`` times,
        a non-empty domain; else the core's :class:`~knotwork.KnotError` (or
        :class:`~knotwork.DegreeError`), whose words are the rule's one definition.

        Examples
        --------
        >>> KnotVector([0, 0, 0, 0, 1, 2, 2, 2]).check_for(3, 5)  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        knotwork.errors.KnotError: knots must number n_control + degree + 1 = 5 + 3 + 1 = 9 \
...got 8; with both ends repeated degree + 1 = 4 times (clamped) they would fit: \
[0, 0, 0, 0, 1, 2, 2, 2, 2]
        """
        self._core.check_for(as_degree(degree), as_count(n_control, "n_control"))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, KnotVector):
            return NotImplemented
        return bool(np.array_equal(self._values, other._values))

    def __hash__(self) -> int:
        return hash(self._values.tobytes())

    def __repr__(self) -> str:
        return f"KnotVector({self._values.tolist()})"

    def __reduce__(self) -> tuple[Any, ...]:
        return (KnotVector, (self._values.tolist(),))


KnotsLike = Union[KnotVector, ArrayLike]


def _knots(knots: KnotsLike) -> KnotVector:
    return knots if isinstance(knots, KnotVector) else KnotVector(knots)


def basis(knots: KnotsLike, degree: int, u: ArrayLike) -> Floats:
    """All basis functions ``N_{i,p}(u)``: the dense ``(len(u), n_basis)`` matrix.

    Cox-de Boor (The NURBS Book, A2.2) with the notes' ``0/0 = 0``. ``u`` may lie
    anywhere in the knot range ``[u_0, u_m]``, where every ``N_{i,p}`` is defined;
    partition of unity holds in the domain ``[u_p, u_(m-p)]``.

    Parameters
    ----------
    knots : KnotVector or array_like
    degree : int
    u : float or array_like
        A scalar gives a row ``(n_basis,)``; an array of shape ``s`` gives ``s + (n_basis,)``.

    Examples
    --------
    >>> from knotwork import basis
    >>> basis([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2, 2.5).tolist()  # The NURBS Book, Ex. 2.3
    [0.0, 0.0, 0.125, 0.75, 0.125, 0.0, 0.0, 0.0]
    """
    values: Floats = basis_derivatives(knots, degree, u, 0)[0]
    return values


@renamed_keyword("order", "nu")
def basis_derivatives(knots: KnotsLike, degree: int, u: ArrayLike, nu: int) -> Floats:
    """Basis functions and their derivatives up to the ``nu``-th (The NURBS Book, A2.3).

    Returns an array of shape ``(nu + 1,) + u.shape + (n_basis,)``: entry ``k`` holds
    the ``k``-th derivatives. Derivatives beyond the ``degree``-th are zero; at a knot
    the derivative is the one from the right (the left limit at the domain's end).
    ``order=``, the old name of ``nu``, still works and warns (DeprecationWarning).

    Examples
    --------
    >>> from knotwork import basis_derivatives
    >>> basis_derivatives([0, 0, 0, 1, 1, 1], 2, 0.5, 1)[1].tolist()
    [-1.0, 0.0, 1.0]
    """
    kv = _knots(knots)
    flat, shape = as_params(u)
    out = kv._core.basis(as_degree(degree), flat, as_count(nu, "nu"))
    return out.reshape((out.shape[0], *shape, out.shape[2]))


@dataclass(frozen=True)
class SparseBasis:
    """The non-zero basis functions at each parameter.

    ``values[..., j, r]`` is ``N_{first[j] + r, p}(u_j)``; ``first[j] = span - degree``.
    """

    first: NDArray[np.uint64]
    values: Floats
    n_basis: int

    def to_dense(self) -> Floats:
        """The dense matrix of :func:`basis` (or its derivatives)."""
        values = self.values
        lead = values.shape[:-2]
        dense = np.zeros((*lead, len(self.first), self.n_basis))
        rows = np.arange(len(self.first))[:, None]
        cols = self.first.astype(np.int64)[:, None] + np.arange(values.shape[-1])
        dense[..., rows, cols] = values
        return dense

    def to_scipy(self) -> Any:
        """The order-0 values as a ``scipy.sparse.csr_array`` ``(len(u), n_basis)``."""
        from scipy import sparse

        values = self.values if self.values.ndim == 2 else self.values[0]
        m, q = values.shape
        cols = self.first.astype(np.int64)[:, None] + np.arange(q)
        indptr = np.arange(0, m * q + 1, q)
        return sparse.csr_array(
            (values.reshape(-1), cols.reshape(-1), indptr), shape=(m, self.n_basis)
        )


@renamed_keyword("order", "nu")
def basis_sparse(
    knots: KnotsLike,
    degree: int,
    u: ArrayLike,
    *,
    nu: int | None = None,
    extrapolate: Extrapolation = False,
) -> SparseBasis:
    """The ``degree + 1`` non-zero basis functions at each ``u`` of the domain.

    For large problems: memory ``O(len(u) * (degree + 1))`` instead of ``O(len(u) * n)``.
    With ``nu=None`` the values have shape ``(len(u), degree + 1)``; with an integer
    ``nu`` they have shape ``(nu + 1, len(u), degree + 1)`` (the derivatives up to the
    ``nu``-th). ``order=``, the old name of ``nu``, still works and warns. With
    ``extrapolate=True`` any finite ``u`` is taken: outside the domain the polynomials
    of its first and last non-empty spans continue (scipy's
    ``BSpline.design_matrix(..., extrapolate=True)``; what ``curve(u, extrapolate=True)``
    evaluates); with ``extrapolate="periodic"`` ``u`` is wrapped into the domain
    ``[t_p, t_n]`` first, ``t_p + (u - t_p) mod (t_n - t_p)`` (scipy's
    ``design_matrix(..., extrapolate='periodic')``); else ``u`` outside the domain is a
    :class:`~knotwork.errors.DomainError`.

    Examples
    --------
    >>> from knotwork import basis_sparse
    >>> s = basis_sparse([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2, [2.5])
    >>> s.first.tolist(), s.values.tolist()
    ([2], [[0.125, 0.75, 0.125]])
    """
    kv = _knots(knots)
    degree = as_degree(degree)
    flat, _ = as_params(u)
    k = 0 if nu is None else as_count(nu, "nu")
    if extrapolation_name(extrapolate) == "periodic":
        flat, extrapolate = wrapped(flat, *kv.domain(degree)), False
    first, values = kv._core.basis_sparse(degree, flat, k, as_flag(extrapolate, "extrapolate"))
    n = kv.n_basis(degree)
    return SparseBasis(first, values[0] if nu is None else values, n)


def basis_function(knots: KnotsLike, degree: int, index: int, u: ArrayLike) -> Floats:
    """One basis function ``N_{index,degree}(u)`` (The NURBS Book, A2.4), of ``u``'s shape.

    Examples
    --------
    >>> from knotwork import basis_function
    >>> basis_function([0, 0, 1, 2, 3, 3], 1, 1, [0.5, 1.0, 1.5]).tolist()
    [0.5, 1.0, 0.5]
    """
    kv = _knots(knots)
    flat, shape = as_params(u)
    out = kv._core.basis_function(as_degree(degree), as_count(index, "index"), flat)
    return np.asarray(out).reshape(shape)


@dataclass(frozen=True)
class Triangle:
    """The notes' triangular scheme at one ``u``.

    ``rows[d]`` is ``(first, values)``: ``values[j] = N_{first + j, d}(u)``, the degree-``d``
    functions that can be non-zero at ``u``.
    """

    u: float
    span: int
    rows: list[tuple[int, Floats]]


def basis_triangle(knots: KnotsLike, degree: int, u: float) -> Triangle:
    """The whole triangle of Cox-de Boor values at ``u``, degree 0 up to ``degree``.

    Examples
    --------
    >>> from knotwork import basis_triangle
    >>> t = basis_triangle([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2, 2.5)
    >>> t.span, [(first, v.tolist()) for first, v in t.rows]
    (4, [(4, [1.0]), (3, [0.5, 0.5]), (2, [0.125, 0.75, 0.125])])
    """
    kv = _knots(knots)
    x = as_scalar(u, "u")
    span, rows = kv._core.triangle(as_degree(degree), x)
    return Triangle(x, int(span), [(int(f), np.asarray(v)) for _, f, v in rows])
