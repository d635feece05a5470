//! Smith's predictor for the fixation loop (book §7.3.2, eqs. 7.15–7.16, Fig. 7.6),
//! collapsed into one transfer function so [`SingleRate`](crate::SingleRate) runs it as any
//! other [`Compensator`].
//!
//! The plant `Klens/(z²(z − 1))` is written `z⁻ᵈ H(z)` (eq. 7.15) with `H` delay-free. A
//! primary controller `D` is designed for `H`, and the predictor runs `H` alongside the
//! plant, feeding back the difference between the undelayed and the delayed model output
//! (eq. 7.16):
//!
//! `U = D (E − H (1 − z⁻ᵈ) U)`, so `D_smith = D / (1 + D H (1 − z⁻ᵈ))`,
//!
//! where `E = Yd − Y` is the pixel error the compensator is given. The closed loop is then
//! `Y/Yd = z⁻ᵈ · DH/(1 + DH)`: the delay-free design, delayed by `d` fields. The delay is
//! not removed, only taken out of the loop — the behaviour of Fig. 7.6.
//!
//! With `D = S/R` and `H = B/(A₁ (z − 1))`, the integrator's factor cancels exactly from
//! `1 − z⁻ᵈ = (z − 1)(z^{d−1} + … + 1)/zᵈ`, leaving the finite-impulse-response model
//! `H(1 − z⁻ᵈ) = B (z^{d−1} + … + 1)/(A₁ zᵈ)`, so
//!
//! `D_smith = S A₁ zᵈ / (R A₁ zᵈ + S B (z^{d−1} + … + 1))`
//!
//! and the characteristic polynomial of plant and `D_smith` is `zᵐ·(R A + S B)`, `A` and
//! `B` the denominator and numerator of `H`: the primary design's poles and the rest at the
//! origin (`m = 4` for `d = 2` and `d = 3`, `m = 3` for `d = 1`; less when `S(0) = 0` and
//! a further power of `z` cancels from `D_smith`). (For
//! a plant that is not an integrator the open-loop poles would stay in the loop; here the
//! cancellation is exact, so the predictor is internally stable.)
//!
//! **Discrepancy.** The extracted eq. 7.16 reads as `U = D(Yd − Y − DH(1 − z⁻ᵈ)U)`; a
//! second `D` inside the bracket would subtract a move (rad) from a pixel error, so we read
//! it as Smith's law `U = D′(Yd − Y − H′(1 − z⁻ᵈ)U)`. Fig. 7.6's caption cites "(7.23)",
//! the pole-placement compensator; the figure itself is the predictor.
//!
//! **Choice of split and primary.** The pure delay of the plant is `d = 2` (a field of
//! vision delay, a field of the robot's communication), leaving `H = Klens/(z − 1)`; the
//! book's normal form (Ord A′ = Ord B′) would take `d = 3` and the biproper
//! `H = Klens z/(z − 1)` — [`smith`] accepts both. With `d = 2`, [`place`] designs the
//! primary: with one added integrator (a PI controller) and the closed-loop pair at the
//! reference design's `0.6 ± 0.4j` ([`SMITH_PRIMARY_POLES`]), the predictor tracks the
//! standard motion with ≈ 49 pixel peak-to-peak error (PID ≈ 88, pole placement ≈ 23)
//! with a stable compensator (poles inside |z| < 0.83). Because the delay stays outside
//! the loop, a constant-velocity target leaves the error `d·Klens·v·T` even with the Type 2
//! primary: the overall loop is not Type 2.

use crate::linalg::Complex;
use crate::vision::{Compensator, MAX_ORDER, place};

/// The pure delay of the standard split `Klens/(z²(z − 1)) = z⁻² · Klens/(z − 1)`.
pub const SMITH_DELAY: usize = 2;

/// The primary design's closed-loop poles for [`smith_place`]: `0.6 ± 0.4j`, the dominant
/// pair of the reference pole-placement design (eq. 7.23).
pub const SMITH_PRIMARY_POLES: [Complex; 2] =
    [Complex { re: 0.6, im: 0.4 }, Complex { re: 0.6, im: -0.4 }];

/// Smith's predictor for the plant `Klens/(z²(z − 1)) = z⁻ᵈ H(z)`, `H = Klens zᵈ/(z²(z − 1))`,
/// around the primary controller `primary` (designed for `H`), as the single transfer
/// function `D/(1 + D H (1 − z⁻ᵈ))` (eq. 7.16) with the plant integrator's factor cancelled
/// and common powers of `z` removed.
///
/// `delay` is `d`: 2 for `H = Klens/(z − 1)` ([`SMITH_DELAY`]), 3 for the book's normal
/// form `H = Klens z/(z − 1)` (eq. 7.15), 1 for `H = Klens/(z(z − 1))`. `None` unless
/// `klens` is finite and non-zero, `delay` is 1, 2 or 3, the primary's coefficients are
/// finite and the result fits [`MAX_ORDER`].
pub fn smith(klens: f64, delay: usize, primary: &Compensator) -> Option<Compensator> {
    if !klens.is_finite() || klens == 0.0 || !(1..=3).contains(&delay) {
        return None;
    }
    if !primary.a.iter().chain(&primary.b).all(|x| x.is_finite()) {
        return None;
    }
    let (s, r, n) = primary.polynomials();
    // H = Klens z^bz / (z^a1 (z − 1)).
    let (a1, bz) = (2usize.saturating_sub(delay), delay.saturating_sub(2));
    // Ascending powers: index i holds the coefficient of z^i.
    const LEN: usize = MAX_ORDER + 5;
    let (mut num, mut den) = ([0.0; LEN], [0.0; LEN]);
    for i in 0..=n {
        let (si, ri) = (s[n - i], r[n - i]);
        num[i + a1 + delay] += si;
        den[i + a1 + delay] += ri;
        for j in 0..delay {
            den[i + bz + j] += klens * si;
        }
    }
    let mut low = 0;
    while low < LEN - 1 && num[low] == 0.0 && den[low] == 0.0 {
        low += 1;
    }
    let top = (low..LEN).rev().find(|&i| den[i] != 0.0)?;
    let deg = top - low;
    if deg > MAX_ORDER {
        return None;
    }
    let (mut sn, mut rd) = ([0.0; MAX_ORDER + 1], [0.0; MAX_ORDER + 1]);
    for k in 0..=deg {
        sn[k] = num[top - k];
        rd[k] = den[top - k];
    }
    Compensator::from_polynomials(&sn[..=deg], &rd[..=deg])
}

/// Smith's predictor with `d` = [`SMITH_DELAY`] and the primary controller designed for
/// `H = Klens/(z − 1)` by [`place`] with `integrators` added integrators and the delay-free
/// closed loop's poles at `poles` (rest at the origin). The documented choice is
/// `smith_place(708.0, 1, &SMITH_PRIMARY_POLES)`: a PI primary, the primary loop
/// `(z − 0.6)² + 0.16`. `None` as for [`place`] and [`smith`].
pub fn smith_place(klens: f64, integrators: usize, poles: &[Complex]) -> Option<Compensator> {
    if !klens.is_finite() {
        return None;
    }
    let primary = place(&[1.0, -1.0], &[klens], integrators, poles)?;
    smith(klens, SMITH_DELAY, &primary)
}
