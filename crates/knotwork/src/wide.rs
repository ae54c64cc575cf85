//! Floating point with an unbounded exponent, for the results that overflow `f64`.
//!
//! A [`Wide`] is `m 2^e` with an `f64` mantissa `1 <= |m| < 2` (or `0`) and an `i64`
//! exponent: each operation rounds its mantissa as `f64` arithmetic rounds (53 bits,
//! to nearest), and no intermediate ever overflows or underflows. A kernel run on
//! `Wide` instead of `f64` (the kernels are generic over [`Real`]) gives what the same
//! kernel would give with an unlimited exponent range, within its documented bound;
//! [`Wide::to_f64`] then rounds that to `f64`, `±inf` beyond `f64::MAX` with the sign of
//! the exact value, so that a finite, mathematically defined result that overflows is
//! `±inf`, never `inf - inf = NaN` (docs/accuracy.md, "Overflow").
//!
//! The evaluation kernels run in `f64` and fall back to their `Wide` form, per point,
//! only where the `f64` result is not finite: the same answer on every kernel path,
//! since every path falls back to the same computation.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The arithmetic a kernel needs, for `f64` (the fast path) and [`Wide`] (overflow).
pub(crate) trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The value of a finite `f64`.
    fn of(x: f64) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn of(x: f64) -> f64 {
        x
    }
}

/// `m 2^e`, `1 <= |m| < 2` or `m = 0` (then `e = 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Wide {
    m: f64,
    e: i64,
}

/// `2^k` for `-1022 <= k <= 1023` (a normal `f64`, built from its bits).
#[inline]
fn pow2(k: i64) -> f64 {
    debug_assert!((-1022..=1023).contains(&k));
    f64::from_bits(((k + 1023) as u64) << 52)
}

impl Wide {
    /// `x 2^e` normalised, for a finite `x`.
    fn scaled(x: f64, e: i64) -> Wide {
        if x == 0.0 {
            return Wide { m: 0.0, e: 0 };
        }
        if !x.is_finite() {
            // Only a division by zero makes one (no kernel divides by zero): kept as
            // it is, so that it comes out as it would in f64, never as a wrong number.
            return Wide { m: x, e: 0 };
        }
        // Subnormals: lift them into the normal range first (exact).
        let (x, e) = if x.abs() < f64::MIN_POSITIVE {
            (x * pow2(64), e - 64)
        } else {
            (x, e)
        };
        let bits = x.to_bits();
        let exp = ((bits >> 52) & 0x7ff) as i64 - 1023;
        // The mantissa with the exponent field of 2^0: exact.
        let m = f64::from_bits((bits & !(0x7ff << 52)) | (1023 << 52));
        Wide { m, e: e + exp }
    }

    /// The nearest `f64` (`±inf` above `f64::MAX`, `±0` or a subnormal below the
    /// smallest normal; the subnormal range is rounded twice, which only its last bit
    /// can notice).
    pub(crate) fn to_f64(self) -> f64 {
        if self.m == 0.0 {
            0.0
        } else if self.e > 1023 {
            f64::INFINITY.copysign(self.m)
        } else if self.e >= -1022 {
            self.m * pow2(self.e)
        } else if self.e >= -1022 - 60 {
            self.m * pow2(self.e + 64) * pow2(-64)
        } else {
            0.0f64.copysign(self.m)
        }
    }
}

impl Real for Wide {
    #[inline]
    fn of(x: f64) -> Wide {
        Wide::scaled(x, 0)
    }
}

impl Neg for Wide {
    type Output = Wide;
    fn neg(self) -> Wide {
        Wide {
            m: -self.m,
            e: self.e,
        }
    }
}

impl Add for Wide {
    type Output = Wide;
    fn add(self, other: Wide) -> Wide {
        let (big, small) = if self.m == 0.0 {
            return other;
        } else if other.m == 0.0 {
            return self;
        } else if self.e >= other.e {
            (self, other)
        } else {
            (other, self)
        };
        // Below 2^-60 of the larger term, the smaller one only decides a rounding that
        // `f64` arithmetic would decide the same way (both sit far below half an ulp).
        let shift = big.e - small.e;
        let m = if shift > 60 {
            big.m
        } else {
            big.m + small.m * pow2(-shift)
        };
        Wide::scaled(m, big.e)
    }
}

impl Sub for Wide {
    type Output = Wide;
    fn sub(self, other: Wide) -> Wide {
        self + -other
    }
}

impl Mul for Wide {
    type Output = Wide;
    fn mul(self, other: Wide) -> Wide {
        Wide::scaled(self.m * other.m, self.e + other.e)
    }
}

impl Div for Wide {
    type Output = Wide;
    /// `self / other` for `other != 0` (the kernels divide only by knot differences
    /// that cover a non-empty span, and by positive weights).
    fn div(self, other: Wide) -> Wide {
        Wide::scaled(self.m / other.m, self.e - other.e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ordinary_arithmetic_gives_the_f64_bits() {
        let xs = [
            1.0,
            -3.5,
            0.1,
            1e-300,
            7e-310,
            5e-324,
            1e300,
            -2.0f64.powi(-1022),
            0.0,
        ];
        for &a in &xs {
            assert_eq!(Wide::of(a).to_f64(), a);
            for &b in &xs {
                let (wa, wb) = (Wide::of(a), Wide::of(b));
                for (w, f) in [(wa * wb, a * b), (wa + wb, a + b), (wa - wb, a - b)] {
                    if f.is_finite() && f.abs() >= f64::MIN_POSITIVE {
                        assert_eq!(w.to_f64(), f, "{a} {b}");
                    }
                }
                if b != 0.0 && (a / b).is_finite() && (a / b).abs() >= f64::MIN_POSITIVE {
                    assert_eq!((wa / wb).to_f64(), a / b, "{a} / {b}");
                }
            }
        }
    }

    #[test]
    fn overflow_keeps_its_sign_and_cancels_exactly() {
        let big = Wide::of(1e300);
        let sq = big * big; // 1e600
        assert_eq!(sq.to_f64(), f64::INFINITY);
        assert_eq!((-sq).to_f64(), f64::NEG_INFINITY);
        // (1e600 + 1e300) - 1e600 = 1e300 where f64 gives inf - inf = NaN.
        assert_eq!(((sq + big) - sq).to_f64(), 0.0); // 1e300 is below 1e600's ulp
        assert_eq!(((sq - sq) + big).to_f64(), 1e300);
        assert_eq!((sq / big).to_f64(), 1e300);
        // 1e-200^2 underflows to 0; its reciprocal squared overflows to inf.
        let tiny = Wide::of(1e-200);
        assert_eq!((tiny * tiny).to_f64(), 0.0);
        assert_eq!((Wide::of(1.0) / (tiny * tiny)).to_f64(), f64::INFINITY);
        assert_eq!((Wide::of(6.0) / (tiny * tiny) * tiny * tiny).to_f64(), 6.0);
    }
}
