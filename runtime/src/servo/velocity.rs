//! Servo blocks of the Puma's joint controllers (§2.3.5, §7.5.1) and their linear models.

use crate::plant::Axis;

/// The analog velocity loop (§2.3.5, eq. 2.77): the velocity demand voltage, less the
/// synthetic tachometer's `Kvel·Ktach·ω`, amplified by `Kgain` into the current loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityLoop {
    /// Forward gain `Kgain`.
    pub kgain: f64,
    /// Tachometer gain `Kvel`.
    pub kvel: f64,
    /// Synthetic tachometer constant `Ktach`, V·s/rad (motor).
    pub ktach: f64,
    /// Limit of the velocity demand, V.
    pub demand_limit: f64,
}

impl VelocityLoop {
    /// The Unimate values: `Kgain = 2.26`, `Kvel = 1.75`, `Ktach = 34e-3`, ±10 V.
    pub const PUMA: VelocityLoop =
        VelocityLoop { kgain: 2.26, kvel: 1.75, ktach: 34e-3, demand_limit: 10.0 };

    /// The current demand for a velocity demand `volts` at motor speed `omega`. The
    /// transconductance's magnitude is used: its sign is the amplifier's polarity, which
    /// the loop's wiring compensates.
    pub fn current_demand(&self, axis: &Axis, volts: f64) -> f64 {
        let v = crate::linalg::clamp(volts, -self.demand_limit, self.demand_limit);
        libm::fabs(axis.drive.ki) * self.kgain * (v - self.kvel * self.ktach * axis.omega)
    }

    /// This loop with `Kvel` (the trimpot R29 that sets each axis's loop gain, §2.3.5)
    /// chosen so that a saturated demand (`demand_limit`) holds `drive`'s motor at `speed`
    /// (motor rad/s) against its viscous and Coulomb friction (averaged over the two
    /// directions), as Table 2.20's θ̇max states: from
    /// `Km·|Ki|·Kgain·(V − Kvel·Ktach·ω) = B ω + τc`. `None` unless that `Kvel` is positive
    /// and finite and the drive can deliver the speed: the current `(B ω + τc)/Km` within
    /// `imax` and the voltage `Rm i + Km ω` within `vmax` (else the amplifier, not the
    /// velocity loop, sets the limit).
    pub fn with_saturated_speed(
        self,
        drive: &crate::plant::Drive,
        speed: f64,
    ) -> Option<VelocityLoop> {
        let f = &drive.friction;
        let b = 0.5 * (f.viscous.pos + f.viscous.neg);
        let tc = 0.5 * (libm::fabs(f.coulomb.pos) + libm::fabs(f.coulomb.neg));
        let forward = self.kgain * libm::fabs(drive.ki) * drive.km;
        let w = libm::fabs(speed);
        if !(forward > 0.0 && drive.km > 0.0 && w > 0.0) {
            return None;
        }
        let current = (b * w + tc) / drive.km;
        if current > drive.imax || drive.rm * current + drive.km * w > drive.vmax {
            return None;
        }
        let kvel = ((forward * self.demand_limit - tc) / w - b) / (forward * self.ktach);
        (kvel.is_finite() && kvel > 0.0).then_some(VelocityLoop { kvel, ..self })
    }

    /// The linear closed loop `Ωm/VΩd = K / (s/p + 1)` (eq. 2.77) for inertia `j` and
    /// viscous friction `b`: returns `(K, p)`, the DC gain (rad/s per V) and the pole (rad/s).
    pub fn linear(&self, ki: f64, km: f64, j: f64, b: f64) -> (f64, f64) {
        let forward = self.kgain * libm::fabs(ki) * km;
        let damping = b + forward * self.kvel * self.ktach;
        (forward / damping, damping / j)
    }
}

/// The digital axis-velocity loop of §7.5.1: a 3-point velocity estimate from encoder
/// angles (eq. 7.37) and the PI compensator `Kv (z − a)/(z − 1)` producing a current demand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DigitalVelocityLoop {
    /// Sample period, s (20 ms in the book).
    pub period: f64,
    /// Compensator gain `Kv`, A per rad/s.
    pub kv: f64,
    /// Compensator zero `a` (0.85).
    pub zero: f64,
    history: [f64; 2],
    samples: u8,
    last_error: f64,
    output: f64,
}

impl DigitalVelocityLoop {
    /// A loop at rest.
    pub fn new(period: f64, kv: f64, zero: f64) -> DigitalVelocityLoop {
        DigitalVelocityLoop {
            period,
            kv,
            zero,
            history: [0.0; 2],
            samples: 0,
            last_error: 0.0,
            output: 0.0,
        }
    }

    /// One sample: the measured (quantised) angle and the demanded velocity in, the
    /// current demand out. Until three angles have been seen the estimate is zero.
    pub fn update(&mut self, angle: f64, demand: f64) -> f64 {
        let estimate = if self.samples >= 2 {
            (3.0 * angle - 4.0 * self.history[0] + self.history[1]) / (2.0 * self.period)
        } else {
            0.0
        };
        self.history = [angle, self.history[0]];
        self.samples = self.samples.saturating_add(1);
        let e = demand - estimate;
        self.output += self.kv * (e - self.zero * self.last_error);
        self.last_error = e;
        if !self.output.is_finite() {
            self.output = 0.0;
        }
        self.output
    }

    /// The velocity estimate of the last update's angles (for logging).
    pub fn estimate(&self, angle: f64) -> f64 {
        (3.0 * angle - 4.0 * self.history[0] + self.history[1]) / (2.0 * self.period)
    }
}

/// The joint-6 digital axis-velocity loop as the book models it (§7.5.1, eq. 7.41): open
/// loop `K (z − 0.85)(z + 0.81)(z − 1/3) / (z² (z − 0.534)(z − 1))` with `K = 6.02e-4·Kv`.
/// Returns the four closed-loop poles for gain `k`.
pub fn dvl_poles(k: f64) -> [crate::linalg::Complex; 4] {
    // Denominator z²(z − 0.534)(z − 1) = z⁴ − 1.534 z³ + 0.534 z².
    let den = [1.0, -1.534, 0.534, 0.0, 0.0];
    // Numerator (z − 0.85)(z + 0.81)(z − 1/3): expand.
    let (a, b, c) = (-0.85, 0.81, -1.0 / 3.0);
    let num = [0.0, 1.0, a + b + c, a * b + a * c + b * c, a * b * c];
    let mut p = [0.0; 5];
    for i in 0..5 {
        p[i] = den[i] + k * num[i];
    }
    let mut out = [crate::linalg::Complex::default(); 15];
    crate::linalg::roots(&p, &mut out);
    [out[0], out[1], out[2], out[3]]
}

/// The gain `K` of [`dvl_poles`] that puts a real closed-loop pole at `pole` (bisection on
/// `[lo, hi]`, where that pole moves monotonically with the gain); `None` if it does not.
pub fn dvl_gain_for_real_pole(pole: f64, lo: f64, hi: f64) -> Option<f64> {
    let real_near = |k: f64| -> Option<f64> {
        dvl_poles(k)
            .iter()
            .filter(|r| libm::fabs(r.im) < 1e-9 && r.re > 0.2 && r.re < 0.6)
            .map(|r| r.re)
            .next()
    };
    let (mut a, mut b) = (lo, hi);
    let (fa, fb) = (real_near(a)? - pole, real_near(b)? - pole);
    if fa * fb > 0.0 {
        return None;
    }
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        let fm = real_near(m)? - pole;
        if fm * fa > 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    Some(0.5 * (a + b))
}

/// The closed-loop frequency response `Ω̂/Ωd` of the [`dvl_poles`] model with gain `k` at
/// `f` Hz (sampled at 50 Hz): `L/(1 + L)` at `z = e^{j2πfT}`.
pub fn dvl_response(k: f64, f: f64) -> crate::linalg::Complex {
    let w = core::f64::consts::TAU * f * 0.02;
    let z = crate::linalg::Complex { re: libm::cos(w), im: libm::sin(w) };
    let c = |re: f64| crate::linalg::Complex { re, im: 0.0 };
    let num = z.sub(c(0.85)).mul(z.add(c(0.81))).mul(z.sub(c(1.0 / 3.0))).mul(c(k));
    let den = z.mul(z).mul(z.sub(c(0.534))).mul(z.sub(c(1.0)));
    num.div(den.add(num))
}
