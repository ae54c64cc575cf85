//! NURBS curves (issue 3): exact conics, rational derivatives (A4.2), the toolbox
//! operations in homogeneous coordinates, and the weight errors.
//!
//! Expected values are closed forms: points of a circle lie at distance `r` from its
//! centre, its tangent is perpendicular to the radius, and `(C - O) . C'' = -|C'|^2`
//! (differentiate `(C - O) . C' = 0`); the end derivative of a rational curve is
//! `C'(0) = p / u_{p+1} * w_1 / w_0 * (P_1 - P_0)` (The NURBS Book, eq. (4.9)).

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI, SQRT_2, TAU};

use knotwork::nurbs::{Nurbs, RationalBezier};
use knotwork::{
    BSpline, Breaks, ErrorKind, Extrapolate, KnotDomain, KnotVector, ParamRange, Weights,
};

fn params(c: &Nurbs, n: usize) -> Vec<f64> {
    let (a, b) = c.domain();
    (0..=n).map(|i| a + (b - a) * i as f64 / n as f64).collect()
}

fn sample(c: &Nurbs, n: usize) -> Vec<f64> {
    let us = params(c, n);
    let mut out = vec![0.0; us.len() * c.dim()];
    c.evaluate_into(&us, &mut out, Extrapolate::No).unwrap();
    out
}

fn max_diff(x: &[f64], y: &[f64]) -> f64 {
    assert_eq!(x.len(), y.len());
    x.iter()
        .zip(y)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}

/// Two curves on the same domain (to rounding) agree at 1001 parameters to `tol`.
fn assert_same(a: &Nurbs, b: &Nurbs, tol: f64) {
    let ((a0, a1), (b0, b1)) = (a.domain(), b.domain());
    assert!(
        (a0 - b0).abs() <= 1e-14 && (a1 - b1).abs() <= 1e-14,
        "{:?} vs {:?}",
        a.domain(),
        b.domain()
    );
    let worst = max_diff(&sample(a, 1000), &sample(b, 1000));
    assert!(worst <= tol, "curves differ by {worst:e}");
}

/// A rational cubic with a double knot and uneven weights.
fn cubic() -> Nurbs {
    let kv = KnotVector::new(vec![0., 0., 0., 0., 0.5, 1.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0]).unwrap();
    let pts = vec![
        0., 0., 1., 2., 2., 3., 3., 1., 4., 0., 5., 2., 6., 3., 7., 1.,
    ];
    let w = vec![1.0, 0.5, 2.0, 1.5, 0.7, 3.0, 1.2, 1.0];
    Nurbs::new(kv, pts, 2, w, 3).unwrap()
}

/// A closed rational cubic on five distinct points.
fn closed() -> Nurbs {
    Nurbs::closed(
        vec![0., 0., 1., 0., 2., 1., 1., 2., 0., 1.],
        2,
        vec![1.0, 2.0, 0.5, 1.5, 1.0],
        3,
    )
    .unwrap()
}

fn radius_error(c: &Nurbs, center: &[f64], r: f64, n: usize) -> f64 {
    let pts = sample(c, n);
    pts.chunks_exact(c.dim())
        .map(|p| {
            let d2: f64 = p.iter().zip(center).map(|(x, o)| (x - o) * (x - o)).sum();
            (d2.sqrt() - r).abs() / r
        })
        .fold(0.0, f64::max)
}

#[test]
fn quarter_circle_with_weights_one_sqrt2_over_2_one() {
    // The NURBS Book, sec. 7.5: a 90° arc is the quadratic with weights (1, cos 45°, 1).
    let kv = KnotVector::new(vec![0., 0., 0., 1., 1., 1.]).unwrap();
    let c = Nurbs::new(
        kv,
        vec![1., 0., 1., 1., 0., 1.],
        2,
        vec![1., FRAC_1_SQRT_2, 1.],
        2,
    )
    .unwrap();
    let err = radius_error(&c, &[0.0, 0.0], 1.0, 1000);
    assert!(err <= 1e-15, "{err:e}");
    // By symmetry C(1/2) is on the diagonal: (sqrt(2)/2, sqrt(2)/2).
    let mid = c.point(0.5).unwrap();
    let ulp = f64::EPSILON / 2.0;
    assert!((mid[0] - FRAC_1_SQRT_2).abs() <= ulp && (mid[1] - FRAC_1_SQRT_2).abs() <= ulp);
    // Eq. (4.9): C'(0) = 2 * (w1 / w0) * (P1 - P0) = (0, sqrt(2)).
    let d = c.derivatives(0.0, 1).unwrap();
    assert!(
        d[1][0].abs() < 1e-16 && (d[1][1] - SQRT_2).abs() < 1e-15,
        "{d:?}"
    );
    // ... and the same by A7.1.
    let a = Nurbs::arc([0.0, 0.0], 1.0, 0.0, FRAC_PI_2).unwrap();
    assert!(
        (a.weights()[1] - FRAC_1_SQRT_2).abs() <= f64::EPSILON,
        "{:?}",
        a.weights()
    );
    assert!(max_diff(&sample(&a, 100), &sample(&c, 100)) < 1e-15);
}

#[test]
fn circle_points_are_on_the_circle() {
    for (center, r) in [
        ([0.0, 0.0], 1.0),
        ([3.0, -2.0], 2.5),
        ([0.25, 0.5], 1e-3),
        ([1.0, 1.0], 1e3),
    ] {
        let c = Nurbs::circle(center, r).unwrap();
        assert_eq!(c.n_control(), 9);
        assert_eq!(
            c.knots().values(),
            &[0., 0., 0., 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1., 1., 1.]
        );
        let err = radius_error(&c, &center, r, 1000);
        // Relative to the radius; the coordinates are rounded relative to |center| + r.
        let scale = 1.0 + (center[0].abs() + center[1].abs()) / r;
        assert!(err <= 1e-15 * scale, "center {center:?} r {r}: {err:e}");
        // Closed exactly, starting at angle 0.
        assert_eq!(c.point(0.0).unwrap(), c.point(1.0).unwrap());
        assert_eq!(c.point(0.0).unwrap(), vec![center[0] + r, center[1]]);
    }
}

#[test]
fn circle_angles_increase() {
    let c = Nurbs::circle([1.0, 2.0], 3.0).unwrap();
    let pts = sample(&c, 1000);
    let mut last = -1.0;
    for p in pts.chunks_exact(2) {
        let mut t = (p[1] - 2.0).atan2(p[0] - 1.0);
        if t < 0.0 || (last > PI && t < 1e-12) {
            t += TAU;
        }
        assert!(t > last || (last == -1.0 && t == 0.0), "{t} after {last}");
        last = t;
    }
    assert!((last - TAU).abs() < 1e-15);
}

#[test]
fn arcs_end_at_their_angles() {
    for (start, end, narcs) in [
        (0.0, FRAC_PI_2, 1),
        (0.3, 2.0, 2),
        (-1.0, 2.5, 3),
        (0.5, 0.5 + 5.0, 4),
        (2.0, 0.5, 1), // clockwise
        (1.0, -3.0, 3),
        (0.7, 0.7 + TAU, 4),
    ] {
        let (center, r) = ([0.5, -1.5], 2.0);
        let c = Nurbs::arc(center, r, start, end).unwrap();
        assert_eq!(c.n_control(), 2 * narcs + 1, "{start} -> {end}");
        let angle = |p: &[f64]| (p[1] - center[1]).atan2(p[0] - center[0]);
        let wrap = |t: f64| (t + PI).rem_euclid(TAU) - PI;
        let p0 = c.point(0.0).unwrap();
        let p1 = c.point(1.0).unwrap();
        assert!(wrap(angle(&p0) - start).abs() < 1e-15, "{start}: {p0:?}");
        assert!(wrap(angle(&p1) - end).abs() < 2e-15, "{end}: {p1:?}");
        assert!(radius_error(&c, &center, r, 1000) <= 2e-15);
        // Angles move monotonically from start to end.
        let pts = sample(&c, 1000);
        let mut prev = start;
        for p in pts.chunks_exact(2).skip(1) {
            let step = wrap(angle(p) - wrap(prev));
            assert!(step * (end - start) > 0.0, "{start} -> {end}: step {step}");
            prev += step;
        }
        assert!((prev - end).abs() < 1e-13, "{prev} vs {end}");
    }
}

#[test]
fn arc_rejects_bad_input() {
    for (r, s, e) in [
        (0.0, 0.0, 1.0),
        (-1.0, 0.0, 1.0),
        (1.0, 1.0, 1.0),
        (1.0, 0.0, 7.0),
        (1.0, f64::NAN, 1.0),
    ] {
        let err = Nurbs::arc([0.0, 0.0], r, s, e).unwrap_err();
        assert_eq!(err.kind(), ErrorKind::Parameter, "{err}");
    }
    let e = Nurbs::arc([0.0, 0.0], -1.0, 0.0, 1.0)
        .unwrap_err()
        .to_string();
    assert_eq!(e, "radius must be positive and finite, got radius = -1");
}

#[test]
fn ellipse_points_are_on_the_ellipse() {
    let (center, a, b, phi) = ([1.0, -0.5], 3.0, 1.25, 0.4f64);
    let major = [a * phi.cos(), a * phi.sin()];
    let c = Nurbs::ellipse(center, major, b).unwrap();
    let worst = sample(&c, 1000)
        .chunks_exact(2)
        .map(|p| {
            let (x, y) = (p[0] - center[0], p[1] - center[1]);
            let (s, t) = (
                x * phi.cos() + y * phi.sin(),
                -x * phi.sin() + y * phi.cos(),
            );
            ((s / a).powi(2) + (t / b).powi(2) - 1.0).abs()
        })
        .fold(0.0, f64::max);
    assert!(worst <= 2e-15, "{worst:e}");
    // C(0) = O + A, C(1/4) = O + B: the ends of the axes.
    let q = c.point(0.25).unwrap();
    assert!((q[0] - (center[0] - b * phi.sin())).abs() < 1e-15);
    assert!((q[1] - (center[1] + b * phi.cos())).abs() < 1e-15);
    assert!(Nurbs::ellipse(center, [0.0, 0.0], 1.0).is_err());
}

#[test]
fn circle_in_a_plane_of_3d() {
    let (center, r) = ([1.0, 2.0, 3.0], 1.5);
    let (x, y) = ([1.0, 1.0, 0.0], [0.0, 0.0, 2.0]);
    let c = Nurbs::circle_in_plane(&center, r, &x, &y).unwrap();
    assert_eq!(c.dim(), 3);
    assert!(radius_error(&c, &center, r, 1000) <= 2e-15);
    let normal = [FRAC_1_SQRT_2, -FRAC_1_SQRT_2, 0.0];
    for p in sample(&c, 200).chunks_exact(3) {
        let off: f64 = (0..3).map(|i| (p[i] - center[i]) * normal[i]).sum();
        assert!(off.abs() < 1e-15, "{off:e}");
    }
    let e = Nurbs::circle_in_plane(&center, r, &x, &[1.0, 0.0, 0.0]).unwrap_err();
    assert!(e.to_string().contains("must be perpendicular"), "{e}");
    // The general elliptic arc takes any two independent vectors.
    let tilted = Nurbs::elliptic_arc(&center, &x, &[1.0, 0.0, 0.5], 0.0, 2.0).unwrap();
    let p = tilted.point(1.0).unwrap();
    for i in 0..3 {
        let expect = center[i] + 2.0f64.cos() * x[i] + 2.0f64.sin() * [1.0, 0.0, 0.5][i];
        assert!((p[i] - expect).abs() < 1e-15);
    }
    assert!(Nurbs::elliptic_arc(&center, &x, &[2.0, 2.0, 0.0], 0.0, 1.0).is_err());
}

#[test]
fn circle_derivatives_are_perpendicular_to_the_radius() {
    for c in [
        Nurbs::circle([0.5, -0.25], 2.0).unwrap(),
        Nurbs::arc([0.0, 0.0], 1.0, 0.2, 3.9).unwrap(),
    ] {
        let center = if c.n_control() == 9 {
            [0.5, -0.25]
        } else {
            [0.0, 0.0]
        };
        let us = params(&c, 1000);
        let m = us.len();
        let mut out = vec![0.0; 3 * m * 2];
        c.derivatives_into(&us, 2, &mut out, Extrapolate::No)
            .unwrap();
        for j in 0..m {
            let p = &out[j * 2..][..2];
            let d1 = &out[(m + j) * 2..][..2];
            let d2 = &out[(2 * m + j) * 2..][..2];
            let rad = [p[0] - center[0], p[1] - center[1]];
            let (r, speed2) = (rad[0].hypot(rad[1]), d1[0] * d1[0] + d1[1] * d1[1]);
            let dot1 = rad[0] * d1[0] + rad[1] * d1[1];
            assert!(
                dot1.abs() <= 1e-14 * r * speed2.sqrt(),
                "u = {}: {dot1:e}",
                us[j]
            );
            // (C - O) . C'' = -|C'|^2.
            let dot2 = rad[0] * d2[0] + rad[1] * d2[1];
            assert!(
                (dot2 + speed2).abs() <= 1e-13 * speed2,
                "u = {}: {dot2} vs {speed2}",
                us[j]
            );
        }
    }
}

#[test]
fn derivatives_match_finite_differences() {
    let c = cubic();
    let order = 4; // above the degree: a rational curve's derivatives do not vanish there
    for u in [0.1, 0.75, 1.3, 2.2, 2.9] {
        let d = c.derivatives(u, order).unwrap();
        let h = 1e-4;
        let f = |t: f64| c.derivatives(t, order - 1).unwrap();
        let (fp, fm) = (f(u + h), f(u - h));
        for k in 1..=order {
            for i in 0..2 {
                let fd = (fp[k - 1][i] - fm[k - 1][i]) / (2.0 * h);
                let scale = 1.0 + d[k][i].abs() + fp[k - 1][i].abs();
                assert!(
                    (fd - d[k][i]).abs() <= 1e-5 * scale,
                    "u = {u}, order {k}: {fd} vs {}",
                    d[k][i]
                );
            }
        }
        assert_eq!(d[0], c.point(u).unwrap());
    }
}

#[test]
fn toolbox_operations_keep_the_curve() {
    for c in [cubic(), closed(), Nurbs::circle([0.5, 1.0], 2.0).unwrap()] {
        let (a, b) = c.domain();
        let u = a + 0.37 * (b - a);
        // Insertion and refinement.
        let ins = c.insert_knot(u, 2).unwrap();
        assert_eq!(ins.n_control(), c.n_control() + 2);
        assert_eq!(ins.is_periodic(), c.is_periodic());
        assert_same(&c, &ins, 1e-13);
        let x: Vec<f64> = (1..12).map(|i| a + (b - a) * i as f64 / 12.7).collect();
        assert_same(&c, &c.refine(&x).unwrap(), 1e-13);
        // Elevation.
        let e = c.elevate(2).unwrap();
        assert_eq!(e.degree(), c.degree() + 2);
        assert_same(&c, &e, 1e-13);
        // Split, subcurve, join.
        let (l, r) = c.split(u).unwrap();
        assert!(max_diff(&l.point(u).unwrap(), &r.point(u).unwrap()) <= 1e-14);
        for (piece, lo, hi) in [(&l, a, u), (&r, u, b)] {
            let us: Vec<f64> = (0..=200)
                .map(|i| lo + (hi - lo) * i as f64 / 200.0)
                .collect();
            for &t in &us {
                let (p, q) = (piece.point(t).unwrap(), c.point(t).unwrap());
                assert!(max_diff(&p, &q) <= 1e-13, "t = {t}");
            }
        }
        let joined = l.join(&r, 1e-12).unwrap();
        let open = c.clamped_form().unwrap();
        assert_same(&open, &joined, 1e-13);
        let sub = c.subcurve(a + 0.2 * (b - a), a + 0.9 * (b - a)).unwrap();
        let t = a + 0.5 * (b - a);
        assert!(max_diff(&sub.point(t).unwrap(), &c.point(t).unwrap()) <= 1e-13);
        // Reversal, reparametrisation.
        let rev = c.reversed().unwrap();
        for t in params(&c, 100) {
            let (p, q) = (rev.point(a + b - t).unwrap(), c.point(t).unwrap());
            assert!(max_diff(&p, &q) <= 1e-13);
        }
        assert_same(&c, &rev.reversed().unwrap(), 1e-13);
        let re = c.reparametrized(-1.0, 1.0).unwrap();
        for (p, q) in sample(&re, 100)
            .chunks_exact(2)
            .zip(sample(&c, 100).chunks_exact(2))
        {
            assert!(max_diff(p, q) <= 1e-13);
        }
    }
}

#[test]
fn bezier_decomposition_keeps_the_curve() {
    for c in [cubic(), closed(), Nurbs::circle([0.0, 0.0], 1.0).unwrap()] {
        let segs = c.to_beziers().unwrap();
        let distinct = c.knots().distinct();
        let (a, b) = c.domain();
        let spans = distinct.iter().filter(|(v, _)| *v >= a && *v < b).count();
        assert_eq!(segs.len(), spans);
        for s in &segs {
            assert_eq!(s.curve.degree(), c.degree());
            for i in 0..=50 {
                let t = i as f64 / 50.0;
                let p = s.curve.point(t).unwrap();
                let q = c.point(s.start + t * (s.end - s.start)).unwrap();
                assert!(max_diff(&p, &q) <= 1e-13, "{p:?} vs {q:?}");
            }
        }
        // And back: the segments joined again are the (clamped) curve.
        let curves: Vec<RationalBezier> = segs.iter().map(|s| s.curve.clone()).collect();
        let breaks: Vec<f64> = segs.iter().map(|s| s.start).chain([b]).collect();
        let back = Nurbs::from_beziers(&curves, Breaks::At(&breaks), 1e-12).unwrap();
        assert_same(&c.clamped_form().unwrap(), &back, 1e-13);
    }
    // The circle is four rational quadratic quarter arcs with weights (1, sqrt(2)/2, 1).
    let segs = Nurbs::circle([0.0, 0.0], 1.0)
        .unwrap()
        .to_beziers()
        .unwrap();
    assert_eq!(segs.len(), 4);
    assert_eq!(segs[1].curve.weights(), &[1.0, FRAC_1_SQRT_2, 1.0]);
}

#[test]
fn removal_after_insertion_restores() {
    for c in [cubic(), closed()] {
        let (a, b) = c.domain();
        let u = a + 0.61 * (b - a);
        let ins = c.insert_knot(u, 2).unwrap();
        let r = ins.remove_knot(u, 2, 1e-12).unwrap();
        assert_eq!(r.removed, 2);
        assert!(r.bound <= 1e-12);
        assert_eq!(r.curve.knots().len(), c.knots().len());
        assert!(max_diff(r.curve.knots().values(), c.knots().values()) <= 1e-14);
        assert!(max_diff(r.curve.control_points(), c.control_points()) <= 1e-13);
        assert!(max_diff(r.curve.weights(), c.weights()) <= 1e-13);
    }
}

#[test]
fn removal_bound_holds_and_scales_the_tolerance() {
    // Insert 1.5, nudge the new control point by 1e-3: removing 1.5 again moves the
    // curve a little, within the reported bound.
    let c = cubic();
    let ins = c.insert_knot(1.5, 1).unwrap();
    let mut pts = ins.control_points().to_vec();
    pts[2 * 5] += 1e-3;
    let nudged = Nurbs::new(ins.knots().clone(), pts, 2, ins.weights().to_vec(), 3).unwrap();
    let r = nudged.remove_knot(1.5, 1, 0.1).unwrap();
    assert_eq!(r.removed, 1);
    let dev = max_diff(&sample(&nudged, 4000), &sample(&r.curve, 4000));
    assert!(
        dev > 0.0 && dev <= r.bound && r.bound <= 0.1,
        "{dev:e} vs {:e}",
        r.bound
    );
    // A tolerance below the move refuses, and leaves the curve as it was.
    let none = nudged.remove_knot(1.5, 1, dev / 10.0).unwrap();
    assert_eq!(none.removed, 0);
    assert_eq!(none.curve, nudged);
    // Simplify after refinement gets back to the original knots.
    let refined = c.refine(&[0.25, 1.5, 2.5]).unwrap();
    let s = refined.simplify(1e-10).unwrap();
    assert_eq!(s.removed, 3);
    assert_same(&c, &s.curve, 1e-12);
    assert!(c.remove_knot(2.0, 1, -1.0).is_err());
    assert!(c.remove_knot(0.3, 1, 1.0).is_err());
}

#[test]
fn equal_weights_are_the_bspline() {
    let b = BSpline::clamped(
        vec![0., 0., 1., 2., 3., 2., 4., 0., 5., 1.],
        2,
        3,
        KnotDomain::Standard,
    )
    .unwrap();
    for w in [1.0, 2.5] {
        let n = Nurbs::from_bspline(&b, Weights::Given(vec![w; 5])).unwrap();
        assert!(n.is_polynomial());
        let us: Vec<f64> = (0..=500).map(|i| 2.0 * i as f64 / 500.0).collect();
        let (mut x, mut y) = (vec![0.0; 1002], vec![0.0; 1002]);
        n.evaluate_into(&us, &mut x, Extrapolate::No).unwrap();
        b.evaluate_into(&us, &mut y, Extrapolate::No).unwrap();
        // Points up to 5 in size: a few ulps of them (w x / w rounds twice).
        assert!(
            max_diff(&x, &y) <= 4.0 * f64::EPSILON * 5.0,
            "{:e}",
            max_diff(&x, &y)
        );
        let (mut dx, mut dy) = (vec![0.0; 3 * 1002], vec![0.0; 3 * 1002]);
        n.derivatives_into(&us, 2, &mut dx, Extrapolate::No)
            .unwrap();
        b.derivatives_into(&us, 2, &mut dy, Extrapolate::No)
            .unwrap();
        assert!(max_diff(&dx, &dy) <= 1e-13);
        assert_eq!(n.to_bspline().unwrap(), b);
    }
    let closed_b = BSpline::closed(vec![0., 0., 1., 0., 1., 1., 0., 1.], 2, 2).unwrap();
    let n = Nurbs::from_bspline(&closed_b, Weights::Ones).unwrap();
    assert!(n.is_periodic());
    assert_eq!(n.to_bspline().unwrap(), closed_b);
    let e = closed().to_bspline().unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Weight);
    assert!(
        e.to_string()
            .contains("weights[1] = 1.5 != weights[0] = 0.5"),
        "{e}"
    );
}

#[test]
fn transform_acts_on_points_with_weights_unchanged() {
    let c = cubic();
    let (m, off) = ([0.0, -2.0, 1.0, 0.5, 1.0, 1.0], [1.0, 2.0, 3.0]);
    let t = c.transformed(&m, 3, &off).unwrap();
    assert_eq!(t.dim(), 3);
    assert_eq!(t.weights(), c.weights());
    for u in [0.0, 0.4, 1.7, 3.0] {
        let p = c.point(u).unwrap();
        let q = t.point(u).unwrap();
        for r in 0..3 {
            let expect = off[r] + m[2 * r] * p[0] + m[2 * r + 1] * p[1];
            assert!((q[r] - expect).abs() <= 1e-13, "{q:?}");
        }
    }
    assert!(c.transformed(&m, 2, &off[..2]).is_err());
}

#[test]
fn closed_curves_wrap() {
    let c = closed();
    assert_eq!(c.domain(), (0.0, 5.0));
    let (p, q) = (c.point(0.3).unwrap(), c.point(5.3).unwrap());
    assert!(max_diff(&p, &q) <= 1e-14);
    assert_eq!(c.point(0.0).unwrap(), c.point(5.0).unwrap());
    // A wrap of the weights is checked and named.
    let kv = KnotVector::closed(3, 2).unwrap();
    let pts = vec![2., 0., 0., 0., 1., 0., 2., 0., 0., 0.];
    let e = Nurbs::new_periodic(kv, pts, 2, vec![1., 2., 3., 1., 3.], 2).unwrap_err();
    assert!(
        e.to_string().contains("weights[1] must equal weights[4]"),
        "{e}"
    );
}

#[test]
fn weight_errors_name_the_weight() {
    let kv = || KnotVector::new(vec![0., 0., 0., 1., 1., 1.]).unwrap();
    let pts = || vec![1., 0., 1., 1., 0., 1.];
    for (w, msg) in [
        (
            vec![1.0, 0.0, 1.0],
            "weights must be positive: weights[1] = 0",
        ),
        (
            vec![1.0, 1.0, -2.5],
            "weights must be positive: weights[2] = -2.5",
        ),
        (
            vec![f64::NAN, 1.0, 1.0],
            "weights must be finite: weights[0] = NaN",
        ),
        (
            vec![1.0, f64::INFINITY, 1.0],
            "weights must be finite: weights[1] = inf",
        ),
        (
            vec![1.0, 1.0],
            "weights must hold one weight per control point: n_control = 3, got 2 weights",
        ),
    ] {
        let e = Nurbs::new(kv(), pts(), 2, w, 2).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::Weight, "{e}");
        assert!(e.to_string().starts_with(msg), "{e}");
    }
    assert!(RationalBezier::new(pts(), 2, vec![1.0, -1.0, 1.0]).is_err());
}

#[test]
fn extrapolation_refuses_a_vanishing_denominator() {
    // Weights (1, 10, 1): w(u) = (1-u)^2 + 20 u (1-u) + u^2 is positive on [0, 1] and
    // just past it (w(1.02) = 0.6328), negative further out (w(-1) = -35).
    let kv = KnotVector::new(vec![0., 0., 0., 1., 1., 1.]).unwrap();
    let c = Nurbs::new(kv, vec![0., 0., 1., 1., 2., 0.], 2, vec![1.0, 10.0, 1.0], 2).unwrap();
    let mut out = vec![0.0; 2];
    assert!(c.evaluate_into(&[1.02], &mut out, Extrapolate::Yes).is_ok());
    let e = c
        .evaluate_into(&[-1.0], &mut out, Extrapolate::Yes)
        .unwrap_err();
    assert!(e.to_string().contains("positive weight"), "{e}");
    assert!(c.evaluate_into(&[1.02], &mut out, Extrapolate::No).is_err());
}

#[test]
fn geometric_queries_work_on_nurbs() {
    use knotwork::geometry::CurveGeometry;
    // A circle of radius r: curvature 1 / r everywhere (left turns: positive), length
    // 2 pi r, bounding box the centre -+ r.
    let (center, r) = ([1.0, -2.0], 1.5);
    let c = Nurbs::circle(center, r).unwrap();
    let us = params(&c, 200);
    for k in c.curvature(&us).unwrap() {
        assert!((k - 1.0 / r).abs() <= 1e-14, "{k}");
    }
    let length = c.length(ParamRange::Domain, 1e-13).unwrap();
    assert!((length.value - TAU * r).abs() <= 1e-12, "{}", length.value);
    let (lo, hi) = c.bounding_box().unwrap();
    for i in 0..2 {
        assert!((lo[i] - (center[i] - r)).abs() <= 1e-14, "{lo:?}");
        assert!((hi[i] - (center[i] + r)).abs() <= 1e-14, "{hi:?}");
    }
}

#[test]
fn rational_basis_is_the_closed_form_of_the_quarter_circle() {
    // Knots 0,0,0,1,1,1 and weights (1, w, 1): R_i = B_i w_i / (B_0 + w B_1 + B_2) with
    // the Bernstein values B = ((1-u)^2, 2u(1-u), u^2) (The NURBS Book, eq. (4.2)).
    let c = Nurbs::circle([0.0, 0.0], 1.0)
        .unwrap()
        .to_beziers()
        .unwrap()[0]
        .curve
        .to_nurbs();
    let us = params(&c, 16);
    let mut r = vec![0.0; us.len() * 3];
    c.rational_basis_into(&us, &mut r).unwrap();
    let points = sample(&c, 16);
    for (k, &u) in us.iter().enumerate() {
        let b = [(1.0 - u) * (1.0 - u), 2.0 * u * (1.0 - u), u * u];
        let weighted: Vec<f64> = b.iter().zip(c.weights()).map(|(b, w)| b * w).collect();
        let total: f64 = weighted.iter().sum();
        let row = &r[k * 3..(k + 1) * 3];
        for i in 0..3 {
            assert!((row[i] - weighted[i] / total).abs() <= 4.0 * f64::EPSILON);
        }
        // C(u) = sum_i R_i P_i.
        for d in 0..2 {
            let x: f64 = (0..3).map(|i| row[i] * c.control_points()[i * 2 + d]).sum();
            assert!((x - points[k * 2 + d]).abs() <= 8.0 * f64::EPSILON);
        }
    }
}

#[test]
fn rational_de_boor_net_projects_the_homogeneous_net() {
    let knots = KnotVector::new(vec![0., 0., 0., 0.5, 1., 1., 1.]).unwrap();
    let control = vec![0., 0., 1., 2., 3., 1., 4., 0.];
    let c = Nurbs::new(knots, control, 2, vec![1., 3., 0.5, 2.], 2).unwrap();
    for &u in &[0.0, 0.2, 0.5, 0.75, 1.0] {
        let net = c.de_boor(u).unwrap();
        let h = c.homogeneous().de_boor(u).unwrap();
        assert_eq!((net.span, net.u), (h.span, h.u));
        assert_eq!(net.homogeneous, h.levels);
        for (x, hl) in net.levels.iter().zip(&net.homogeneous) {
            let projected: Vec<f64> = hl
                .chunks_exact(3)
                .flat_map(|p| [p[0] / p[2], p[1] / p[2]])
                .collect();
            assert_eq!(x, &projected);
        }
        let p = c.point(u).unwrap();
        assert!(max_diff(&net.levels[2], &p) <= 8.0 * f64::EPSILON * 4.0);
    }
    assert_eq!(c.de_boor(1.5).unwrap_err().kind(), ErrorKind::Domain);
    let mut r = vec![0.0; 4];
    assert_eq!(
        c.rational_basis_into(&[f64::NAN], &mut r)
            .unwrap_err()
            .kind(),
        ErrorKind::Parameter
    );
    assert_eq!(r, vec![0.0; 4]);
}
