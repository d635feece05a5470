//! The Unimate digital position loop (book §2.3.6, Figs. 2.22–2.26): host setpoints in
//! encoder counts every `2^N` servo periods, linearly interpolated at the 924 µs servo rate;
//! `v_DAC = (10/2048)(e_d − e_m)` through the 12-bit DAC; then, in analog electronics, a
//! gain/integral stage and the lead network `13(s + 37.3)/(s + 373)` (eq. 2.81) produce the
//! velocity demand, limited to ±10 V, for the analog velocity loop.
//!
//! The text lost the stage's exact form. Modelled here (and said in the reproduction
//! notes): a gain `Ks = 11.3 / 1.3` so that lead and stage give the stated DC gain of 11.3
//! (eq. 2.83), plus, while on station (within 50 counts of the setpoint, §8.1), an integral
//! path `303/(s + 1)` of `v_DAC` (Fig. 2.26), whose input Fig. 2.26's switch sets to 0
//! when the axis leaves station: its state is not reset ("bumpless" switching) but relaxes
//! with the lag's 1 s time constant.

use crate::plant::Axis;
use crate::servo::VelocityLoop;

/// The servo period, s.
pub const T_SERVO: f64 = 924e-6;

/// Lead network `13(s + 37.3)/(s + 373) = 13 − 4364.1/(s + 373)` as a state `x' = −373 x + u`.
const LEAD_HF: f64 = 13.0;
const LEAD_POLE: f64 = 373.0;
const LEAD_RESIDUE: f64 = 13.0 * (373.0 - 37.3);

/// The joint's digital position loop and its analog compensation, driving a velocity loop.
#[derive(Debug, Clone, Copy)]
pub struct PositionLoop {
    /// The analog velocity loop it commands.
    pub velocity_loop: VelocityLoop,
    /// Gain of the stage before the lead network.
    pub stage_gain: f64,
    /// Gain of the on-station integral path `k/(s + 1)`; 0 disables integral action (a state
    /// built up before relaxes).
    pub integral_gain: f64,
    /// Position error (counts) within which the axis is on station.
    pub station: f64,
    /// Host setpoint interval, in servo periods (`2^N`, N = 2…7).
    pub setpoint_every: u32,
    lead: f64,
    integral: f64,
    dac: f64,
    on_station: bool,
    clock: f64,
    ticks: u64,
    setpoint_prev: f64,
    setpoint_next: f64,
}

impl PositionLoop {
    /// The Unimate loop with the book's constants; `integral` enables on-station integral action.
    pub fn new(setpoint_every: u32, integral: bool) -> PositionLoop {
        PositionLoop {
            velocity_loop: VelocityLoop::PUMA,
            stage_gain: 11.3 / 1.3,
            integral_gain: if integral { 303.0 } else { 0.0 },
            station: 50.0,
            setpoint_every: setpoint_every.max(1),
            lead: 0.0,
            integral: 0.0,
            dac: 0.0,
            on_station: false,
            clock: 0.0,
            ticks: 0,
            setpoint_prev: 0.0,
            setpoint_next: 0.0,
        }
    }

    /// Starts at the setpoint `counts` (both the previous and the next host setpoint).
    pub fn hold(&mut self, counts: f64) {
        self.setpoint_prev = counts;
        self.setpoint_next = counts;
    }

    /// The DAC voltage last written (V).
    pub fn dac(&self) -> f64 {
        self.dac
    }

    /// True while on station.
    pub fn on_station(&self) -> bool {
        self.on_station
    }

    /// The servo ticks done so far.
    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    /// The velocity demand (V) the analog electronics produce now.
    pub fn velocity_demand(&self) -> f64 {
        let u = self.stage_gain * self.dac + self.integral;
        crate::linalg::clamp(
            LEAD_HF * u - LEAD_RESIDUE * self.lead,
            -self.velocity_loop.demand_limit,
            self.velocity_loop.demand_limit,
        )
    }

    /// Advances `dt` (much shorter than the servo period): a servo tick when one falls due,
    /// with `setpoint(tick)` asked for a new host setpoint (counts) every `setpoint_every`
    /// ticks; then the analog states. Returns the current demand for the axis's drive.
    pub fn step(&mut self, dt: f64, axis: &Axis, setpoint: &mut dyn FnMut(u64) -> f64) -> f64 {
        if !(dt.is_finite() && dt > 0.0) {
            return 0.0;
        }
        self.clock += dt;
        while self.clock >= T_SERVO {
            self.clock -= T_SERVO;
            let every = u64::from(self.setpoint_every);
            if self.ticks.is_multiple_of(every) {
                self.setpoint_prev = self.setpoint_next;
                let s = setpoint(self.ticks / every);
                if s.is_finite() {
                    self.setpoint_next = s;
                }
            }
            let phase = ((self.ticks % every) + 1) as f64 / every as f64;
            let demand = self.setpoint_prev + (self.setpoint_next - self.setpoint_prev) * phase;
            let count = axis.drive.count();
            let measured = if count > 0.0 { libm::floor(axis.theta / count) } else { 0.0 };
            let error = libm::round(demand) - measured;
            // 12-bit DAC: 10/2048 V per count of error, -10 V ... 9.995 V.
            self.dac = crate::linalg::clamp(error * 10.0 / 2048.0, -10.0, 10.0 - 10.0 / 2048.0);
            self.on_station = libm::fabs(error) < self.station;
            self.ticks += 1;
        }
        // Analog parts (forward Euler at the fine step).
        let u = self.stage_gain * self.dac + self.integral;
        self.lead += dt * (u - LEAD_POLE * self.lead);
        // Fig. 2.26's switch picks the integral block's input: v_DAC on station, 0 off it,
        // where the lag 303/(s + 1) then relaxes with its 1 s time constant.
        let input = if self.on_station { self.integral_gain * self.dac } else { 0.0 };
        self.integral += dt * (input - self.integral);
        if !self.lead.is_finite() || !self.integral.is_finite() {
            self.lead = 0.0;
            self.integral = 0.0;
        }
        self.velocity_loop.current_demand(axis, self.velocity_demand())
    }
}
