//! The camera and the vision system of the fixation loop (book §4.1, §6.3, appendix C):
//! a target projected onto the 512×512 sensor, rasterised as a binary blob (a pixel is set
//! when its centre lies inside the target's image), and its centroid taken from the region's
//! moments — accumulated run by run along the scanlines, as the APA-512 does, so no image
//! is stored and pixel quantisation is real.

/// Sensor size, pixels.
pub const SENSOR: usize = 512;

/// The moments of a binary region: `m00` (area), `m10`, `m01`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Moments {
    /// Pixel count.
    pub m00: f64,
    /// Σ x.
    pub m10: f64,
    /// Σ y.
    pub m01: f64,
}

impl Moments {
    /// The centroid `(x, y)`, or `None` for an empty region.
    pub fn centroid(&self) -> Option<(f64, f64)> {
        (self.m00 > 0.0).then(|| (self.m10 / self.m00, self.m01 / self.m00))
    }

    /// The sum of two regions' moments.
    pub fn add(&self, o: &Moments) -> Moments {
        Moments { m00: self.m00 + o.m00, m10: self.m10 + o.m10, m01: self.m01 + o.m01 }
    }
}

/// The moments of a disc of `radius` pixels centred at `(u, v)` (pixel coordinates: pixel
/// `(i, j)` covers `[i, i+1) × [j, j+1)`, its centre at `(i + ½, j + ½)`), clipped to the
/// sensor.
pub fn disc(u: f64, v: f64, radius: f64) -> Moments {
    let mut m = Moments::default();
    if !(u.is_finite() && v.is_finite() && radius.is_finite() && radius > 0.0) {
        return m;
    }
    let rows_from = libm::floor(v - radius).max(0.0) as i64;
    let rows_to = (libm::ceil(v + radius) as i64).min(SENSOR as i64 - 1);
    for j in rows_from..=rows_to {
        let y = j as f64 + 0.5;
        let dy = y - v;
        let h2 = radius * radius - dy * dy;
        if h2 < 0.0 {
            continue;
        }
        let h = libm::sqrt(h2);
        // Pixels whose centre x = i + ½ lies in [u − h, u + h].
        let a = (libm::ceil(u - h - 0.5) as i64).max(0);
        let b = (libm::floor(u + h - 0.5) as i64).min(SENSOR as i64 - 1);
        if b < a {
            continue;
        }
        let n = (b - a + 1) as f64;
        m.m00 += n;
        m.m10 += n * (a + b + 1) as f64 / 2.0;
        m.m01 += n * y;
    }
    m
}

/// The moments of the region a disc of `radius` pixels sweeps moving in a straight line
/// from `(u0, v0)` to `(u1, v1)` during the exposure (a capsule: the pixels whose centres lie
/// within `radius` of the segment), clipped to the sensor — motion blur (§6.4.5).
pub fn swept_disc(from: (f64, f64), to: (f64, f64), radius: f64) -> Moments {
    let ((u0, v0), (u1, v1)) = (from, to);
    let mut m = Moments::default();
    if ![u0, v0, u1, v1, radius].iter().all(|x| x.is_finite()) || radius <= 0.0 {
        return m;
    }
    let (du, dv) = (u1 - u0, v1 - v0);
    let len2 = du * du + dv * dv;
    if len2 < 1e-18 {
        return disc(u0, v0, radius);
    }
    let lo_x = (libm::floor(u0.min(u1) - radius).max(0.0)) as i64;
    let hi_x = (libm::ceil(u0.max(u1) + radius) as i64).min(SENSOR as i64 - 1);
    let lo_y = (libm::floor(v0.min(v1) - radius).max(0.0)) as i64;
    let hi_y = (libm::ceil(v0.max(v1) + radius) as i64).min(SENSOR as i64 - 1);
    let r2 = radius * radius;
    for j in lo_y..=hi_y {
        let y = j as f64 + 0.5;
        for i in lo_x..=hi_x {
            let x = i as f64 + 0.5;
            let t = (((x - u0) * du + (y - v0) * dv) / len2).clamp(0.0, 1.0);
            let (ex, ey) = (x - (u0 + t * du), y - (v0 + t * dv));
            if ex * ex + ey * ey <= r2 {
                m.m00 += 1.0;
                m.m10 += x;
                m.m01 += y;
            }
        }
    }
    m
}

/// The compound lens's nodal point (§6.3.2, eqs. 6.17–6.21): the camera rotates about a
/// point `radius` behind the nodal point, the target `distance` in front of it, so a
/// bearing error `e` appears at `φ = atan2((r + l) sin e, (r + l) cos e − r)` and images at
/// `αx f tan φ`: for small angles a lens gain `αx f (l + r)/l`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nodal {
    /// `αx f`, pixel/rad (634 for the book's lens and camera).
    pub alpha_f: f64,
    /// Distance from the rotation axis to the nodal point, m (86 mm measured).
    pub radius: f64,
    /// Distance from the nodal point to the target, m (610 mm in that experiment).
    pub distance: f64,
}

impl Nodal {
    /// The book's measurement: `αx f = 634`, `r = 86 mm`, `l = 610 mm`.
    pub const BOOK: Nodal = Nodal { alpha_f: 634.0, radius: 0.086, distance: 0.610 };

    /// The image-plane offset (pixels) of a bearing error `e` (rad).
    pub fn image(&self, e: f64) -> f64 {
        let big = self.radius + self.distance;
        let phi = libm::atan2(big * libm::sin(e), big * libm::cos(e) - self.radius);
        self.alpha_f * libm::tan(phi)
    }

    /// The small-angle lens gain `αx f (l + r)/l` (eq. 6.21), pixel/rad.
    pub fn klens(&self) -> f64 {
        self.alpha_f * (self.distance + self.radius) / self.distance
    }
}

/// A camera fixating by rotation: image-plane position from the bearing error (small
/// angles), `u = u0 + Klens (x_t − x_r)`, or through the lens's nodal point if one is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Lens gain, pixel/rad (708 measured for rotational fixation, §6.3).
    pub klens: f64,
    /// The image of the optical axis, pixels.
    pub principal: (f64, f64),
    /// The target's image radius, pixels.
    pub target_radius: f64,
    /// The lens geometry; `None`: the linear lens gain `klens`.
    pub nodal: Option<Nodal>,
}

impl Camera {
    /// The book's camera: Klens = 708 pixel/rad, axis at the sensor's centre, a target
    /// imaged 10 pixels in radius.
    pub const BOOK: Camera =
        Camera { klens: 708.0, principal: (256.0, 256.0), target_radius: 10.0, nodal: None };

    /// The image-plane offset (pixels from the principal point) of a bearing error (rad).
    pub fn image(&self, e: f64) -> f64 {
        match self.nodal {
            Some(n) => n.image(e),
            None => self.klens * e,
        }
    }

    /// The measured centroid (pixels, relative to the principal point) of a target at
    /// bearing error `(ex, ey)` rad; `None` when it is outside the sensor.
    pub fn measure(&self, ex: f64, ey: f64) -> Option<(f64, f64)> {
        let (u, v) = (self.principal.0 + self.image(ex), self.principal.1 + self.image(ey));
        let (x, y) = disc(u, v, self.target_radius).centroid()?;
        Some((x - self.principal.0, y - self.principal.1))
    }

    /// The measured centroid and area of a target whose bearing error moves from `from`
    /// to `to` during the exposure: the blob is the swept disc (motion blur, §6.4.5).
    pub fn measure_moving(&self, from: (f64, f64), to: (f64, f64)) -> Option<((f64, f64), f64)> {
        let p = |e: (f64, f64)| {
            (self.principal.0 + self.image(e.0), self.principal.1 + self.image(e.1))
        };
        let m = swept_disc(p(from), p(to), self.target_radius);
        let (x, y) = m.centroid()?;
        Some(((x - self.principal.0, y - self.principal.1), m.m00))
    }
}
