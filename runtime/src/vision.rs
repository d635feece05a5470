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

/// A camera fixating by rotation: image-plane position from the bearing error (small
/// angles), `u = u0 + Klens (x_t − x_r)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Lens gain, pixel/rad (708 measured for rotational fixation, §6.3).
    pub klens: f64,
    /// The image of the optical axis, pixels.
    pub principal: (f64, f64),
    /// The target's image radius, pixels.
    pub target_radius: f64,
}

impl Camera {
    /// The book's camera: Klens = 708 pixel/rad, axis at the sensor's centre, a target
    /// imaged 10 pixels in radius.
    pub const BOOK: Camera =
        Camera { klens: 708.0, principal: (256.0, 256.0), target_radius: 10.0 };

    /// The measured centroid (pixels, relative to the principal point) of a target at
    /// bearing error `(ex, ey)` rad; `None` when it is outside the sensor.
    pub fn measure(&self, ex: f64, ey: f64) -> Option<(f64, f64)> {
        let (u, v) = (self.principal.0 + self.klens * ex, self.principal.1 + self.klens * ey);
        let (x, y) = disc(u, v, self.target_radius).centroid()?;
        Some((x - self.principal.0, y - self.principal.1))
    }
}
