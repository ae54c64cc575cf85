//! The surface kernels against the curves' own evaluation (the tensor product taken
//! one direction at a time: each row a curve in v, their points a curve in u) and
//! against closed forms.

use super::{Direction, Net, Surface};
use crate::{BSpline, Extrapolate, KnotVector};

/// A deterministic pseudo-random sequence in [-1, 1) (xorshift).
fn noise(seed: u64, n: usize) -> Vec<f64> {
    let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect()
}

fn sample() -> Surface {
    let ku = KnotVector::new(vec![0., 0., 0., 0., 0.3, 0.7, 1., 1., 1., 1.]).unwrap();
    let kv = KnotVector::new(vec![-1., -1., -1., 0.5, 2., 2., 2.]).unwrap();
    let net = Net::new(noise(7, 6 * 4 * 3), 6, 4, 3).unwrap();
    Surface::new(ku, kv, net, 3, 2).unwrap()
}

/// `S(u, v)` the slow way: every row's v-curve at `v`, then the u-curve through them.
fn by_curves(s: &Surface, u: f64, v: f64) -> Vec<f64> {
    let (n_u, n_v, d) = s.net().shape();
    let mut column = Vec::new();
    for i in 0..n_u {
        let row = s.net().values()[i * n_v * d..][..n_v * d].to_vec();
        let c = BSpline::new(
            s.knots(Direction::V).clone(),
            row,
            d,
            s.degree(Direction::V),
        )
        .unwrap();
        column.extend(c.point(v).unwrap());
    }
    let c = BSpline::new(
        s.knots(Direction::U).clone(),
        column,
        d,
        s.degree(Direction::U),
    )
    .unwrap();
    let mut out = vec![0.0; d];
    c.evaluate_into(&[u], &mut out, Extrapolate::No).unwrap();
    out
}

#[test]
fn points_equal_the_curves_tensor_product() {
    let s = sample();
    for (i, (u, v)) in [
        (0.0, -1.0),
        (0.31, 0.2),
        (0.7, 0.5),
        (1.0, 2.0),
        (0.05, 1.9),
    ]
    .into_iter()
    .enumerate()
    {
        let (a, b) = (s.point(u, v).unwrap(), by_curves(&s, u, v));
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-14, "point {i}: {a:?} vs {b:?}");
        }
    }
}

#[test]
fn grid_pairs_and_points_give_the_same_bits() {
    let s = sample();
    let us = [0.0, 0.25, 0.3, 0.999, 1.0];
    let vs = [-1.0, 0.0, 0.5, 2.0];
    let mut grid = vec![0.0; us.len() * vs.len() * 3 * 9];
    s.derivatives_grid_into(&us, &vs, 2, &mut grid).unwrap();
    let mut pairs = Vec::new();
    for &u in &us {
        for &v in &vs {
            pairs.extend([u, v]);
        }
    }
    let mut scattered = vec![0.0; grid.len()];
    s.derivatives_at_into(&pairs, 2, &mut scattered).unwrap();
    assert_eq!(grid, scattered);
    for (j, pair) in pairs.chunks(2).enumerate() {
        assert_eq!(
            s.point(pair[0], pair[1]).unwrap(),
            grid[j * 27..][..3].to_vec()
        );
    }
}

#[test]
fn first_partials_match_the_curves_derivatives() {
    // d/du at fixed v is the derivative of the u-curve through the rows' points.
    let s = sample();
    let (u, v) = (0.42, 0.8);
    let (n_u, n_v, d) = s.net().shape();
    let mut column = Vec::new();
    for i in 0..n_u {
        let row = s.net().values()[i * n_v * d..][..n_v * d].to_vec();
        let c = BSpline::new(s.knots(Direction::V).clone(), row, d, 2).unwrap();
        column.extend(c.point(v).unwrap());
    }
    let c = BSpline::new(s.knots(Direction::U).clone(), column, d, 3).unwrap();
    let mut want = vec![0.0; 3 * d];
    c.derivatives_into(&[u], 2, &mut want, Extrapolate::No)
        .unwrap();
    let mut got = vec![0.0; 9 * d];
    s.derivatives_at_into(&[u, v], 2, &mut got).unwrap();
    for k in 0..3 {
        for c in 0..d {
            let (x, y) = (got[(k * 3) * d + c], want[k * d + c]);
            assert!(
                (x - y).abs() < 1e-12 * (1.0 + y.abs()),
                "k = {k}: {x} vs {y}"
            );
        }
    }
}

#[test]
fn a_rational_patch_is_the_projection_of_its_weighted_net() {
    // The quarter cylinder x^2 + y^2 = 1 over z in [0, 1]: a quadratic arc in u
    // (weights 1, sqrt(2)/2, 1), a line in v.
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let ku = KnotVector::new(vec![0., 0., 0., 1., 1., 1.]).unwrap();
    let kv = KnotVector::new(vec![0., 0., 1., 1.]).unwrap();
    let pts = [
        1., 0., 0., 1., 0., 1., 1., 1., 0., 1., 1., 1., 0., 1., 0., 0., 1., 1.,
    ];
    let net = Net::new(pts.to_vec(), 3, 2, 3).unwrap();
    let s = Surface::rational(ku, kv, net, vec![1., 1., h, h, 1., 1.], 2, 1).unwrap();
    let us: Vec<f64> = (0..=20).map(|i| i as f64 / 20.0).collect();
    let mut out = vec![0.0; us.len() * us.len() * 3 * 4];
    s.derivatives_grid_into(&us, &us, 1, &mut out).unwrap();
    for (j, cell) in out.chunks(12).enumerate() {
        let (x, y, z) = (cell[0], cell[1], cell[2]);
        assert!((x * x + y * y - 1.0).abs() < 1e-15, "point {j}");
        assert!((z - us[j % us.len()]).abs() < 1e-15);
        // S_u is tangent to the circle: S . S_u = 0 in the plane; S_v = (0, 0, 1).
        assert!((x * cell[6] + y * cell[7]).abs() < 1e-14);
        assert!(cell[3].abs() + cell[4].abs() + (cell[5] - 1.0).abs() < 1e-15);
    }
}

#[test]
fn closed_directions_wrap_and_bad_input_names_its_direction() {
    let kv = KnotVector::closed(4, 2).unwrap();
    let ku = KnotVector::new(vec![0., 0., 1., 1.]).unwrap();
    let mut pts = Vec::new();
    for i in 0..2 {
        let row: Vec<f64> = (0..4).map(|j| (i * 4 + j) as f64).collect();
        let mut wrapped = row[2..].to_vec();
        wrapped.extend(&row);
        pts.extend(wrapped);
    }
    let net = Net::new(pts, 2, 6, 1).unwrap();
    let s = Surface::new(ku, kv, net, 1, 2).unwrap();
    let closed = s.clone().closed_in(Direction::V).unwrap();
    assert_eq!(
        closed.point(0.5, 0.5).unwrap(),
        closed.point(0.5, 4.5).unwrap()
    );
    let e = s.point(0.5, 4.5).unwrap_err();
    assert_eq!((e.argument(), e.rule()), ("v", "in_domain"));
    let e = s.closed_in(Direction::U).unwrap_err();
    assert_eq!(e.argument(), "control_net");
    let net = Net::new(vec![0.0; 12], 2, 2, 3).unwrap();
    let k = KnotVector::new(vec![0., 0., 1., 1.]).unwrap();
    let long = KnotVector::new(vec![0., 0., 0.5, 1., 1.]).unwrap();
    let e = Surface::new(k.clone(), long, net.clone(), 1, 1).unwrap_err();
    assert_eq!((e.argument(), e.rule()), ("knots_v", "knot_count"));
    let e = Surface::new(k.clone(), k.clone(), net.clone(), 2, 1).unwrap_err();
    assert_eq!(e.argument(), "degree_u");
    let e = Surface::rational(k.clone(), k, net, vec![1.0; 3], 1, 1).unwrap_err();
    assert_eq!(
        (e.argument(), e.rule()),
        ("weights", "one_per_control_point")
    );
}
