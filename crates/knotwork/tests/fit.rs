//! Fitting (issue 5): interpolation, least squares, fitting to a tolerance, smoothing
//! and Bezier fits, against closed forms, a naive dense reference and the theory.
//!
//! Tolerances: interpolants pass through their points to `1e-12` times the data's
//! size (the collocation matrices here have condition estimates below `1e3`, so the
//! backward-stable LU leaves residuals of a few hundred ulps at most). Comparisons with
//! the dense reference, which solves the normal equations (squared condition), use
//! `1e-9`, each with its reason below.

#[allow(dead_code)]
mod naive;

use knotwork::fit::{
    self, banded, fit_bezier, fit_tolerance, interpolate, least_squares, smooth, BezierFit,
    EndCondition, Interpolation, Knots, LeastSquares, Parameters, Parametrization, Penalty,
    Smoothing,
};
use knotwork::{BSpline, ErrorKind, Extrapolate, KnotVector};

/// A deterministic uniform generator on `[0, 1)` (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn normal(&mut self) -> f64 {
        // Box-Muller.
        let (a, b) = (self.next().max(1e-300), self.next());
        (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    }
}

/// A random walk of `n` points in dimension `dim` (no two consecutive points equal).
fn walk(n: usize, dim: usize, seed: u64) -> Vec<f64> {
    let mut r = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let mut pts = vec![0.0; n * dim];
    for k in 1..n {
        for c in 0..dim {
            pts[k * dim + c] = pts[(k - 1) * dim + c] + r.normal() + 0.3;
        }
    }
    pts
}

fn eval(c: &BSpline, us: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; us.len() * c.dim()];
    c.evaluate_into(us, &mut out, Extrapolate::No).unwrap();
    out
}

fn ders(c: &BSpline, u: f64, order: usize) -> Vec<f64> {
    let mut out = vec![0.0; (order + 1) * c.dim()];
    c.derivatives_into(&[u], order, &mut out, Extrapolate::No)
        .unwrap();
    out
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn interpolants_pass_through_every_point() {
    let methods = [
        Parametrization::Chord,
        Parametrization::Centripetal,
        Parametrization::Uniform,
    ];
    for p in 1..=7 {
        for dim in 1..=4 {
            for n in [p + 1, p + 2, 23] {
                let pts = walk(n, dim, (p * 100 + dim * 10 + n) as u64);
                let scale = max_abs(&pts).max(1.0);
                for m in methods {
                    for knots in [Knots::Auto, Knots::Average, Knots::NotAKnot] {
                        let opts = Interpolation {
                            parameters: Parameters::Method(m),
                            knots: knots.clone(),
                            ..Default::default()
                        };
                        let c = interpolate(&pts, dim, p, &opts).unwrap();
                        let u = fit::parameters(&pts, dim, m).unwrap();
                        assert_eq!(c.domain(), (0.0, 1.0));
                        let err = max_diff(&eval(&c, &u), &pts);
                        assert!(
                            err <= 1e-12 * scale,
                            "p = {p}, dim = {dim}, n = {n}, {m:?}, {knots:?}: {err:e}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn averaged_knots_are_eq_9_8() {
    // The NURBS Book Ex. 9.1: parameters 0, 5/17, 9/17, 14/17, 1 (chord lengths of
    // Q = (0,0), (3,4), (-1,4), (-4,0), (-4,-3)) and p = 3: U = {0,0,0,0,28/51,1,1,1,1}.
    let pts = [0., 0., 3., 4., -1., 4., -4., 0., -4., -3.];
    let u = fit::parameters(&pts, 2, Parametrization::Chord).unwrap();
    let expected = [0.0, 5.0 / 17.0, 9.0 / 17.0, 14.0 / 17.0, 1.0];
    assert!(max_diff(&u, &expected) < 1e-15);
    let c = interpolate(&pts, 2, 3, &Interpolation::default()).unwrap();
    let t = c.knots().values();
    assert_eq!(t.len(), 9);
    assert!((t[4] - 28.0 / 51.0).abs() < 1e-15);
    assert_eq!(&t[..4], &[0.0; 4]);
    assert_eq!(&t[5..], &[1.0; 4]);
}

#[test]
fn interpolation_reproduces_a_spline_in_its_space() {
    // Samples of a spline at its Greville abscissae (which satisfy Schoenberg-Whitney)
    // with the spline's own knots give back its control points.
    let kv = KnotVector::new(vec![0., 0., 0., 0., 0.2, 0.5, 0.55, 0.8, 1., 1., 1., 1.]).unwrap();
    let control: Vec<f64> = walk(8, 3, 7);
    let spline = BSpline::new(kv.clone(), control.clone(), 3, 3).unwrap();
    let t = kv.values();
    let greville: Vec<f64> = (0..8)
        .map(|j| (t[j + 1] + t[j + 2] + t[j + 3]) / 3.0)
        .collect();
    let pts = eval(&spline, &greville);
    let opts = Interpolation {
        parameters: Parameters::Given(greville),
        knots: Knots::Given(t.to_vec()),
        ..Default::default()
    };
    let c = interpolate(&pts, 3, 3, &opts).unwrap();
    assert!(max_diff(c.control_points(), &control) < 1e-12 * max_abs(&control));
}

#[test]
fn end_derivatives_are_met() {
    for p in 2..=6 {
        for (kl, kr) in [(1, 1), (1, 0), (0, 1), (1, 1), (p - 1, p - 1), (p - 1, 0)] {
            let dim = 2;
            let n = 9;
            let pts = walk(n, dim, (p * 7 + kl * 3 + kr) as u64);
            let mut r = Rng(p as u64 * 31 + 5);
            let mut conds = |k: usize| -> Vec<EndCondition> {
                (1..=k)
                    .map(|o| EndCondition::new(o, vec![r.normal() * 5.0, r.normal() * 5.0]))
                    .collect()
            };
            let (start, end) = (conds(kl), conds(kr));
            let opts = Interpolation {
                start: start.clone(),
                end: end.clone(),
                ..Default::default()
            };
            let c = interpolate(&pts, dim, p, &opts).unwrap();
            assert_eq!(c.n_control(), n + kl + kr);
            let u = fit::parameters(&pts, dim, Parametrization::Chord).unwrap();
            let scale = max_abs(&pts);
            assert!(max_diff(&eval(&c, &u), &pts) <= 1e-12 * scale, "p = {p}");
            for (at, conds) in [(0.0, &start), (1.0, &end)] {
                let d = ders(&c, at, p);
                // The sum C^(r) = sum_j N^(r)_j P_j cancels terms of size
                // sum_j |N^(r)_j| |P_j| (they grow like span^-r): rounding is relative
                // to that size (as in test_scipy.py), not to the derivative; 1e-12 of it
                // leaves room for condition estimates up to ~1e4.
                let span = c.knots().span(at, p).unwrap();
                let mut nd = vec![0.0; (p + 1) * (p + 1)];
                let mut sc = knotwork::basis::BasisScratch::new(p);
                knotwork::basis::derivatives_into(
                    c.knots().values(),
                    span,
                    at,
                    p,
                    p,
                    &mut nd,
                    &mut sc,
                );
                let cp = c.control_points();
                for cond in conds {
                    let got = &d[cond.order * dim..(cond.order + 1) * dim];
                    let size: f64 = (0..=p)
                        .map(|j| {
                            let pj = &cp[(span - p + j) * dim..(span - p + j + 1) * dim];
                            nd[cond.order * (p + 1) + j].abs() * max_abs(pj)
                        })
                        .sum();
                    let err = max_diff(got, &cond.value);
                    assert!(
                        err <= 1e-12 * size.max(1.0),
                        "p = {p}, ({kl}, {kr}): order {} at {at}: {err:e}",
                        cond.order
                    );
                }
            }
        }
    }
}

#[test]
fn complete_cubic_is_a9_2() {
    // A9.2 (eqs. (9.14)-(9.15) of the C2 cubic with end derivatives): knots at the
    // parameters, P_1 = Q_0 + u_4 / 3 D_0 and P_{n+1} = Q_n - (1 - u_{n+2}) / 3 D_n.
    let pts = walk(7, 2, 3);
    let (d0, d1) = (vec![2.0, -1.0], vec![0.5, 3.0]);
    let opts = Interpolation {
        start: vec![EndCondition::new(1, d0.clone())],
        end: vec![EndCondition::new(1, d1.clone())],
        ..Default::default()
    };
    let c = interpolate(&pts, 2, 3, &opts).unwrap();
    let u = fit::parameters(&pts, 2, Parametrization::Chord).unwrap();
    let t = c.knots().values();
    assert_eq!(&t[4..9], &u[1..6]);
    let cp = c.control_points();
    let n = 6;
    for k in 0..2 {
        assert!((cp[2 + k] - (pts[k] + t[4] / 3.0 * d0[k])).abs() < 1e-13);
        let want = pts[n * 2 + k] - (1.0 - t[n + 2]) / 3.0 * d1[k];
        assert!((cp[(n + 1) * 2 + k] - want).abs() < 1e-13);
    }
}

#[test]
fn natural_and_clamped_cubics() {
    let pts = walk(12, 3, 11);
    let u = fit::parameters(&pts, 3, Parametrization::Chord).unwrap();
    for (opts, order) in [
        (Interpolation::natural(3), 2),
        (Interpolation::clamped(3), 1),
    ] {
        let c = interpolate(&pts, 3, 3, &opts).unwrap();
        // Knots at the data: the classic spline (scipy's `_augknt`).
        assert_eq!(&c.knots().values()[4..14], &u[1..11]);
        for at in [0.0, 1.0] {
            let d = ders(&c, at, order);
            assert!(max_abs(&d[order * 3..]) < 1e-10 * max_abs(&pts), "{d:?}");
        }
        assert!(max_diff(&eval(&c, &u), &pts) < 1e-12 * max_abs(&pts));
    }
}

#[test]
fn closed_interpolation_through_a_regular_polygon() {
    // A regular N-gon with uniform parameters and the cubic's knots at the parameters:
    // by symmetry P_j = r Q_j, and C(u_j) = (P_{j-1} + 4 P_j + P_{j+1}) / 6 gives
    // r = 6 / (4 + 2 cos(2 pi / N)).
    for nn in [4usize, 5, 8, 13] {
        let pts: Vec<f64> = (0..nn)
            .flat_map(|j| {
                let a = 2.0 * std::f64::consts::PI * j as f64 / nn as f64;
                [a.cos(), a.sin()]
            })
            .collect();
        let opts = Interpolation {
            closed: true,
            ..Default::default()
        };
        let c = interpolate(&pts, 2, 3, &opts).unwrap();
        assert!(c.is_periodic());
        let r = 6.0 / (4.0 + 2.0 * (2.0 * std::f64::consts::PI / nn as f64).cos());
        let cp = c.control_points();
        // The knots are the parameters (t_k = k / N, domain [0, 1]) and N_j peaks at
        // knot t_{j-1}: the control point of Q_j is P_{j+1} (P_{j+N} = P_j).
        assert_eq!(c.domain(), (0.0, 1.0));
        for j in 0..nn {
            for k in 0..2 {
                let got = cp[((j + 1) % nn) * 2 + k];
                assert!((got - r * pts[j * 2 + k]).abs() < 1e-14, "N = {nn}");
            }
        }
    }
}

#[test]
fn closed_interpolation_is_invariant_to_a_cyclic_shift() {
    for p in 1..=6 {
        for nn in [p + 1, 9, 14] {
            for method in [Parametrization::Chord, Parametrization::Centripetal] {
                for knots in [Knots::Auto, Knots::Average] {
                    let pts = walk_closed(nn, 2, (p * 13 + nn) as u64);
                    let opts = Interpolation {
                        parameters: Parameters::Method(method),
                        knots: knots.clone(),
                        closed: true,
                        ..Default::default()
                    };
                    let c = interpolate(&pts, 2, p, &opts).unwrap();
                    let u = fit::closed_parameters(&pts, 2, method).unwrap();
                    let scale = max_abs(&pts);
                    assert!(max_diff(&eval(&c, &u[..nn]), &pts) <= 1e-12 * scale);
                    for s in 1..nn {
                        let mut shifted = pts[s * 2..].to_vec();
                        shifted.extend_from_slice(&pts[..s * 2]);
                        let cs = interpolate(&shifted, 2, p, &opts).unwrap();
                        // Same point set, parameter shifted by u_s: C_s(v) = C(v + u_s).
                        let vs: Vec<f64> = (0..97).map(|i| i as f64 / 97.0).collect();
                        let moved: Vec<f64> = vs.iter().map(|v| v + u[s]).collect();
                        let err = max_diff(&eval(&cs, &vs), &eval(&c, &moved));
                        assert!(
                            err <= 1e-12 * scale,
                            "p = {p}, N = {nn}, shift {s}, {method:?}, {knots:?}: {err:e}"
                        );
                    }
                }
            }
        }
    }
}

/// A closed polygon: points around a wobbly circle.
fn walk_closed(n: usize, dim: usize, seed: u64) -> Vec<f64> {
    let mut r = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let mut pts = Vec::with_capacity(n * dim);
    for k in 0..n {
        let a = 2.0 * std::f64::consts::PI * (k as f64 + 0.4 * r.next()) / n as f64;
        let rad = 3.0 + r.next();
        pts.push(rad * a.cos());
        pts.push(rad * a.sin());
        for _ in 2..dim {
            pts.push(r.normal());
        }
    }
    pts
}

#[test]
fn closed_interpolation_is_smooth_across_the_seam() {
    for p in 1..=7 {
        let nn = p + 6;
        let pts = walk_closed(nn, 3, p as u64);
        let opts = Interpolation {
            closed: true,
            ..Default::default()
        };
        let c = interpolate(&pts, 3, p, &opts).unwrap();
        let (a, b) = c.domain();
        // The same pieces as an open curve: the derivatives of order < p at the
        // domain's start (from the right) equal those at its end (from the left).
        let open = BSpline::new(c.knots().clone(), c.control_points().to_vec(), 3, p).unwrap();
        let (da, db) = (ders(&open, a, p - 1), ders(&open, b, p - 1));
        for r in 0..p {
            let (x, y) = (&da[r * 3..(r + 1) * 3], &db[r * 3..(r + 1) * 3]);
            let scale = max_abs(x).max(1.0);
            assert!(
                max_diff(x, y) <= 1e-10 * scale,
                "p = {p}, order {r}: {x:?} vs {y:?}"
            );
        }
    }
}

fn expect_kind<T: std::fmt::Debug>(r: knotwork::Result<T>, kind: ErrorKind, needle: &str) {
    let e = r.expect_err("expected an error");
    assert_eq!(e.kind(), kind, "{e}");
    assert!(e.to_string().contains(needle), "{e}");
}

#[test]
fn interpolation_errors_name_the_cause() {
    let d = Interpolation::default();
    // Consecutive equal points: duplicate chord parameters.
    let pts = [0., 0., 1., 1., 1., 1., 2., 0.];
    expect_kind(
        interpolate(&pts, 2, 2, &d),
        ErrorKind::Parameter,
        "points[2] = points[1]",
    );
    // Closed with the first point repeated at the end.
    let closed = Interpolation {
        closed: true,
        ..Default::default()
    };
    let sq = [0., 0., 1., 0., 1., 1., 0., 1., 0., 0.];
    expect_kind(
        interpolate(&sq, 2, 3, &closed),
        ErrorKind::Parameter,
        "repeats points[0]",
    );
    // Too few points for the degree.
    expect_kind(
        interpolate(&[0., 1., 2.], 1, 3, &d),
        ErrorKind::Degree,
        "too few for degree 3",
    );
    // A closed curve needs two distinct points (fewer than degree + 1 is fine: issue 16).
    expect_kind(
        interpolate(&sq[..2], 2, 3, &closed),
        ErrorKind::Degree,
        "at least 2",
    );
    // Non-finite data.
    expect_kind(
        interpolate(&[0., 1., f64::NAN, 3.], 2, 1, &d),
        ErrorKind::Parameter,
        "points[1][0] = NaN",
    );
    // Knots that violate Schoenberg-Whitney: no parameter in (0.9, 1) for N_3 ... .
    let pts = walk(5, 1, 1);
    let opts = Interpolation {
        parameters: Parameters::Given(vec![0.0, 0.1, 0.2, 0.3, 1.0]),
        knots: Knots::Given(vec![0., 0., 0., 0.8, 0.9, 1., 1., 1.]),
        ..Default::default()
    };
    expect_kind(
        interpolate(&pts, 1, 2, &opts),
        ErrorKind::Knot,
        "Schoenberg-Whitney",
    );
    // Given parameters must increase strictly.
    let opts = Interpolation {
        parameters: Parameters::Given(vec![0.0, 0.5, 0.5, 1.0]),
        ..Default::default()
    };
    expect_kind(
        interpolate(&walk(4, 2, 2), 2, 2, &opts),
        ErrorKind::Parameter,
        "strictly increasing",
    );
    // Nearly coincident parameters: an ill-conditioned system, with its estimate.
    let opts = Interpolation {
        parameters: Parameters::Given(vec![0.0, 0.3, 0.3 + 1e-13, 0.6, 1.0]),
        knots: Knots::Given(vec![0., 0., 0., 0., 0.3 + 5e-14, 1., 1., 1., 1.]),
        ..Default::default()
    };
    expect_kind(
        interpolate(&walk(5, 2, 5), 2, 3, &opts),
        ErrorKind::Parameter,
        "condition estimate",
    );
    // Not-a-knot replaces end conditions.
    let opts = Interpolation {
        knots: Knots::NotAKnot,
        ..Interpolation::natural(2)
    };
    expect_kind(
        interpolate(&walk(6, 2, 2), 2, 3, &opts),
        ErrorKind::Knot,
        "not-a-knot",
    );
}

/// `min ||W^(1/2) (B x - Q)||` over the unknowns not fixed, by the dense normal
/// equations and Gaussian elimination with partial pivoting (test-only reference).
fn dense_lsq(
    t: &[f64],
    p: usize,
    u: &[f64],
    w: &[f64],
    pts: &[f64],
    dim: usize,
    fixed: &[Option<Vec<f64>>],
) -> Vec<f64> {
    let n = t.len() - p - 1;
    let end = t[n];
    let free: Vec<usize> = (0..n).filter(|&j| fixed[j].is_none()).collect();
    let nf = free.len();
    let mut a = vec![0.0; nf * nf];
    let mut b = vec![0.0; nf * dim];
    for (k, &uk) in u.iter().enumerate() {
        let row: Vec<f64> = (0..n).map(|j| naive::basis(t, j, p, uk, end)).collect();
        let mut rhs: Vec<f64> = pts[k * dim..(k + 1) * dim].to_vec();
        for (j, f) in fixed.iter().enumerate() {
            if let Some(v) = f {
                for c in 0..dim {
                    rhs[c] -= row[j] * v[c];
                }
            }
        }
        for (fi, &i) in free.iter().enumerate() {
            for (fj, &j) in free.iter().enumerate() {
                a[fi * nf + fj] += w[k] * row[i] * row[j];
            }
            for c in 0..dim {
                b[fi * dim + c] += w[k] * row[i] * rhs[c];
            }
        }
    }
    // Gaussian elimination with partial pivoting.
    for col in 0..nf {
        let piv = (col..nf)
            .max_by(|&x, &y| a[x * nf + col].abs().total_cmp(&a[y * nf + col].abs()))
            .unwrap();
        for c in 0..nf {
            a.swap(col * nf + c, piv * nf + c);
        }
        for c in 0..dim {
            b.swap(col * dim + c, piv * dim + c);
        }
        for r in col + 1..nf {
            let l = a[r * nf + col] / a[col * nf + col];
            for c in col..nf {
                a[r * nf + c] -= l * a[col * nf + c];
            }
            for c in 0..dim {
                b[r * dim + c] -= l * b[col * dim + c];
            }
        }
    }
    for r in (0..nf).rev() {
        for c in r + 1..nf {
            for d in 0..dim {
                b[r * dim + d] -= a[r * nf + c] * b[c * dim + d];
            }
        }
        for d in 0..dim {
            b[r * dim + d] /= a[r * nf + r];
        }
    }
    let mut out = vec![0.0; n * dim];
    let mut fi = 0;
    for j in 0..n {
        match &fixed[j] {
            Some(v) => out[j * dim..(j + 1) * dim].copy_from_slice(v),
            None => {
                out[j * dim..(j + 1) * dim].copy_from_slice(&b[fi * dim..(fi + 1) * dim]);
                fi += 1;
            }
        }
    }
    out
}

#[test]
fn least_squares_matches_a_dense_reference() {
    // The reference squares the condition number (estimates below 1e3 here), so 1e-9
    // relative covers its rounding.
    for p in 1..=5 {
        for (m, n) in [(40, p + 1), (40, 12), (100, 30), (31, 31)] {
            for (fix, tangents, weighted) in [
                (false, false, false),
                (true, false, false),
                (true, true, true),
                (false, false, true),
            ] {
                if tangents && n < 4 {
                    continue;
                }
                let dim = 2;
                let pts = walk(m, dim, (p * 1000 + m + n) as u64);
                let mut r = Rng(m as u64 + 17);
                let w: Vec<f64> = (0..m)
                    .map(|_| if weighted { 0.1 + 2.0 * r.next() } else { 1.0 })
                    .collect();
                let (d0, d1) = (vec![3.0, -2.0], vec![1.0, 4.0]);
                let opts = LeastSquares {
                    weights: weighted.then(|| w.clone()),
                    fix_ends: fix,
                    start_tangent: tangents.then(|| d0.clone()),
                    end_tangent: tangents.then(|| d1.clone()),
                    ..Default::default()
                };
                let c = least_squares(&pts, dim, n, p, &opts).unwrap();
                let t = c.knots().values();
                let u = fit::parameters(&pts, dim, Parametrization::Chord).unwrap();
                let mut fixed: Vec<Option<Vec<f64>>> = vec![None; n];
                if fix {
                    fixed[0] = Some(pts[..dim].to_vec());
                    fixed[n - 1] = Some(pts[(m - 1) * dim..].to_vec());
                }
                if tangents {
                    let h0 = (t[p + 1] - t[0]) / p as f64;
                    let h1 = (t[n + p] - t[n - 1]) / p as f64;
                    fixed[1] = Some((0..dim).map(|k| pts[k] + h0 * d0[k]).collect());
                    fixed[n - 2] = Some(
                        (0..dim)
                            .map(|k| pts[(m - 1) * dim + k] - h1 * d1[k])
                            .collect(),
                    );
                }
                let want = dense_lsq(t, p, &u, &w, &pts, dim, &fixed);
                let err = max_diff(c.control_points(), &want);
                assert!(
                    err <= 1e-9 * max_abs(&want),
                    "p = {p}, m = {m}, n = {n}, fix {fix}, tangents {tangents}: {err:e}"
                );
                if tangents {
                    let (a, b) = (ders(&c, 0.0, 1), ders(&c, 1.0, 1));
                    assert!(max_diff(&a[2..], &d0) < 1e-10 && max_diff(&b[2..], &d1) < 1e-10);
                }
                if fix {
                    assert_eq!(&c.control_points()[..dim], &pts[..dim]);
                }
            }
        }
    }
}

#[test]
fn least_squares_reproduces_a_spline_in_its_space() {
    let kv = KnotVector::new(vec![0., 0., 0., 0.3, 0.5, 0.9, 1., 1., 1.]).unwrap();
    let control = walk(6, 3, 42);
    let spline = BSpline::new(kv.clone(), control.clone(), 3, 2).unwrap();
    let u: Vec<f64> = (0..200).map(|k| (k as f64 / 199.0).powf(1.3)).collect();
    let pts = eval(&spline, &u);
    for fix_ends in [false, true] {
        let opts = LeastSquares {
            parameters: Parameters::Given(u.clone()),
            knots: Some(kv.values().to_vec()),
            fix_ends,
            ..Default::default()
        };
        let c = least_squares(&pts, 3, 6, 2, &opts).unwrap();
        assert!(max_diff(c.control_points(), &control) < 1e-12 * max_abs(&control));
    }
}

#[test]
fn least_squares_knots_keep_schoenberg_whitney() {
    // Clustered parameters: eqs. (9.68)-(9.69) still give a solvable system for every
    // number of control points up to the number of points.
    let u: Vec<f64> = (0..60).map(|k| ((k as f64) / 59.0).powi(4)).collect();
    let pts: Vec<f64> = u.iter().flat_map(|&x| [x, (7.0 * x).sin()]).collect();
    for p in 1..=4 {
        for n in p + 1..=60 {
            let opts = LeastSquares {
                parameters: Parameters::Given(u.clone()),
                ..Default::default()
            };
            let c = least_squares(&pts, 2, n, p, &opts);
            assert!(c.is_ok(), "p = {p}, n = {n}: {:?}", c.err());
        }
    }
}

#[test]
fn least_squares_errors_name_the_cause() {
    let pts = walk(30, 2, 9);
    // All data left of 0.5 but knots spread over [0, 1]: N_5 has no data.
    let u: Vec<f64> = (0..30).map(|k| k as f64 / 29.0 * 0.45).chain([]).collect();
    let mut u2 = u.clone();
    u2[29] = 1.0;
    let opts = LeastSquares {
        parameters: Parameters::Given(u2),
        knots: Some(vec![0., 0., 0., 0.2, 0.6, 0.8, 1., 1., 1.]),
        fix_ends: false,
        ..Default::default()
    };
    expect_kind(
        least_squares(&pts, 2, 6, 2, &opts),
        ErrorKind::Knot,
        "Schoenberg-Whitney",
    );
    // More control points than points.
    expect_kind(
        least_squares(&pts, 2, 31, 3, &LeastSquares::default()),
        ErrorKind::Parameter,
        "n_control",
    );
    // Too few control points for the degree.
    expect_kind(
        least_squares(&pts, 2, 3, 3, &LeastSquares::default()),
        ErrorKind::Degree,
        "degree 3",
    );
    // Non-finite weights, negative weights.
    let mut w = vec![1.0; 30];
    w[4] = f64::INFINITY;
    let opts = LeastSquares {
        weights: Some(w.clone()),
        ..Default::default()
    };
    expect_kind(
        least_squares(&pts, 2, 8, 3, &opts),
        ErrorKind::Weight,
        "weights[4] = inf",
    );
    w[4] = -1.0;
    let opts = LeastSquares {
        weights: Some(w),
        ..Default::default()
    };
    expect_kind(
        least_squares(&pts, 2, 8, 3, &opts),
        ErrorKind::Weight,
        "non-negative",
    );
    // Tangents without fixed ends.
    let opts = LeastSquares {
        fix_ends: false,
        start_tangent: Some(vec![1.0, 0.0]),
        ..Default::default()
    };
    expect_kind(
        least_squares(&pts, 2, 8, 3, &opts),
        ErrorKind::Parameter,
        "fix_ends",
    );
}

#[test]
fn zero_weights_drop_points() {
    let pts = walk(40, 2, 3);
    let mut w = vec![1.0; 40];
    let mut kept = Vec::new();
    let mut uk = Vec::new();
    let u = fit::parameters(&pts, 2, Parametrization::Chord).unwrap();
    for k in 0..40 {
        if k % 3 == 1 {
            w[k] = 0.0;
        } else {
            kept.extend_from_slice(&pts[k * 2..k * 2 + 2]);
            uk.push(u[k]);
        }
    }
    let a = least_squares(
        &pts,
        2,
        9,
        3,
        &LeastSquares {
            weights: Some(w),
            ..Default::default()
        },
    )
    .unwrap();
    let b = least_squares(
        &kept,
        2,
        9,
        3,
        &LeastSquares {
            parameters: Parameters::Given(uk),
            knots: Some(a.knots().values().to_vec()),
            ..Default::default()
        },
    )
    .unwrap();
    assert!(max_diff(a.control_points(), b.control_points()) < 1e-12 * max_abs(&pts));
}

#[test]
fn fit_to_tolerance() {
    let pts: Vec<f64> = (0..500)
        .flat_map(|k| {
            let x = k as f64 / 499.0 * 10.0;
            [x, x.sin() + 0.2 * (3.0 * x).cos()]
        })
        .collect();
    for (tol, p) in [(1e-2, 3), (1e-5, 3), (1e-7, 5), (1e-3, 1)] {
        let f = fit_tolerance(&pts, 2, tol, p, &Parameters::default()).unwrap();
        assert!(f.max_error <= tol, "tol {tol}: {}", f.max_error);
        // The reported error is the distance at the parameters.
        let got = eval(&f.curve, &f.parameters);
        let worst = got
            .chunks(2)
            .zip(pts.chunks(2))
            .map(|(a, b)| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt())
            .fold(0.0, f64::max);
        assert_eq!(worst, f.max_error);
        assert!(f.curve.n_control() < 250, "{}", f.curve.n_control());
        assert_eq!(&f.curve.control_points()[..2], &pts[..2]);
    }
    // Tighter than the data allow: noise on a line needs every point.
    let mut r = Rng(5);
    let noisy: Vec<f64> = (0..60)
        .flat_map(|k| [k as f64, 1e-3 * r.normal()])
        .collect();
    let f = fit_tolerance(&noisy, 2, 1e-9, 3, &Parameters::default()).unwrap();
    assert!(f.max_error <= 1e-9);
    expect_kind(
        fit_tolerance(&noisy, 2, 0.0, 3, &Parameters::default()),
        ErrorKind::Parameter,
        "positive",
    );
}

#[test]
fn smoothing_limits() {
    let mut r = Rng(77);
    let m = 120;
    let u: Vec<f64> = (0..m).map(|k| k as f64 / (m - 1) as f64).collect();
    let pts: Vec<f64> = u
        .iter()
        .flat_map(|&x| [(6.0 * x).sin() + 0.1 * r.normal(), x * x + 0.1 * r.normal()])
        .collect();
    for penalty in [Penalty::Difference(2), Penalty::SecondDerivative] {
        // lam = 0 is the least-squares fit on the same knots.
        let base = Smoothing {
            parameters: Parameters::Given(u.clone()),
            n_control: Some(20),
            penalty,
            ..Default::default()
        };
        let s0 = smooth(
            &pts,
            2,
            3,
            &Smoothing {
                lam: Some(0.0),
                ..base.clone()
            },
        )
        .unwrap();
        let lsq = least_squares(
            &pts,
            2,
            20,
            3,
            &LeastSquares {
                parameters: Parameters::Given(u.clone()),
                knots: Some(s0.curve.knots().values().to_vec()),
                fix_ends: false,
                ..Default::default()
            },
        )
        .unwrap();
        assert!(max_diff(s0.curve.control_points(), lsq.control_points()) < 1e-12);
        assert!((s0.dof - 20.0).abs() < 1e-9);
        // lam -> infinity: the least-squares straight line in u (both penalties vanish
        // exactly on lines traversed uniformly).
        let big = smooth(
            &pts,
            2,
            3,
            &Smoothing {
                lam: Some(1e12),
                ..base.clone()
            },
        )
        .unwrap();
        assert!((big.dof - 2.0).abs() < 1e-4, "{penalty:?}: {}", big.dof);
        let line = least_squares(
            &pts,
            2,
            2,
            1,
            &LeastSquares {
                parameters: Parameters::Given(u.clone()),
                fix_ends: false,
                ..Default::default()
            },
        )
        .unwrap();
        let err = max_diff(&eval(&big.curve, &u), &eval(&line, &u));
        assert!(err < 1e-6, "{penalty:?}: {err:e}");
        // GCV picks an interior lam: smoother than interpolation, closer to the truth
        // than the data are.
        let gcv = smooth(&pts, 2, 3, &base).unwrap();
        assert!(gcv.dof > 4.0 && gcv.dof < 19.0, "{penalty:?}: {}", gcv.dof);
        let fitted = eval(&gcv.curve, &u);
        let truth: Vec<f64> = u.iter().flat_map(|&x| [(6.0 * x).sin(), x * x]).collect();
        let rms = |a: &[f64]| {
            (a.iter()
                .zip(&truth)
                .map(|(x, y)| (x - y) * (x - y))
                .sum::<f64>()
                / a.len() as f64)
                .sqrt()
        };
        assert!(rms(&fitted) < 0.6 * rms(&pts), "{penalty:?}");
    }
}

#[test]
fn smoothing_reports_rss_and_dof() {
    // rss and dof against their definitions: the hat matrix column by column.
    let pts = walk(25, 1, 8);
    let u: Vec<f64> = (0..25).map(|k| k as f64 / 24.0).collect();
    let opts = Smoothing {
        parameters: Parameters::Given(u.clone()),
        n_control: Some(10),
        lam: Some(0.3),
        ..Default::default()
    };
    let s = smooth(&pts, 1, 3, &opts).unwrap();
    let fitted = eval(&s.curve, &u);
    let rss: f64 = fitted
        .iter()
        .zip(&pts)
        .map(|(a, b)| (a - b) * (a - b))
        .sum();
    assert!((s.rss - rss).abs() < 1e-12 * rss.max(1.0));
    let mut trace = 0.0;
    for k in 0..25 {
        let mut e = vec![0.0; 25];
        e[k] = 1.0;
        let h = smooth(&e, 1, 3, &opts).unwrap();
        trace += eval(&h.curve, &u[k..=k])[0];
    }
    assert!((s.dof - trace).abs() < 1e-10, "{} vs {trace}", s.dof);
}

#[test]
fn bezier_fits() {
    // Points on a cubic Bezier curve at known parameters: recovered exactly.
    let b = knotwork::Bezier::new(vec![0., 0., 1., 3., 4., 3., 5., 0.], 2).unwrap();
    let u: Vec<f64> = (0..30).map(|k| (k as f64 / 29.0).powf(0.8)).collect();
    let mut pts = vec![0.0; 60];
    b.evaluate_into(&u, &mut pts, Extrapolate::No).unwrap();
    for fix_ends in [true, false] {
        let opts = BezierFit {
            parameters: Parameters::Given(u.clone()),
            fix_ends,
            ..Default::default()
        };
        let f = fit_bezier(&pts, 2, 3, &opts).unwrap();
        assert!(max_diff(f.control_points(), b.control_points()) < 1e-12);
    }
    // High degree: the Bernstein design matrix by QR stays accurate (the normal
    // equations of degree 15 would lose about 9 digits).
    let u: Vec<f64> = (0..200).map(|k| k as f64 / 199.0).collect();
    let truth: Vec<f64> = (0..16).map(|i| ((i * 7) % 5) as f64).collect();
    let b = knotwork::Bezier::new(truth.clone(), 1).unwrap();
    let mut pts = vec![0.0; 200];
    b.evaluate_into(&u, &mut pts, Extrapolate::No).unwrap();
    let opts = BezierFit {
        parameters: Parameters::Given(u),
        fix_ends: false,
        ..Default::default()
    };
    let f = fit_bezier(&pts, 1, 15, &opts).unwrap();
    assert!(max_diff(f.control_points(), &truth) < 1e-8);
    expect_kind(
        fit_bezier(&pts[..3], 1, 3, &BezierFit::default()),
        ErrorKind::Degree,
        "too few",
    );
}

#[test]
fn banded_lu_and_condition_against_dense() {
    let mut r = Rng(3);
    for (n, kl, ku) in [(12, 2, 3), (30, 4, 1), (9, 0, 2), (25, 3, 3)] {
        let mut dense = vec![0.0; n * n];
        let mut rows = banded::SparseRows::new(n, 0);
        for i in 0..n {
            let mut entries = Vec::new();
            for j in i.saturating_sub(kl)..(i + ku + 1).min(n) {
                let v = r.normal() + if i == j { 0.5 } else { 0.0 };
                dense[i * n + j] = v;
                entries.push((j, v));
            }
            rows.push(entries);
        }
        let lu = rows.factor().unwrap();
        let x: Vec<f64> = (0..n).map(|_| r.normal()).collect();
        let b: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| dense[i * n + j] * x[j]).sum())
            .collect();
        let mut y = b.clone();
        lu.solve(&mut y, 1);
        let cond = lu.condition();
        assert!(max_diff(&y, &x) < 1e-14 * cond * max_abs(&x), "n = {n}");
        // The true 1-norm condition from the dense inverse (column by column).
        let mut inv_norm = 0.0f64;
        for j in 0..n {
            let mut e = vec![0.0; n];
            e[j] = 1.0;
            lu.solve(&mut e, 1);
            inv_norm = inv_norm.max(e.iter().map(|v| v.abs()).sum());
        }
        let true_cond = lu.norm1() * inv_norm;
        assert!(cond <= true_cond * (1.0 + 1e-12) && cond >= true_cond / 10.0);
    }
}

/// The natural cubic spline through `(x_k, y_k)` by its textbook tridiagonal system in
/// the second derivatives `M_k` (Burden & Faires, *Numerical Analysis*, 3.5, Alg. 3.4),
/// evaluated at `v`: the reference for the `lam = 0` smoothing limit, no code shared.
fn natural_spline(x: &[f64], y: &[f64], v: f64) -> f64 {
    let n = x.len() - 1;
    let h: Vec<f64> = (0..n).map(|i| x[i + 1] - x[i]).collect();
    // Thomas algorithm on the interior equations, M_0 = M_n = 0.
    let (mut c, mut d) = (vec![0.0; n + 1], vec![0.0; n + 1]);
    for i in 1..n {
        let rhs = 6.0 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
        let diag = 2.0 * (h[i - 1] + h[i]) - h[i - 1] * c[i - 1];
        c[i] = h[i] / diag;
        d[i] = (rhs - h[i - 1] * d[i - 1]) / diag;
    }
    let mut m = vec![0.0; n + 1];
    for i in (1..n).rev() {
        m[i] = d[i] - c[i] * m[i + 1];
    }
    let i = (0..n).rev().find(|&i| x[i] <= v).unwrap_or(0);
    let (a, b) = (x[i + 1] - v, v - x[i]);
    (m[i] * a * a * a + m[i + 1] * b * b * b) / (6.0 * h[i])
        + (y[i] / h[i] - m[i] * h[i] / 6.0) * a
        + (y[i + 1] / h[i] - m[i + 1] * h[i] / 6.0) * b
}

#[test]
fn smoothing_with_lam_zero_is_the_natural_interpolant() {
    // Issue 10: `lam = 0` with the second-derivative penalty was refused as
    // ill-conditioned; the limit is the natural cubic spline through the data.
    let x: Vec<f64> = (0..15).map(|k| (k as f64 / 14.0).powf(1.3)).collect();
    let y: Vec<f64> = x.iter().map(|&t| (3.0 * t).sin() + 0.2 * t).collect();
    for weights in [None, Some((0..15).map(|k| 1.0 + k as f64 / 7.0).collect())] {
        let s = smooth(
            &y,
            1,
            3,
            &Smoothing {
                parameters: Parameters::Given(x.clone()),
                penalty: Penalty::SecondDerivative,
                lam: Some(0.0),
                weights,
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(s.lam, 0.0);
        assert!(s.rss <= 1e-24, "rss {}", s.rss);
        assert!(!s.gcv.is_nan() && !s.dof.is_nan());
        for k in 0..=280 {
            let v = (k as f64 / 280.0).min(1.0);
            let got = s.curve.point(v).unwrap()[0];
            let want = natural_spline(&x, &y, v);
            assert!((got - want).abs() <= 1e-13, "v = {v}: {got} vs {want}");
        }
    }
}

#[test]
fn smoothing_with_lam_zero_and_every_documented_option() {
    // lam = 0 with the difference penalty on fewer control points than data is plain
    // least squares; with chord or centripetal parameters and weights it still works.
    let pts = walk(40, 2, 3);
    for penalty in [
        Penalty::Difference(2),
        Penalty::Difference(3),
        Penalty::SecondDerivative,
    ] {
        for method in [
            Parametrization::Chord,
            Parametrization::Centripetal,
            Parametrization::Uniform,
        ] {
            let s = smooth(
                &pts,
                2,
                3,
                &Smoothing {
                    parameters: Parameters::Method(method),
                    penalty,
                    lam: Some(0.0),
                    ..Default::default()
                },
            )
            .unwrap();
            assert!(s.curve.control_points().iter().all(|v| v.is_finite()));
            assert!(s.rss.is_finite() && !s.gcv.is_nan());
        }
    }
}

#[test]
fn smoothing_points_near_1e299_do_not_panic() {
    // Issue 10: the chord lengths overflowed to inf, the parameters became NaN and the
    // banded QR's row-order assertion panicked.
    let mut pts = vec![1e299];
    pts.extend([0.0; 10]);
    match smooth(&pts, 1, 3, &Smoothing::default()) {
        Ok(s) => assert!(s.curve.control_points().iter().all(|v| v.is_finite())),
        Err(e) => assert!(!e.to_string().is_empty()),
    }
    // A polygon longer than f64 holds still gets its chord-length ratios.
    let u = fit::parameters(&[0.0, 1e308, 0.0, 1e308], 1, Parametrization::Chord).unwrap();
    assert_eq!(u, vec![0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0]);
}
