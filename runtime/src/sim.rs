//! A multi-rate simulator: one plant integrated at a fixed step, any number of discrete
//! blocks each sampling it at its own period and holding its output in between, and a log
//! written through a callback (caller-provided storage: nothing is allocated here).

/// A plant advanced by fixed steps with a held input.
pub trait Plant {
    /// What the blocks command (held between their samples).
    type Input;
    /// Advances by `dt` under `input`.
    fn step(&mut self, dt: f64, input: &Self::Input);
    /// True once the plant has met a value it could not integrate (and kept its last state).
    fn fault(&self) -> bool {
        false
    }
}

/// A discrete-time block: samples the plant every `period` seconds and writes the input.
pub trait Block<P: Plant> {
    /// Sample period, s.
    fn period(&self) -> f64;
    /// One sample at time `t`.
    fn update(&mut self, t: f64, plant: &P, input: &mut P::Input);
}

/// What a run did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Report {
    /// Plant steps taken.
    pub steps: u64,
    /// Block updates made.
    pub updates: u64,
    /// True if the plant reported a fault.
    pub fault: bool,
}

/// Runs `duration` seconds in steps of `dt`: at each step, every block whose next sample
/// time has come updates (in slice order), then the plant advances; `log(t, plant, input)`
/// is called after every step. Blocks with a non-positive period update every step.
pub fn run<P: Plant>(
    plant: &mut P,
    blocks: &mut [&mut dyn Block<P>],
    input: &mut P::Input,
    dt: f64,
    duration: f64,
    log: &mut dyn FnMut(f64, &P, &P::Input),
) -> Report {
    let mut report = Report::default();
    if !(dt.is_finite() && dt > 0.0 && duration.is_finite() && duration >= 0.0) {
        return report;
    }
    let steps = libm::round(duration / dt) as u64;
    // Next sample index per block, in whole plant steps, so periods do not drift.
    let mut next = [0u64; 32];
    let count = blocks.len().min(next.len());
    for k in 0..steps {
        let t = k as f64 * dt;
        for (b, n) in blocks.iter_mut().take(count).zip(next.iter_mut()) {
            if k >= *n {
                b.update(t, plant, input);
                report.updates += 1;
                let period = b.period();
                let every = if period.is_finite() && period > 0.0 {
                    libm::round(period / dt).max(1.0) as u64
                } else {
                    1
                };
                *n = k + every;
            }
        }
        plant.step(dt, input);
        report.steps += 1;
        log(t + dt, plant, input);
        if plant.fault() {
            report.fault = true;
            break;
        }
    }
    report
}
