//! A fuzz driver for the core's public entry points, on stable Rust (no cargo-fuzz, no
//! new dependency): seeded generated inputs, every call under `catch_unwind` and a
//! watchdog, a JSON summary at the end.
//!
//! ```text
//! cargo run --release -p knotwork --example fuzz -- --seconds 60 --seed 1
//! cargo run --release -p knotwork --example fuzz -- --replay refine 1234567   # one call
//! cargo run --release -p knotwork --example fuzz -- --seconds 60 --fail-on panic,hang
//! cargo run --release -p knotwork --example fuzz -- --seconds 300 --entry intersect
//! ```
//!
//! The exit status is 1 when a finding of a kind named by `--fail-on` (default: all
//! three, `panic,hang,nan`) occurred, else 0; the summary lists every finding.
//!
//! Findings: a panic, a call that runs past `--limit` seconds (default 5; a hang), or
//! an accepted call (`Ok`) whose result holds a NaN (valid input never gives NaN;
//! input with NaN must be refused). Typed errors are not findings: refusing is right.
//! Each finding carries the entry point and the call's seed, which `--replay` reruns.
//!
//! # The generators (the Python hypothesis fuzz in tests/test_fuzz_api.py mirrors them)
//!
//! Every call draws its inputs from a SplitMix64 stream seeded by the call's seed.
//! - **Floats** (coordinates, parameters, weights): 85 % ordinary, uniform in
//!   `[-10, 10]`; 15 % hostile, one of NaN, +inf, -inf, 1e300, -1e300, 1e-300,
//!   5e-324 (denormal), 0, -0, f64::MAX, f64::MIN_POSITIVE, 1e154 (squares overflow).
//!   A parameter is drawn in the curve's domain 70 % of the time (ends included),
//!   else as a hostile or out-of-domain float.
//! - **Tolerances**: 75 % `10^U(-12, 0)`; 25 % one of 0, -1, NaN, inf, 1e-300, 1e-20,
//!   1e300, 5e-324.
//! - **Sizes and counts** (degrees, times, n, orders): 85 % small (`0 ..= 12`), 15 % one
//!   of 0, 1, 1e5, 1e6, 3e9, 2^32, 2^62, usize::MAX (3e9 and above exceed every size
//!   limit and must be refused at once).
//! - **Knots**: the notes' clamped / unclamped / closed integer knots, or random sorted
//!   values with repeated knots (multiplicity up to `degree + 1`), with a 15 % chance of
//!   a hostile scale: spacing 1e-200, magnitudes 1e300, or both ends 1e-300 apart.
//! - **Curves**: Bezier (degree 0-8), B-spline clamped / unclamped / closed / on random
//!   knots (degree 0-6, dimension 1-3, 2-D most often), NURBS (random positive weights,
//!   15 % hostile weights 1e-300 / 1e300), control points from the float generator with
//!   a 15 % chance of one global scale of 1e300 or 1e-300.

use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::thread;
use std::time::{Duration, Instant};

use knotwork::fit::{self, LeastSquares, Parameters, Parametrization, Penalty, Smoothing};
use knotwork::geometry::CurveGeometry;
use knotwork::nurbs::Nurbs;
use knotwork::{BSpline, Bezier, Breaks, Extrapolate, KnotDomain, KnotVector, ParamRange, Weights};

/// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): a seeded, splittable stream.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
}

const HOSTILE_FLOATS: [f64; 12] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    -1e300,
    1e-300,
    5e-324,
    0.0,
    -0.0,
    f64::MAX,
    f64::MIN_POSITIVE,
    1e154,
];
const HOSTILE_TOLS: [f64; 8] = [
    0.0,
    -1.0,
    f64::NAN,
    f64::INFINITY,
    1e-300,
    1e-20,
    1e300,
    5e-324,
];
const HOSTILE_SIZES: [usize; 8] = [
    0,
    1,
    100_000,
    1_000_000,
    3_000_000_000,
    1 << 32,
    1 << 62,
    usize::MAX,
];

/// Prints a generated input when `FUZZ_SHOW` is set (for `--replay`).
fn show(x: &dyn std::fmt::Debug) {
    if std::env::var_os("FUZZ_SHOW").is_some() {
        eprintln!("{x:?}");
    }
}

/// The generators of the module docs.
struct Gen(Rng);

impl Gen {
    fn float(&mut self) -> f64 {
        if self.0.chance(0.15) {
            self.0.pick(&HOSTILE_FLOATS)
        } else {
            20.0 * self.0.unit() - 10.0
        }
    }
    fn floats(&mut self, n: usize) -> Vec<f64> {
        let scale = if self.0.chance(0.15) {
            self.0.pick(&[1e300, 1e-300])
        } else {
            1.0
        };
        (0..n).map(|_| self.float() * scale).collect()
    }
    fn tol(&mut self) -> f64 {
        if self.0.chance(0.25) {
            self.0.pick(&HOSTILE_TOLS)
        } else {
            10f64.powf(-12.0 * self.0.unit())
        }
    }
    fn size(&mut self) -> usize {
        if self.0.chance(0.15) {
            self.0.pick(&HOSTILE_SIZES)
        } else {
            self.0.below(13)
        }
    }
    /// A parameter in `[a, b]` mostly, else hostile or outside.
    fn param(&mut self, (a, b): (f64, f64)) -> f64 {
        if self.0.chance(0.7) {
            match self.0.below(6) {
                0 => a,
                1 => b,
                _ => a + (b - a) * self.0.unit(),
            }
        } else if self.0.chance(0.5) {
            self.float()
        } else {
            b + (b - a) * self.0.unit()
        }
    }
    fn params(&mut self, domain: (f64, f64)) -> Vec<f64> {
        let n = 1 + self.0.below(8);
        (0..n).map(|_| self.param(domain)).collect()
    }
    fn knots(&mut self, n_control: usize, degree: usize) -> Vec<f64> {
        let len = n_control + degree + 1;
        let (spacing, offset) = if self.0.chance(0.15) {
            self.0
                .pick(&[(1e-200, 0.0), (1e300, 0.0), (1e-300, 1.0), (1.0, 1e300)])
        } else {
            (1.0, 0.0)
        };
        let mut t = Vec::with_capacity(len);
        let mut x = 0.0;
        while t.len() < len {
            let top = if self.0.chance(0.3) { degree + 1 } else { 1 };
            let mult = 1 + self.0.below(top);
            for _ in 0..mult.min(len - t.len()) {
                t.push(offset + spacing * x);
            }
            x += 0.1 + self.0.unit();
        }
        t
    }
    fn bezier(&mut self) -> Option<Bezier> {
        let dim = self.0.pick(&[1, 2, 2, 2, 3]);
        let n = 1 + self.0.below(9);
        let c = Bezier::new(self.floats(n * dim), dim).ok();
        show(&c);
        c
    }
    fn bspline(&mut self) -> Option<BSpline> {
        let c = self.bspline_raw();
        show(&c);
        c
    }
    fn bspline_raw(&mut self) -> Option<BSpline> {
        let dim = self.0.pick(&[1, 2, 2, 2, 3]);
        let p = self.0.below(7);
        let n = p + 1 + self.0.below(10);
        let pts = self.floats(n * dim);
        match self.0.below(4) {
            0 => BSpline::clamped(pts, dim, p, KnotDomain::Standard).ok(),
            1 => BSpline::unclamped(pts, dim, p, KnotDomain::Standard).ok(),
            2 => BSpline::closed(pts, dim, p).ok(),
            _ => {
                let t = self.knots(n, p);
                BSpline::new(KnotVector::new(t).ok()?, pts, dim, p).ok()
            }
        }
    }
    fn nurbs(&mut self) -> Option<Nurbs> {
        let c = self.bspline()?;
        let n = c.n_control();
        let w: Vec<f64> = (0..n)
            .map(|_| {
                if self.0.chance(0.15) {
                    self.0.pick(&[1e-300, 1e300, 0.0, -1.0])
                } else {
                    0.2 + 3.0 * self.0.unit()
                }
            })
            .collect();
        if c.is_periodic() {
            return None;
        }
        Nurbs::from_bspline(&c, Weights::Given(w)).ok()
    }
}

/// What one call returned: the floats of an accepted result (checked for NaN), or
/// nothing for a refusal.
type Outcome = Option<Vec<f64>>;

fn ok<T>(r: knotwork::Result<T>, f: impl FnOnce(T) -> Vec<f64>) -> Outcome {
    r.ok().map(f)
}

fn bs(c: BSpline) -> Vec<f64> {
    let mut v = c.control_points().to_vec();
    v.extend_from_slice(c.knots().values());
    v
}

fn nu(c: Nurbs) -> Vec<f64> {
    let mut v = c.control_points().to_vec();
    v.extend_from_slice(c.weights());
    v.extend_from_slice(c.knots().values());
    v
}

/// The evaluation of `c` at generated parameters (its points and first derivatives).
fn eval_bspline(c: &BSpline, g: &mut Gen) -> Outcome {
    let us = g.params(c.domain());
    let order = g.0.below(4);
    let mut out = vec![0.0; (order + 1) * us.len() * c.dim()];
    let extrapolate = g.0.chance(0.3);
    if std::env::var_os("FUZZ_SHOW").is_some() {
        eprintln!("us {us:?} order {order} extrapolate {extrapolate}");
    }
    ok(
        c.derivatives_into(&us, order, &mut out, extrapolate.into()),
        |_| out,
    )
}

type Entry = fn(&mut Gen) -> Outcome;

/// The entry points, by name.
fn entries() -> Vec<(&'static str, Entry)> {
    vec![
        ("knot_vector", |g| {
            let (n, p) = (g.size(), g.size());
            let kv = match g.0.below(4) {
                0 => KnotVector::clamped(n, p),
                1 => KnotVector::unclamped(n, p),
                2 => KnotVector::closed(n, p),
                _ => KnotVector::new(g.floats(n.min(64))),
            };
            ok(kv, |k| k.values().to_vec())
        }),
        ("bspline_eval", |g| eval_bspline(&g.bspline()?, g)),
        ("bezier_eval", |g| {
            let b = g.bezier()?;
            let us = g.params((0.0, 1.0));
            let mut out = vec![0.0; us.len() * b.dim()];
            let ex = g.0.chance(0.3);
            show(&(&us, ex));
            ok(b.evaluate_into(&us, &mut out, ex.into()), |_| out)
        }),
        ("nurbs_eval", |g| {
            let c = g.nurbs()?;
            let us = g.params(c.domain());
            let order = g.0.below(3);
            let mut out = vec![0.0; (order + 1) * us.len() * c.dim()];
            ok(
                c.derivatives_into(&us, order, &mut out, Extrapolate::No),
                |_| out,
            )
        }),
        ("basis_dense", |g| {
            let p = g.0.below(6);
            let n = p + 1 + g.0.below(6);
            let kv = KnotVector::new(g.knots(n, p)).ok()?;
            let (a, b) = (kv.values()[0], kv.values()[kv.len() - 1]);
            let us = g.params((a, b));
            let order = g.size().min(1 << 20);
            show(&(&kv, p, &us, order));
            let mut out = vec![0.0; (order.min(8) + 1) * us.len() * n];
            ok(
                knotwork::basis::dense_derivatives_into(&kv, p, &us, order.min(8), &mut out),
                |_| out,
            )
        }),
        ("insert_knot", |g| {
            let c = g.bspline()?;
            let u = g.param(c.domain());
            ok(c.insert_knot(u, g.size()), bs)
        }),
        ("refine", |g| {
            let c = g.bspline()?;
            let mut x = g.params(c.domain());
            if g.0.chance(0.8) {
                x.sort_by(f64::total_cmp);
            }
            ok(c.refine(&x), bs)
        }),
        ("remove_knot", |g| {
            let c = g.bspline()?;
            let t = c.knots().values();
            let u = t[g.0.below(t.len())];
            ok(c.remove_knot(u, g.size(), g.tol()), |r| bs(r.curve))
        }),
        ("simplify", |g| {
            let c = g.bspline()?;
            ok(c.simplify(g.tol()), |r| bs(r.curve))
        }),
        ("to_from_beziers", |g| {
            let c = g.bspline()?;
            let segs = c.to_beziers().ok()?;
            let beziers: Vec<Bezier> = segs.into_iter().map(|s| s.curve).collect();
            ok(
                BSpline::from_beziers(&beziers, Breaks::Uniform, g.tol()),
                bs,
            )
        }),
        ("elevate", |g| {
            let times = g.size();
            if std::env::var_os("FUZZ_SHOW").is_some() {
                eprintln!("times {times}");
            }
            match g.0.below(3) {
                0 => ok(g.bspline()?.elevate(times), bs),
                1 => ok(g.nurbs()?.elevate(times), nu),
                _ => ok(g.bezier()?.elevate(times), |b| b.control_points().to_vec()),
            }
        }),
        ("reduce", |g| {
            let tol = g.tol();
            match g.0.below(3) {
                0 => ok(g.bspline()?.reduce(tol), |r| bs(r.curve)),
                1 => ok(g.nurbs()?.reduce(tol), |r| nu(r.curve)),
                _ => ok(g.bezier()?.reduce(tol), |(b, e)| {
                    let mut v = b.control_points().to_vec();
                    v.push(e);
                    v
                }),
            }
        }),
        ("edit", |g| {
            let c = g.bspline()?;
            let d = c.domain();
            match g.0.below(6) {
                0 => ok(c.split(g.param(d)), |(l, r)| [bs(l), bs(r)].concat()),
                1 => ok(c.subcurve(g.param(d), g.param(d)), bs),
                2 => ok(c.reversed(), bs),
                3 => ok(c.reparametrized(g.float(), g.float()), bs),
                4 => {
                    let o = c.clone();
                    ok(c.join(&o, g.tol()), bs)
                }
                _ => {
                    let m = g.floats(c.dim() * c.dim());
                    let off = g.floats(c.dim());
                    ok(c.transformed(&m, c.dim(), &off), bs)
                }
            }
        }),
        ("nurbs_ops", |g| {
            let c = g.nurbs()?;
            let d = c.domain();
            match g.0.below(5) {
                0 => ok(c.reversed(), nu),
                1 => ok(c.split(g.param(d)), |(l, r)| [nu(l), nu(r)].concat()),
                2 => ok(c.to_beziers(), |s| {
                    s.iter()
                        .flat_map(|b| b.curve.control_points().to_vec())
                        .collect()
                }),
                3 => ok(c.simplify(g.tol()), |r| nu(r.curve)),
                _ => ok(c.insert_knot(g.param(d), g.size()), nu),
            }
        }),
        ("length", |g| {
            let c = g.bspline()?;
            ok(c.length(ParamRange::Domain, g.tol()), |l| {
                vec![l.value, l.error]
            })
        }),
        ("sample_equal_length", |g| {
            let c = g.bspline()?;
            // Up to 1e4 samples (linear work); huge counts must be refused at once.
            let n = match g.size() {
                n if n <= 10_000 || n > 1 << 31 => n,
                _ => 1000,
            };
            ok(c.sample_equal_length(n, g.tol()), |u| u)
        }),
        ("closest_point", |g| {
            let c = g.bspline()?;
            let k = 1 + g.0.below(4);
            let q = g.floats(c.dim() * k);
            if std::env::var_os("FUZZ_SHOW").is_some() {
                eprintln!("queries {q:?}");
            }
            ok(c.closest_points(&q, g.tol()), |r| {
                [r.u, r.points, r.distance].concat()
            })
        }),
        ("bounding_box", |g| {
            if g.0.chance(0.3) {
                return ok(g.nurbs()?.bounding_box(), |(a, b)| [a, b].concat());
            }
            ok(g.bspline()?.bounding_box(), |(a, b)| [a, b].concat())
        }),
        ("flatten", |g| {
            let c = g.bspline()?;
            // Ordinary tolerances from 1e-8 (the output grows as tol^-1/2: 1e-12 gives
            // 1e7 points, seconds of honest linear work, not a hang); hostile ones as drawn.
            let tol = g.tol();
            let tol = if tol.is_nan() || HOSTILE_TOLS.contains(&tol) {
                tol
            } else {
                tol.max(1e-8)
            };
            ok(c.flatten(tol), |p| [p.points, p.u].concat())
        }),
        ("curvature", |g| {
            let c = g.bspline()?;
            let us = g.params(c.domain());
            ok(c.curvature(&us), |k| k)
        }),
        ("intersect", |g| {
            let (a, b) = (g.bspline()?, g.bspline()?);
            let tol = g.tol();
            let pts = |v: Vec<knotwork::geometry::CurveIntersection>| {
                v.into_iter()
                    .flat_map(|h| [vec![h.u, h.v], h.point].concat())
                    .collect()
            };
            match g.0.below(3) {
                0 => ok(a.intersect(&b, tol), pts),
                1 => ok(a.self_intersections(tol), pts),
                _ => {
                    let (p, d) = (g.floats(2), g.floats(2));
                    ok(a.intersect_line(&p, &d, tol), |v| {
                        v.into_iter()
                            .flat_map(|h| [vec![h.u, h.t], h.point].concat())
                            .collect()
                    })
                }
            }
        }),
        ("fit", |g| {
            let dim = g.0.pick(&[1, 2, 3]);
            let m = 2 + g.0.below(30);
            let pts = g.floats(m * dim);
            let p = g.0.below(6);
            let method = g.0.pick(&[
                Parametrization::Chord,
                Parametrization::Centripetal,
                Parametrization::Uniform,
            ]);
            let parameters = Parameters::Method(method);
            match g.0.below(4) {
                0 => ok(
                    fit::interpolate(
                        &pts,
                        dim,
                        p,
                        &fit::Interpolation {
                            parameters,
                            ..Default::default()
                        },
                    ),
                    bs,
                ),
                1 => ok(
                    fit::least_squares(
                        &pts,
                        dim,
                        g.size(),
                        p,
                        &LeastSquares {
                            parameters,
                            ..Default::default()
                        },
                    ),
                    bs,
                ),
                2 => {
                    let penalty = if g.0.chance(0.5) {
                        Penalty::SecondDerivative
                    } else {
                        Penalty::Difference(1 + g.0.below(3))
                    };
                    let lam = if g.0.chance(0.5) {
                        None
                    } else {
                        Some(g.0.pick(&[0.0, 1e-12, 1.0, 1e12, f64::NAN, -1.0]))
                    };
                    ok(
                        fit::smooth(
                            &pts,
                            dim,
                            p,
                            &Smoothing {
                                parameters,
                                penalty,
                                lam,
                                ..Default::default()
                            },
                        ),
                        |s| [bs(s.curve), vec![s.lam, s.rss, s.dof]].concat(),
                    )
                }
                _ => ok(
                    fit::fit_tolerance(&pts, dim, g.tol(), p, &parameters),
                    |f| bs(f.curve),
                ),
            }
        }),
    ]
}

/// One finding, reproducible with `--replay name seed`.
struct Finding {
    entry: &'static str,
    seed: u64,
    kind: &'static str,
    message: String,
}

fn run_one(entry: Entry, seed: u64) -> std::result::Result<Outcome, String> {
    catch_unwind(AssertUnwindSafe(|| entry(&mut Gen(Rng(seed))))).map_err(|e| {
        e.downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| e.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "panic".into())
    })
}

fn classify(
    entry: &'static str,
    seed: u64,
    r: std::result::Result<Outcome, String>,
) -> Option<Finding> {
    match r {
        Err(message) => Some(Finding {
            entry,
            seed,
            kind: "panic",
            message,
        }),
        Ok(Some(v)) if v.iter().any(|x| x.is_nan()) => Some(Finding {
            entry,
            seed,
            kind: "nan",
            message: "an accepted call returned NaN".into(),
        }),
        Ok(_) => None,
    }
}

struct Args {
    fail_on: Vec<String>,
    seconds: f64,
    seed: u64,
    limit: f64,
    replay: Option<(String, u64)>,
    /// The entry points to run (`--entry a,b`); empty: all of them.
    only: Vec<String>,
}

fn args() -> Args {
    let mut a = Args {
        fail_on: vec!["panic".into(), "hang".into(), "nan".into()],
        seconds: 60.0,
        seed: 1,
        limit: 5.0,
        replay: None,
        only: Vec::new(),
    };
    let v: Vec<String> = std::env::args().skip(1).collect();
    let mut i = 0;
    while i < v.len() {
        let next = |i: usize| v.get(i + 1).cloned().unwrap_or_default();
        match v[i].as_str() {
            "--seconds" => a.seconds = next(i).parse().expect("--seconds N"),
            "--seed" => a.seed = next(i).parse().expect("--seed N"),
            "--limit" => a.limit = next(i).parse().expect("--limit SECONDS"),
            "--fail-on" => a.fail_on = next(i).split(',').map(String::from).collect(),
            "--entry" => a.only = next(i).split(',').map(String::from).collect(),
            "--replay" => {
                a.replay = Some((
                    next(i),
                    v.get(i + 2)
                        .and_then(|s| s.parse().ok())
                        .expect("--replay NAME SEED"),
                ));
                i += 1;
            }
            other => panic!(
                "unknown argument {other}: --seconds N --seed N --limit S --fail-on KINDS \
                 --entry NAMES --replay NAME SEED"
            ),
        }
        i += 2;
    }
    a
}

/// What the worker is doing: `(entry index, seed, started)`.
type Current = Arc<Mutex<Option<(usize, u64, Instant)>>>;

fn main() {
    let a = args();
    std::panic::set_hook(Box::new(|_| {}));
    let mut table = entries();
    if !a.only.is_empty() {
        table.retain(|(n, _)| a.only.iter().any(|o| o == n));
        assert!(!table.is_empty(), "--entry names no entry point");
    }
    if let Some((name, seed)) = a.replay {
        let (n, e) = table
            .iter()
            .find(|(n, _)| *n == name)
            .expect("no such entry point");
        let r = run_one(*e, seed);
        if std::env::var_os("FUZZ_SHOW").is_some() {
            eprintln!("outcome {r:?}");
        }
        match classify(n, seed, r) {
            Some(f) => println!(
                "{{\"entry\": \"{n}\", \"seed\": {seed}, \"finding\": \"{}\", \"message\": {:?}}}",
                f.kind, f.message
            ),
            None => println!("{{\"entry\": \"{n}\", \"seed\": {seed}, \"finding\": null}}"),
        }
        return;
    }
    let start = Instant::now();
    let budget = Duration::from_secs_f64(a.seconds);
    let limit = Duration::from_secs_f64(a.limit);
    let mut counts: BTreeMap<&'static str, (u64, u64)> = BTreeMap::new();
    let mut findings: Vec<Finding> = Vec::new();
    let mut stream = Rng(a.seed);
    let mut hung = 0;
    // Workers run calls until told to stop; a hung worker is abandoned (Rust cannot
    // kill a thread) and a fresh one takes over, at most 3 times.
    'workers: while start.elapsed() < budget && hung < 3 {
        let current: Current = Arc::new(Mutex::new(None));
        let (tx, rx) = mpsc::channel::<(usize, u64)>();
        let (done_tx, done_rx) =
            mpsc::channel::<(usize, u64, std::result::Result<Outcome, String>)>();
        let cur = current.clone();
        let entries_w = table.clone();
        thread::spawn(move || {
            for (i, seed) in rx {
                *cur.lock().unwrap() = Some((i, seed, Instant::now()));
                let r = run_one(entries_w[i].1, seed);
                *cur.lock().unwrap() = None;
                if done_tx.send((i, seed, r)).is_err() {
                    return;
                }
            }
        });
        loop {
            if start.elapsed() >= budget {
                break 'workers;
            }
            let i = stream.below(table.len());
            let seed = stream.next();
            tx.send((i, seed)).expect("worker alive");
            loop {
                match done_rx.recv_timeout(Duration::from_millis(50)) {
                    Ok((i, seed, r)) => {
                        let name = table[i].0;
                        let c = counts.entry(name).or_default();
                        c.0 += 1;
                        if let Some(f) = classify(name, seed, r) {
                            c.1 += 1;
                            findings.push(f);
                        }
                        break;
                    }
                    Err(_) => {
                        let now = *current.lock().unwrap();
                        if let Some((i, seed, t0)) = now {
                            if t0.elapsed() > limit {
                                let name = table[i].0;
                                let c = counts.entry(name).or_default();
                                c.0 += 1;
                                c.1 += 1;
                                findings.push(Finding {
                                    entry: name,
                                    seed,
                                    kind: "hang",
                                    message: format!("no answer within {} s", a.limit),
                                });
                                hung += 1;
                                continue 'workers;
                            }
                        }
                    }
                }
            }
        }
    }
    print_summary(
        &a,
        start.elapsed().as_secs_f64(),
        &table,
        &counts,
        &findings,
    );
    // Abandoned workers may still spin: end the process.
    let failing = findings
        .iter()
        .any(|f| a.fail_on.iter().any(|k| k == f.kind));
    std::process::exit(if failing { 1 } else { 0 });
}

fn print_summary(
    a: &Args,
    elapsed: f64,
    table: &[(&'static str, Entry)],
    counts: &BTreeMap<&'static str, (u64, u64)>,
    findings: &[Finding],
) {
    let executions: u64 = counts.values().map(|c| c.0).sum();
    let mut out = String::new();
    out.push_str(&format!(
        "{{\n  \"seed\": {},\n  \"seconds\": {:.1},\n  \"executions\": {executions},\n  \"findings\": {},\n  \"entry_points\": {{\n",
        a.seed,
        elapsed,
        findings.len()
    ));
    let rows: Vec<String> = table
        .iter()
        .map(|(n, _)| {
            let (e, f) = counts.get(n).copied().unwrap_or((0, 0));
            format!("    \"{n}\": {{\"executions\": {e}, \"findings\": {f}}}")
        })
        .collect();
    out.push_str(&rows.join(",\n"));
    out.push_str("\n  },\n  \"reproduce\": [\n");
    let rows: Vec<String> = findings
        .iter()
        .take(50)
        .map(|f| {
            format!(
                "    {{\"entry\": \"{}\", \"seed\": {}, \"kind\": \"{}\", \"message\": {:?}, \"command\": \"cargo run --release -p knotwork --example fuzz -- --replay {} {}\"}}",
                f.entry, f.seed, f.kind, f.message, f.entry, f.seed
            )
        })
        .collect();
    out.push_str(&rows.join(",\n"));
    out.push_str("\n  ]\n}");
    println!("{out}");
}
