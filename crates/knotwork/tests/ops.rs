//! The toolbox operations leave the curve unchanged where they should (issue 3):
//! insertion, refinement, decomposition, elevation, split, removal after insertion.

use knotwork::{BSpline, Bezier, Breaks, Extrapolate, KnotDomain, KnotVector};

fn sample(c: &BSpline, n: usize) -> Vec<f64> {
    let (a, b) = c.domain();
    let us: Vec<f64> = (0..=n).map(|i| a + (b - a) * i as f64 / n as f64).collect();
    let mut out = vec![0.0; us.len() * c.dim()];
    c.evaluate_into(&us, &mut out, Extrapolate::No).unwrap();
    out
}

fn assert_same(a: &BSpline, b: &BSpline, tol: f64) {
    let (x, y) = (sample(a, 400), sample(b, 400));
    let worst = x
        .iter()
        .zip(&y)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max);
    assert!(worst <= tol, "curves differ by {worst:e}");
}

fn cubic() -> BSpline {
    // A non-uniform clamped cubic with a double knot.
    let kv = KnotVector::new(vec![0., 0., 0., 0., 0.5, 1.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0]).unwrap();
    let pts = vec![
        0., 0., 1., 2., 2., 3., 3., 1., 4., 0., 5., 2., 6., 3., 7., 1.,
    ];
    BSpline::new(kv, pts, 2, 3).unwrap()
}

fn unclamped() -> BSpline {
    BSpline::unclamped(
        vec![0., 0., 1., 2., 2., 3., 3., 1., 4., 0., 5., 2.],
        2,
        3,
        KnotDomain::Standard,
    )
    .unwrap()
}

fn closed() -> BSpline {
    BSpline::closed(vec![0., 0., 1., 0., 2., 1., 1., 2., 0., 1.], 2, 3).unwrap()
}

#[test]
fn insertion_keeps_the_curve() {
    for c in [cubic(), unclamped(), closed()] {
        let (a, b) = c.domain();
        for u in [a + 0.3 * (b - a), a + 0.5 * (b - a), a] {
            let Some(times) = c.degree().checked_sub(c.knots().multiplicity(u)) else {
                continue; // a clamped end is already past full multiplicity
            };
            let d = c.insert_knot(u, times).unwrap();
            assert_eq!(d.knots().multiplicity(u), c.degree());
            assert_eq!(d.is_periodic(), c.is_periodic());
            assert_same(&c, &d, 1e-13);
        }
    }
}

#[test]
fn insertion_past_the_maximum_is_an_error() {
    let c = cubic();
    let e = c.insert_knot(1.0, 2).unwrap_err().to_string();
    assert!(
        e.contains("multiplicity of u = 1 at most degree = 3: it is 2"),
        "{e}"
    );
    assert!(c.insert_knot(3.5, 1).is_err());
}

#[test]
fn refinement_equals_repeated_insertion() {
    for c in [cubic(), unclamped(), closed()] {
        let (a, b) = c.domain();
        let x: Vec<f64> = (1..10).map(|i| a + (b - a) * i as f64 / 10.3).collect();
        let r = c.refine(&x).unwrap();
        let mut s = c.clone();
        for &u in &x {
            s = s.insert_knot(u, 1).unwrap();
        }
        assert_eq!(r.n_control(), s.n_control());
        for (p, q) in r.control_points().iter().zip(s.control_points()) {
            assert!((p - q).abs() < 1e-12);
        }
        assert_same(&c, &r, 1e-13);
    }
}

#[test]
fn notes_cubic_on_eight_points_is_five_beziers() {
    // The notes: a degree 3 B-spline on 8 points is five cubic Bezier segments.
    let pts: Vec<f64> = (0..8).flat_map(|i| [i as f64, (i % 3) as f64]).collect();
    let c = BSpline::clamped(pts, 2, 3, KnotDomain::Standard).unwrap();
    let segs = c.to_beziers().unwrap();
    assert_eq!(segs.len(), 5);
    for s in &segs {
        for k in 0..=20 {
            let t = k as f64 / 20.0;
            let u = s.start + (s.end - s.start) * t;
            let (p, q) = (c.point(u).unwrap(), s.curve.point(t).unwrap());
            assert!((p[0] - q[0]).abs() < 1e-13 && (p[1] - q[1]).abs() < 1e-13);
        }
    }
    let back = BSpline::from_beziers(
        &segs.iter().map(|s| s.curve.clone()).collect::<Vec<_>>(),
        Breaks::At(&[0., 1., 2., 3., 4., 5.]),
        1e-12,
    )
    .unwrap();
    assert_same(&c, &back, 1e-13);
}

#[test]
fn elevation_keeps_the_curve_and_continuity() {
    for c in [cubic(), unclamped(), closed()] {
        let e = c.elevate(2).unwrap();
        assert_eq!(e.degree(), 5);
        assert_same(&c, &e, 1e-12);
        // The double knot at 1 stays a knot of multiplicity 2 + 2.
        if c == cubic() {
            assert_eq!(e.knots().multiplicity(1.0), 4);
            assert_eq!(e.knots().multiplicity(0.5), 3);
        }
        assert_eq!(e.is_periodic(), c.is_periodic());
    }
}

#[test]
fn removal_after_insertion_restores() {
    for c in [cubic(), unclamped(), closed()] {
        let (a, b) = c.domain();
        let u = a + 0.37 * (b - a);
        let d = c.insert_knot(u, 2).unwrap();
        let r = d.remove_knot(u, 2, 1e-12).unwrap();
        assert_eq!(r.removed, 2);
        assert_eq!(r.curve.n_control(), c.n_control());
        for (p, q) in r.curve.control_points().iter().zip(c.control_points()) {
            assert!((p - q).abs() < 1e-12, "{p} vs {q}");
        }
        for (p, q) in r.curve.knots().values().iter().zip(c.knots().values()) {
            assert!((p - q).abs() < 1e-12, "{p} vs {q}");
        }
    }
}

#[test]
fn removal_refuses_beyond_tol() {
    let c = cubic();
    let r = c.remove_knot(2.0, 1, 1e-9).unwrap();
    assert_eq!(r.removed, 0);
    assert_eq!(r.curve, c);
    assert!(c.remove_knot(1.7, 1, 1.0).is_err(), "1.7 is not a knot");
    assert!(c.remove_knot(0.0, 1, 1.0).is_err(), "0 is a domain end");
}

#[test]
fn split_and_subcurve() {
    for c in [cubic(), unclamped()] {
        let (a, b) = c.domain();
        let u = a + 0.4 * (b - a);
        let (l, r) = c.split(u).unwrap();
        assert_eq!(l.domain(), (a, u));
        assert_eq!(r.domain(), (u, b));
        for k in 0..=50 {
            let v = a + (u - a) * k as f64 / 50.0;
            let (p, q) = (c.point(v).unwrap(), l.point(v).unwrap());
            assert!((p[0] - q[0]).abs() < 1e-13 && (p[1] - q[1]).abs() < 1e-13);
            let w = u + (b - u) * k as f64 / 50.0;
            let (p, q) = (c.point(w).unwrap(), r.point(w).unwrap());
            assert!((p[0] - q[0]).abs() < 1e-13 && (p[1] - q[1]).abs() < 1e-13);
        }
        let j = l.join(&r, 1e-12).unwrap();
        assert_same(&c, &j, 1e-13);
        let s = c.subcurve(a + 0.2 * (b - a), a + 0.7 * (b - a)).unwrap();
        let m = a + 0.5 * (b - a);
        let (p, q) = (c.point(m).unwrap(), s.point(m).unwrap());
        assert!((p[0] - q[0]).abs() < 1e-13);
    }
}

#[test]
fn bezier_elevation_and_reduction() {
    let b = Bezier::new(vec![0., 0., 1., 2., 3., 2., 4., 0.], 2).unwrap();
    let e = b.elevate(3).unwrap();
    assert_eq!(e.degree(), 6);
    for k in 0..=20 {
        let t = k as f64 / 20.0;
        let (p, q) = (b.point(t).unwrap(), e.point(t).unwrap());
        assert!((p[0] - q[0]).abs() < 1e-14 && (p[1] - q[1]).abs() < 1e-14);
    }
    // An elevated curve reduces back exactly (bound ~ rounding).
    let (r, bound) = e.reduce(1e-12).unwrap();
    assert!(bound < 1e-13);
    assert_eq!(r.degree(), 5);
    // A true cubic cannot be reduced to a quadratic within 1e-3.
    let err = b.reduce(1e-3).unwrap_err().to_string();
    assert!(err.contains("moves the curve by up to"), "{err}");
    let (_, bound) = b.reduce(10.0).unwrap();
    assert!(bound > 1e-3);
}

#[test]
fn bspline_reduction_of_elevated_curve() {
    let c = cubic();
    let e = c.elevate(1).unwrap();
    let r = e.reduce(1e-9).unwrap();
    assert_eq!(r.curve.degree(), 3);
    assert_same(&c, &r.curve, 1e-9);
    assert!(r.bound < 1e-9);
}

/// A clamped cubic of `n` points on non-uniform knots with a few double knots: the
/// long curves the linear-time paths (issue 10) are checked on.
fn long_cubic(n: usize) -> BSpline {
    let mut knots = vec![0.0; 4];
    let mut x = 0.0;
    for i in 0..n - 4 {
        x += 1.0 + 0.5 * ((i * 37 % 11) as f64 / 11.0);
        knots.push(x);
        if i % 17 == 5 && knots.len() < n {
            knots.push(x); // a double knot
        }
    }
    knots.truncate(n);
    let end = x + 1.0;
    knots.extend([end; 4]);
    let pts: Vec<f64> = (0..n)
        .flat_map(|i| {
            let t = i as f64;
            [t, (t / 5.0).sin() + 0.01 * ((i * 7919) % 13) as f64]
        })
        .collect();
    BSpline::new(KnotVector::new(knots).unwrap(), pts, 2, 3).unwrap()
}

/// The old `simplify`, one public removal at a time from the first knot again after
/// each success: the reference the one-pass sweep must reproduce bit for bit.
fn simplify_reference(c: &BSpline, tol: f64) -> (BSpline, usize, f64) {
    let (mut curve, mut removed, mut bound) = (c.clone(), 0, 0.0);
    'outer: loop {
        let (a, b) = curve.domain();
        for (u, _) in curve.knots().distinct() {
            if u <= a || u >= b {
                continue;
            }
            let r = curve.remove_knot(u, usize::MAX, tol - bound).unwrap();
            if r.removed > 0 {
                removed += r.removed;
                bound += r.bound;
                curve = r.curve;
                continue 'outer;
            }
        }
        return (curve, removed, bound);
    }
}

#[test]
fn simplify_equals_removal_one_knot_at_a_time() {
    // Knots inserted into a smooth curve come out again; the tolerances span none
    // removed to most removed.
    let base = long_cubic(60);
    let (a, b) = base.domain();
    let extra: Vec<f64> = (1..40).map(|i| a + (b - a) * i as f64 / 40.0).collect();
    let refined = base.refine(&extra).unwrap();
    for c in [base, refined, cubic()] {
        for tol in [0.0, 1e-12, 1e-3, 0.05, 0.5, 5.0] {
            let fast = c.simplify(tol).unwrap();
            let (curve, removed, bound) = simplify_reference(&c, tol);
            assert_eq!(fast.removed, removed, "tol {tol}");
            assert_eq!(fast.bound, bound, "tol {tol}");
            assert_eq!(fast.curve, curve, "tol {tol}");
        }
    }
}

#[test]
fn simplify_refuses_a_nan_tolerance_even_without_interior_knots() {
    let c = BSpline::clamped(
        vec![0., 0., 1., 1., 2., 0., 3., 1.],
        2,
        3,
        KnotDomain::Standard,
    )
    .unwrap();
    assert!(c.simplify(f64::NAN).is_err());
    assert!(c.simplify(-1.0).is_err());
}

#[test]
fn long_curve_elevation_keeps_the_curve_and_multiplicities() {
    let c = long_cubic(400);
    let e = c.elevate(1).unwrap();
    assert_eq!(e.degree(), 4);
    assert_same(&c, &e, 1e-11);
    // Every knot keeps its multiplicity plus one (continuity C^(p - r) kept).
    let (ca, ea) = (c.knots().distinct(), e.knots().distinct());
    assert_eq!(ca.len(), ea.len());
    for ((u, r), (v, s)) in ca.iter().zip(&ea) {
        assert_eq!(u, v);
        assert_eq!(*s, r + 1, "knot {u}");
    }
}

#[test]
fn decomposition_matches_de_boor_at_dense_parameters() {
    let c = long_cubic(300);
    let segs = c.to_beziers().unwrap();
    // One segment per non-empty span, in order, end to start.
    let spans = c.knots().distinct().len() - 1;
    assert_eq!(segs.len(), spans);
    for w in segs.windows(2) {
        assert_eq!(w[0].end, w[1].start);
    }
    let mut worst: f64 = 0.0;
    for s in &segs {
        for k in 0..=16 {
            let t = k as f64 / 16.0;
            let u = if k == 16 {
                s.end
            } else {
                s.start + t * (s.end - s.start)
            };
            let bez = s.curve.point(t).unwrap();
            let deboor = c.point(u).unwrap();
            for (x, y) in bez.iter().zip(&deboor) {
                worst = worst.max((x - y).abs() / (1.0 + y.abs()));
            }
        }
    }
    // Coordinates up to ~300: a few hundred ulps of them.
    assert!(
        worst <= 1e-12,
        "decomposition differs from de Boor by {worst:e}"
    );
}

#[test]
fn refinement_of_a_long_curve_keeps_it() {
    let c = long_cubic(2000);
    let (a, b) = c.domain();
    let x: Vec<f64> = (1..700).map(|i| a + (b - a) * (i as f64 / 700.0)).collect();
    let r = c.refine(&x).unwrap();
    assert_eq!(r.n_control(), c.n_control() + x.len());
    assert_same(&c, &r, 1e-10);
}

#[test]
fn reversal_that_rounding_would_break_is_an_error() {
    // Issue 10: on the domain [0, 1], 1 - 1e-300 and 1 - 2e-300 both round to 1, so the
    // reversed knots gained a triple knot at 1 (beyond degree + 1 = 2): a broken
    // invariant for BSpline, a panic for NURBS.
    let kv = KnotVector::new(vec![-1.0, 0.0, 1e-300, 2e-300, 1.0, 2.0]).unwrap();
    let c = BSpline::new(kv.clone(), vec![0.0; 8], 2, 1).unwrap();
    let e = c.reversed().unwrap_err();
    assert_eq!(e.kind(), knotwork::ErrorKind::Knot);
    assert!(e.to_string().contains("1e-300"), "{e}");
    let n = knotwork::nurbs::Nurbs::new(kv, vec![0.0; 8], 2, vec![1.0; 4], 1).unwrap();
    assert!(n.reversed().is_err());
    // Ordinary knots reverse as before.
    let r = cubic().reversed().unwrap();
    assert_eq!(
        r.reversed().unwrap().control_points(),
        cubic().control_points()
    );
}

#[test]
fn an_overflowing_transform_is_an_error() {
    // Issue 10: a finite matrix mapping finite points beyond f64 returned inf silently.
    let c = cubic();
    let e = c
        .transformed(&[1e308, 0.0, 0.0, 1.0], 2, &[0.0, 0.0])
        .unwrap_err();
    assert_eq!(e.argument(), "matrix", "{e}");
    let b = Bezier::new(vec![0.0, 0.0, 1e300, 1.0], 2).unwrap();
    assert!(b
        .transformed(&[1e10, 0.0, 0.0, 1.0], 2, &[0.0, 0.0])
        .is_err());
}

#[test]
fn nan_tolerances_are_refused() {
    // Issue 10: every comparison with NaN is false, so NaN accepted any gap or bound.
    let nan = f64::NAN;
    let c = cubic();
    assert!(c.reduce(nan).is_err());
    assert!(c.join(&c, nan).is_err());
    assert!(c.join(&c, -1.0).is_err());
    let seg = c.to_beziers().unwrap();
    let beziers: Vec<Bezier> = seg.iter().map(|s| s.curve.clone()).collect();
    assert!(BSpline::from_beziers(&beziers, Breaks::Uniform, nan).is_err());
    assert!(BSpline::from_beziers(&beziers, Breaks::Uniform, f64::INFINITY).is_ok());
    assert!(beziers[0].reduce(nan).is_err());
    let n = knotwork::nurbs::Nurbs::new(
        c.knots().clone(),
        c.control_points().to_vec(),
        2,
        vec![1.0; 8],
        3,
    )
    .unwrap();
    assert!(n.join(&n, nan).is_err());
    assert!(n.reduce(nan).is_err());
}

#[test]
fn fuzz_simplify_of_a_closed_single_span_curve_terminates() {
    // `--replay simplify 5375783018455287577`: a closed degree-0 curve on one span kept
    // its knot, but the periodic removal reported a removed copy, so simplify looped.
    let c = BSpline::closed(vec![-3.2e-300, -5.8e-300], 2, 0).unwrap();
    let r = c.simplify(1e-6).unwrap();
    assert_eq!(r.removed, c.n_control() - r.curve.n_control());
    let r = c.remove_knot(0.0, usize::MAX, 1.0).unwrap();
    assert_eq!(r.removed, c.n_control() - r.curve.n_control());
}
