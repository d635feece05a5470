//! The feedback compensators of §7.3, designed on the single-rate plant for the design
//! lens gain.

use symdyn_runtime::{Camera, Compensator, SingleRate};

use super::setup::{Controller, FixationSetup, TR, TV};
use crate::Error;

/// The visual compensator of `setup` (designed on the single-rate model, as the book does).
pub fn compensator(setup: &FixationSetup, camera: Camera) -> Result<Compensator, Error> {
    Ok(match setup.controller {
        Controller::Proportional => Compensator::proportional(setup.kp * TV / TR),
        Controller::Pid => pid(camera)?,
        Controller::Poleplace => poleplace(camera)?,
        // A PI primary for the delay-free Klens/(z − 1), its pair at the reference 0.6 ± 0.4j.
        Controller::Smith => {
            symdyn_runtime::smith_place(camera.klens, 1, &symdyn_runtime::SMITH_PRIMARY_POLES)
                .ok_or_else(|| design_failed("Smith predictor", camera))?
        }
        // Type 2 with a stable compensator: the reference poles (0.6 ± 0.4j, 0.4, 0) give an
        // unstable one (§7.3.4: "stable estimator and closed-loop poles do not necessarily
        // result in a stable compensator").
        Controller::Statefeedback => {
            let (controller, estimator) = symdyn_runtime::STABLE_TYPE2_POLES;
            symdyn_runtime::state_feedback(
                camera.klens,
                symdyn_runtime::LoopType::Type2,
                &controller,
                &estimator,
            )
            .ok_or_else(|| design_failed("state-feedback", camera))?
        }
        Controller::Lqg => symdyn_runtime::lqg(
            camera.klens,
            symdyn_runtime::LoopType::Type2,
            &symdyn_runtime::LqgWeights::TYPE2_STABLE,
        )
        .ok_or_else(|| design_failed("LQG (Riccati recurrence)", camera))?,
        Controller::Feedforward => {
            return Err(Error::setup(
                "the feed-forward controller has no transfer function (a bug)",
            ));
        }
    })
}

/// A design that found no solution for the lens gain it was made for.
fn design_failed(what: &str, design: Camera) -> Error {
    Error::setup(format!(
        "the {what} design found no solution for a design lens gain of {} pixel/rad",
        crate::num(design.klens)
    ))
}

/// The pole-placement controller of §7.3.4 (eq. 7.23): Type 2 (an added integrator), the
/// closed-loop poles of the single-rate plant `Klens/(z²(z − 1))` at `0.6 ± 0.4j, 0.4, 0`
/// and the rest at the origin. For Klens = 708 this is the book's
/// `(7.01 z² − 5.65 z)/(z³ − 0.6 z² + 0.4 z − 0.8)` (in rad/s per pixel), signs restored.
pub fn poleplace(camera: Camera) -> Result<Compensator, Error> {
    use symdyn_runtime::Complex;
    let poles = [
        Complex { re: 0.6, im: 0.4 },
        Complex { re: 0.6, im: -0.4 },
        Complex { re: 0.4, im: 0.0 },
        Complex { re: 0.0, im: 0.0 },
    ];
    symdyn_runtime::place(&[1.0, -1.0, 0.0, 0.0], &[camera.klens], 1, &poles)
        .ok_or_else(|| design_failed("pole-placement", camera))
}

/// The PID of §7.3 (eqs. 7.12–7.14): zeros at z = 0.3 and 0.9, its gain chosen so that the
/// dominant closed-loop pair sits at real part 0.85 (the book's 0.85 ± 0.20j; the printed
/// P, I, D gains are lost).
pub fn pid(camera: Camera) -> Result<symdyn_runtime::Compensator, Error> {
    let real_of = |k: f64| {
        let mut lp = SingleRate::new(camera, 0.0);
        lp.compensator = symdyn_runtime::Compensator::pid(k / camera.klens, 0.3, 0.9);
        let (p, n) = lp.poles();
        p[..n]
            .iter()
            .filter(|z| z.im > 1e-9)
            .map(|z| (z.abs(), z.re))
            .fold((0.0, f64::NAN), |a, b| if b.0 > a.0 { b } else { a })
            .1
    };
    // The pair's real part falls from 1 as the gain rises (K ≈ 0.3 to 0.35 for 0.85).
    let (mut lo, mut hi) = (0.05, 0.38);
    if !(real_of(lo) > 0.85 && real_of(hi) < 0.85) {
        return Err(design_failed("PID (no gain puts the dominant pair at 0.85)", camera));
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if real_of(mid) > 0.85 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(symdyn_runtime::Compensator::pid(0.5 * (lo + hi) / camera.klens, 0.3, 0.9))
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_pid_design_puts_the_dominant_pair_at_real_part_0_85() {
        // D(z) = g (z − 0.3)(z − 0.9)/(z (z − 1)) on Klens/(z²(z − 1)): the closed loop's
        // characteristic polynomial is z³(z − 1)² + K (z − 0.3)(z − 0.9), K = g·Klens.
        let camera = symdyn_runtime::Camera::BOOK;
        let (s, _, _) = super::pid(camera).unwrap().polynomials();
        let k = s[0] * camera.klens;
        let ch = [1.0, -2.0, 1.0, k, -1.2 * k, 0.27 * k];
        let mut out = [symdyn_runtime::Complex::default(); 15];
        let n = symdyn_runtime::roots(&ch, &mut out);
        let pair = out[..n]
            .iter()
            .filter(|z| z.im > 1e-9)
            .max_by(|a, b| a.abs().total_cmp(&b.abs()))
            .unwrap();
        assert!((pair.re - 0.85).abs() < 1e-6, "{pair:?}, K = {k}");
        assert!(out[..n].iter().all(|z| z.abs() < 1.0), "stable");
    }
}
