//! Which evaluation kernel runs: the library's choice, or one forced for the tests.
//!
//! The library picks a kernel by the curve and the parameter alone, never by the size
//! or order of a batch (one parameter, one answer): see `docs/accuracy.md`. So that
//! the tests can hold every kernel to the references on any machine, whatever its CPU,
//! each can be forced: the environment variable `KNOTWORK_KERNEL` (read once, at first
//! use) or [`set`] names one of
//!
//! - `auto`: the library's choice (the default);
//! - `power`: every B-spline span in its power form about the span's midpoint;
//! - `bernstein`: every B-spline span in its scaled Bernstein form;
//! - `deboor`: de Boor's algorithm for every parameter;
//!
//! optionally followed by `,portable` (or `KNOTWORK_PORTABLE=1`), which turns off the
//! AVX2 compilations of the lane kernels. A forced kernel applies to B-splines (and so
//! to NURBS through their homogeneous curve); Bezier curves have one kernel only (de
//! Casteljau), whose lanes the portable switch still governs.
//!
//! This is a test-only switch: it exists so that the portable path and the kernels the
//! library does not pick for a degree are proven too. It changes no result's accuracy
//! guarantee (each kernel meets its own documented bound), only which kernel runs.

use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::OnceLock;

/// An evaluation kernel of B-spline curves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kernel {
    /// The library's choice by degree and by whether `u` lies in the domain.
    Auto,
    /// Each span's power form about its midpoint (Horner).
    Power,
    /// Each span's scaled Bernstein form (Schumaker & Volk's Horner).
    Bernstein,
    /// De Boor's algorithm (The NURBS Book, eq. (5.8)).
    DeBoor,
}

impl Kernel {
    fn code(self) -> u8 {
        match self {
            Kernel::Auto => 0,
            Kernel::Power => 1,
            Kernel::Bernstein => 2,
            Kernel::DeBoor => 3,
        }
    }

    fn from_code(code: u8) -> Kernel {
        match code {
            1 => Kernel::Power,
            2 => Kernel::Bernstein,
            3 => Kernel::DeBoor,
            _ => Kernel::Auto,
        }
    }

    /// The kernel a name (as in `KNOTWORK_KERNEL`) stands for.
    pub fn from_name(name: &str) -> Option<Kernel> {
        match name.trim().to_ascii_lowercase().as_str() {
            "auto" | "" => Some(Kernel::Auto),
            "power" => Some(Kernel::Power),
            "bernstein" => Some(Kernel::Bernstein),
            "deboor" | "de_boor" | "basis" => Some(Kernel::DeBoor),
            _ => None,
        }
    }

    /// The kernel's name.
    pub fn name(self) -> &'static str {
        match self {
            Kernel::Auto => "auto",
            Kernel::Power => "power",
            Kernel::Bernstein => "bernstein",
            Kernel::DeBoor => "deboor",
        }
    }
}

/// Bit 0..=1: the kernel; bit 2: portable lanes only.
fn state() -> &'static AtomicU8 {
    static STATE: OnceLock<AtomicU8> = OnceLock::new();
    STATE.get_or_init(|| {
        let spec = std::env::var("KNOTWORK_KERNEL").unwrap_or_default();
        let mut parts = spec.split(',');
        let kernel = parts
            .next()
            .and_then(Kernel::from_name)
            .unwrap_or(Kernel::Auto);
        let portable = parts.any(|p| p.trim().eq_ignore_ascii_case("portable"))
            || std::env::var("KNOTWORK_PORTABLE").is_ok_and(|v| v.trim() == "1");
        AtomicU8::new(encode(kernel, portable))
    })
}

fn encode(kernel: Kernel, portable: bool) -> u8 {
    kernel.code() | (u8::from(portable) << 2)
}

/// Forces `kernel` (and, if `portable`, the lanes without AVX2) from now on, for every
/// curve and thread. Test-only: see the module's documentation.
#[doc(hidden)]
pub fn set(kernel: Kernel, portable: bool) {
    state().store(encode(kernel, portable), Ordering::Relaxed);
}

/// The kernel forced (`Kernel::Auto` when none is).
pub fn kernel() -> Kernel {
    Kernel::from_code(state().load(Ordering::Relaxed) & 3)
}

/// Whether the portable lanes are forced.
pub fn portable() -> bool {
    state().load(Ordering::Relaxed) & 4 != 0
}

/// Whether the AVX2 compilation of the lane kernels runs: the CPU has AVX2 and the
/// portable lanes are not forced.
#[inline]
pub(crate) fn use_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        !portable() && std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
