//! The velocity feed-forward controller (§7.5, eq. 7.62) over a digital axis-velocity loop.

use symdyn_runtime::{Axis, Camera, Feedforward, FeedforwardLoop, FilterKind, Tracker};

mod common;
use common::{J6_FRICTION, J6_VISCOUS, dvl, j6_drive};

fn looped(kind: FilterKind, friction: bool) -> FeedforwardLoop {
    let d = j6_drive(if friction { J6_FRICTION } else { J6_VISCOUS });
    let j = 4e-5;
    let camera = Camera { target_radius: 20.0, ..Camera::BOOK };
    let ff = Feedforward::book(Tracker::book(kind, 0.02), camera.klens);
    FeedforwardLoop::new(camera, ff, dvl(&d, j), Axis::new(j, d))
}

#[test]
fn a_constant_velocity_target_is_followed_with_no_steady_state_error() {
    for kind in
        [FilterKind::Kalman, FilterKind::AlphaBetaBenedictBordner, FilterKind::AlphaBetaGamma]
    {
        for friction in [false, true] {
            let mut lp = looped(kind, friction);
            let v = 0.3;
            let mut tail = Vec::new();
            for k in 0..400 {
                let t = k as f64 * 0.02;
                let r = lp.field(-0.1 + v * t);
                if k >= 300 {
                    tail.push(r.centroid.expect("the target stays in view"));
                }
            }
            // Type 2 through the feed-forward: the error is only the centroid's quantisation.
            let mean = tail.iter().sum::<f64>() / tail.len() as f64;
            let worst = tail.iter().fold(0.0f64, |a, e| a.max(e.abs()));
            assert!(
                mean.abs() < 0.3 && worst < 1.0,
                "{kind:?}, friction {friction}: mean {mean}, worst {worst}"
            );
        }
    }
}

#[test]
fn nothing_moves_until_the_target_has_been_seen_twice() {
    let mut lp = looped(FilterKind::Kalman, true);
    // Field 0 exposes; field 1 reports the first sighting; field 2 the second: the demand
    // may be non-zero only from field 2.
    let mut demands = Vec::new();
    for k in 0..4 {
        demands.push(lp.field(0.05 + 0.2 * k as f64 * 0.02).demand);
    }
    assert_eq!(&demands[..2], &[0.0, 0.0]);
    assert!(demands[2] != 0.0);
}

#[test]
fn the_integral_acts_only_inside_its_window() {
    let tracker = Tracker::book(FilterKind::Kalman, 0.02);
    let mut a = Feedforward::book(tracker, 708.0);
    let no_integral = || {
        let mut f = Feedforward::book(tracker, 708.0);
        f.ki = 0.0;
        f
    };
    let mut b = no_integral();
    // Outside the window (20 px > 10 px) the law is the same with or without iKi.
    for _ in 0..10 {
        assert_eq!(a.update(Some(20.0), 0.1), b.update(Some(20.0), 0.1));
    }
    // Inside, the integral adds iKi Σ iX.
    let (mut a, mut b) = (Feedforward::book(tracker, 708.0), no_integral());
    let mut diff = 0.0;
    for k in 0..10 {
        diff = a.update(Some(4.0), 0.1) - b.update(Some(4.0), 0.1);
        if k == 9 {
            // Initiated from the second field: nine fields summed.
            assert!((diff - 0.0042 * 4.0 * 9.0).abs() < 1e-12, "{diff}");
        }
    }
    assert!(diff > 0.0);
    // A lost target resets and stops.
    assert_eq!(a.update(None, 0.1), 0.0);
}
