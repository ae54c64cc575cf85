//! A naive, test-only reference for the kernels of knotwork.
//!
//! Everything here is the textbook formula written out literally, for clarity and not
//! for speed, and shares no code with the crate's kernels:
//!
//! - the Cox-de Boor recursion (the notes' (1.1) and (1.2), The NURBS Book eq. (2.5)),
//!   recursive, with the convention `0/0 = 0`, on half-open spans `[t_i, t_{i+1})`
//!   whose last non-empty one is closed on the right (the notes' closed interval in
//!   (1.2) is an erratum: it counts a knot in two spans);
//! - derivatives of the basis by The NURBS Book eq. (2.10), recursively;
//! - the curve as the literal sum `P(u) = sum_i N_{i,p}(u) P_i` over *all* `i`;
//! - de Casteljau's triangle, level by level, as the notes draw it;
//! - the Bernstein sum `sum_i C(n,i) u^i (1-u)^(n-i) P_i` for low degrees;
//! - the notes' closed periodic curve `P(u) = sum_i N_{0,k}((u - i) mod N) p_i`.
//!
//! Knots are plain slices; `end` is the right end of the range whose last non-empty
//! span is closed: `t_m` for the whole knot range, `t_n` for a curve's domain, and for
//! the basis over the whole range [`basis_end`] (the domain's end inside the domain).

/// `N_{i,0}(u)`: 1 on the half-open span `[t_i, t_{i+1})`, 0 elsewhere; at `u == end`
/// only the last non-empty span ending at `end` (the largest `i` with `t_i < end`)
/// holds `u`.
pub fn degree_zero(t: &[f64], i: usize, u: f64, end: f64) -> f64 {
    let holds = if u == end {
        t[i] < end && t[i + 1] >= end
    } else {
        t[i] <= u && u < t[i + 1]
    };
    if holds {
        1.0
    } else {
        0.0
    }
}

/// The closed end for the degree-`p` basis at `u` anywhere in `[t_0, t_m]`, as knotwork
/// defines it (`KnotVector::basis_span`): inside a non-empty domain `[t_p, t_n]` the
/// domain's end `t_n` (so that `sum_i N_{i,p}(u) P_i` is the curve there, also at `t_n`),
/// elsewhere the end `t_m` of the whole range. Both are "the last non-empty span closed
/// on the right", of the domain and of the whole range.
pub fn basis_end(t: &[f64], p: usize, u: f64) -> f64 {
    let (n, m) = (t.len() - p - 1, t.len() - 1);
    if t[p] < t[n] && t[p] <= u && u <= t[n] {
        t[n]
    } else {
        t[m]
    }
}

/// `num / den` with the convention `0/0 = 0`: a zero denominator means a zero-length
/// support, whose function is identically zero, so the whole term is zero.
fn ratio(num: f64, den: f64) -> f64 {
    if den == 0.0 {
        0.0
    } else {
        num / den
    }
}

/// `N_{i,p}(u)` by the literal Cox-de Boor recursion
/// `N_{i,p} = (u - t_i)/(t_{i+p} - t_i) N_{i,p-1} + (t_{i+p+1} - u)/(t_{i+p+1} - t_{i+1}) N_{i+1,p-1}`.
pub fn basis(t: &[f64], i: usize, p: usize, u: f64, end: f64) -> f64 {
    if p == 0 {
        return degree_zero(t, i, u, end);
    }
    let left = ratio(u - t[i], t[i + p] - t[i]) * basis(t, i, p - 1, u, end);
    let right = ratio(t[i + p + 1] - u, t[i + p + 1] - t[i + 1]) * basis(t, i + 1, p - 1, u, end);
    left + right
}

/// The `k`-th derivative `N^{(k)}_{i,p}(u)` by The NURBS Book eq. (2.10):
/// `N^{(k)}_{i,p} = p (N^{(k-1)}_{i,p-1} / (t_{i+p} - t_i) - N^{(k-1)}_{i+1,p-1} / (t_{i+p+1} - t_{i+1}))`,
/// `0/0 = 0`; derivatives of order above `p` are zero.
pub fn basis_derivative(t: &[f64], i: usize, p: usize, k: usize, u: f64, end: f64) -> f64 {
    derivative_rec(t, i, p, k, u, end, false)
}

/// The same recursion as [`basis_derivative`] with every term replaced by its absolute
/// value. Each term of the recursion carries a relative rounding error of a few `eps`,
/// so this bounds the rounding error of an evaluation (the naive one, or A2.2 / A2.3,
/// whose terms are the same products in another order) by `depth * eps * scale`.
/// For `k = 0` it equals the value itself (all terms are non-negative).
pub fn basis_derivative_scale(t: &[f64], i: usize, p: usize, k: usize, u: f64, end: f64) -> f64 {
    derivative_rec(t, i, p, k, u, end, true)
}

fn derivative_rec(t: &[f64], i: usize, p: usize, k: usize, u: f64, end: f64, abs: bool) -> f64 {
    if k == 0 {
        return basis(t, i, p, u, end);
    }
    if p == 0 {
        return 0.0;
    }
    let pf = p as f64;
    let a = ratio(pf, t[i + p] - t[i]) * derivative_rec(t, i, p - 1, k - 1, u, end, abs);
    let b =
        ratio(pf, t[i + p + 1] - t[i + 1]) * derivative_rec(t, i + 1, p - 1, k - 1, u, end, abs);
    if abs {
        a.abs() + b.abs()
    } else {
        a - b
    }
}

/// The span of `u`: the index `i` with `N_{i,0}(u) = 1` (`None` if there is none).
pub fn span(t: &[f64], u: f64, end: f64) -> Option<usize> {
    (0..t.len() - 1).find(|&i| degree_zero(t, i, u, end) == 1.0)
}

/// The number of control points of a degree-`p` curve on `t`.
pub fn n_control(t: &[f64], p: usize) -> usize {
    t.len() - p - 1
}

/// The literal sum `P^{(k)}(u) = sum_{i=0}^{n-1} N^{(k)}_{i,p}(u) P_i` over every control
/// point, on the domain `[t_p, t_n]` (so `end = t_n`), and its rounding scale
/// `sum_i |N^{(k)}_{i,p}|_abs |P_i|` per coordinate (see [`basis_derivative_scale`]).
pub fn curve_derivative(
    t: &[f64],
    p: usize,
    control: &[f64],
    dim: usize,
    k: usize,
    u: f64,
) -> (Vec<f64>, Vec<f64>) {
    let n = n_control(t, p);
    let end = t[n];
    let mut point = vec![0.0; dim];
    let mut scale = vec![0.0; dim];
    for i in 0..n {
        let nik = basis_derivative(t, i, p, k, u, end);
        let sik = basis_derivative_scale(t, i, p, k, u, end);
        for c in 0..dim {
            point[c] += nik * control[i * dim + c];
            scale[c] += sik * control[i * dim + c].abs();
        }
    }
    (point, scale)
}

/// The literal sum `P(u) = sum_i N_{i,p}(u) P_i` on the domain `[t_p, t_n]`.
pub fn curve_point(t: &[f64], p: usize, control: &[f64], dim: usize, u: f64) -> Vec<f64> {
    curve_derivative(t, p, control, dim, 0, u).0
}

/// Control points of the `k`-th derivative curve by The NURBS Book eq. (3.8) applied `k`
/// times: `Q_i = p (P_{i+1} - P_i) / (t_{i+p+1} - t_{i+1})`, `0/0 = 0`, on the knots
/// `t_1 .. t_{m-1}`. Returned with the derivative's knots and degree; the curve lies
/// in the convex hull of these points, so `max |Q_i|` bounds `|P^{(k)}|`.
pub fn derivative_control_points(
    t: &[f64],
    p: usize,
    control: &[f64],
    dim: usize,
    k: usize,
) -> (Vec<f64>, usize, Vec<f64>) {
    let (mut t, mut p, mut q) = (t.to_vec(), p, control.to_vec());
    for _ in 0..k {
        if p == 0 {
            q.iter_mut().for_each(|x| *x = 0.0);
            continue;
        }
        let n = q.len() / dim;
        let mut next = Vec::with_capacity((n - 1) * dim);
        for i in 0..n - 1 {
            let f = ratio(p as f64, t[i + p + 1] - t[i + 1]);
            for c in 0..dim {
                next.push(f * (q[(i + 1) * dim + c] - q[i * dim + c]));
            }
        }
        t = t[1..t.len() - 1].to_vec();
        p -= 1;
        q = next;
    }
    (t, p, q)
}

/// De Casteljau's triangle at `u`, literally: level 0 is the control polygon, level `r`
/// holds `b_i^r = (1 - u) b_i^{r-1} + u b_{i+1}^{r-1}`, the last level is the point.
pub fn de_casteljau(control: &[f64], dim: usize, u: f64) -> Vec<Vec<f64>> {
    let mut levels = vec![control.to_vec()];
    let n = control.len() / dim;
    for r in 1..n {
        let prev = &levels[r - 1];
        let mut next = Vec::with_capacity((n - r) * dim);
        for i in 0..n - r {
            for c in 0..dim {
                next.push((1.0 - u) * prev[i * dim + c] + u * prev[(i + 1) * dim + c]);
            }
        }
        levels.push(next);
    }
    levels
}

/// The binomial coefficient `C(n, i)` as a float (exact while it stays below `2^53`,
/// i.e. for the low degrees it is used at).
pub fn binomial(n: usize, i: usize) -> f64 {
    let mut c = 1.0;
    for j in 0..i {
        // c * (n - j) is divisible by j + 1: every intermediate is an integer.
        c = c * (n - j) as f64 / (j + 1) as f64;
    }
    c
}

/// The Bernstein polynomial `B_{n,i}(u) = C(n,i) u^i (1-u)^(n-i)` (the notes, section 1).
pub fn bernstein(n: usize, i: usize, u: f64) -> f64 {
    binomial(n, i) * u.powi(i as i32) * (1.0 - u).powi((n - i) as i32)
}

/// The Bezier point as the Bernstein sum `sum_i B_{n,i}(u) P_i` (low degrees only: the
/// binomials and powers are formed explicitly).
pub fn bernstein_point(control: &[f64], dim: usize, u: f64) -> Vec<f64> {
    let n = control.len() / dim - 1;
    let mut point = vec![0.0; dim];
    for i in 0..=n {
        let b = bernstein(n, i, u);
        for c in 0..dim {
            point[c] += b * control[i * dim + c];
        }
    }
    point
}

/// The notes' closed periodic curve `P(u) = sum_i N_{0,k}((u - i) mod N) p_i` on `N`
/// points, with `N_{0,k}` the uniform B-spline of degree `p` on the knots `0, 1, ..., p + 1`.
/// All spans are half-open here (`end = +inf`): the argument is reduced modulo `N`, and
/// a closed last span would count `x = p + 1` in two places.
pub fn closed_point(points: &[f64], dim: usize, p: usize, u: f64) -> Vec<f64> {
    let n_points = points.len() / dim;
    let uniform: Vec<f64> = (0..=p + 1).map(|i| i as f64).collect();
    let mut point = vec![0.0; dim];
    for i in 0..n_points {
        let x = (u - i as f64).rem_euclid(n_points as f64);
        let b = basis(&uniform, 0, p, x, f64::INFINITY);
        for c in 0..dim {
            point[c] += b * points[i * dim + c];
        }
    }
    point
}
