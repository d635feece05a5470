//! The friction laws written out: each [`Law`]'s one definition ([`Law::piecewise`], in
//! `regressor/params.rs`, which also evaluates it) rendered as tokens of the local `u`, the
//! factor in `regressor` and `torque_with`.

use proc_macro2::{Ident, TokenStream};
use quote::quote;

#[cfg(test)]
use crate::regressor::Law;
use crate::regressor::{Piecewise, Term};

impl Term {
    fn tokens(self, u: &Ident) -> TokenStream {
        match self {
            Term::U => quote!(#u),
            Term::One => quote!(1.0),
            Term::MinusOne => quote!(-1.0),
            Term::Zero => quote!(0.0),
        }
    }
}

impl Piecewise {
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

    /// Each law's values, by hand: the module documentation of `regressor/params.rs`.
    #[test]
    fn each_law_evaluates_as_documented() {
        let at = |law: Law| [-2.5, -0.0, 0.0, 3.0].map(|u| law.factor(u));
        assert_eq!(at(Law::Viscous), [-2.5, -0.0, 0.0, 3.0]);
        assert_eq!(at(Law::Coulomb), [-1.0, 0.0, 0.0, 1.0]);
        assert_eq!(at(Law::ViscousPos), [0.0, 0.0, 0.0, 3.0]);
        assert_eq!(at(Law::ViscousNeg), [-2.5, 0.0, 0.0, 0.0]);
        assert_eq!(at(Law::CoulombPos), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(at(Law::CoulombNeg), [1.0, 0.0, 0.0, 0.0]);
        assert!(Law::Viscous.factor(f64::NAN).is_nan());
        for law in LAWS.into_iter().skip(1) {
            assert_eq!(law.factor(f64::NAN), 0.0, "{law:?}");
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
