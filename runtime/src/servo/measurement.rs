//! What a digital controller of the arm sees: encoder-quantised angles (book §8.1.5) and
//! a velocity estimate filtered from their differences (eq. 8.37).

/// The angles `q` as encoders of `resolution` (link units per count; 0 for none) read
/// them: each rounded down to a whole count.
pub(crate) fn quantised<const N: usize>(q: &[f64; N], resolution: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| {
        let r = resolution[i];
        if r > 0.0 { libm::floor(q[i] / r) * r } else { q[i] }
    })
}

/// The velocity filter of eq. 8.37, `v̂ ← λ v̂ + (1 − λ) Δq/T`: zero until it has seen two
/// samples.
#[derive(Debug, Clone, Copy)]
pub(crate) struct VelocityFilter<const N: usize> {
    last: Option<[f64; N]>,
    velocity: [f64; N],
}

impl<const N: usize> VelocityFilter<N> {
    /// A filter that has seen nothing.
    pub(crate) const fn new() -> VelocityFilter<N> {
        VelocityFilter { last: None, velocity: [0.0; N] }
    }

    /// The estimate.
    pub(crate) fn velocity(&self) -> [f64; N] {
        self.velocity
    }

    /// Takes the sample `measured`, `period` after the last, with pole `lambda`; returns
    /// the new estimate.
    pub(crate) fn update(&mut self, measured: &[f64; N], period: f64, lambda: f64) -> [f64; N] {
        match self.last {
            Some(last) => {
                for i in 0..N {
                    let raw = (measured[i] - last[i]) / period;
                    self.velocity[i] = lambda * self.velocity[i] + (1.0 - lambda) * raw;
                }
            }
            None => self.velocity = [0.0; N],
        }
        self.last = Some(*measured);
        self.velocity
    }
}
