//! Polynomials in the joint variables with `f64` coefficients, kept canonical modulo
//! `S_i² + C_i² = 1`: no monomial holds `S_i` to a power above one (`S_i² → 1 − C_i²`).

use rustc_hash::FxHashMap;

use crate::expr::Var;

/// Most joints the expansion handles (five variables each fit the monomial key).
pub const MAX_JOINTS: usize = 12;
const SLOTS: usize = 5 * MAX_JOINTS;

/// Machine words of a [`Monomial`]: eight exponents (bytes) each.
const WORDS: usize = SLOTS.div_ceil(8);

/// A product of variables: one exponent (a byte) per variable slot (`5 j + kind`), slot `s`
/// in byte `7 − s mod 8` of word `s / 8`. Words compare as integers, so the order is the
/// slots' lexicographic one (the terms' order, which the sums' order follows), and a
/// product is eight word additions instead of sixty byte ones.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Monomial([u64; WORDS]);

fn slot(v: Var) -> usize {
    let kind = match v {
        Var::Sin(_) => 0,
        Var::Cos(_) => 1,
        Var::Q(_) => 2,
        Var::Qd(_) => 3,
        Var::Qdd(_) => 4,
        Var::Tau(_) | Var::Param(_) => {
            unreachable!("expand refuses torques and parameters before making monomials")
        }
    };
    5 * v.joint().unwrap_or(0) + kind
}

fn var_of(slot: usize) -> Var {
    let j = (slot / 5) as u8;
    match slot % 5 {
        0 => Var::Sin(j),
        1 => Var::Cos(j),
        2 => Var::Q(j),
        3 => Var::Qd(j),
        _ => Var::Qdd(j),
    }
}

/// The word and the bit shift of a slot's byte.
fn place(slot: usize) -> (usize, u32) {
    (slot / 8, 8 * (7 - (slot % 8) as u32))
}

/// Bytes 0xFE in every sine slot: a sine's exponent is 2 or more where a word meets it.
const SINES_SQUARED: [u64; WORDS] = {
    let mut m = [0u64; WORDS];
    let mut j = 0;
    while j < MAX_JOINTS {
        let s = 5 * j;
        m[s / 8] |= 0xFE << (8 * (7 - (s % 8)));
        j += 1;
    }
    m
};

impl Monomial {
    /// The empty product, 1.
    pub const ONE: Monomial = Monomial([0; WORDS]);

    /// A single variable.
    pub fn var(v: Var) -> Monomial {
        Monomial::ONE.with(v, 1)
    }

    fn get(&self, slot: usize) -> u8 {
        let (w, shift) = place(slot);
        (self.0[w] >> shift) as u8
    }

    /// The exponent of `v`.
    pub fn exponent(&self, v: Var) -> u8 {
        self.get(slot(v))
    }

    /// The variables with their exponents in the book's order: sines, cosines, prismatic
    /// coordinates, rates, accelerations, each by joint (`S2*C2^2*qd1*qdd3`).
    pub fn factors(&self) -> impl Iterator<Item = (Var, u8)> + '_ {
        (0..5)
            .flat_map(|kind| (0..MAX_JOINTS).map(move |j| 5 * j + kind))
            .filter(|&s| self.get(s) > 0)
            .map(|s| (var_of(s), self.get(s)))
    }

    /// The same monomial with `v`'s exponent set to `exponent`.
    pub fn with(mut self, v: Var, exponent: u8) -> Monomial {
        let (w, shift) = place(slot(v));
        self.0[w] = (self.0[w] & !(0xFF << shift)) | (u64::from(exponent) << shift);
        self
    }

    /// The product: bytewise sums without carries between them, `None` if one overflows.
    fn times(&self, other: &Monomial) -> Option<Monomial> {
        const HIGH: u64 = 0x8080_8080_8080_8080;
        let mut out = [0u64; WORDS];
        let mut carries = 0;
        for (o, (&a, &b)) in out.iter_mut().zip(self.0.iter().zip(&other.0)) {
            let sum = ((a & !HIGH) + (b & !HIGH)) ^ ((a ^ b) & HIGH);
            carries |= ((a & b) | ((a | b) & !sum)) & HIGH;
            *o = sum;
        }
        (carries == 0).then_some(Monomial(out))
    }

    /// True when some sine is squared (or more).
    fn has_sine_squared(&self) -> bool {
        self.0.iter().zip(&SINES_SQUARED).any(|(w, m)| w & m != 0)
    }

    /// The non-zero exponents by variable slot (`5 j + kind`, kind 0..5 = S, C, q, qd, qdd).
    pub(crate) fn slots(&self) -> impl Iterator<Item = (usize, u8)> + '_ {
        (0..SLOTS).map(|s| (s, self.get(s))).filter(|(_, e)| *e > 0)
    }

    /// The variable of a slot.
    pub(crate) fn slot_var(slot: usize) -> Var {
        var_of(slot)
    }

    /// The same monomial with one factor `v` taken out (`None` if it has none).
    pub(crate) fn divide(&self, v: Var) -> Option<Monomial> {
        let e = self.exponent(v);
        (e > 0).then(|| self.with(v, e - 1))
    }

    /// True for the empty product.
    pub fn is_one(&self) -> bool {
        self.0.iter().all(|w| *w == 0)
    }

    /// Total degree in the rates `qd`.
    pub fn qd_degree(&self) -> u32 {
        (0..MAX_JOINTS).map(|j| u32::from(self.get(5 * j + 3))).sum()
    }

    /// Total degree in the accelerations `qdd`.
    pub fn qdd_degree(&self) -> u32 {
        (0..MAX_JOINTS).map(|j| u32::from(self.get(5 * j + 4))).sum()
    }

    /// The value at a state.
    pub fn eval(&self, vars: &dyn Fn(Var) -> f64) -> f64 {
        self.factors().map(|(v, e)| vars(v).powi(e as i32)).product()
    }
}

impl std::fmt::Display for Monomial {
    /// `C2^2*qdd1`; the empty product prints as `1`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut first = true;
        for (v, e) in self.factors() {
            if !first {
                f.write_str("*")?;
            }
            first = false;
            if e == 1 { write!(f, "{v}")? } else { write!(f, "{v}^{e}")? }
        }
        if first {
            f.write_str("1")?;
        }
        Ok(())
    }
}

/// A sum of coefficient × monomial terms, each monomial once, in canonical form.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Poly {
    /// The terms, sorted by monomial.
    pub terms: Vec<(Monomial, f64)>,
}

/// A coefficient that a sum has cancelled down to rounding noise (relative to the sizes
/// of what was summed) is an exact zero.
const CANCELLED: f64 = 1e-11;

/// Accumulates terms, reducing `S² → 1 − C²` and dropping cancelled coefficients. Each
/// monomial's coefficient is summed in push order (the hasher decides nothing but speed).
#[derive(Debug, Default)]
pub(crate) struct Accumulator {
    map: FxHashMap<Monomial, (f64, f64)>,
}

impl Accumulator {
    pub fn push(&mut self, m: Monomial, c: f64) {
        if c == 0.0 {
            return;
        }
        // Reduce the first S_j² found (one mask test per word says whether there is one);
        // the parts are canonical after at most one step per joint because the factors were.
        if m.has_sine_squared() {
            for j in 0..MAX_JOINTS {
                let s = Var::Sin(j as u8);
                let e = m.exponent(s);
                if e >= 2 {
                    let base = m.with(s, e - 2);
                    self.push(base, c);
                    let cos = Var::Cos(j as u8);
                    let ce = base.exponent(cos);
                    self.push(base.with(cos, ce + 2), -c);
                    return;
                }
            }
        }
        let e = self.map.entry(m).or_insert((0.0, 0.0));
        e.0 += c;
        e.1 += c.abs();
    }

    pub fn finish(self) -> Poly {
        let mut terms: Vec<(Monomial, f64)> = self
            .map
            .into_iter()
            .filter(|(_, (sum, size))| sum.abs() > CANCELLED * size)
            .map(|(m, (sum, _))| (m, sum))
            .collect();
        terms.sort_unstable_by_key(|a| a.0);
        Poly { terms }
    }
}

/// A product's exponent overflowed (a pathological model).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Overflow;

impl Poly {
    /// The constant `c`.
    pub fn constant(c: f64) -> Poly {
        if c == 0.0 { Poly::default() } else { Poly { terms: vec![(Monomial::ONE, c)] } }
    }

    /// The variable `v`.
    pub fn var(v: Var) -> Poly {
        Poly { terms: vec![(Monomial::var(v), 1.0)] }
    }

    /// `a + b`: the two sorted term lists merged (canonical operands stay canonical: no
    /// `S²` can appear), a monomial in both summed as `0 + a + b` and dropped if that
    /// cancelled, as the accumulator of products sums.
    pub fn add(a: &Poly, b: &Poly) -> Poly {
        let mut terms = Vec::with_capacity(a.terms.len() + b.terms.len());
        let (mut i, mut j) = (0, 0);
        while i < a.terms.len() && j < b.terms.len() {
            let ((ma, ca), (mb, cb)) = (a.terms[i], b.terms[j]);
            match ma.cmp(&mb) {
                std::cmp::Ordering::Less => {
                    terms.push((ma, ca));
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    terms.push((mb, cb));
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let (sum, size) = (0.0 + ca + cb, 0.0 + ca.abs() + cb.abs());
                    if sum.abs() > CANCELLED * size {
                        terms.push((ma, sum));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        terms.extend_from_slice(&a.terms[i..]);
        terms.extend_from_slice(&b.terms[j..]);
        Poly { terms }
    }

    /// `-a`.
    pub fn neg(a: &Poly) -> Poly {
        Poly { terms: a.terms.iter().map(|(m, c)| (*m, -c)).collect() }
    }

    /// `a · b`.
    pub fn mul(a: &Poly, b: &Poly) -> Result<Poly, Overflow> {
        let capacity = a.terms.len().saturating_mul(b.terms.len()).min(1 << 12);
        let mut acc =
            Accumulator { map: FxHashMap::with_capacity_and_hasher(capacity, Default::default()) };
        for (ma, ca) in &a.terms {
            for (mb, cb) in &b.terms {
                acc.push(ma.times(mb).ok_or(Overflow)?, ca * cb);
            }
        }
        Ok(acc.finish())
    }

    /// The value at a state.
    pub fn eval(&self, vars: &dyn Fn(Var) -> f64) -> f64 {
        self.terms.iter().map(|(m, c)| c * m.eval(vars)).sum()
    }

    /// Number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// True for the zero polynomial.
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sine_squared_reduces_to_one_minus_cosine_squared() {
        let s = Poly::var(Var::Sin(1));
        let c = Poly::var(Var::Cos(1));
        let s2 = Poly::mul(&s, &s).unwrap();
        let c2 = Poly::mul(&c, &c).unwrap();
        // S² + C² = 1, exactly.
        assert_eq!(Poly::add(&s2, &c2), Poly::constant(1.0));
        let printed: Vec<String> = s2.terms.iter().map(|(m, c)| format!("{c}*{m}")).collect();
        assert_eq!(printed, ["1*1", "-1*C2^2"]);
    }

    #[test]
    fn the_printer_writes_book_style_terms() {
        let m = Monomial::var(Var::Cos(1)).with(Var::Cos(1), 2).with(Var::Qdd(0), 1);
        assert_eq!(m.to_string(), "C2^2*qdd1");
        assert_eq!(Monomial::ONE.to_string(), "1");
    }

    /// The packed words order, multiply and overflow as the slots' bytes would.
    #[test]
    fn packed_monomials_order_and_multiply_as_their_exponent_arrays() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let random = |next: &mut dyn FnMut() -> u64| {
            let mut bytes = [0u8; SLOTS];
            let mut m = Monomial::ONE;
            for (s, b) in bytes.iter_mut().enumerate() {
                let r = next();
                // Mostly zeros, some small exponents, a few near the byte's limit.
                *b = match r % 16 {
                    0..=9 => 0,
                    10..=14 => (r >> 8) as u8 % 4,
                    _ => 120 + (r >> 8) as u8 % 136,
                };
                m = m.with(var_of(s), *b);
            }
            (bytes, m)
        };
        for _ in 0..20_000 {
            let ((a, ma), (b, mb)) = (random(&mut next), random(&mut next));
            assert_eq!(a.cmp(&b), ma.cmp(&mb));
            assert!((0..SLOTS).all(|s| ma.get(s) == a[s]));
            let sums: Option<Vec<u8>> = a.iter().zip(&b).map(|(x, y)| x.checked_add(*y)).collect();
            match (sums, ma.times(&mb)) {
                (Some(sums), Some(p)) => assert!((0..SLOTS).all(|s| p.get(s) == sums[s])),
                (None, None) => {}
                (sums, p) => panic!("{a:?} × {b:?}: {sums:?} against {p:?}"),
            }
            let squared = (0..MAX_JOINTS).any(|j| a[5 * j] >= 2);
            assert_eq!(ma.has_sine_squared(), squared);
        }
    }

    #[test]
    fn cancellation_to_rounding_noise_is_zero() {
        let a = Poly::constant(0.1 + 0.2);
        let b = Poly::constant(-0.3);
        assert!(Poly::add(&a, &b).is_empty());
    }
}
