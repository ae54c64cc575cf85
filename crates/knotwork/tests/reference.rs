//! Exact reference values, each with its source: the lecture notes' exercises (see
//! `shared/SEED-NOTES.md`, never its errata), The NURBS Book (Piegl & Tiller, 2nd ed.)
//! Examples 2.2 - 2.4, closed forms, and every error the public API can produce with
//! its message.
//!
//! The values are rationals; where they are dyadic and the kernels' arithmetic is exact
//! they are compared with `==`, elsewhere to a few ulps (`ulps`), which is the rounding
//! of a handful of operations on numbers of magnitude at most the scale given.

#[allow(dead_code)]
mod naive;

#[allow(dead_code)]
mod fixtures;

use knotwork::basis;
use knotwork::{BSpline, Bezier, Error, ErrorKind, Extrapolate, KnotDomain, KnotVector};
use serde_json::Value;

/// Asserts `|got - want| <= n ulps of scale` (i.e. `n * eps * scale`), elementwise.
fn ulps(got: &[f64], want: &[f64], n: f64, scale: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (j, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= n * f64::EPSILON * scale,
            "{what}[{j}]: got {g}, want {w} (diff {:e})",
            (g - w).abs()
        );
    }
}

fn kv(values: &[f64]) -> KnotVector {
    KnotVector::new(values.to_vec()).unwrap()
}

/// Every `N_{i,p}(u)`, `i = 0 .. n_basis`, by three routes: the dense matrix, the sparse
/// form (inside the domain) and A2.4 one function at a time; all must agree to the ulp.
fn all_basis(knots: &KnotVector, p: usize, u: f64) -> Vec<f64> {
    let n = knots.n_basis(p).unwrap();
    let mut dense = vec![0.0; n];
    basis::dense_into(knots, p, &[u], &mut dense).unwrap();
    let one: Vec<f64> = (0..n)
        .map(|i| basis::one(knots, p, i, u).unwrap())
        .collect();
    ulps(&one, &dense, 4.0, 1.0, "one vs dense");
    let (a, b) = knots.domain(p).unwrap();
    if a <= u && u <= b {
        let mut first = [0usize];
        let mut values = vec![0.0; p + 1];
        basis::sparse_into(knots, p, &[u], 0, &mut first, &mut values).unwrap();
        let mut sparse = vec![0.0; n];
        sparse[first[0]..first[0] + p + 1].copy_from_slice(&values);
        ulps(&sparse, &dense, 4.0, 1.0, "sparse vs dense");
    }
    dense
}

// ---------------------------------------------------------------------------------
// The notes' exercises (their knots and basis pieces: tests/data/notes.json).
// ---------------------------------------------------------------------------------

/// The notes' exercise of `degree` on `n_control` points, from the shared fixtures,
/// after checking that `KnotVector::clamped` gives its knots (equation (1.3)).
fn exercise(degree: usize, n_control: usize) -> (Value, KnotVector) {
    let notes = fixtures::load("notes");
    let case = fixtures::list(&notes["exercises"])
        .iter()
        .find(|c| c["degree"] == degree && c["n_control"] == n_control)
        .unwrap_or_else(|| panic!("no exercise of degree {degree} on {n_control} points"))
        .clone();
    let knots = KnotVector::clamped(n_control, degree).unwrap();
    assert_eq!(knots.values(), fixtures::numbers(&case["knots"]).as_slice());
    (case, knots)
}

/// Notes, exercise: degree 2 (order 3) with 3 control points, knots (0,0,0,1,1,1):
/// `N_{0,3} = (1-u)^2, N_{1,3} = 2u(1-u), N_{2,3} = u^2`, i.e. the Bezier curve.
#[test]
fn notes_degree_2_three_points_is_the_bezier_curve() {
    let (case, knots) = exercise(2, 3);
    let pts = vec![0., 0., 1., 2., 3., 0.];
    let spline = BSpline::new(knots.clone(), pts.clone(), 2, 2).unwrap();
    let bez = Bezier::new(pts.clone(), 2).unwrap();
    for j in 0..=16 {
        let u = j as f64 / 16.0;
        let want = fixtures::all_basis_values(&case, u, 1.0, 0);
        ulps(&all_basis(&knots, 2, u), &want, 2.0, 1.0, "N_{i,3}");
        let point = [
            want[1] * 1. + want[2] * 3.,
            want[1] * 2., // p0 = (0,0), p1 = (1,2), p2 = (3,0)
        ];
        ulps(&spline.point(u).unwrap(), &point, 4.0, 3.0, "spline");
        ulps(&bez.point(u).unwrap(), &point, 4.0, 3.0, "bezier");
    }
}

/// Notes, exercise: degree 1 (order 2) with 4 control points, knots (0,0,1,2,3,3):
/// `P(u) = (1-u)p0 + u p1` on [0,1], `(2-u)p1 + (u-1)p2` on [1,2],
/// `(3-u)p2 + (u-2)p3` on [2,3].
#[test]
fn notes_degree_1_four_points_piecewise_linear() {
    let (case, knots) = exercise(1, 4);
    let p = [[0., 0.], [1., 1.], [2., 0.], [3., 1.]];
    let spline = BSpline::new(knots.clone(), p.concat(), 2, 1).unwrap();
    for j in 0..=24 {
        let u = j as f64 / 8.0;
        let (lo, a, b) = if u <= 1. {
            (0, 1. - u, u)
        } else if u <= 2. {
            (1, 2. - u, u - 1.)
        } else {
            (2, 3. - u, u - 2.)
        };
        let want = [
            a * p[lo][0] + b * p[lo + 1][0],
            a * p[lo][1] + b * p[lo + 1][1],
        ];
        assert_eq!(spline.point(u).unwrap(), want, "u = {u}");
        let mut n = [0.0; 4];
        n[lo] = a;
        n[lo + 1] = b;
        assert_eq!(fixtures::all_basis_values(&case, u, 3.0, 0), n, "u = {u}");
        assert_eq!(all_basis(&knots, 1, u), n, "u = {u}");
    }
}

/// Notes, exercise: degree 1 with 5 control points, knots (0,0,1,2,3,4,4): the
/// piecewise-linear curve `(i+1-u) p_i + (u-i) p_{i+1}` on `[i, i+1]`, `i = 0..3`.
#[test]
fn notes_degree_1_five_points_piecewise_linear() {
    let (case, knots) = exercise(1, 5);
    let p = [3., -1., 4., 1., -5.];
    let spline = BSpline::new(knots, p.to_vec(), 1, 1).unwrap();
    for j in 0..=32 {
        let u = j as f64 / 8.0;
        let i = (u.floor() as usize).min(3);
        let want = (i as f64 + 1. - u) * p[i] + (u - i as f64) * p[i + 1];
        assert_eq!(spline.point(u).unwrap(), vec![want], "u = {u}");
        let n = fixtures::all_basis_values(&case, u, 4.0, 0);
        let sum: f64 = n.iter().zip(&p).map(|(n, p)| n * p).sum();
        assert_eq!(sum, want, "the notes' pieces at u = {u}");
    }
}

/// Notes, exercise: degree 3 with 5 control points. Its knot vector has
/// `n + k + 1 = 9` knots, (0,0,0,0,1,2,2,2,2) (the notes print eight: an erratum, see
/// `errors_knot_count_names_the_rule`). The basis, expanded symbolically from (1.1):
/// on [0,1): `(1-u)^3, u(7u^2-18u+12)/4, u^2(3-2u)/2, u^3/4, 0`;
/// on [1,2]: `0, (2-u)^3/4, (u-2)^2(2u-1)/2, (2-u)(7u^2-10u+4)/4, (u-1)^3`.
#[test]
fn notes_degree_3_five_points() {
    let (case, knots) = exercise(3, 5);
    for j in 0..=32 {
        let u = j as f64 / 16.0;
        let want = fixtures::all_basis_values(&case, u, 2.0, 0);
        // The closed forms and the recursion round differently: a few ulps of 1.
        ulps(
            &all_basis(&knots, 3, u),
            &want,
            16.0,
            1.0,
            &format!("u = {u}"),
        );
    }
}

/// Notes, the periodic uniform cubic normalised to one span `0 <= u <= 1`:
/// `N_0 = (1-u)^3/6, N_1 = (3u^3-6u^2+4)/6, N_2 = (-3u^3+3u^2+3u+1)/6, N_3 = u^3/6`,
/// and the matrix form `P(u) = [u^3 u^2 u 1] M [p0..p3]^T`,
/// `M = 1/6 [[-1,3,-3,1],[3,-6,3,0],[-3,0,3,0],[1,4,1,0]]`.
#[test]
fn notes_periodic_uniform_cubic_one_span() {
    // Four points of degree 3 on the periodic knots 0..7 (8 knots: the notes print
    // 0,1,2,3,4,5,6,8, an erratum); the domain [3, 4] is one span.
    let knots = KnotVector::unclamped(4, 3).unwrap();
    assert_eq!(knots.values(), &[0., 1., 2., 3., 4., 5., 6., 7.]);
    let pts = [[0., 0.], [1., 3.], [4., 3.], [5., 0.]];
    let spline = BSpline::new(knots.clone(), pts.concat(), 2, 3).unwrap();
    assert_eq!(spline.domain(), (3.0, 4.0));
    // The notes' u_i = i - k: the knots -4 .. 3 give the same curve shifted by 4.
    let shifted_knots: Vec<f64> = (-4..=3).map(f64::from).collect();
    let shifted = BSpline::new(kv(&shifted_knots), pts.concat(), 2, 3).unwrap();
    let periodic = &fixtures::load("notes")["periodic_uniform_cubic"];
    let m: Vec<Vec<f64>> = fixtures::list(&periodic["matrix"])
        .iter()
        .map(fixtures::numbers)
        .collect();
    assert_eq!(fixtures::number(&periodic["matrix_denominator"]), 6.);
    for j in 0..=16 {
        let w = j as f64 / 16.0;
        let n: Vec<f64> = fixtures::list(&periodic["basis"])
            .iter()
            .map(|c| fixtures::polynomial(&fixtures::numbers(c), w)[0])
            .collect();
        ulps(&all_basis(&knots, 3, 3. + w), &n, 8.0, 1.0, "N_i");
        let mono = [w.powi(3), w * w, w, 1.];
        let mut matrix_form = [0.0; 2];
        for (c, out) in matrix_form.iter_mut().enumerate() {
            for r in 0..4 {
                for (i, pt) in pts.iter().enumerate() {
                    *out += mono[r] * m[r][i] / 6. * pt[c];
                }
            }
        }
        // Values up to 5, sums of 16 products: a few ulps of the scale 5.
        ulps(
            &spline.point(3. + w).unwrap(),
            &matrix_form,
            16.0,
            5.0,
            "matrix form",
        );
        ulps(
            &shifted.point(w - 1.).unwrap(),
            &matrix_form,
            16.0,
            5.0,
            "shifted knots",
        );
    }
}

/// The notes' closed periodic curve `P(u) = sum_i N_{0,k}((u - i) mod N) p_i` on
/// `[0, N]`, cubic: on `[j, j+1)`, with `w = u - j` and indices modulo `N`,
/// `P(u) = [w^3 w^2 w 1] M [p_{j-3}, p_{j-2}, p_{j-1}, p_j]^T` (the matrix of the
/// periodic uniform cubic above), and it wraps any `u`.
#[test]
fn notes_closed_periodic_cubic_closed_form() {
    let pts = [[0., 0.], [2., -1.], [4., 1.], [3., 4.], [-1., 3.]];
    let n = pts.len();
    let curve = BSpline::closed(pts.concat(), 2, 3).unwrap();
    assert_eq!(curve.domain(), (0.0, n as f64));
    assert!(curve.is_periodic());
    let m = [
        [-1., 3., -3., 1.],
        [3., -6., 3., 0.],
        [-3., 0., 3., 0.],
        [1., 4., 1., 0.],
    ];
    for jj in -40..=80 {
        let u = jj as f64 / 8.0; // from -N to 2N: outside the domain the curve wraps
        let x = u.rem_euclid(n as f64);
        let j = x.floor() as usize;
        let w = x - j as f64;
        let mono = [w.powi(3), w * w, w, 1.];
        let mut want = [0.0; 2];
        for (c, out) in want.iter_mut().enumerate() {
            for r in 0..4 {
                for (col, back) in [3usize, 2, 1, 0].iter().enumerate() {
                    let pt = pts[(j + n - back) % n];
                    *out += mono[r] * m[r][col] / 6. * pt[c];
                }
            }
        }
        let mut got = [0.0; 2];
        curve
            .evaluate_into(&[u], &mut got, Extrapolate::No)
            .unwrap();
        ulps(&got, &want, 16.0, 4.0, &format!("u = {u}"));
    }
    // P(0) = (p_{N-3} + 4 p_{N-2} + p_{N-1}) / 6.
    let p0 = curve.point(0.0).unwrap();
    let want = [(4. + 4. * 3. - 1.) / 6., (1. + 16. + 3.) / 6.];
    ulps(&p0, &want, 4.0, 4.0, "P(0)");
}

/// The closed quadratic: on `[j, j+1)`, `P = (1-w)^2/2 p_{j-2} + (-2w^2+2w+1)/2 p_{j-1}
/// + w^2/2 p_j` (the uniform quadratic B-spline's three pieces).
#[test]
fn closed_periodic_quadratic_closed_form() {
    let pts = [1., 5., -2., 0.];
    let n = pts.len();
    let curve = BSpline::closed(pts.to_vec(), 1, 2).unwrap();
    for jj in 0..=32 {
        let u = jj as f64 / 8.0;
        let j = (u.floor() as usize) % n;
        let w = u - u.floor();
        let want = (1. - w).powi(2) / 2. * pts[(j + n - 2) % n]
            + (-2. * w * w + 2. * w + 1.) / 2. * pts[(j + n - 1) % n]
            + w * w / 2. * pts[j];
        ulps(
            &curve.point(u).unwrap(),
            &[want],
            8.0,
            5.0,
            &format!("u = {u}"),
        );
        ulps(
            &curve.point(u).unwrap(),
            &naive::closed_point(&pts, 1, 2, u),
            8.0,
            5.0,
            "naive",
        );
    }
}

// ---------------------------------------------------------------------------------
// The NURBS Book, Examples 2.2 - 2.4: U = {0,0,0,1,2,3,4,4,5,5,5}, degree 2.
// ---------------------------------------------------------------------------------

fn ex_2_2_knots() -> KnotVector {
    kv(&fixtures::numbers(&fixtures::load("nurbs_book")["knots"]))
}

/// The degree-2 functions of The NURBS Book Ex. 2.2 on each span (the fixture's
/// expanded pieces), as `(value, first derivative, second derivative)` of `N_{i,2}`.
fn ex_2_2(i: usize, u: f64) -> (f64, f64, f64) {
    let book = fixtures::load("nurbs_book");
    let [n0, n1, n2] = fixtures::basis_value(&book["example_2_2"]["basis"][i], u, 5.0);
    (n0, n1, n2)
}

/// The NURBS Book Ex. 2.3: u = 5/2 lies in span 4, and the non-zero functions there are
/// `N_{2,2} = 1/8, N_{3,2} = 6/8, N_{4,2} = 1/8`.
#[test]
fn nurbs_book_example_2_3() {
    let knots = ex_2_2_knots();
    assert_eq!(knots.span(2.5, 2).unwrap(), 4);
    assert_eq!(knots.full_span(2.5).unwrap(), 4);
    let mut first = [0usize];
    let mut values = [0.0; 3];
    basis::sparse_into(&knots, 2, &[2.5], 0, &mut first, &mut values).unwrap();
    let ex = &fixtures::load("nurbs_book")["example_2_3"];
    assert_eq!(fixtures::number(&ex["u"]), 2.5);
    assert_eq!(first, [2]);
    assert_eq!(first[0] as f64, fixtures::number(&ex["first"]));
    assert_eq!(values.to_vec(), fixtures::numbers(&ex["values"]));
    let mut dense = [0.0; 8];
    basis::dense_into(&knots, 2, &[2.5], &mut dense).unwrap();
    assert_eq!(dense, [0., 0., 1. / 8., 6. / 8., 1. / 8., 0., 0., 0.]);
    for (i, want) in dense.iter().enumerate() {
        assert_eq!(basis::one(&knots, 2, i, 2.5).unwrap(), *want, "one({i})");
    }
    let (span, rows) = basis::triangle(&knots, 2, 2.5).unwrap();
    assert_eq!(span as f64, fixtures::number(&ex["span"]));
    // Degree 0: N_{4,0} = 1; degree 1: N_{3,1} = N_{4,1} = 1/2; degree 2: as above.
    for (row, want) in rows.iter().zip(fixtures::list(&ex["triangle"])) {
        assert_eq!(row.first as f64, fixtures::number(&want["first"]));
        assert_eq!(row.values, fixtures::numbers(&want["values"]));
    }
    assert_eq!(rows.len(), 3);
    // The naive recursion gives the same values.
    for (i, want) in dense.iter().enumerate() {
        assert_eq!(naive::basis(knots.values(), i, 2, 2.5, 5.0), *want);
    }
}

/// The NURBS Book Ex. 2.4: the derivatives at u = 5/2 are `N'_{2,2} = -1/2, N'_{3,2} = 0,
/// N'_{4,2} = 1/2`, the second derivatives `1, -2, 1`; and on every span the functions
/// and derivatives of Ex. 2.2, including at the knots (right-sided) and at u = 5.
#[test]
fn nurbs_book_example_2_4_derivatives() {
    let knots = ex_2_2_knots();
    let mut first = [0usize];
    let mut values = [0.0; 9];
    basis::sparse_into(&knots, 2, &[2.5], 2, &mut first, &mut values).unwrap();
    let ex = &fixtures::load("nurbs_book")["example_2_4"];
    assert_eq!(first[0] as f64, fixtures::number(&ex["first"]));
    let want: Vec<Vec<f64>> = fixtures::list(&ex["derivatives"])
        .iter()
        .map(fixtures::numbers)
        .collect();
    ulps(&values[0..3], &want[0], 1.0, 1.0, "N");
    ulps(&values[3..6], &want[1], 4.0, 1.0, "N'");
    ulps(&values[6..9], &want[2], 4.0, 2.0, "N''");

    let us: Vec<f64> = (0..=40).map(|j| j as f64 / 8.0).collect();
    let mut dense = vec![0.0; 3 * us.len() * 8];
    basis::dense_derivatives_into(&knots, 2, &us, 2, &mut dense).unwrap();
    for (r, &u) in us.iter().enumerate() {
        for i in 0..8 {
            let (n0, n1, n2) = ex_2_2(i, u);
            let got = [0, 1, 2].map(|k| dense[(k * us.len() + r) * 8 + i]);
            // The expanded pieces have terms up to 81 (at u < 5) that cancel to at most 2:
            // a few ulps of 100.
            ulps(&got, &[n0, n1, n2], 8.0, 100.0, &format!("N_{i} at {u}"));
        }
        // The scalar curve with control points e_3 is N_{3,2}; its derivatives by A3.2.
        let mut e3 = vec![0.0; 8];
        e3[3] = 1.0;
        let curve = BSpline::new(knots.clone(), e3, 1, 2).unwrap();
        let mut out = [0.0; 3];
        curve
            .derivatives_into(&[u], 2, &mut out, Extrapolate::No)
            .unwrap();
        let (n0, n1, n2) = ex_2_2(3, u);
        ulps(&out, &[n0, n1, n2], 8.0, 100.0, &format!("curve e3 at {u}"));
    }
}

// ---------------------------------------------------------------------------------
// Bezier curves: the notes' section 1 and the erratum on the end tangent.
// ---------------------------------------------------------------------------------

/// Notes: the explicit cubic `(1-u)^3 p0 + 3u(1-u)^2 p1 + 3u^2(1-u) p2 + u^3 p3`.
#[test]
fn bezier_explicit_cubic() {
    let p = [[0., 0.], [1., 3.], [3., 3.], [4., -1.]];
    let bez = Bezier::new(p.concat(), 2).unwrap();
    for j in 0..=16 {
        let u = j as f64 / 16.;
        let b = [
            (1. - u).powi(3),
            3. * u * (1. - u).powi(2),
            3. * u * u * (1. - u),
            u.powi(3),
        ];
        let want = [0, 1].map(|c| (0..4).map(|i| b[i] * p[i][c]).sum::<f64>());
        ulps(&bez.point(u).unwrap(), &want, 8.0, 4.0, &format!("u = {u}"));
    }
}

/// Notes: de Casteljau's construction at u = 0.25, 0.5, 0.75 with every level. On the
/// integer polygon (0,0),(0,4),(4,4),(4,0) every level is dyadic, so exact.
#[test]
fn de_casteljau_levels_at_quarter_points() {
    let bez = Bezier::new(vec![0., 0., 0., 4., 4., 4., 4., 0.], 2).unwrap();
    let cases: [(f64, [&[f64]; 3]); 3] = [
        (
            0.25,
            [
                &[0., 1., 1., 4., 4., 3.],
                &[0.25, 1.75, 1.75, 3.75],
                &[0.625, 2.25],
            ],
        ),
        (
            0.5,
            [&[0., 2., 2., 4., 4., 2.], &[1., 3., 3., 3.], &[2., 3.]],
        ),
        (
            0.75,
            [
                &[0., 3., 3., 4., 4., 1.],
                &[2.25, 3.75, 3.75, 1.75],
                &[3.375, 2.25],
            ],
        ),
    ];
    for (u, want) in cases {
        let levels = bez.de_casteljau(u, Extrapolate::No).unwrap();
        assert_eq!(levels.len(), 4);
        assert_eq!(levels[0], bez.control_points());
        for r in 1..4 {
            assert_eq!(levels[r], want[r - 1], "u = {u}, level {r}");
        }
        assert_eq!(bez.point(u).unwrap(), want[2]);
        assert_eq!(naive::de_casteljau(bez.control_points(), 2, u), levels);
    }
}

/// Notes: the curve passes through P_0 and P_n, and its end tangents lie along
/// P_1 - P_0 and P_n - P_{n-1}, with length `n` times theirs (the notes print
/// `P_1 - P_0`: right direction, wrong length); the second end derivative is
/// `n (n - 1) (P_2 - 2 P_1 + P_0)`.
#[test]
fn bezier_end_points_and_end_derivatives() {
    let p = [[0., 0.], [1., 2.], [3., 3.], [6., 2.], [7., 0.]];
    let n = 4.0;
    let bez = Bezier::new(p.concat(), 2).unwrap();
    assert_eq!(bez.point(0.0).unwrap(), p[0]);
    ulps(&bez.point(1.0).unwrap(), &p[4], 2.0, 7.0, "P(1)");
    let d1 = bez.derivative(1).unwrap();
    assert_eq!(d1.degree(), 3);
    assert_eq!(
        d1.point(0.0).unwrap(),
        [n * (p[1][0] - p[0][0]), n * (p[1][1] - p[0][1])]
    );
    ulps(
        &d1.point(1.0).unwrap(),
        &[n * (p[4][0] - p[3][0]), n * (p[4][1] - p[3][1])],
        4.0,
        8.0,
        "P'(1)",
    );
    let d2 = bez.derivative(2).unwrap();
    let want = [0, 1].map(|c| n * (n - 1.) * (p[2][c] - 2. * p[1][c] + p[0][c]));
    assert_eq!(d2.point(0.0).unwrap(), want);
    // Derivatives beyond the degree vanish.
    assert_eq!(bez.derivative(5).unwrap().control_points(), &[0., 0.]);
}

/// Notes: reversing the control points gives the same curve, traversed backwards.
#[test]
fn bezier_reversed_points_same_curve() {
    let bez = Bezier::new(vec![0., 1., 3., -2., 5.], 1).unwrap();
    let rev = bez.reversed();
    assert_eq!(rev.control_points(), &[5., -2., 3., 1., 0.]);
    for j in 0..=16 {
        let u = j as f64 / 16.;
        ulps(
            &rev.point(1. - u).unwrap(),
            &bez.point(u).unwrap(),
            16.0,
            5.0,
            "reversed",
        );
    }
}

/// Notes: Bezier curves are a special case of B-splines (knots 0 and 1, each n + 1 times).
#[test]
fn bezier_is_a_clamped_bspline() {
    let bez = Bezier::new(vec![0., 0., 1., 2., 3., 3., 4., 0.], 2).unwrap();
    let spline = bez.to_bspline();
    assert_eq!(spline.degree(), 3);
    assert_eq!(spline.knots().values(), &[0., 0., 0., 0., 1., 1., 1., 1.]);
    assert_eq!(spline.control_points(), bez.control_points());
    for j in 0..=16 {
        let u = j as f64 / 16.;
        ulps(
            &spline.point(u).unwrap(),
            &bez.point(u).unwrap(),
            8.0,
            4.0,
            "to_bspline",
        );
    }
}

/// The notes' knot vectors (equation (1.3), the periodic `u_i = i`), from the shared
/// fixtures, with the misprinted ones the notes show refused where they are wrong.
#[test]
fn notes_knot_vectors() {
    let vectors = &fixtures::load("notes")["knot_vectors"];
    for (kind, make) in [
        (
            "clamped",
            KnotVector::clamped as fn(usize, usize) -> knotwork::Result<KnotVector>,
        ),
        ("unclamped", KnotVector::unclamped),
    ] {
        for case in fixtures::list(&vectors[kind]) {
            let n = case["n_control"].as_u64().unwrap() as usize;
            let p = case["degree"].as_u64().unwrap() as usize;
            let knots = make(n, p).unwrap();
            assert_eq!(knots.values(), fixtures::numbers(&case["knots"]).as_slice());
            assert_eq!(knots.len(), n + p + 1, "{kind}({n}, {p})");
            if !case["notes_print"].is_null() {
                assert_ne!(
                    knots.values(),
                    fixtures::numbers(&case["notes_print"]).as_slice()
                );
            }
        }
    }
}

/// Notes (1.3) with the normalisation to [0, 1]: `clamped(7, 3)` on [0, 1] has the
/// interior knots 1/4, 1/2, 3/4.
#[test]
fn clamped_knots_mapped_to_unit_interval() {
    let knots = KnotVector::clamped(7, 3)
        .unwrap()
        .mapped_to(3, 0., 1.)
        .unwrap();
    assert_eq!(
        knots.values(),
        &[0., 0., 0., 0., 0.25, 0.5, 0.75, 1., 1., 1., 1.]
    );
    let curve = BSpline::clamped(vec![0.; 7], 1, 3, KnotDomain::Interval(0., 1.)).unwrap();
    assert_eq!(curve.knots(), &knots);
    let unclamped = KnotVector::unclamped(4, 3)
        .unwrap()
        .mapped_to(3, 0., 1.)
        .unwrap();
    assert_eq!(unclamped.values(), &[-3., -2., -1., 0., 1., 2., 3., 4.]);
}

// ---------------------------------------------------------------------------------
// Errors: every variant the public API produces, with its message and class.
// ---------------------------------------------------------------------------------

fn check_error(err: Error, kind: ErrorKind, class: &str, message: &str) {
    assert_eq!(err.kind(), kind, "{err:?}");
    assert_eq!(err.kind().class_name(), class, "{err:?}");
    assert_eq!(err.to_string(), message, "{err:?}");
}

#[test]
fn errors_non_finite() {
    check_error(
        KnotVector::new(vec![0., f64::NAN, 1.]).unwrap_err(),
        ErrorKind::Knot,
        "KnotError",
        "knots must be finite: knots[1] = NaN",
    );
    check_error(
        Bezier::new(vec![0., 1., f64::INFINITY, 2.], 2).unwrap_err(),
        ErrorKind::ControlPoint,
        "ControlPointError",
        "control_points must be finite: control_points[2] = inf",
    );
    let knots = KnotVector::clamped(3, 1).unwrap();
    check_error(
        BSpline::new(knots, vec![0., f64::NEG_INFINITY, 1.], 1, 1).unwrap_err(),
        ErrorKind::ControlPoint,
        "ControlPointError",
        "control_points must be finite: control_points[1] = -inf",
    );
    let curve = BSpline::clamped(vec![0., 1., 2.], 1, 1, KnotDomain::Standard).unwrap();
    check_error(
        curve.point(f64::NAN).unwrap_err(),
        ErrorKind::Parameter,
        "ParameterError",
        "u must be finite: u[0] = NaN",
    );
    let mut out = [0.0; 3];
    check_error(
        curve
            .evaluate_into(&[0.5, 1.0, f64::INFINITY], &mut out, Extrapolate::Yes)
            .unwrap_err(),
        ErrorKind::Parameter,
        "ParameterError",
        "u must be finite: u[2] = inf",
    );
    let mut dense = [0.0; 6];
    check_error(
        basis::dense_into(curve.knots(), 1, &[0.0, f64::NAN], &mut dense).unwrap_err(),
        ErrorKind::Parameter,
        "ParameterError",
        "u must be finite: u[1] = NaN",
    );
    let bez = Bezier::new(vec![0., 1.], 1).unwrap();
    check_error(
        bez.de_casteljau(f64::NAN, Extrapolate::No).unwrap_err(),
        ErrorKind::Parameter,
        "ParameterError",
        "u must be finite: u[0] = NaN",
    );
}

#[test]
fn errors_knots_decreasing_and_too_few_distinct() {
    check_error(
        KnotVector::new(vec![0., 2., 1.]).unwrap_err(),
        ErrorKind::Knot,
        "KnotError",
        "knots must be non-decreasing: knots[2] = 1 < knots[1] = 2",
    );
    check_error(
        KnotVector::new(vec![1., 1., 1.]).unwrap_err(),
        ErrorKind::Knot,
        "KnotError",
        "knots must hold at least two distinct values, got 3 knot(s) all equal",
    );
    let empty = KnotVector::new(vec![]).unwrap_err();
    assert_eq!(empty, Error::TooFewDistinctKnots { len: 0 });
    assert_eq!(empty.kind(), ErrorKind::Knot);
}

/// The notes' erratum: degree 3 with 5 control points printed with 8 knots
/// (0,0,0,0,1,2,2,2). The message must say that 9 are needed and why: `n + k + 1`.
#[test]
fn errors_knot_count_names_the_rule() {
    let knots = kv(&[0., 0., 0., 0., 1., 2., 2., 2.]);
    let err = BSpline::new(knots, vec![0.; 5], 1, 3).unwrap_err();
    assert_eq!(
        err,
        Error::KnotCount {
            n_control: 5,
            degree: 3,
            got: 8,
            completed: Some(vec![0., 0., 0., 0., 1., 2., 2., 2., 2.]),
        }
    );
    check_error(
        err,
        ErrorKind::Knot,
        "KnotError",
        "knots must number n_control + degree + 1 = 5 + 3 + 1 = 9 (in the notes' notation \
         n + k + 1 with n + 1 = 5 control points and order k = degree + 1 = 4), got 8; with \
         both ends repeated degree + 1 = 4 times (clamped) they would fit: \
         [0, 0, 0, 0, 1, 2, 2, 2, 2]",
    );
}

#[test]
fn errors_multiplicity_and_empty_domain() {
    // Interior knot 1 three times at degree 1 (at most degree + 1 = 2).
    check_error(
        BSpline::new(kv(&[0., 0., 1., 1., 1., 2., 2.]), vec![0.; 5], 1, 1).unwrap_err(),
        ErrorKind::Knot,
        "KnotError",
        "knots may repeat at most degree + 1 = 2 times: knot 1 (knots[2]) appears 3 times",
    );
    // And at the end.
    check_error(
        BSpline::new(kv(&[0., 0., 0., 1., 2.]), vec![0.; 3], 1, 1).unwrap_err(),
        ErrorKind::Knot,
        "KnotError",
        "knots may repeat at most degree + 1 = 2 times: knot 0 (knots[0]) appears 3 times",
    );
    // Degree 1, two points on (0,1,1,2): the domain [t_1, t_2] = [1, 1] is empty.
    check_error(
        BSpline::new(kv(&[0., 1., 1., 2.]), vec![0., 1.], 1, 1).unwrap_err(),
        ErrorKind::Knot,
        "KnotError",
        "knots must give a non-empty domain [knots[1], knots[2]], got [1, 1]",
    );
    check_error(
        kv(&[0., 1., 1., 2.]).domain(1).unwrap_err(),
        ErrorKind::Knot,
        "KnotError",
        "knots must give a non-empty domain [knots[1], knots[2]], got [1, 1]",
    );
}

#[test]
fn errors_degree() {
    check_error(
        BSpline::clamped(vec![0., 1., 2.], 1, 4, KnotDomain::Standard).unwrap_err(),
        ErrorKind::Degree,
        "DegreeError",
        "degree 4 needs at least 5 control points, got 3",
    );
    check_error(
        KnotVector::closed(2, 2).unwrap_err(),
        ErrorKind::Degree,
        "DegreeError",
        "degree 2 needs at least 3 control points, got 2",
    );
    check_error(
        basis::one(&kv(&[0., 1., 2.]), 5, 0, 0.5).unwrap_err(),
        ErrorKind::Degree,
        "DegreeError",
        "degree 5 needs at least degree + 2 = 7 knots, got 3",
    );
}

#[test]
fn errors_control_points_and_shapes() {
    check_error(
        Bezier::new(vec![], 2).unwrap_err(),
        ErrorKind::ControlPoint,
        "ControlPointError",
        "control_points must hold at least one point, got none",
    );
    check_error(
        Bezier::new(vec![1.], 0).unwrap_err(),
        ErrorKind::ControlPoint,
        "ControlPointError",
        "control_points must have at least one coordinate per point, got dimension 0",
    );
    check_error(
        BSpline::clamped(vec![1., 2., 3.], 2, 1, KnotDomain::Standard).unwrap_err(),
        ErrorKind::Shape,
        "ShapeError",
        "control_points must hold whole points of dimension 2, got 3 values",
    );
    let curve = BSpline::clamped(vec![0., 0., 1., 1., 2., 0.], 2, 2, KnotDomain::Standard).unwrap();
    let mut out = [0.0; 3];
    check_error(
        curve
            .evaluate_into(&[0.5, 1.0], &mut out, Extrapolate::No)
            .unwrap_err(),
        ErrorKind::Shape,
        "ShapeError",
        "out must have length 4, got 3",
    );
    let mut first = [0usize; 1];
    let mut values = [0.0; 6];
    check_error(
        basis::sparse_into(curve.knots(), 2, &[0.5, 1.0], 0, &mut first, &mut values).unwrap_err(),
        ErrorKind::Shape,
        "ShapeError",
        "first must have length 2, got 1",
    );
}

#[test]
fn errors_domain_and_index() {
    let curve = BSpline::new(kv(&[0., 0., 1., 2., 3., 3.]), vec![0., 1., 2., 3.], 1, 1).unwrap();
    check_error(
        curve.point(3.5).unwrap_err(),
        ErrorKind::Domain,
        "DomainError",
        "u must lie in the domain [0, 3], got u = 3.5 (pass extrapolate=True to evaluate outside)",
    );
    check_error(
        Bezier::new(vec![0., 1.], 1)
            .unwrap()
            .point(-0.25)
            .unwrap_err(),
        ErrorKind::Domain,
        "DomainError",
        "u must lie in the domain [0, 1], got u = -0.25 (pass extrapolate=True to evaluate outside)",
    );
    assert!(matches!(
        curve.knots().span(-1.0, 1),
        Err(Error::OutOfDomain { u, start, end, .. }) if u == -1.0 && start == 0.0 && end == 3.0
    ));
    // A call without `extrapolate` does not offer it.
    check_error(
        curve.knots().span(-1.0, 1).unwrap_err(),
        ErrorKind::Domain,
        "DomainError",
        "u must lie in the domain [0, 3], got u = -1",
    );
    check_error(
        basis::one(&ex_2_2_knots(), 2, 8, 2.5).unwrap_err(),
        ErrorKind::Parameter,
        "ParameterError",
        "index must lie in 0 .. 7, got 8",
    );
}

#[test]
fn errors_not_periodic() {
    // Degree 2 on the closed knots -2 ..= 5 needs p_0 = p_3 and p_1 = p_4.
    check_error(
        BSpline::new_periodic(
            KnotVector::closed(3, 2).unwrap(),
            vec![0., 1., 2., 3., 4.],
            1,
            2,
        )
        .unwrap_err(),
        ErrorKind::Knot,
        "KnotError",
        "control_points of a closed curve must wrap: control point 0 must equal control point 3 (period 3 points \
         for degree 2), got [0.0] and [3.0]",
    );
    // Knots whose spacing does not repeat (like the notes' misprinted 0,1,...,6,8).
    check_error(
        BSpline::new_periodic(
            kv(&[-2., -1., 0., 1., 2., 3., 4., 6.]),
            vec![0., 1., 2., 0., 1.],
            1,
            2,
        )
        .unwrap_err(),
        ErrorKind::Knot,
        "KnotError",
        "knots of a closed curve must wrap: knots[7] - knots[4] must equal the period knots[5] - knots[2] \
         = 3, got 4",
    );
}

#[test]
fn errors_invalid_domain_argument() {
    check_error(
        BSpline::clamped(vec![0., 1., 2.], 1, 1, KnotDomain::Interval(1., 0.)).unwrap_err(),
        ErrorKind::Parameter,
        "ParameterError",
        "domain must be (start, end) with finite start < end, got (1, 0)",
    );
    check_error(
        KnotVector::clamped(3, 1)
            .unwrap()
            .mapped_to(1, 0., f64::NAN)
            .unwrap_err(),
        ErrorKind::Parameter,
        "ParameterError",
        "domain must be (start, end) with finite start < end, got (0, NaN)",
    );
}

// ---------------------------------------------------------------------------------
// Regressions: the smallest cases of core bugs these tests found (fixed ones run).
// ---------------------------------------------------------------------------------

/// The derivative of a degree-`p` curve has the knots `t_1 .. t_{m-1}`
/// (`n_control + p - 1` of them; once only degree 2 got the count right). Cubic on 5
/// points: P' on (0,0,0,1,2,2,2), `Q_i = 3 (P_{i+1} - P_i) / (t_{i+4} - t_{i+1})`.
#[test]
fn derivative_of_clamped_cubic() {
    let curve = BSpline::clamped(vec![0., 1., 4., 2., 5.], 1, 3, KnotDomain::Standard).unwrap();
    let d = curve.derivative(1).expect("derivative of a cubic");
    assert_eq!(d.knots().values(), &[0., 0., 0., 1., 2., 2., 2.]);
    // 3 * 1/1, 3 * 3/2, 3 * (-2)/2, 3 * 3/1.
    assert_eq!(d.control_points(), &[3., 4.5, -3., 9.]);
}

/// Degree 1: the derivative is the degree-0 curve of slopes on knots (0,1,2,3).
#[test]
fn derivative_of_piecewise_linear() {
    let curve = BSpline::clamped(vec![0., 1., 4., 2.], 1, 1, KnotDomain::Standard).unwrap();
    let d = curve.derivative(1).expect("derivative of a degree-1 curve");
    assert_eq!(d.knots().values(), &[0., 1., 2., 3.]);
    assert_eq!(d.control_points(), &[1., 3., -2.]);
}

/// Extrapolating left of a domain whose first span is empty (`t_p = t_{p+1}`) must use
/// the first non-empty span (it once used the empty one: 0/0, NaN). Degree 1, knots
/// (0,1,1,2,3), points 0,10,30: on [1,2), `P = (2-u) 10 + (u-1) 30`, so P(0.5) = 0 and
/// P(0) = -10.
#[test]
fn extrapolation_left_of_an_empty_first_span() {
    let curve = BSpline::new(kv(&[0., 1., 1., 2., 3.]), vec![0., 10., 30.], 1, 1).unwrap();
    let mut out = [0.0; 2];
    curve
        .evaluate_into(&[0.5, 0.0], &mut out, Extrapolate::Yes)
        .unwrap();
    assert_eq!(out, [0.0, -10.0]);
}

/// The notes' closed curve `sum_i N_{0,k}((u - i) mod N) p_i` at degree 0 is `p_j` on
/// `[j, j+1)`, and at `u = N` it is `p_0` (the argument wraps to 0). The core once
/// evaluated `u = N` on the closed last span and returned `p_{N-1}`: `P(N) != P(0)`.
#[test]
fn closed_degree_zero_wraps_at_the_domain_end() {
    let curve = BSpline::closed(vec![1., 2., 3.], 1, 0).unwrap();
    assert_eq!(curve.point(0.0).unwrap(), vec![1.0]);
    assert_eq!(curve.point(3.0).unwrap(), vec![1.0]);
}
