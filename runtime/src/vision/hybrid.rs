//! Hybrid visual control of a major axis (book §8.1.6, eqs. 8.38–8.39): a joint swings
//! under computed torque along its quintic until the target comes into view of the
//! end-effector camera; a few fields later control passes to a visual PD law computed every
//! 20 ms, `θ̇d = iKp (iXd − iX) − iKv iẊ̂` (optionally with an integral term), whose velocity demand the 2 ms computed-torque
//! loop follows with the position error and trajectory feed-forward dropped (eq. 8.39).
//!
//! The camera translates: over the small angles near the target the image moves by
//! `x = r θ` (eq. 8.10), `r` the radius of camera rotation, seen with the translational lens
//! gain (0.766 mm/pixel at the working distance, §8.1), rasterised and measured by moments
//! like every other camera here, and reported one field late.

use crate::model::Dynamics;
use crate::plant::Arm;
use crate::servo::ComputedTorque;
use crate::sim::Block;
use crate::vision::Camera;

/// The hybrid controller of joint `joint` of an `N`-joint arm.
#[derive(Debug, Clone, Copy)]
pub struct Hybrid<const N: usize> {
    /// The computed-torque controller (2 ms) that runs throughout.
    pub inner: ComputedTorque<N>,
    /// The visually controlled joint.
    pub joint: usize,
    /// The camera: lens gain in pixel per metre of lateral displacement.
    pub camera: Camera,
    /// Radius of camera rotation about the joint's axis, m (eq. 8.9).
    pub radius: f64,
    /// The target's lateral position, m, in the same coordinate `r θ` (0 = the trajectory's
    /// end).
    pub target: f64,
    /// Visual proportional gain iKp, rad/s per pixel.
    pub kp: f64,
    /// Visual derivative gain iKv, rad/s per pixel/s.
    pub kv: f64,
    /// Visual integral gain iKi, rad/s per pixel·s (0: the book's PD law; it found some
    /// integral "helpful in the longer term" against friction). The integral runs only
    /// under visual control and, as in the feed-forward controller's eq. 7.62, only while
    /// the error is within `window`; it is reset outside.
    pub ki: f64,
    /// The integral's window, pixels.
    pub window: f64,
    /// Desired centroid iXd, pixels.
    pub desired: f64,
    /// Field period, s.
    pub field: f64,
    /// Fields from the first sighting to the switch to visual control (the book saw 4).
    pub switch_after: u32,
    ticks: u64,
    exposed: Option<f64>,
    previous: Option<f64>,
    integral: f64,
    sightings: u32,
    switched_at: Option<f64>,
    last_pixel: Option<f64>,
}

impl<const N: usize> Hybrid<N> {
    /// The controller around `inner` for `joint`, with `camera`, `radius`, `target` and
    /// the visual gains.
    pub fn new(
        inner: ComputedTorque<N>,
        joint: usize,
        (camera, radius, target): (Camera, f64, f64),
        (kp, kv): (f64, f64),
    ) -> Hybrid<N> {
        Hybrid {
            inner,
            joint: joint.min(N.saturating_sub(1)),
            camera,
            radius,
            target,
            kp,
            kv,
            ki: 0.0,
            window: 5.0,
            desired: 0.0,
            field: 0.02,
            switch_after: 4,
            ticks: 0,
            exposed: None,
            previous: None,
            integral: 0.0,
            sightings: 0,
            switched_at: None,
            last_pixel: None,
        }
    }

    /// When control passed to vision, s.
    pub fn switched_at(&self) -> Option<f64> {
        self.switched_at
    }

    /// The centroid last reported (pixels from the principal point), if the target is seen.
    pub fn pixel(&self) -> Option<f64> {
        self.last_pixel
    }

    /// One field at time `t` with the joint at `q` (rad): the vision system reports last
    /// field's centroid, the camera exposes, and once switched the visual law sets the
    /// velocity demand.
    fn field_sample(&mut self, t: f64, q: f64) {
        let reported = self.exposed;
        self.exposed = self.camera.measure(self.target - self.radius * q, 0.0).map(|m| m.0);
        self.last_pixel = reported;
        match reported {
            Some(x) => {
                self.sightings = self.sightings.saturating_add(1);
                if self.switched_at.is_none() && self.sightings > self.switch_after {
                    self.switched_at = Some(t);
                }
                if self.switched_at.is_some() {
                    // iẊ̂ by first difference of consecutive centroids (pixel/s).
                    let rate = self.previous.map_or(0.0, |p| (x - p) / self.field);
                    // Here iX = (target − r θ)/k grows as the camera falls behind, the
                    // opposite sign to the book's image axis, so eq. 8.38 reads
                    // θ̇d = iKp (iX − iXd) + iKv iẊ̂: PD on the error either way.
                    if libm::fabs(x - self.desired) < self.window {
                        self.integral += (x - self.desired) * self.field;
                    } else {
                        self.integral = 0.0;
                    }
                    let v = self.kp * (x - self.desired) + self.kv * rate + self.ki * self.integral;
                    if let Some(d) = self.inner.velocity_demand.get_mut(self.joint) {
                        *d = Some(v);
                    }
                }
                self.previous = Some(x);
            }
            None => {
                self.sightings = 0;
                self.previous = None;
                if self.switched_at.is_some() {
                    // Lost from view under visual control: stop the joint.
                    if let Some(d) = self.inner.velocity_demand.get_mut(self.joint) {
                        *d = Some(0.0);
                    }
                }
            }
        }
    }
}

impl<const N: usize, D: Dynamics<N>> Block<Arm<N, D>> for Hybrid<N> {
    fn period(&self) -> f64 {
        self.inner.period
    }

    fn update(&mut self, t: f64, plant: &Arm<N, D>, input: &mut [f64; N]) {
        let per_field = if self.inner.period > 0.0 {
            libm::round(self.field / self.inner.period).max(1.0) as u64
        } else {
            1
        };
        // A joint out of range (the field is public) leaves the swing to computed torque.
        if let (0, Some(&q)) = (self.ticks % per_field, plant.state.q.get(self.joint)) {
            self.field_sample(t, q);
        }
        self.ticks += 1;
        <ComputedTorque<N> as Block<Arm<N, D>>>::update(&mut self.inner, t, plant, input);
    }
}
