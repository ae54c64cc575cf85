//! Points and partial derivatives of surfaces, on grids and at scattered pairs.
//!
//! At each `(u, v)` the kernel takes the `p + 1` and `q + 1` non-zero basis functions
//! and their derivatives in each direction (A2.3: row 0 is A2.2's values) and sums the
//! tensor product over the span's `(p + 1) x (q + 1)` control points: The NURBS Book,
//! A3.6 (A3.5 where only the point is asked for: the same loop, one row). A rational
//! surface sums its weighted points `(w P, w)` the same way and then applies A4.4's
//! quotient rule (A4.3's projection for the point).
//!
//! One parameter, one answer: the basis values depend only on the knots, the span and
//! the parameter, and the sums run in the same order at every point, so a grid, a list
//! of pairs, a single point, any chunking across threads and any order of points give
//! the same bits (and `S(u, v)` is the `(0, 0)` entry of the derivatives, bit for bit).
//! From [`crate::bspline::PARALLEL_MIN`] points the work is split into fixed chunks on
//! the configured threads ([`crate::threads`]).

use super::{Direction, Surface};
use crate::basis::{self, check_finite, check_len, check_params, BasisScratch};
use crate::bspline::PARALLEL_MIN;
use crate::error::{Error, ErrorKind, Result};
use crate::knots::find_span;
use crate::threads::for_each_chunk;
use crate::validate;

/// The highest derivative order a surface evaluates (`nu`): the quotient rule's
/// binomials and the sizes `(nu + 1)^2` per point stay far inside `f64` and memory.
pub const MAX_ORDER: usize = 64;

/// Points per parallel task.
const CHUNK: usize = 1 << 12;

/// One direction's basis at one parameter: the span and `(order + 1) x (degree + 1)`
/// values, row `k` the `k`-th derivatives.
type Side<'a> = (usize, &'a [f64]);

/// Work space of one thread.
struct Sums {
    /// `(q + 1) x width`: the u sums of the span's columns (A3.5's `temp`).
    temp: Vec<f64>,
    /// `(order + 1)^2 x width`: the homogeneous derivatives.
    skl: Vec<f64>,
    /// Pascal's triangle `(order + 1)^2` for A4.4.
    binomial: Vec<f64>,
}

impl Sums {
    fn new(surface: &Surface, order: usize) -> Sums {
        let k = order + 1;
        let width = surface.width();
        let mut binomial = vec![0.0; k * k];
        for n in 0..k {
            binomial[n * k] = 1.0;
            for j in 1..=n {
                binomial[n * k + j] = binomial[(n - 1) * k + j - 1] + binomial[(n - 1) * k + j];
            }
        }
        Sums {
            temp: vec![0.0; (surface.degree[1] + 1) * width],
            skl: vec![0.0; k * k * width],
            binomial,
        }
    }
}

impl Surface {
    /// The values summed per control point: `dim`, or `dim + 1` when rational.
    fn width(&self) -> usize {
        self.net.dim + usize::from(self.weights.is_some())
    }

    /// The point `S(u, v)`.
    pub fn point(&self, u: f64, v: f64) -> Result<Vec<f64>> {
        let mut out = vec![0.0; self.net.dim];
        self.evaluate_at_into(&[u, v], &mut out)?;
        Ok(out)
    }

    /// The points at the pairs `uv` (flat `[u0, v0, u1, v1, ...]`) into `out`
    /// (`(m, dim)`). On error `out` is untouched.
    pub fn evaluate_at_into(&self, uv: &[f64], out: &mut [f64]) -> Result<()> {
        self.derivatives_at_into(uv, 0, out)
    }

    /// The points on the grid `us x vs` into `out` (`(len(us), len(vs), dim)`).
    pub fn evaluate_grid_into(&self, us: &[f64], vs: &[f64], out: &mut [f64]) -> Result<()> {
        self.derivatives_grid_into(us, vs, 0, out)
    }

    /// The partial derivatives `d^(k+l) S / du^k dv^l` for `k, l <= order` at the pairs
    /// `uv` into `out`, laid out `(m, order + 1, order + 1, dim)`.
    pub fn derivatives_at_into(&self, uv: &[f64], order: usize, out: &mut [f64]) -> Result<()> {
        let (pairs, rest) = uv.as_chunks::<2>();
        if !rest.is_empty() {
            return Err(Error::Ragged {
                argument: "uv",
                len: uv.len(),
                dim: 2,
            });
        }
        check_order(order)?;
        let us: Vec<f64> = pairs.iter().map(|p| p[0]).collect();
        let vs: Vec<f64> = pairs.iter().map(|p| p[1]).collect();
        self.check(Direction::U, &us)?;
        self.check(Direction::V, &vs)?;
        let block = (order + 1) * (order + 1) * self.net.dim;
        let expected = validate::values_for(
            "uv",
            pairs.len(),
            "the number of values",
            &[pairs.len(), block],
        )?;
        check_len("out", out.len(), expected)?;
        let (p, q) = (self.degree[0], self.degree[1]);
        let work = |chunk: &[[f64; 2]], o: &mut [f64]| {
            let mut sums = Sums::new(self, order);
            let (mut su, mut sv) = (BasisScratch::new(p), BasisScratch::new(q));
            let mut nu = vec![0.0; (order + 1) * (p + 1)];
            let mut nv = vec![0.0; (order + 1) * (q + 1)];
            for (pair, o) in chunk.iter().zip(o.chunks_exact_mut(block)) {
                let iu = self.basis_at(Direction::U, pair[0], order, &mut nu, &mut su);
                let iv = self.basis_at(Direction::V, pair[1], order, &mut nv, &mut sv);
                self.at((iu, &nu), (iv, &nv), order, &mut sums, o);
            }
        };
        if pairs.len() >= PARALLEL_MIN {
            for_each_chunk(pairs, out, CHUNK, block, &work);
        } else {
            work(pairs, out);
        }
        Ok(())
    }

    /// The partial derivatives for `k, l <= order` on the grid `us x vs` into `out`,
    /// laid out `(len(us), len(vs), order + 1, order + 1, dim)`. Each direction's basis
    /// is computed once per parameter.
    pub fn derivatives_grid_into(
        &self,
        us: &[f64],
        vs: &[f64],
        order: usize,
        out: &mut [f64],
    ) -> Result<()> {
        check_order(order)?;
        self.check(Direction::U, us)?;
        self.check(Direction::V, vs)?;
        let block = (order + 1) * (order + 1) * self.net.dim;
        let expected = validate::values_for(
            "u",
            us.len(),
            "the number of values",
            &[us.len(), vs.len(), block],
        )?;
        check_len("out", out.len(), expected)?;
        if expected == 0 {
            return Ok(());
        }
        let (p, q) = (self.degree[0], self.degree[1]);
        let rows_v = (order + 1) * (q + 1);
        let mut basis_v = validate::zeros(
            "v",
            vs.len(),
            "the number of basis values",
            vs.len() * rows_v,
        )?;
        let mut scratch = BasisScratch::new(q);
        let spans_v: Vec<usize> = vs
            .iter()
            .zip(basis_v.chunks_exact_mut(rows_v))
            .map(|(&v, b)| self.basis_at(Direction::V, v, order, b, &mut scratch))
            .collect();
        let row = vs.len() * block;
        let (w, n_v, ku) = (self.width(), self.net.n_v, order.min(p));
        let work = |chunk: &[f64], o: &mut [f64]| {
            let mut sums = Sums::new(self, order);
            let mut su = BasisScratch::new(p);
            let mut nu = vec![0.0; (order + 1) * (p + 1)];
            // Every column's u sums at this u, once for all the v of the row.
            let mut columns = vec![0.0; (ku + 1) * n_v * w];
            for (&u, o) in chunk.iter().zip(o.chunks_exact_mut(row)) {
                let iu = self.basis_at(Direction::U, u, order, &mut nu, &mut su);
                for (kk, c) in columns.chunks_exact_mut(n_v * w).enumerate() {
                    self.column_sums(iu, &nu[kk * (p + 1)..][..p + 1], 0, n_v, c);
                }
                let cells = o.chunks_exact_mut(block).zip(basis_v.chunks_exact(rows_v));
                for ((o, nv), &iv) in cells.zip(&spans_v) {
                    sums.skl.fill(0.0);
                    for (kk, c) in columns.chunks_exact(n_v * w).enumerate() {
                        let span = &c[(iv - q) * w..][..(q + 1) * w];
                        self.along_v(span, (iv, nv), kk, order, &mut sums.skl);
                    }
                    self.project_into(order, &sums, o);
                }
            }
        };
        if us.len() * vs.len() >= PARALLEL_MIN {
            for_each_chunk(us, out, (CHUNK / vs.len()).max(1), row, &work);
        } else {
            work(us, out);
        }
        Ok(())
    }

    /// Every parameter of direction `d` is finite and, unless the surface is closed
    /// in `d` (it then wraps), inside the domain.
    fn check(&self, d: Direction, ts: &[f64]) -> Result<()> {
        let r = if self.periodic[d.index()] {
            check_finite(ts)
        } else {
            let (a, b) = self.domain(d);
            check_params(ts, a, b)
        };
        r.map_err(|e| d.error(e))
    }

    /// `t` wrapped into the domain where the surface is closed in `d` (as a closed
    /// curve wraps its parameter: the period's end evaluates in the last span).
    fn wrap(&self, d: Direction, t: f64) -> f64 {
        if !self.periodic[d.index()] {
            return t;
        }
        let (a, b) = self.domain(d);
        if a <= t && t <= b {
            return if t == b && self.degree[d.index()] == 0 {
                a
            } else {
                t
            };
        }
        let w = a + (t - a).rem_euclid(b - a);
        if w < b {
            w
        } else {
            a
        }
    }

    /// The span of `t` in direction `d` and its basis functions with their
    /// derivatives up to `order` into `out` (A2.1, A2.3).
    fn basis_at(
        &self,
        d: Direction,
        t: f64,
        order: usize,
        out: &mut [f64],
        scratch: &mut BasisScratch,
    ) -> usize {
        let i = d.index();
        let t = self.wrap(d, t);
        let p = self.degree[i];
        let knots = self.knots[i].values();
        let span = find_span(knots, p, self.n_control(d) - 1, t);
        basis::derivatives_into(knots, span, t, p, order, out, scratch);
        span
    }

    /// The derivatives `(order + 1, order + 1, dim)` at one point from its two bases:
    /// A3.6 in A3.5's order, the u sums of the span's `q + 1` columns first, then the
    /// v sums of those. A grid computes the u sums of every column once per u
    /// ([`Self::column_sums`] over all `n_v`) and takes the same `q + 1` of them: the
    /// same operations in the same order, so the same bits.
    fn at(&self, (su, nu): Side<'_>, v: Side<'_>, order: usize, sums: &mut Sums, out: &mut [f64]) {
        let (p, q) = (self.degree[0], self.degree[1]);
        sums.skl.fill(0.0);
        for kk in 0..=order.min(p) {
            self.column_sums(
                su,
                &nu[kk * (p + 1)..][..p + 1],
                v.0 - q,
                q + 1,
                &mut sums.temp,
            );
            self.along_v(&sums.temp, v, kk, order, &mut sums.skl);
        }
        self.project_into(order, sums, out);
    }

    /// The point's derivatives from the homogeneous sums: A4.4 for a rational surface.
    fn project_into(&self, order: usize, sums: &Sums, out: &mut [f64]) {
        if self.weights.is_some() {
            project(&sums.skl, order, self.net.dim, &sums.binomial, out);
        } else {
            out.copy_from_slice(&sums.skl);
        }
    }

    /// A3.5's inner sum: `T_c = sum_r bu_r P_{su-p+r, c}` for the `n_cols` columns from
    /// `first`, `r` ascending from zero, into `out` (`n_cols x width`).
    fn column_sums(&self, su: usize, bu: &[f64], first: usize, n_cols: usize, out: &mut [f64]) {
        let (p, w, n_v) = (self.degree[0], self.width(), self.net.n_v);
        let out = &mut out[..n_cols * w];
        out.fill(0.0);
        for (r, &b) in bu.iter().enumerate() {
            let row = &self.homogeneous[((su - p + r) * n_v + first) * w..][..n_cols * w];
            for (t, x) in out.iter_mut().zip(row) {
                *t += b * x;
            }
        }
    }

    /// A3.6's outer sums: `SKL[kk][l] += sum_s N^(l)_{sv-q+s}(v) T_s` for every
    /// `l <= order` from the span's column sums `span` (`(q + 1) x width`).
    fn along_v(&self, span: &[f64], (_, nv): Side<'_>, kk: usize, order: usize, skl: &mut [f64]) {
        let (q, w, k) = (self.degree[1], self.width(), order + 1);
        for l in 0..=order.min(q) {
            let bv = &nv[l * (q + 1)..][..q + 1];
            let o = &mut skl[(kk * k + l) * w..][..w];
            for (b, t) in bv.iter().zip(span.chunks_exact(w)) {
                for (oc, x) in o.iter_mut().zip(t) {
                    *oc += b * x;
                }
            }
        }
    }
}

/// A4.4 (The NURBS Book, p. 137): the derivatives of `S = A / w` from the homogeneous
/// ones `skl` (`(order + 1)^2 x (dim + 1)`, the last coordinate `w`'s):
/// `S_kl = (A_kl - sum_j C(l,j) w_0j S_k,l-j - sum_i C(k,i) w_i0 S_k-i,l
/// - sum_i C(k,i) sum_j C(l,j) w_ij S_k-i,l-j) / w_00`, in the book's order.
fn project(skl: &[f64], order: usize, dim: usize, binomial: &[f64], out: &mut [f64]) {
    let (k1, d) = (order + 1, dim + 1);
    let w = |k: usize, l: usize| skl[(k * k1 + l) * d + dim];
    let bin = |n: usize, j: usize| binomial[n * k1 + j];
    for k in 0..=order {
        for l in 0..=order {
            for c in 0..dim {
                let s = |k: usize, l: usize, out: &[f64]| out[(k * k1 + l) * dim + c];
                let mut v = skl[(k * k1 + l) * d + c];
                for j in 1..=l {
                    v -= bin(l, j) * w(0, j) * s(k, l - j, out);
                }
                for i in 1..=k {
                    v -= bin(k, i) * w(i, 0) * s(k - i, l, out);
                    let mut v2 = 0.0;
                    for j in 1..=l {
                        v2 += bin(l, j) * w(i, j) * s(k - i, l - j, out);
                    }
                    v -= bin(k, i) * v2;
                }
                out[(k * k1 + l) * dim + c] = v / w(0, 0);
            }
        }
    }
}

/// `order <= MAX_ORDER` (the derivative order `nu`), else [`Error::TooLarge`].
pub fn check_order(order: usize) -> Result<()> {
    if order > MAX_ORDER {
        return Err(Error::TooLarge {
            argument: "nu",
            value: order,
            what: "the derivative order",
            needed: order,
            limit: MAX_ORDER,
            kind: ErrorKind::Parameter,
        });
    }
    Ok(())
}
