//! The velocity feed-forward controller (§7.5, eq. 7.62) over a digital axis-velocity loop.

use symdyn_runtime::{
    Axis, Camera, DigitalVelocityLoop, Directional, Drive, Feedforward, FeedforwardLoop,
    FilterKind, Friction, Tracker,
};

/// Joint 6's drive (Table 2.13 motor constants), with or without its friction.
fn drive(friction: bool) -> Drive {
    Drive {
        jm: 33e-6,
        gear: 76.686,
        km: 0.0534,
        rm: 3.9,
        ki: 0.2,
        imax: 1.5,
        vmax: 40.0,
        encoder: 500.0,
        friction: if friction {
            Friction {
                viscous: Directional::new(3.67e-5, 3.67e-5),
                coulomb: Directional::new(3.96e-3, -1.05e-2),
                stiction: Directional::new(5e-3, -1.2e-2),
            }
        } else {
            Friction::viscous(3.67e-5)
        },
    }
}

fn looped(kind: FilterKind, friction: bool) -> FeedforwardLoop {
    let d = drive(friction);
    // The PI gain for the book's closed-loop real pole at 0.384 (eq. 7.41) for this motor:
    // ZOH of Km/(s(Js + B)) times the estimator's 3/(2T).
    let (j, t) = (4e-5, 0.02);
    let p = d.friction.viscous.pos / j;
    let lead = d.km / d.friction.viscous.pos * (t - (1.0 - (-p * t).exp()) / p);
    let k = symdyn_runtime::dvl_gain_for_real_pole(0.384, 0.1, 1.0).unwrap();
    let dvl = DigitalVelocityLoop::new(t, k / (lead * 3.0 / (2.0 * t)), 0.85);
    let camera = Camera { target_radius: 20.0, ..Camera::BOOK };
    let ff = Feedforward::book(Tracker::book(kind, 0.02), camera.klens);
    FeedforwardLoop::new(camera, ff, dvl, Axis::new(j, d))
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
