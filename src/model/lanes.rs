//! The numbers a front corner's closure, its rows of the equations of motion and its loads' work
//! compute with ([`Lane`]): one corner's `f64`, or both front corners at once as a [`Pair`], whose
//! element-wise operations are two-wide SIMD instructions (SSE2, part of every x86-64); the body's
//! and the seat's Wk filters run as a pair the same way. Each lane of a pair does exactly the
//! scalar operations of its corner (or filter), so a pair's results equal the two one by one, bit
//! for bit.
//!
//! On x86-64 a pair lives in one SSE2 register and its operations are the packed instructions
//! themselves: left to the compiler's vectoriser, plain `[f64; 2]` arithmetic came out half
//! scalar, with the lanes shuffled between, and the pair solve cost more than two single ones.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A number of the corner's computations: `f64` for one corner, [`Pair`] for the axle's two.
pub trait Lane:
    Copy
    + Default
    + PartialEq
    + std::fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A truth per lane.
    type Mask: Copy + Default + PartialEq + std::fmt::Debug;
    /// `v` in every lane.
    fn splat(v: f64) -> Self;
    /// √x.
    fn sqrt(self) -> Self;
    /// (sin x, cos x), by `libm`.
    fn sincos(self) -> (Self, Self);
    /// max(x, floor).
    fn at_least(self, floor: f64) -> Self;
    /// x clamped to [−1, 1].
    fn clamp_unit(self) -> Self;
    /// |x| ≤ 1.
    fn within_unit(self) -> Self::Mask;
    /// The number of lane `i`.
    fn lane(self, i: usize) -> f64;
    /// The numbers `f(i)` in lanes `i`: a scalar function (a branching one) lane by lane.
    fn from_lanes(f: impl Fn(usize) -> f64) -> Self;
}

impl Lane for f64 {
    type Mask = bool;

    fn splat(v: f64) -> f64 {
        v
    }

    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }

    #[inline(always)]
    fn sincos(self) -> (f64, f64) {
        libm::sincos(self)
    }

    #[inline(always)]
    fn at_least(self, floor: f64) -> f64 {
        self.max(floor)
    }

    #[inline(always)]
    fn clamp_unit(self) -> f64 {
        self.clamp(-1.0, 1.0)
    }

    #[inline(always)]
    fn within_unit(self) -> bool {
        self.abs() <= 1.0
    }

    #[inline(always)]
    fn lane(self, _: usize) -> f64 {
        self
    }

    #[inline(always)]
    fn from_lanes(f: impl Fn(usize) -> f64) -> f64 {
        f(0)
    }
}

/// The two-wide register and its operations.
#[cfg(target_arch = "x86_64")]
mod register {
    use std::arch::x86_64::{
        __m128d, _mm_add_pd, _mm_cvtsd_f64, _mm_div_pd, _mm_mul_pd, _mm_set_pd, _mm_set1_pd,
        _mm_sqrt_pd, _mm_sub_pd, _mm_unpackhi_pd, _mm_xor_pd,
    };

    pub type Register = __m128d;

    // SAFETY (every block below): SSE2 is part of the x86-64 baseline, so every CPU this code
    // runs on has it, and none of these intrinsics touches memory.
    #[inline(always)]
    pub fn new(lanes: [f64; 2]) -> Register {
        unsafe { _mm_set_pd(lanes[1], lanes[0]) }
    }
    #[inline(always)]
    pub fn lanes(r: Register) -> [f64; 2] {
        unsafe { [_mm_cvtsd_f64(r), _mm_cvtsd_f64(_mm_unpackhi_pd(r, r))] }
    }
    #[inline(always)]
    pub fn add(a: Register, b: Register) -> Register {
        unsafe { _mm_add_pd(a, b) }
    }
    #[inline(always)]
    pub fn sub(a: Register, b: Register) -> Register {
        unsafe { _mm_sub_pd(a, b) }
    }
    #[inline(always)]
    pub fn mul(a: Register, b: Register) -> Register {
        unsafe { _mm_mul_pd(a, b) }
    }
    #[inline(always)]
    pub fn div(a: Register, b: Register) -> Register {
        unsafe { _mm_div_pd(a, b) }
    }
    #[inline(always)]
    pub fn neg(a: Register) -> Register {
        unsafe { _mm_xor_pd(a, _mm_set1_pd(-0.0)) }
    }
    #[inline(always)]
    pub fn sqrt(a: Register) -> Register {
        unsafe { _mm_sqrt_pd(a) }
    }
}

/// The two-wide register and its operations, lane by lane where there is no SSE2.
#[cfg(not(target_arch = "x86_64"))]
mod register {
    pub type Register = [f64; 2];

    pub fn new(lanes: [f64; 2]) -> Register {
        lanes
    }
    pub fn lanes(r: Register) -> [f64; 2] {
        r
    }
    pub fn add(a: Register, b: Register) -> Register {
        [a[0] + b[0], a[1] + b[1]]
    }
    pub fn sub(a: Register, b: Register) -> Register {
        [a[0] - b[0], a[1] - b[1]]
    }
    pub fn mul(a: Register, b: Register) -> Register {
        [a[0] * b[0], a[1] * b[1]]
    }
    pub fn div(a: Register, b: Register) -> Register {
        [a[0] / b[0], a[1] / b[1]]
    }
    pub fn neg(a: Register) -> Register {
        [-a[0], -a[1]]
    }
    pub fn sqrt(a: Register) -> Register {
        a.map(f64::sqrt)
    }
}

/// Two corners' numbers, left then right, in one register.
#[derive(Clone, Copy)]
pub struct Pair(register::Register);

impl Pair {
    /// The pair of `lanes`.
    #[inline(always)]
    pub fn new(lanes: [f64; 2]) -> Pair {
        Pair(register::new(lanes))
    }

    /// Its lanes.
    #[inline(always)]
    pub fn lanes(self) -> [f64; 2] {
        register::lanes(self.0)
    }

    /// Each lane of `f` applied to the lanes.
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Pair {
        Pair::new(self.lanes().map(f))
    }

    /// The lanes of two 3-vectors side by side.
    pub fn zip3(a: [f64; 3], b: [f64; 3]) -> [Pair; 3] {
        [0, 1, 2].map(|k| Pair::new([a[k], b[k]]))
    }

    /// Lane `i` of a 3-vector of pairs.
    #[inline(always)]
    pub fn lane3(v: [Pair; 3], i: usize) -> [f64; 3] {
        v.map(|p| p.lanes()[i])
    }
}

impl Default for Pair {
    fn default() -> Pair {
        Pair::new([0.0; 2])
    }
}

impl PartialEq for Pair {
    fn eq(&self, o: &Pair) -> bool {
        self.lanes() == o.lanes()
    }
}

impl std::fmt::Debug for Pair {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.lanes().fmt(f)
    }
}

macro_rules! lanewise {
    ($($trait:ident $method:ident),*) => {$(
        impl $trait for Pair {
            type Output = Pair;
            #[inline(always)]
            fn $method(self, o: Pair) -> Pair {
                Pair(register::$method(self.0, o.0))
            }
        }
    )*};
}

lanewise!(Add add, Sub sub, Mul mul, Div div);

impl Neg for Pair {
    type Output = Pair;
    #[inline(always)]
    fn neg(self) -> Pair {
        Pair(register::neg(self.0))
    }
}

impl Lane for Pair {
    type Mask = [bool; 2];

    fn splat(v: f64) -> Pair {
        Pair::new([v, v])
    }

    #[inline(always)]
    fn sqrt(self) -> Pair {
        Pair(register::sqrt(self.0))
    }

    #[inline(always)]
    fn sincos(self) -> (Pair, Pair) {
        let [(s0, c0), (s1, c1)] = self.lanes().map(libm::sincos);
        (Pair::new([s0, s1]), Pair::new([c0, c1]))
    }

    #[inline(always)]
    fn at_least(self, floor: f64) -> Pair {
        self.map(|x| x.max(floor))
    }

    #[inline(always)]
    fn clamp_unit(self) -> Pair {
        self.map(|x| x.clamp(-1.0, 1.0))
    }

    #[inline(always)]
    fn within_unit(self) -> [bool; 2] {
        self.lanes().map(|x| x.abs() <= 1.0)
    }

    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        self.lanes()[i]
    }

    #[inline(always)]
    fn from_lanes(f: impl Fn(usize) -> f64) -> Pair {
        Pair::new([f(0), f(1)])
    }
}

#[cfg(test)]
mod tests {
    use super::{Lane, Pair};

    /// Every operation of a pair equals its lanes' scalar ones, bit for bit (the corner's pair solve
    /// relies on it; `corner` tests the whole closure the same way).
    #[test]
    fn a_pairs_operations_are_its_lanes_scalar_ones() {
        let (a, b) = ([0.3, -1.7], [2.5e-3, 7.0]);
        let (p, q) = (Pair::new(a), Pair::new(b));
        for i in 0..2 {
            let (x, y) = (a[i], b[i]);
            let ops = [
                ((p + q).lanes()[i], x + y),
                ((p - q).lanes()[i], x - y),
                ((p * q).lanes()[i], x * y),
                ((p / q).lanes()[i], x / y),
                ((-p).lanes()[i], -x),
                (q.sqrt().lanes()[i], y.sqrt()),
                (p.sincos().0.lanes()[i], libm::sincos(x).0),
                (p.sincos().1.lanes()[i], libm::sincos(x).1),
                (p.at_least(0.0).lanes()[i], x.max(0.0)),
                (p.clamp_unit().lanes()[i], x.clamp(-1.0, 1.0)),
            ];
            for (k, (pair, scalar)) in ops.into_iter().enumerate() {
                assert_eq!(pair.to_bits(), scalar.to_bits(), "operation {k}, lane {i}");
            }
            assert_eq!(p.within_unit()[i], x.abs() <= 1.0);
            assert_eq!(p.lane(i).to_bits(), x.to_bits());
            assert_eq!(
                Pair::from_lanes(|j| a[j] * b[j]).lane(i).to_bits(),
                (x * y).to_bits()
            );
        }
    }
}
