//! The friction laws as one definition each: a value of the link-equivalent motor velocity
//! `u` by its sign, which both evaluates ([`Piecewise::eval`], what `Law::factor` computes)
//! and is emitted ([`Piecewise::tokens`], the factor in `regressor` and `torque_with`).

use proc_macro2::{Ident, TokenStream};
use quote::quote;

use crate::regressor::Law;

/// A factor's value on one side of zero.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Term {
    /// `u` itself.
    U,
    /// A constant.
    One,
    MinusOne,
    Zero,
}

impl Term {
    #[allow(
        dead_code,
        reason = "until `Law::factor` (regressor/params.rs) calls `Piecewise::eval`"
    )]
    fn eval(self, u: f64) -> f64 {
        match self {
            Term::U => u,
            Term::One => 1.0,
            Term::MinusOne => -1.0,
            Term::Zero => 0.0,
        }
    }

    fn tokens(self, u: &Ident) -> TokenStream {
        match self {
            Term::U => quote!(#u),
            Term::One => quote!(1.0),
            Term::MinusOne => quote!(-1.0),
            Term::Zero => quote!(0.0),
        }
    }
}

/// `positive` while `u > 0`, `negative` while `u < 0`, `zero` otherwise (at rest, or NaN).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Piecewise {
    pub positive: Term,
    pub negative: Term,
    pub zero: Term,
}

impl Piecewise {
    /// The factor at `u`.
    #[allow(dead_code, reason = "until `Law::factor` (regressor/params.rs) calls it")]
    pub(crate) fn eval(self, u: f64) -> f64 {
        if u > 0.0 {
            self.positive.eval(u)
        } else if u < 0.0 {
            self.negative.eval(u)
        } else {
            self.zero.eval(u)
        }
    }

    /// The factor as an expression of the local `u`, with no branch a side shares with
    /// `zero`.
    pub(crate) fn tokens(self, u: &Ident) -> TokenStream {
        let (p, n, z) = (self.positive.tokens(u), self.negative.tokens(u), self.zero.tokens(u));
        match (self.positive == self.zero, self.negative == self.zero) {
            (true, true) => z,
            (false, true) => quote!(if #u > 0.0 { #p } else { #z }),
            (true, false) => quote!(if #u < 0.0 { #n } else { #z }),
            (false, false) => quote!(if #u > 0.0 { #p } else if #u < 0.0 { #n } else { #z }),
        }
    }
}

impl Law {
    /// The law's definition (see the module documentation).
    pub(crate) fn piecewise(self) -> Piecewise {
        use Term::{MinusOne, One, U, Zero};
        let law = |positive, negative, zero| Piecewise { positive, negative, zero };
        match self {
            Law::Viscous => law(U, U, U),
            Law::Coulomb => law(One, MinusOne, Zero),
            Law::ViscousPos => law(U, Zero, Zero),
            Law::ViscousNeg => law(Zero, U, Zero),
            Law::CoulombPos => law(One, Zero, Zero),
            Law::CoulombNeg => law(Zero, One, Zero),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LAWS: [Law; 6] = [
        Law::Viscous,
        Law::Coulomb,
        Law::ViscousPos,
        Law::ViscousNeg,
        Law::CoulombPos,
        Law::CoulombNeg,
    ];

    /// The emitted definition evaluates as `Law::factor` does, at rest and on either side.
    #[test]
    fn the_definition_is_what_the_regressor_evaluates() {
        for law in LAWS {
            for u in [-2.5, -1e-300, 0.0, -0.0, 1e-300, 3.0, f64::INFINITY, f64::NEG_INFINITY] {
                let (want, got) = (law.factor(u), law.piecewise().eval(u));
                assert!(want == got, "{law:?} at {u}: {got} vs {want}");
            }
            assert_eq!(law.factor(f64::NAN).is_nan(), law.piecewise().eval(f64::NAN).is_nan());
        }
    }

    #[test]
    fn each_law_is_written_with_the_branches_it_needs() {
        let u = crate::emit::item::ident("u3");
        let text = |law: Law| law.piecewise().tokens(&u).to_string();
        assert_eq!(text(Law::Viscous), "u3");
        assert_eq!(
            text(Law::Coulomb),
            "if u3 > 0.0 { 1.0 } else if u3 < 0.0 { - 1.0 } else { 0.0 }"
        );
        assert_eq!(text(Law::ViscousNeg), "if u3 < 0.0 { u3 } else { 0.0 }");
        assert_eq!(text(Law::CoulombPos), "if u3 > 0.0 { 1.0 } else { 0.0 }");
    }
}
