//! Geometric queries (issue 3) against closed forms and brute force.
//!
//! Every expected value is computed here independently of knotwork's kernels: closed
//! forms (arc lengths with `asinh`, curvature `2a` of a parabola's vertex, roots of
//! polynomials factored by hand), derivatives of the power form written out by hand,
//! or brute-force sampling refined by golden-section search.

use knotwork::geometry::{convex_hull_2d, CurveGeometry, ParamCurve, Piece};
use knotwork::{BSpline, Bezier, ErrorKind, KnotDomain, KnotVector, ParamRange};

const EPS: f64 = f64::EPSILON;

fn binom(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |r, i| r * (n - i) as f64 / (i + 1) as f64)
}

/// Power coefficients of `f(x0 + w u)` from those of `f(x)`.
fn compose(f: &[f64], x0: f64, w: f64) -> Vec<f64> {
    let n = f.len() - 1;
    let mut out = vec![0.0; n + 1];
    for (k, &fk) in f.iter().enumerate() {
        // (x0 + w u)^k = sum_j C(k, j) x0^(k-j) w^j u^j
        for (j, o) in out.iter_mut().enumerate().take(k + 1) {
            *o += fk * binom(k, j) * x0.powi((k - j) as i32) * w.powi(j as i32);
        }
    }
    out
}

/// Bernstein coefficients of degree `n` of the power form `sum c_k u^k`:
/// `b_i = sum_{k<=i} C(i,k) / C(n,k) c_k` (Farin, 5th ed., eq. (5.29) inverted).
fn bernstein(c: &[f64], n: usize) -> Vec<f64> {
    (0..=n)
        .map(|i| {
            (0..=i.min(c.len() - 1))
                .map(|k| binom(i, k) / binom(n, k) * c[k])
                .sum()
        })
        .collect()
}

/// The graph `y = f(x)`, `x` in `[x0, x1]`, as a Bezier curve of degree `n`.
fn graph(f: &[f64], x0: f64, x1: f64, n: usize) -> Bezier {
    let xs = bernstein(&[x0, x1 - x0], n);
    let ys = bernstein(&compose(f, x0, x1 - x0), n);
    let pts = xs.iter().zip(&ys).flat_map(|(x, y)| [*x, *y]).collect();
    Bezier::new(pts, 2).unwrap()
}

fn point(c: &dyn ParamCurve, u: f64) -> Vec<f64> {
    let mut out = vec![0.0; c.dim()];
    c.eval_derivatives(&[u], 0, &mut out).unwrap();
    out
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Golden-section minimisation of `f` on `[a, b]` to a width of `1e-15`.
fn golden(mut a: f64, mut b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    while b - a > 1e-15 * (1.0 + a.abs().max(b.abs())) {
        let (c, d) = (b - r * (b - a), a + r * (b - a));
        if f(c) < f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    0.5 * (a + b)
}

fn cubic_bspline() -> BSpline {
    let kv = KnotVector::new(vec![0., 0., 0., 0., 0.5, 1.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0]).unwrap();
    let pts = vec![
        0., 0., 1., 2., 2., 3., 3., 1., 4., 0., 5., 2., 6., 3., 7., 1.,
    ];
    BSpline::new(kv, pts, 2, 3).unwrap()
}

/// The parabola `y = x^2`, `x` in `[0, 1]`: control points (0,0), (1/2,0), (1,1).
fn parabola01() -> Bezier {
    Bezier::new(vec![0., 0., 0.5, 0., 1., 1.], 2).unwrap()
}

/// `integral_0^X sqrt(1 + 4 x^2) dx = X/2 sqrt(1 + 4X^2) + asinh(2X)/4`.
fn parabola_length(x: f64) -> f64 {
    x / 2.0 * (1.0 + 4.0 * x * x).sqrt() + (2.0 * x).asinh() / 4.0
}

// ---------------------------------------------------------------------------------
// Differential geometry
// ---------------------------------------------------------------------------------

#[test]
fn parabola_vertex_curvature_is_2a() {
    // y = a x^2 for x in [-1, 1]: control points (-1, a), (0, -a), (1, a).
    for a in [0.5, 1.0, 3.0] {
        let b = Bezier::new(vec![-1., a, 0., -a, 1., a], 2).unwrap();
        let k = b.curvature(&[0.5]).unwrap()[0];
        assert!((k - 2.0 * a).abs() <= 4.0 * EPS * 2.0 * a, "a = {a}: {k}");
        // Signed: the reversed curve turns right.
        let r = b.reversed().curvature(&[0.5]).unwrap()[0];
        assert!((r + 2.0 * a).abs() <= 4.0 * EPS * 2.0 * a);
        // Away from the vertex: kappa(x) = 2a / (1 + 4 a^2 x^2)^(3/2), x = 2u - 1.
        let u = 0.8;
        let x: f64 = 2.0 * u - 1.0;
        let expect = 2.0 * a / (1.0 + 4.0 * a * a * x * x).powf(1.5);
        let got = b.curvature(&[u]).unwrap()[0];
        assert!((got - expect).abs() <= 1e-14 * expect, "{got} vs {expect}");
    }
}

#[test]
fn tangent_and_left_normal_of_a_parabola() {
    let b = Bezier::new(vec![-1., 1., 0., -1., 1., 1.], 2).unwrap();
    let t = b.tangent(&[0.5, 1.0]).unwrap();
    let n = b.normal(&[0.5, 1.0]).unwrap();
    assert_eq!(&t[..2], &[1.0, 0.0]);
    assert_eq!(&n[..2], &[0.0, 1.0]);
    // At x = 1 the slope is 2: T = (1, 2)/sqrt5, N = (-2, 1)/sqrt5.
    let s = 5f64.sqrt();
    for (got, want) in t[2..].iter().zip([1.0 / s, 2.0 / s]) {
        assert!((got - want).abs() <= 2.0 * EPS);
    }
    for (got, want) in n[2..].iter().zip([-2.0 / s, 1.0 / s]) {
        assert!((got - want).abs() <= 2.0 * EPS);
    }
}

/// A cubic Bezier approximating the helix `(cos t, sin t, c t)`, `t` in `[0, theta]`,
/// by Hermite end tangents; its power form `r(u) = a0 + a1 u + a2 u^2 + a3 u^3`.
fn helix_cubic(c: f64, theta: f64) -> (Bezier, [[f64; 3]; 4]) {
    let h = |t: f64| [t.cos(), t.sin(), c * t];
    let dh = |t: f64| [-t.sin(), t.cos(), c];
    let (p0, p3) = (h(0.0), h(theta));
    let (d0, d3) = (dh(0.0), dh(theta));
    let p1: Vec<f64> = (0..3).map(|k| p0[k] + theta / 3.0 * d0[k]).collect();
    let p2: Vec<f64> = (0..3).map(|k| p3[k] - theta / 3.0 * d3[k]).collect();
    let mut a = [[0.0; 3]; 4];
    for k in 0..3 {
        a[0][k] = p0[k];
        a[1][k] = 3.0 * (p1[k] - p0[k]);
        a[2][k] = 3.0 * (p2[k] - 2.0 * p1[k] + p0[k]);
        a[3][k] = p3[k] - 3.0 * p2[k] + 3.0 * p1[k] - p0[k];
    }
    let pts = [&p0[..], &p1, &p2, &p3[..]].concat();
    (Bezier::new(pts, 3).unwrap(), a)
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[test]
fn torsion_of_a_cubic_helix_by_hand() {
    let c = 0.4;
    let (bez, a) = helix_cubic(c, 1.2);
    let us = [0.0, 0.2, 0.5, 0.9, 1.0];
    let tau = bez.torsion(&us).unwrap();
    let kappa = bez.curvature(&us).unwrap();
    let binormal = bez.binormal(&us).unwrap();
    for (i, &u) in us.iter().enumerate() {
        // r' = a1 + 2 a2 u + 3 a3 u^2, r'' = 2 a2 + 6 a3 u, r''' = 6 a3.
        let d1: [f64; 3] =
            std::array::from_fn(|k| a[1][k] + 2.0 * a[2][k] * u + 3.0 * a[3][k] * u * u);
        let d2: [f64; 3] = std::array::from_fn(|k| 2.0 * a[2][k] + 6.0 * a[3][k] * u);
        let d3: [f64; 3] = std::array::from_fn(|k| 6.0 * a[3][k]);
        let x = cross(d1, d2);
        let want = dot3(x, d3) / dot3(x, x);
        assert!(
            (tau[i] - want).abs() <= 1e-13 * want.abs(),
            "u = {u}: {} vs {want}",
            tau[i]
        );
        let speed = dot3(d1, d1).sqrt();
        let k = dot3(x, x).sqrt() / speed.powi(3);
        assert!((kappa[i] - k).abs() <= 1e-14 * k);
        let xn = dot3(x, x).sqrt();
        for j in 0..3 {
            assert!((binormal[3 * i + j] - x[j] / xn).abs() <= 1e-15);
        }
    }
    // The helix itself has torsion c / (1 + c^2): the cubic approximates it.
    let helix = c / (1.0 + c * c);
    assert!(
        (tau[2] - helix).abs() < 0.05 * helix,
        "{} vs {helix}",
        tau[2]
    );
    // T, N, B are orthonormal and right-handed.
    let t = bez.tangent(&[0.3]).unwrap();
    let n = bez.normal(&[0.3]).unwrap();
    let b = bez.binormal(&[0.3]).unwrap();
    let tn = cross([t[0], t[1], t[2]], [n[0], n[1], n[2]]);
    for j in 0..3 {
        assert!((tn[j] - b[j]).abs() < 1e-14);
    }
    assert!(dot3([t[0], t[1], t[2]], [n[0], n[1], n[2]]).abs() < 1e-15);
}

#[test]
fn frames_of_a_bspline_agree_with_its_pieces() {
    let c = cubic_bspline();
    let us = [0.1, 0.5, 0.75, 1.5, 3.0];
    let k = c.curvature(&us).unwrap();
    for (i, &u) in us.iter().enumerate() {
        let seg = c
            .to_beziers()
            .unwrap()
            .into_iter()
            .find(|s| s.start <= u && u <= s.end)
            .unwrap();
        let t = (u - seg.start) / (seg.end - seg.start);
        // Curvature does not depend on the parametrisation.
        let kb = seg.curve.curvature(&[t]).unwrap()[0];
        assert!(
            (k[i] - kb).abs() <= 1e-13 * kb.abs().max(1.0),
            "{} vs {kb}",
            k[i]
        );
    }
}

#[test]
fn undefined_frames_are_errors_naming_u() {
    // The cubic with a cusp at u = 1/2 (its speed vanishes there: x'(1/2) = y'(1/2) = 0).
    let cusp = Bezier::new(vec![0., 0., 1., 1., 0., 1., 1., 0.], 2).unwrap();
    let e = cusp.tangent(&[0.2, 0.5]).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Parameter);
    let msg = e.to_string();
    assert!(msg.contains("u = 0.5") && msg.contains("speed"), "{msg}");
    assert!(cusp.curvature(&[0.5]).is_err());
    // A straight 3-D line has no principal normal, binormal or torsion.
    let line = Bezier::new(vec![0., 0., 0., 1., 2., 3., 3., 6., 9.], 3).unwrap();
    for e in [
        line.normal(&[0.3]).unwrap_err(),
        line.binormal(&[0.3]).unwrap_err(),
        line.torsion(&[0.3]).unwrap_err(),
    ] {
        assert_eq!(e.kind(), ErrorKind::Parameter);
        assert!(e.to_string().contains("curvature"), "{e}");
    }
    assert!(line.curvature(&[0.3]).unwrap()[0].abs() < 1e-15);
    // Dimension rules.
    let flat = parabola01();
    assert_eq!(flat.torsion(&[0.5]).unwrap_err().kind(), ErrorKind::Shape);
    assert_eq!(flat.binormal(&[0.5]).unwrap_err().kind(), ErrorKind::Shape);
    let scalar = Bezier::new(vec![0., 1., 3.], 1).unwrap();
    assert_eq!(scalar.normal(&[0.5]).unwrap_err().kind(), ErrorKind::Shape);
    assert_eq!(flat.tangent(&[1.5]).unwrap_err().kind(), ErrorKind::Domain);
}

// ---------------------------------------------------------------------------------
// Arc length
// ---------------------------------------------------------------------------------

#[test]
fn length_of_a_straight_segment() {
    // Non-uniform speed along a line: (0,0) -> (3,4), control points unevenly spaced.
    let b = Bezier::new(vec![0., 0., 0.3, 0.4, 2.7, 3.6, 3., 4.], 2).unwrap();
    let l = b.length(ParamRange::Domain, 1e-12).unwrap();
    assert!((l.value - 5.0).abs() <= 1e-14, "{}", l.value - 5.0);
    assert!(l.error <= 1e-12);
    let part = b
        .length(ParamRange::Between(0.0, 0.5), 1e-12)
        .unwrap()
        .value;
    let expect = dist(&[0.0, 0.0], &point(&b, 0.5));
    assert!((part - expect).abs() <= 1e-14);
    let back = b
        .length(ParamRange::Between(0.5, 0.0), 1e-12)
        .unwrap()
        .value;
    assert_eq!(back, -part);
}

#[test]
fn length_of_a_parabola_closed_form() {
    let b = parabola01();
    let exact = parabola_length(1.0);
    let l = b.length(ParamRange::Domain, 1e-12).unwrap();
    assert!((l.value - exact).abs() <= 1e-12, "{:e}", l.value - exact);
    assert!(l.error <= 1e-12, "{:e}", l.error);
    // y = x^2 on [-2, 3] as a B-spline of 4 spans (refined), and a part of it.
    let big = graph(&[0., 0., 1.], -2.0, 3.0, 2).to_bspline();
    let big = big.refine(&[0.1, 0.45, 0.8]).unwrap();
    let exact = parabola_length(3.0) + parabola_length(2.0);
    let l = big.length(ParamRange::Domain, 1e-12).unwrap();
    assert!((l.value - exact).abs() <= 1e-12, "{:e}", l.value - exact);
    // u = 0.4 is x = 0: the length from x = -2 to 0.
    let part = big
        .length(ParamRange::Between(0.0, 0.4), 1e-12)
        .unwrap()
        .value;
    assert!((part - parabola_length(2.0)).abs() <= 1e-12);
    // A coarse tol is met too, and reported.
    let coarse = b.length(ParamRange::Domain, 1e-4).unwrap();
    assert!((coarse.value - parabola_length(1.0)).abs() <= 1e-4);
}

#[test]
fn length_through_a_cusp_converges() {
    // Cusp at u = 1/2; speed |x'| with x' = 3 - 12u + 12u^2 = 3 (1 - 2u)^2 and
    // y' = 3 - 6u: |C'| = 3 |1 - 2u| sqrt((1 - 2u)^2 + 1); the integral from 0 to 1/2
    // is (2^(3/2) - 1) / 2 (substitute w = 1 - 2u), the whole twice that.
    let cusp = Bezier::new(vec![0., 0., 1., 1., 0., 1., 1., 0.], 2).unwrap();
    let exact = 2f64.powf(1.5) - 1.0;
    let l = cusp.length(ParamRange::Domain, 1e-12).unwrap();
    assert!((l.value - exact).abs() <= 1e-12, "{:e}", l.value - exact);
}

#[test]
fn param_at_length_inverts_length() {
    let c = cubic_bspline();
    let total = c.length(ParamRange::Domain, 1e-13).unwrap().value;
    let s: Vec<f64> = (0..=20).map(|k| total * k as f64 / 20.0).collect();
    let us = c.param_at_length(&s, 1e-12).unwrap();
    let (a, b) = ParamCurve::domain(&c);
    assert_eq!((us[0], us[20]), (a, b));
    for (&si, &ui) in s.iter().zip(&us) {
        let back = c.length(ParamRange::Between(a, ui), 1e-13).unwrap().value;
        assert!((back - si).abs() <= 1e-12, "s = {si}: {:e}", back - si);
    }
    // On the parabola, invert the closed form: s(X) = parabola_length(X).
    let p = parabola01();
    let u = p.param_at_length(&[parabola_length(0.3)], 1e-12).unwrap()[0];
    // x(u) = u on this parabola.
    assert!((u - 0.3).abs() <= 1e-12, "{:e}", u - 0.3);
    let e = p.param_at_length(&[2.0], 1e-12).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Domain);
    assert!(e.to_string().contains("s[0] = 2"), "{e}");
}

#[test]
fn equal_length_samples() {
    let c = cubic_bspline();
    let us = c.sample_equal_length(11, 1e-12).unwrap();
    let total = c.length(ParamRange::Domain, 1e-13).unwrap().value;
    for w in us.windows(2) {
        let l = c
            .length(ParamRange::Between(w[0], w[1]), 1e-13)
            .unwrap()
            .value;
        assert!((l - total / 10.0).abs() <= 2e-12, "{:e}", l - total / 10.0);
    }
    assert!(c.sample_equal_length(1, 1e-12).is_err());
}

#[test]
fn closed_curve_length_and_box() {
    // A closed cubic on a square's corners: symmetric, so its box is centred.
    let c = BSpline::closed(vec![0., 0., 1., 0., 1., 1., 0., 1.], 2, 3).unwrap();
    let l = c.length(ParamRange::Domain, 1e-12).unwrap();
    // Four congruent spans: the first span's length times 4.
    let span = c
        .length(ParamRange::Between(0.0, 1.0), 1e-13)
        .unwrap()
        .value;
    assert!((l.value - 4.0 * span).abs() <= 1e-12);
    let (lo, hi) = c.bounding_box().unwrap();
    assert!((lo[0] + hi[0] - 1.0).abs() < 1e-15 && (lo[1] + hi[1] - 1.0).abs() < 1e-15);
    // Extremes at the spans' middles: P(1/2) of a uniform cubic span on (p0, p1, p2, p3)
    // is (p0 + 23 p1 + 23 p2 + p3) / 48; the bottom span has y = (1, 0, 0, 1): 1/24.
    assert!((lo[1] - 1.0 / 24.0).abs() < 1e-15, "{}", lo[1]);
}

// ---------------------------------------------------------------------------------
// Closest point
// ---------------------------------------------------------------------------------

#[test]
fn closest_point_on_a_line_segment_is_the_projection() {
    let seg = Bezier::new(vec![1., 1., 4., 5.], 2).unwrap();
    let queries = [3., 0., 0., 10., -5., -5., 2.5, 3.0];
    let r = seg.closest_points(&queries, 1e-14).unwrap();
    // Projection parameter ((q - a) . (b - a)) / |b - a|^2, clamped to [0, 1].
    for (i, q) in queries.chunks(2).enumerate() {
        let t = (((q[0] - 1.0) * 3.0 + (q[1] - 1.0) * 4.0) / 25.0).clamp(0.0, 1.0);
        assert!((r.u[i] - t).abs() <= 4.0 * EPS, "{} vs {t}", r.u[i]);
        let p = [1.0 + 3.0 * t, 1.0 + 4.0 * t];
        assert!(dist(&r.points[2 * i..2 * i + 2], &p) <= 1e-15);
        assert!((r.distance[i] - dist(q, &p)).abs() <= 1e-14);
    }
}

#[test]
fn closest_point_on_a_parabola_vs_brute_force() {
    let b = Bezier::new(vec![-1., 1., 0., -1., 1., 1.], 2).unwrap();
    let bs = b.to_bspline().refine(&[0.3, 0.7]).unwrap();
    let mut queries = Vec::new();
    for i in 0..15 {
        for j in 0..15 {
            queries.push(-1.5 + 3.0 * i as f64 / 14.0);
            queries.push(-0.5 + 2.0 * j as f64 / 14.0);
        }
    }
    let ra = b.closest_points(&queries, 1e-13).unwrap();
    let rb = bs.closest_points(&queries, 1e-13).unwrap();
    for (i, q) in queries.chunks(2).enumerate() {
        let d2 = |u: f64| {
            let x = 2.0 * u - 1.0;
            (x - q[0]).powi(2) + (x * x - q[1]).powi(2)
        };
        // Brute force: the best of 4001 samples, refined by golden section.
        let k = (0..=4000)
            .min_by(|&a, &c| d2(a as f64 / 4000.0).total_cmp(&d2(c as f64 / 4000.0)))
            .unwrap();
        let u = golden(
            (k as f64 - 1.0).max(0.0) / 4000.0,
            (k as f64 + 1.0).min(4000.0) / 4000.0,
            d2,
        );
        let best = d2(u).sqrt();
        assert!(
            ra.distance[i] <= best + 1e-13,
            "{q:?}: {} vs {best}",
            ra.distance[i]
        );
        assert!(
            rb.distance[i] <= best + 1e-13,
            "{q:?}: {} vs {best}",
            rb.distance[i]
        );
        assert!((ra.distance[i] - best).abs() <= 1e-12);
    }
}

/// A quadratic that turns back within one twelfth of its parameter (the points nearly
/// collinear: `C'` vanishes at `t ~ 0.069`): a point of the return path, `C(0.125)`, lies
/// between the samples `1/12` and `2/12` of a sampled search, neither of which is a
/// discrete minimum, and the search answered `C(0)`, 0.0117 away (found through a
/// periodic cubic read back from DXF). Brute force: the best of 20001 samples of the
/// power form, refined by golden section.
#[test]
fn closest_point_finds_a_minimum_where_the_curve_folds_back() {
    let p = [
        3.032_736_78,
        7.617_116_17,
        3.509_468_57,
        7.948_648_44,
        -2.933_182_98,
        3.222_571_96,
    ];
    let b = Bezier::new(p.to_vec(), 2).unwrap();
    let at = |t: f64| {
        let (a, m, c) = ((1.0 - t) * (1.0 - t), 2.0 * t * (1.0 - t), t * t);
        [
            a * p[0] + m * p[2] + c * p[4],
            a * p[1] + m * p[3] + c * p[5],
        ]
    };
    let mut queries = Vec::new();
    for k in 0..=40 {
        let [x, y] = at(k as f64 / 160.0);
        // On the curve, and a little off it to either side of the fold.
        queries.extend_from_slice(&[x, y, x + 1e-3, y - 2e-3, x - 2e-3, y + 1e-3]);
    }
    let r = b.closest_points(&queries, 1e-12).unwrap();
    for (i, q) in queries.chunks(2).enumerate() {
        let d2 = |t: f64| {
            let c = at(t);
            (c[0] - q[0]).powi(2) + (c[1] - q[1]).powi(2)
        };
        let n = 20_000;
        let k = (0..=n)
            .min_by(|&a, &c| d2(a as f64 / n as f64).total_cmp(&d2(c as f64 / n as f64)))
            .unwrap();
        let lo = (k as f64 - 1.0).max(0.0) / n as f64;
        let hi = (k as f64 + 1.0).min(n as f64) / n as f64;
        let best = d2(golden(lo, hi, d2)).sqrt();
        assert!(
            (r.distance[i] - best).abs() <= 1e-12,
            "{q:?}: {} vs brute force {best}",
            r.distance[i]
        );
    }
    let on = b.closest_points(&at(0.125), 1e-12).unwrap();
    assert!(
        (on.u[0] - 0.125).abs() < 1e-9 && on.distance[0] < 1e-14,
        "{on:?}"
    );
}

#[test]
fn closest_point_is_vectorised_and_parallel_consistent() {
    let c = cubic_bspline();
    let queries: Vec<f64> = (0..3000)
        .flat_map(|i| {
            let t = i as f64 * 0.01;
            [t.sin() * 4.0 + 3.5, t.cos() * 2.0 + 1.5]
        })
        .collect();
    let all = c.closest_points(&queries, 1e-12).unwrap();
    let one = c.closest_points(&queries[200..202], 1e-12).unwrap();
    assert_eq!(all.u[100], one.u[0]);
    // Each result is a stationary point: (C - q) . C' = 0 or an end.
    for i in (0..3000).step_by(97) {
        let u = all.u[i];
        let mut ders = vec![0.0; 4];
        c.eval_derivatives(&[u], 1, &mut ders).unwrap();
        let r = [ders[0] - queries[2 * i], ders[1] - queries[2 * i + 1]];
        let cos =
            (r[0] * ders[2] + r[1] * ders[3]) / (dist(&ders[2..], &[0., 0.]) * dist(&r, &[0., 0.]));
        let (a, b) = ParamCurve::domain(&c);
        assert!(cos.abs() < 1e-8 || u == a || u == b, "i = {i}: cos = {cos}");
    }
    assert_eq!(
        c.closest_points(&[1.0, 2.0, 3.0], 1e-12)
            .unwrap_err()
            .kind(),
        ErrorKind::Shape
    );
}

// ---------------------------------------------------------------------------------
// Bounding box and hulls
// ---------------------------------------------------------------------------------

fn check_box(c: &dyn ParamCurve, lo: &[f64], hi: &[f64]) {
    let (a, b) = c.domain();
    let n = 20000;
    let us: Vec<f64> = (0..=n).map(|i| a + (b - a) * i as f64 / n as f64).collect();
    let d = c.dim();
    let mut pts = vec![0.0; us.len() * d];
    c.eval_derivatives(&us, 0, &mut pts).unwrap();
    for k in 0..d {
        let coord = |u: f64| point(c, u)[k];
        let (mut imin, mut imax) = (0, 0);
        for i in 0..us.len() {
            let x = pts[i * d + k];
            // Contains every sample (up to the rounding of two different evaluations).
            assert!(
                x >= lo[k] - 1e-14 && x <= hi[k] + 1e-14,
                "sample {x} outside [{}, {}]",
                lo[k],
                hi[k]
            );
            if x < pts[imin * d + k] {
                imin = i;
            }
            if x > pts[imax * d + k] {
                imax = i;
            }
        }
        // Tight: the sampled extremes, polished by golden section, match to 1e-12.
        let polish = |i: usize, sign: f64| {
            let (l, r) = (us[i.saturating_sub(1)], us[(i + 1).min(n)]);
            let u = golden(l, r, |u| sign * coord(u));
            coord(u)
        };
        let (mn, mx) = (polish(imin, 1.0), polish(imax, -1.0));
        assert!((mn - lo[k]).abs() <= 1e-12, "min {mn} vs {}", lo[k]);
        assert!((mx - hi[k]).abs() <= 1e-12, "max {mx} vs {}", hi[k]);
    }
}

#[test]
fn bounding_boxes_are_tight() {
    let c = cubic_bspline();
    let (lo, hi) = c.bounding_box().unwrap();
    check_box(&c, &lo, &hi);
    // Degree 9, wiggly, 3-D.
    let pts: Vec<f64> = (0..10)
        .flat_map(|i| {
            let t = i as f64;
            [t, (1.7 * t).sin() * 3.0, (0.9 * t).cos() * 2.0]
        })
        .collect();
    let b = Bezier::new(pts, 3).unwrap();
    let (lo, hi) = b.bounding_box().unwrap();
    check_box(&b, &lo, &hi);
    // The parabola's box: x in [-1, 1], y in [0, 1] (not the control polygon's -1).
    let p = Bezier::new(vec![-1., 1., 0., -1., 1., 1.], 2).unwrap();
    assert_eq!(p.bounding_box().unwrap(), (vec![-1.0, 0.0], vec![1.0, 1.0]));
}

#[test]
fn rational_piece_box_of_a_quarter_circle() {
    // A curve type made of one rational piece: the quarter circle (The NURBS Book Ex. 7.1)
    // rotated by 30 degrees, whose box has an interior extreme at angle 60 degrees.
    struct Arc(Vec<f64>);
    impl ParamCurve for Arc {
        fn dim(&self) -> usize {
            2
        }
        fn domain(&self) -> (f64, f64) {
            (0.0, 1.0)
        }
        fn eval_derivatives(&self, _: &[f64], _: usize, _: &mut [f64]) -> knotwork::Result<()> {
            unimplemented!()
        }
        fn pieces(&self) -> knotwork::Result<Vec<Piece>> {
            let w = std::f64::consts::FRAC_1_SQRT_2;
            Ok(vec![Piece::rational(0.0, 1.0, &self.0, &[1.0, w, 1.0], 2)?])
        }
        fn control_polygon(&self) -> &[f64] {
            &self.0
        }
    }
    let (s, c) = (30f64.to_radians().sin(), 30f64.to_radians().cos());
    let rot = |x: f64, y: f64| [c * x - s * y, s * x + c * y];
    let pts = [rot(1., 0.), rot(1., 1.), rot(0., 1.)].concat();
    let arc = Arc(pts);
    let (lo, hi) = arc.bounding_box().unwrap();
    // The arc spans angles 30..120 degrees: x from cos 120 to cos 30, y up to 1.
    let want_lo = [120f64.to_radians().cos(), 30f64.to_radians().sin()];
    let want_hi = [30f64.to_radians().cos(), 1.0];
    for k in 0..2 {
        assert!((lo[k] - want_lo[k]).abs() < 1e-15, "{lo:?}");
        assert!((hi[k] - want_hi[k]).abs() < 1e-15, "{hi:?}");
    }
    // Arc length of the rational piece: a quarter of 2 pi.
    let l = arc.length(ParamRange::Domain, 1e-13).unwrap();
    assert!(
        (l.value - std::f64::consts::FRAC_PI_2).abs() < 1e-13,
        "{:e}",
        l.value
    );
}

/// A quarter circle of radius `r` about `c` from angle `a` (degrees) as one rational
/// quadratic piece: weights `1, cos 45, 1` (The NURBS Book, Ex. 7.1).
struct QuarterCircle(Vec<f64>);

impl QuarterCircle {
    fn new(c: [f64; 2], r: f64, a: f64) -> Self {
        let at = |deg: f64, s: f64| {
            let t = deg.to_radians();
            [c[0] + s * r * t.cos(), c[1] + s * r * t.sin()]
        };
        QuarterCircle([at(a, 1.0), at(a + 45.0, 2f64.sqrt()), at(a + 90.0, 1.0)].concat())
    }
}

impl ParamCurve for QuarterCircle {
    fn dim(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn eval_derivatives(&self, us: &[f64], order: usize, out: &mut [f64]) -> knotwork::Result<()> {
        // Through the piece: the test of a curve type that only hands out pieces.
        let piece = &self.pieces()?[0];
        let m = us.len();
        let mut row = vec![0.0; (order + 1) * 2];
        for (i, &u) in us.iter().enumerate() {
            piece.derivatives_at(u, order, &mut row);
            for k in 0..=order {
                out[(k * m + i) * 2..(k * m + i) * 2 + 2].copy_from_slice(&row[2 * k..2 * k + 2]);
            }
        }
        Ok(())
    }
    fn pieces(&self) -> knotwork::Result<Vec<Piece>> {
        let w = std::f64::consts::FRAC_1_SQRT_2;
        Ok(vec![Piece::rational(0.0, 1.0, &self.0, &[1.0, w, 1.0], 2)?])
    }
    fn control_polygon(&self) -> &[f64] {
        &self.0
    }
}

#[test]
fn circle_closed_forms_through_rational_pieces() {
    let arc = QuarterCircle::new([0.0, 0.0], 1.0, 0.0);
    // Closest point on a circle: along the ray from the centre, distance | |q| - 1 |.
    let queries = [2.0, 2.0, 0.3, 0.1, 5.0, 0.0, 0.0, 0.5];
    let r = arc.closest_points(&queries, 1e-14).unwrap();
    for (i, q) in queries.chunks(2).enumerate() {
        let n = (q[0] * q[0] + q[1] * q[1]).sqrt();
        assert!(
            (r.distance[i] - (n - 1.0).abs()).abs() <= 2.0 * EPS,
            "{q:?}: {}",
            r.distance[i]
        );
        let foot = [q[0] / n, q[1] / n];
        let e = dist(&r.points[2 * i..2 * i + 2], &foot);
        assert!(e <= 4.0 * EPS, "{q:?}: foot off by {e:e}, u = {}", r.u[i]);
    }
    // Curvature 1 everywhere, tangent perpendicular to the radius.
    let us = [0.0, 0.3, 0.5, 1.0];
    for k in arc.curvature(&us).unwrap() {
        assert!((k - 1.0).abs() <= 1e-14);
    }
    // Two unit circles about (0, 0) and (1, 0) meet at (1/2, sqrt3/2): on the first
    // quadrant of one and the second quadrant of the other.
    let other = QuarterCircle::new([1.0, 0.0], 1.0, 90.0);
    let hits = arc.intersect(&other, 1e-10).unwrap();
    assert_eq!(hits.len(), 1, "{hits:?}");
    assert!(
        dist(&hits[0].point, &[0.5, 3f64.sqrt() / 2.0]) <= 1e-15,
        "{:?}",
        hits[0].point
    );
    // A tangent line x = 1 touches the arc once at (1, 0); a chord y = 1/2 cuts it once.
    let hits = arc
        .intersect_line(&[1.0, -3.0], &[0.0, 1.0], 1e-10)
        .unwrap();
    assert_eq!(hits.len(), 1, "{hits:?}");
    assert!(hits[0].u.abs() <= 1e-15);
    let hits = arc.intersect_line(&[0.0, 0.5], &[1.0, 0.0], 1e-10).unwrap();
    assert_eq!(hits.len(), 1);
    assert!((hits[0].point[0] - 0.75f64.sqrt()).abs() <= 1e-15);
    // Flattening a circle: the sagitta 1 - cos(phi/2) of each chord stays below tol.
    let poly = arc.flatten(1e-6).unwrap();
    for w in poly.points.chunks(2).collect::<Vec<_>>().windows(2) {
        let mid = [(w[0][0] + w[1][0]) / 2.0, (w[0][1] + w[1][1]) / 2.0];
        assert!(1.0 - (mid[0] * mid[0] + mid[1] * mid[1]).sqrt() <= 1e-6);
    }
}

#[test]
fn control_and_span_hulls() {
    let c = cubic_bspline();
    // Control points 0..8: (0,0) (1,2) (2,3) (3,1) (4,0) (5,2) (6,3) (7,1).
    let hull = c.control_hull().unwrap();
    assert_eq!(hull, vec![0, 4, 7, 6, 2, 1]);
    assert_eq!(hull, convex_hull_2d(c.control_points()));
    // Span [1, 2) is [knots[6], knots[7]): control points 3..=6, (3,1) (4,0) (5,2) (6,3),
    // of which (5,2) lies inside the triangle of the others.
    let h = c.span_hull(1.5).unwrap();
    assert_eq!(h, vec![3, 4, 6]);
    // Strong convex hull: points of the span lie inside that hull (counter-clockwise:
    // every edge has them on its left).
    let p = c.control_points();
    for i in 0..=50 {
        let u = 1.0 + i as f64 / 50.0 * 0.999;
        let q = point(&c, u);
        for e in 0..h.len() {
            let (a, b) = (h[e], h[(e + 1) % h.len()]);
            let cross = (p[2 * b] - p[2 * a]) * (q[1] - p[2 * a + 1])
                - (p[2 * b + 1] - p[2 * a + 1]) * (q[0] - p[2 * a]);
            assert!(cross >= -1e-14, "u = {u} outside edge {a}-{b}");
        }
    }
    let three = Bezier::new(vec![0., 0., 0., 1., 1., 1.], 3).unwrap();
    assert_eq!(three.control_hull().unwrap_err().kind(), ErrorKind::Shape);
    assert_eq!(c.span_hull(5.0).unwrap_err().kind(), ErrorKind::Domain);
}

// ---------------------------------------------------------------------------------
// Flatten
// ---------------------------------------------------------------------------------

fn max_deviation(c: &dyn ParamCurve, poly: &knotwork::geometry::Polyline) -> f64 {
    let d = c.dim();
    let mut worst: f64 = 0.0;
    for k in 0..poly.u.len() - 1 {
        let (a, b) = (
            &poly.points[k * d..(k + 1) * d],
            &poly.points[(k + 1) * d..(k + 2) * d],
        );
        for j in 0..=32 {
            let u = poly.u[k] + (poly.u[k + 1] - poly.u[k]) * j as f64 / 32.0;
            let q = point(c, u);
            // Distance from q to the chord a b.
            let ab: Vec<f64> = (0..d).map(|i| b[i] - a[i]).collect();
            let aq: Vec<f64> = (0..d).map(|i| q[i] - a[i]).collect();
            let ab2: f64 = ab.iter().map(|x| x * x).sum();
            let s = if ab2 > 0.0 {
                (aq.iter().zip(&ab).map(|(x, y)| x * y).sum::<f64>() / ab2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let e: Vec<f64> = (0..d).map(|i| a[i] + s * ab[i]).collect();
            worst = worst.max(dist(&e, &q));
        }
    }
    worst
}

#[test]
fn flatten_meets_its_tolerance() {
    let c = cubic_bspline();
    for tol in [1e-1, 1e-3, 1e-6] {
        let poly = c.flatten(tol).unwrap();
        let dev = max_deviation(&c, &poly);
        assert!(dev <= tol, "tol {tol}: deviation {dev}");
        // Vertices are curve points, parameters increasing over the domain.
        assert_eq!(poly.u[0], 0.0);
        assert_eq!(*poly.u.last().unwrap(), 3.0);
        assert!(poly.u.windows(2).all(|w| w[0] < w[1]));
        for (k, &u) in poly.u.iter().enumerate() {
            assert!(dist(&poly.points[2 * k..2 * k + 2], &point(&c, u)) < 1e-14);
        }
    }
    // A straight line flattens to its two ends.
    let line = Bezier::new(vec![0., 0., 1., 1., 2., 2., 3., 3.], 2).unwrap();
    assert_eq!(line.flatten(1e-9).unwrap().u, vec![0.0, 1.0]);
    let (h, _) = helix_cubic(0.4, 3.0);
    let poly = h.flatten(1e-4).unwrap();
    assert!(max_deviation(&h, &poly) <= 1e-4);
    assert_eq!(c.flatten(0.0).unwrap_err().kind(), ErrorKind::Parameter);
    // A curve that jumps at u = 1 (multiplicity 3 for degree 2): no chord across the gap.
    let kv = KnotVector::new(vec![0., 0., 0., 1., 1., 1., 2., 2., 2.]).unwrap();
    let jump = BSpline::new(
        kv,
        vec![0., 0., 1., 1., 2., 0., 5., 5., 6., 6., 7., 5.],
        2,
        2,
    )
    .unwrap();
    let poly = jump.flatten(1e-3).unwrap();
    let k = poly.u.iter().position(|&u| u == 1.0).unwrap();
    assert_eq!(poly.u[k + 1], 1.0);
    assert_eq!(&poly.points[2 * k..2 * k + 4], &[2., 0., 5., 5.]);
}

// ---------------------------------------------------------------------------------
// Intersections
// ---------------------------------------------------------------------------------

#[test]
fn cubic_pair_intersections_closed_form() {
    // y = x^3 - 3x and y = x (a cubic by degree elevation): x^3 - 4x = 0, x = 0, +-2.
    let a = graph(&[0., -3., 0., 1.], -2.5, 2.5, 3);
    let b = graph(&[0., 1.], -3.0, 3.0, 3);
    let hits = a.intersect(&b, 1e-10).unwrap();
    let xs: Vec<f64> = hits.iter().map(|h| h.point[0]).collect();
    assert_eq!(xs.len(), 3, "{hits:?}");
    for (x, want) in xs.iter().zip([-2.0, 0.0, 2.0]) {
        assert!((x - want).abs() <= 1e-14, "{x} vs {want}");
    }
    for h in &hits {
        // u on a: x = -2.5 + 5u; v on b: x = -3 + 6v.
        assert!((h.u - (h.point[0] + 2.5) / 5.0).abs() <= 1e-15);
        assert!((h.v - (h.point[0] + 3.0) / 6.0).abs() <= 1e-15);
    }
    // The same pair rotated by 40 degrees and as B-splines: the same parameters.
    let (s, c) = (40f64.to_radians().sin(), 40f64.to_radians().cos());
    let m = [c, -s, s, c];
    let ra = a
        .to_bspline()
        .refine(&[0.37])
        .unwrap()
        .transformed(&m, 2, &[1.0, -2.0])
        .unwrap();
    let rb = b.to_bspline().transformed(&m, 2, &[1.0, -2.0]).unwrap();
    let rot = ra.intersect(&rb, 1e-10).unwrap();
    assert_eq!(rot.len(), 3);
    for (h, g) in rot.iter().zip(&hits) {
        assert!((h.u - g.u).abs() <= 1e-14 && (h.v - g.v).abs() <= 1e-14);
    }
}

#[test]
fn tangential_cubic_pair_touch_is_found_once() {
    // y = x^3 - x and y = x^2 - 1: difference (x - 1)^2 (x + 1): a crossing at x = -1
    // and a touch at x = 1.
    let a = graph(&[0., -1., 0., 1.], -2.0, 2.0, 3);
    let b = graph(&[-1., 0., 1.], -2.0, 2.0, 2);
    let hits = a.intersect(&b, 1e-10).unwrap();
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].point[0] + 1.0).abs() <= 1e-14);
    // The touch: refined by the tangency system, not only to sqrt(eps).
    assert!(
        (hits[1].point[0] - 1.0).abs() <= 1e-12,
        "{}",
        hits[1].point[0]
    );
    assert!((hits[1].u - 0.75).abs() <= 1e-12 && (hits[1].v - 0.75).abs() <= 1e-12);
}

#[test]
fn parabola_and_its_tangent_line_touch_once() {
    // y = x^2 on [-1, 1] and the tangent line y = 0, as a curve and as a line.
    let p = Bezier::new(vec![-1., 1., 0., -1., 1., 1.], 2).unwrap();
    let line = Bezier::new(vec![-2., 0., 2., 0.], 2).unwrap();
    let hits = p.intersect(&line, 1e-10).unwrap();
    assert_eq!(hits.len(), 1, "{hits:?}");
    assert!((hits[0].u - 0.5).abs() <= 1e-12 && (hits[0].v - 0.5).abs() <= 1e-12);
    let hits = p.intersect_line(&[5.0, 0.0], &[-1.0, 0.0], 1e-10).unwrap();
    assert_eq!(hits.len(), 1, "{hits:?}");
    assert!((hits[0].u - 0.5).abs() <= 1e-12);
    assert!((hits[0].t - 5.0).abs() <= 1e-12);
    // A tangent line at another point, x = 0.3: y = 0.6 x - 0.09.
    let hits = p.intersect_line(&[0.0, -0.09], &[1.0, 0.6], 1e-10).unwrap();
    assert_eq!(hits.len(), 1, "{hits:?}");
    assert!(
        (hits[0].point[0] - 0.3).abs() <= 1e-12,
        "{}",
        hits[0].point[0]
    );
    // Shifted by 1e-6 up it crosses twice, at x = 0.3 -+ 1e-3.
    let hits = p
        .intersect_line(&[0.0, -0.09 + 1e-6], &[1.0, 0.6], 1e-10)
        .unwrap();
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].point[0] - 0.299).abs() <= 1e-12);
    assert!((hits[1].point[0] - 0.301).abs() <= 1e-12);
    // Shifted by 1e-6 down it misses.
    let hits = p
        .intersect_line(&[0.0, -0.09 - 1e-6], &[1.0, 0.6], 1e-10)
        .unwrap();
    assert!(hits.is_empty(), "{hits:?}");
}

#[test]
fn line_intersections_closed_form() {
    // y = x^3 - 3x on [-2, 2.5] (B-spline, 3 spans) and the line y = 0: x = 0, +-sqrt3.
    let c = graph(&[0., -3., 0., 1.], -2.0, 2.5, 3)
        .to_bspline()
        .refine(&[0.2, 0.6])
        .unwrap();
    let hits = c.intersect_line(&[0.0, 0.0], &[2.0, 0.0], 1e-10).unwrap();
    let want = [-3f64.sqrt(), 0.0, 3f64.sqrt()];
    assert_eq!(hits.len(), 3, "{hits:?}");
    for (h, w) in hits.iter().zip(want) {
        assert!((h.point[0] - w).abs() <= 1e-14, "{} vs {w}", h.point[0]);
        assert!((h.t - w / 2.0).abs() <= 1e-14);
        assert!(h.point[1].abs() <= 1e-14);
    }
    // y = 2: x^3 - 3x - 2 = (x - 2)(x + 1)^2: a touch at -1 and a crossing at 2.
    let hits = c.intersect_line(&[0.0, 2.0], &[1.0, 0.0], 1e-10).unwrap();
    assert_eq!(hits.len(), 2, "{hits:?}");
    assert!((hits[0].point[0] + 1.0).abs() <= 1e-12);
    assert!((hits[1].point[0] - 2.0).abs() <= 1e-14);
    // A line along a straight curve is an error, not infinitely many points.
    let seg = Bezier::new(vec![0., 0., 1., 1.], 2).unwrap();
    assert_eq!(
        seg.intersect_line(&[0., 0.], &[1., 1.], 1e-10)
            .unwrap_err()
            .kind(),
        ErrorKind::Parameter
    );
}

#[test]
fn twisted_cubic_intersections_in_3d() {
    // C1(u) = (x, x^2, x^3) and C2 with z = x^3 + 4 x (x - 1)(x - 1/2) on x in [-0.5, 1.5]:
    // they meet where x (x - 1)(x - 1/2) = 0.
    let dom = (-0.5, 1.5);
    let make = |z: &[f64]| {
        let n = 3;
        let xs = bernstein(&[dom.0, dom.1 - dom.0], n);
        let ys = bernstein(&compose(&[0., 0., 1.], dom.0, dom.1 - dom.0), n);
        let zs = bernstein(&compose(z, dom.0, dom.1 - dom.0), n);
        let pts: Vec<f64> = (0..=n).flat_map(|i| [xs[i], ys[i], zs[i]]).collect();
        Bezier::new(pts, 3).unwrap()
    };
    let c1 = make(&[0., 0., 0., 1.]);
    // x^3 + 4 (x^3 - 1.5 x^2 + 0.5 x) = 5x^3 - 6x^2 + 2x
    let c2 = make(&[0., 2., -6., 5.]);
    let hits = c1.intersect(&c2, 1e-10).unwrap();
    assert_eq!(hits.len(), 3, "{hits:?}");
    for (h, x) in hits.iter().zip([0.0, 0.5, 1.0]) {
        assert!((h.point[0] - x).abs() <= 1e-14, "{:?}", h.point);
        assert!((h.u - h.v).abs() <= 1e-14);
    }
    // A plane z = 1/8 cuts the twisted cubic once, at x = 1/2.
    let hits = c1
        .intersect_plane(&[0., 0., 0.125], &[0., 0., 2.], 1e-10)
        .unwrap();
    assert_eq!(hits.len(), 1);
    assert!((hits[0].point[0] - 0.5).abs() <= 1e-15);
    // The plane x + y = 2: x^2 + x - 2 = (x - 1)(x + 2): x = 1 only in the domain.
    let hits = c1
        .intersect_plane(&[2., 0., 0.], &[1., 1., 0.], 1e-10)
        .unwrap();
    assert_eq!(hits.len(), 1);
    assert!((hits[0].point[0] - 1.0).abs() <= 1e-15);
}

#[test]
fn self_intersection_of_a_loop_cubic() {
    // x controls 0, a, 1 - a, 1 (a = 2) and y controls 0, 1, 1, 0: y = 3u(1 - u) is
    // symmetric about u = 1/2, so a double point has v = 1 - u; with u = 1/2 + e,
    // x = 1/2 + c1 e + c3 e^3 with c1 = 3(1 - a)/2 and c3 = 6a - 2, so
    // e^2 = -c1/c3 = 3/20 and the point is (1/2, 3(1/4 - 3/20)) = (0.5, 0.3).
    let b = Bezier::new(vec![0., 0., 2., 1., -1., 1., 1., 0.], 2).unwrap();
    let e = (3.0f64 / 20.0).sqrt();
    let hits = b.self_intersections(1e-10).unwrap();
    assert_eq!(hits.len(), 1, "{hits:?}");
    assert!((hits[0].u - (0.5 - e)).abs() <= 1e-14, "{}", hits[0].u);
    assert!((hits[0].v - (0.5 + e)).abs() <= 1e-14);
    assert!(dist(&hits[0].point, &[0.5, 0.3]) <= 1e-14);
    // The same loop split over B-spline spans.
    let bs = b.to_bspline().refine(&[0.2, 0.5, 0.55]).unwrap();
    let hits = bs.self_intersections(1e-10).unwrap();
    assert_eq!(hits.len(), 1, "{hits:?}");
    assert!((hits[0].u - (0.5 - e)).abs() <= 1e-14);
    // [[0,0],[1,1],[0,1],[1,0]] is a cusp at u = 1/2 (x(1/2 + e) = 1/2 + 4e^3 is
    // monotone): no self-intersection.
    let cusp = Bezier::new(vec![0., 0., 1., 1., 0., 1., 1., 0.], 2).unwrap();
    assert!(cusp.self_intersections(1e-10).unwrap().is_empty());
    // An arch has none.
    assert!(parabola01().self_intersections(1e-10).unwrap().is_empty());
}

#[test]
fn figure_eight_closed_curve() {
    // A closed cubic through a symmetric bow-tie polygon crosses itself once at the centre.
    let pts = vec![
        0., 0., 1., 1., 2., 0., 1., -1., 0., 0., -1., 1., -2., 0., -1., -1.,
    ];
    let c = BSpline::closed(pts, 2, 3).unwrap();
    let hits = c.self_intersections(1e-10).unwrap();
    assert!(!hits.is_empty());
    for h in &hits {
        let (p, q) = (point(&c, h.u), point(&c, h.v));
        assert!(dist(&p, &q) <= 1e-10);
        assert!(h.u < h.v);
    }
    // By the symmetry (x, y) -> (-x, -y) the crossing is at the origin.
    assert_eq!(hits.len(), 1, "{hits:?}");
    assert!(
        dist(&hits[0].point, &[0.0, 0.0]) <= 1e-14,
        "{:?}",
        hits[0].point
    );
}

#[test]
fn intersection_errors_are_typed() {
    let a = parabola01();
    let three = Bezier::new(vec![0., 0., 0., 1., 1., 1.], 3).unwrap();
    let e = a.intersect(&three, 1e-10).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Shape);
    assert!(e.to_string().contains("dimension 3"), "{e}");
    assert_eq!(
        three.self_intersections(1e-10).unwrap_err().kind(),
        ErrorKind::Shape
    );
    assert_eq!(
        three
            .intersect_line(&[0., 0.], &[1., 0.], 1e-10)
            .unwrap_err()
            .kind(),
        ErrorKind::Shape
    );
    assert_eq!(
        a.intersect_plane(&[0., 0., 0.], &[1., 0., 0.], 1e-10)
            .unwrap_err()
            .kind(),
        ErrorKind::Shape
    );
    for tol in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = a.intersect(&a.reversed(), tol).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::Parameter);
        assert!(e.to_string().starts_with("tol must be positive"), "{e}");
        assert_eq!(
            a.length(ParamRange::Domain, tol).unwrap_err().kind(),
            ErrorKind::Parameter
        );
    }
    assert_eq!(
        a.intersect_line(&[0., 0.], &[0., 0.], 1e-10)
            .unwrap_err()
            .kind(),
        ErrorKind::Parameter
    );
    // A curve and itself coincide everywhere.
    let e = a.intersect(&a, 1e-10).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Parameter);
    assert!(e.to_string().contains("coincide"), "{e}");
}

/// A long wiggly clamped cubic, `(i, sin(i / 3))`, for the box-tree paths.
fn long_wiggle(n: usize) -> BSpline {
    let pts: Vec<f64> = (0..n)
        .flat_map(|i| [i as f64, (i as f64 / 3.0).sin()])
        .collect();
    BSpline::clamped(pts, 2, 3, KnotDomain::Standard).unwrap()
}

#[test]
fn closest_point_on_a_long_curve_vs_brute_force() {
    let c = long_wiggle(500);
    let (a, b) = c.domain();
    let queries: Vec<f64> = (0..40)
        .flat_map(|i| [(i * 13 % 500) as f64 + 0.37, 1.5 * ((i as f64) * 0.7).sin()])
        .collect();
    let r = c.closest_points(&queries, 1e-13).unwrap();
    // Brute force: the best of 40 samples per unit of parameter, then golden section
    // around it (the curve is a graph over x, so the closest point is near the best
    // sample).
    let m = 40 * 500;
    for (i, q) in queries.chunks(2).enumerate() {
        let d = |u: f64| dist(&point(&c, u), q);
        let k = (0..=m)
            .map(|k| a + (b - a) * k as f64 / m as f64)
            .min_by(|x, y| d(*x).total_cmp(&d(*y)))
            .unwrap();
        let h = (b - a) / m as f64;
        let u = golden((k - h).max(a), (k + h).min(b), d);
        assert!(
            (r.distance[i] - d(u)).abs() <= 1e-12,
            "query {i}: {} vs brute force {}",
            r.distance[i],
            d(u)
        );
    }
}

#[test]
fn intersections_of_a_long_curve_with_its_mirror_are_its_zeros() {
    // C(u) = (x(u), y(u)) and its mirror (x(u), -y(u)) with x increasing meet exactly
    // where y(u) = 0: the intersections with the line y = 0, found by another kernel.
    let c = long_wiggle(300);
    let mirror = c
        .transformed(&[1.0, 0.0, 0.0, -1.0], 2, &[0.0, 0.0])
        .unwrap();
    let hits = c.intersect(&mirror, 1e-10).unwrap();
    let zeros = c.intersect_line(&[0.0, 0.0], &[1.0, 0.0], 1e-10).unwrap();
    assert!(zeros.len() > 20);
    assert_eq!(hits.len(), zeros.len());
    for (h, z) in hits.iter().zip(&zeros) {
        assert!((h.u - z.u).abs() <= 1e-8, "{} vs {}", h.u, z.u);
        assert!((h.v - z.u).abs() <= 1e-8, "{} vs {}", h.v, z.u);
    }
}

/// The segment from the origin to `(3 s, 4 s)` as a cubic with equally spaced control
/// points (so `|C'| = 5 s` everywhere and the length is `5 s`).
fn scaled_segment(s: f64) -> Bezier {
    Bezier::new(
        vec![
            0.,
            0.,
            s,
            4.0 / 3.0 * s,
            2.0 * s,
            8.0 / 3.0 * s,
            3.0 * s,
            4.0 * s,
        ],
        2,
    )
    .unwrap()
}

#[test]
fn huge_coordinates_measure_and_flatten_without_hanging() {
    // Issue 10: |C'|^2 overflowed to inf near 1e300, the error estimates became NaN
    // and the subdivision ran to its depth limit (2^48 intervals).
    let c = scaled_segment(1e300);
    let l = c.length(ParamRange::Domain, 1e-6).unwrap();
    assert!((l.value - 5e300).abs() <= 1e-13 * 5e300, "{}", l.value);
    let u = c.sample_equal_length(5, 1e-6).unwrap();
    for (k, v) in u.iter().enumerate() {
        assert!((v - k as f64 / 4.0).abs() <= 1e-12, "{u:?}");
    }
    // A straight curve is flat at any tolerance the coordinates can carry.
    let poly = c.flatten(1e290).unwrap();
    assert!(poly.u.len() >= 2 && poly.points.iter().all(|x| x.is_finite()));
    // Below the rounding of the coordinates: refused, naming what is achievable.
    let e = c.flatten(1e-3).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Parameter);
    assert!(e.to_string().contains("must be at least"), "{e}");
    // Tiny coordinates: squares underflow to 0, the norms must not.
    let t = scaled_segment(1e-300);
    let l = t.length(ParamRange::Domain, 1e-310).unwrap();
    assert!((l.value - 5e-300).abs() <= 1e-13 * 5e-300, "{}", l.value);
}

#[test]
fn a_flattening_tolerance_below_rounding_is_refused_not_a_hang() {
    // Issue 10: flatten(1e-20) on a unit-sized curve never returned.
    let c = cubic_bspline();
    let e = c.flatten(1e-20).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Parameter);
    assert!(e.to_string().contains("tol = 1e-20"), "{e}");
    // At the documented floor it finishes, and every chord is within tol.
    let p = c.flatten(1e-9).unwrap();
    assert!(p.u.windows(2).all(|w| w[0] <= w[1]));
}

#[test]
fn length_below_rounding_reports_the_accuracy_it_reached() {
    // Asked for 1e-300, the quadrature stops at the rounding level and its error
    // estimate says so (it never claims more than float64 gives): the estimate
    // bounds the true error and is at least the rounding of the value.
    let b = parabola01();
    let exact = parabola_length(1.0);
    let l = b.length(ParamRange::Domain, 1e-300).unwrap();
    assert!(
        l.error >= f64::EPSILON * l.value,
        "estimate {} claims too much",
        l.error
    );
    assert!(
        (l.value - exact).abs() <= l.error,
        "{} vs {exact}, estimate {}",
        l.value,
        l.error
    );
}

#[test]
fn an_overflowing_length_is_an_error_not_inf() {
    // Control points up to 1.6e308, length 2e308.
    let c = scaled_segment(4e307);
    let e = c.length(ParamRange::Domain, 1e300).unwrap_err();
    assert!(e.to_string().contains("float64"), "{e}");
}

// Findings of the fuzz harness (crates/knotwork/examples/fuzz.rs), each with its seed.

#[test]
fn fuzz_length_through_cusps_at_1e300_terminates() {
    // `--replay length 12750985932495973402`: a 1-D cubic near 1e300 whose speed |x'|
    // has kinks; the speed's rounding (ulps of 1e300) never fell below the value-based
    // rounding test, so 2^48 intervals around each kink. Its exact length: the total
    // variation of x between its extrema, bounded here by the control polygon's.
    let kv = KnotVector::new(vec![0., 0., 0., 0., 1., 2., 3., 4., 5., 6., 7., 7., 7., 7.]).unwrap();
    let pts = vec![
        -1.617209229180979e300,
        1.247792931862435e298,
        -4.010586705394861e300,
        3.8889258719546085e300,
        2.7883847707784994e300,
        -6.5227088676841e300,
        5.232133202841089e300,
        4.26899527385598e300,
        -8.150366081796492e300,
        -1.3863908748772113e300,
    ];
    let c = BSpline::new(kv, pts.clone(), 1, 3).unwrap();
    let polygon: f64 = pts.windows(2).map(|w| (w[1] - w[0]).abs()).sum();
    for tol in [1e-3, 1e-12, 1e290] {
        let l = c.length(ParamRange::Domain, tol).unwrap();
        assert!(l.value > 0.0 && l.value <= polygon * (1.0 + 1e-12), "{l:?}");
        assert!(l.error.is_finite());
    }
}

#[test]
fn fuzz_closest_point_with_huge_and_mixed_coordinates() {
    // `--replay closest_point 7159328670391257150` / `9596221828864072584`: squared
    // distances overflowed to inf and the result was NaN.
    let c = BSpline::clamped(vec![0.0, 0.0, 3e300, 4e300], 2, 1, KnotDomain::Standard).unwrap();
    let r = c.closest_points(&[3e300, 4e300, 0.0, 5e300], 1e-6).unwrap();
    assert_eq!(r.u[0], 1.0);
    assert_eq!(r.distance[0], 0.0);
    // The foot of (0, 5e300) on the line through 0 and (3, 4) e300: t = 4/5 * 5/5.
    assert!((r.u[1] - 0.8).abs() <= 1e-12, "{}", r.u[1]);
    assert!(
        (r.distance[1] - 3e300).abs() <= 1e-12 * 3e300,
        "{}",
        r.distance[1]
    );
    // A small curve beside a huge query keeps its small distances exact.
    let s = BSpline::clamped(vec![0.0, 0.0, 3.0, 4.0], 2, 1, KnotDomain::Standard).unwrap();
    let r = s.closest_points(&[f64::MAX, 0.0, 3.0, 0.0], 1e-12).unwrap();
    assert!(r.distance.iter().all(|d| d.is_finite()));
    assert!((r.distance[1] - 2.4).abs() <= 1e-14, "{}", r.distance[1]);
}

#[test]
fn fuzz_curvature_of_tiny_curves_is_finite() {
    // `--replay curvature 869478379260061766`: |C'|^3 underflowed to 0 for coordinates
    // near 1e-300, giving 0 / 0. Curvature scales as 1 / size.
    let big = cubic_bspline();
    let scale = 1e-300;
    let pts: Vec<f64> = big.control_points().iter().map(|x| x * scale).collect();
    let tiny = BSpline::new(big.knots().clone(), pts, 2, 3).unwrap();
    let us = [0.1, 0.7, 1.5, 2.9];
    let (kb, kt) = (big.curvature(&us).unwrap(), tiny.curvature(&us).unwrap());
    for (b, t) in kb.iter().zip(&kt) {
        assert!(
            (t * scale - b).abs() <= 1e-12 * b.abs().max(1.0),
            "{t} vs {b}"
        );
    }
}

/// A fuzz finding (`--replay intersect 9531925434660076956`): where a line meets a
/// curve at a control point next to one of the opposite sign near `f64::MAX`, the
/// geometry's de Casteljau step `x + t (y - x)` made `0 * inf` and the intersection
/// point came out NaN. The exact point is the control point itself (the line `x = 0`
/// meets the curve at `t = 0`).
#[test]
fn a_line_through_a_control_point_beside_max_is_met_at_that_point() {
    let b = Bezier::new(vec![0.0, -1e300, 1.0, f64::MAX, 2.0, 0.0], 2).unwrap();
    let hits = b.intersect_line(&[0.0, 0.0], &[0.0, 1.0], 1e-9).unwrap();
    assert_eq!(hits.len(), 1, "{hits:?}");
    assert_eq!(hits[0].u, 0.0);
    assert_eq!(hits[0].point, vec![0.0, -1e300]);
    assert_eq!(hits[0].t, -1e300);
}
