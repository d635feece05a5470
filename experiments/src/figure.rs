//! Figures in the book's style (Figs. 2.16, 2.20, 7.5, 7.9, 7.34, 8.3, 8.12): panels stacked
//! over a shared time axis, black on white, the response solid and the demand dotted, a
//! caption underneath; written as SVG through plotters. One function per kind of figure:
//! [`series`] (every servo run), [`fixation`], [`two_axis`], [`histogram`].

use std::path::Path;

use plotters::prelude::*;

use crate::{Error, Series};

/// How a curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// The measured or simulated response.
    Solid,
    /// The demand or the reference.
    Dotted,
    /// A second response, in grey.
    Grey,
}

/// One curve: its legend label, style and points (NaN values leave gaps).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Its legend label (empty: none).
    pub label: String,
    /// How it is drawn.
    pub style: Style,
    /// Its points.
    pub points: Vec<(f64, f64)>,
}

/// One panel: its y-axis label and curves.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The y axis's label.
    pub y_label: String,
    /// Its curves.
    pub curves: Vec<Curve>,
    /// A logarithmic x axis (frequency responses).
    pub log_x: bool,
}

/// Writes `panels` stacked, sharing the x axis labelled `x_label`, with `caption` below.
pub fn write(file: &Path, panels: &[Panel], x_label: &str, caption: &str) -> Result<(), Error> {
    let draw = || -> Result<(), Box<dyn std::error::Error>> {
        let lines = wrap(caption, 105);
        let foot_height = 30 + 18 * lines.len() as u32;
        let height = 10 + foot_height + 260 * panels.len() as u32;
        let root = SVGBackend::new(file, (760, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let (body, foot) = root.split_vertically(height - foot_height);
        for (k, line) in lines.iter().enumerate() {
            let y = 15 + 18 * k as i32;
            foot.draw(&Text::new(line.clone(), (20, y), ("serif", 14).into_font()))?;
        }
        let (x0, x1) = panels
            .iter()
            .flat_map(|p| p.curves.iter().flat_map(|c| c.points.iter().map(|q| q.0)))
            .filter(|x| x.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
        let (x0, x1) = if x0 < x1 { (x0, x1) } else { (0.0, 1.0) };
        let areas = body.split_evenly((panels.len(), 1));
        for (i, (panel, area)) in panels.iter().zip(&areas).enumerate() {
            let (y0, y1) = panel
                .curves
                .iter()
                .flat_map(|c| c.points.iter().map(|q| q.1))
                .filter(|y| y.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| (a.min(y), b.max(y)));
            let (y0, y1) = if y0 < y1 { (y0, y1) } else { (y0 - 1.0, y0 + 1.0) };
            let (y0, y1) = if y0.is_finite() { (y0, y1) } else { (-1.0, 1.0) };
            let pad = 0.08 * (y1 - y0);
            let last = i + 1 == panels.len();
            let y_tick = |y: &f64| tick(*y, y1 - y0);
            let mut builder = ChartBuilder::on(area);
            builder.margin(12).x_label_area_size(if last { 40 } else { 25 }).y_label_area_size(70);
            let style = |s: Style| match s {
                Style::Solid => BLACK.stroke_width(1),
                Style::Dotted => BLACK.stroke_width(1),
                Style::Grey => RGBColor(140, 140, 140).stroke_width(1),
            };
            macro_rules! curves {
                ($chart:expr) => {{
                    let c = &mut $chart;
                    for curve in &panel.curves {
                        // Split at NaN so gaps stay gaps.
                        let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
                        for &(x, y) in &curve.points {
                            if x.is_finite() && y.is_finite() {
                                runs.last_mut().unwrap().push((x, y));
                            } else if !runs.last().unwrap().is_empty() {
                                runs.push(Vec::new());
                            }
                        }
                        let mut first = true;
                        for run in runs.into_iter().filter(|r| !r.is_empty()) {
                            let st = style(curve.style);
                            let drawn = if curve.style == Style::Dotted {
                                c.draw_series(DashedLineSeries::new(run, 3, 3, st))?
                            } else {
                                c.draw_series(LineSeries::new(run, st))?
                            };
                            if first && !curve.label.is_empty() {
                                let dotted = curve.style == Style::Dotted;
                                drawn.label(curve.label.clone()).legend(move |(x, y)| {
                                    if dotted {
                                        PathElement::new(vec![(x, y), (x + 6, y)], st)
                                    } else {
                                        PathElement::new(vec![(x, y), (x + 20, y)], st)
                                    }
                                });
                                first = false;
                            }
                        }
                    }
                    if panel.curves.iter().any(|c| !c.label.is_empty()) {
                        c.configure_series_labels()
                            .position(SeriesLabelPosition::UpperRight)
                            .background_style(WHITE)
                            .border_style(BLACK)
                            .label_font(("serif", 13))
                            .draw()?;
                    }
                }};
            }
            // The chart on an x axis of either kind (linear, or log for frequencies).
            macro_rules! chart {
                ($x:expr) => {{
                    let mut chart = builder.build_cartesian_2d($x, (y0 - pad)..(y1 + pad))?;
                    let mut mesh = chart.configure_mesh();
                    mesh.disable_mesh()
                        .y_desc(panel.y_label.as_str())
                        .y_label_formatter(&y_tick)
                        .label_style(("serif", 13));
                    if last {
                        mesh.x_desc(x_label);
                    }
                    mesh.draw()?;
                    curves!(chart);
                }};
            }
            if panel.log_x { chart!((x0.max(1e-6)..x1).log_scale()) } else { chart!(x0..x1) }
        }
        root.present()?;
        Ok(())
    };
    draw().map_err(|e| Error::Figure {
        file: file.to_path_buf(),
        what: "plot",
        message: e.to_string(),
    })
}

/// A curve from columns `x` and `y` of `rows`.
pub fn curve<R: AsRef<[f64]>>(
    label: &str,
    style: Style,
    rows: &[R],
    (x, y): (usize, usize),
) -> Curve {
    Curve {
        label: label.to_string(),
        style,
        points: rows.iter().map(|r| (r.as_ref()[x], r.as_ref()[y])).collect(),
    }
}

/// `text` broken at spaces into lines of at most `width` characters (a longer word stays
/// whole on its own line).
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = vec![String::new()];
    for word in text.split_whitespace() {
        let line = lines.last_mut().expect("never empty");
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(word.to_string());
        } else {
            if !line.is_empty() {
                line.push(' ');
            }
            line.push_str(word);
        }
    }
    lines
}

/// A tick label: `y` rounded to the decimals the axis's `range` needs, then written as
/// [`crate::num`] writes numbers (trailing zeros dropped, exponents when huge,
/// never "-0").
fn tick(y: f64, range: f64) -> String {
    let decimals = (2.0 - range.abs().max(1e-12).log10().floor()).clamp(0.0, 12.0);
    let scale = 10f64.powf(decimals);
    crate::num((y * scale).round() / scale)
}

/// A servo series as a book-style figure: columns grouped into panels by their unit (the
/// suffix after the quantity's name), demands dotted, responses solid.
pub fn series(file: &Path, s: &Series) -> Result<(), Error> {
    // (quantity, unit): "qd_rad_s" is the quantity "qd" in rad/s.
    let split = |c: &str| {
        ["_rad_s", "_radm_s", "_rad", "_Nm", "_A", "_V", "_px", "_dB", "_deg", "_counts"]
            .iter()
            .find(|u| c.ends_with(*u))
            .map_or((c.replace('_', " "), c.to_string()), |u| {
                (c[..c.len() - u.len()].replace('_', " "), u[1..].replace('_', "/"))
            })
    };
    let mut panels: Vec<Panel> = Vec::new();
    for (i, c) in s.columns.iter().enumerate() {
        let (quantity, u) = split(c);
        let curve = Curve {
            label: quantity,
            style: if c.contains("demand") { Style::Dotted } else { Style::Solid },
            points: joined_if_sampled(s.rows.iter().map(|r| (r[0], r[i + 1])).collect()),
        };
        match panels.last_mut() {
            Some(p) if p.y_label == u => p.curves.push(curve),
            _ => panels.push(Panel { y_label: u, curves: vec![curve], log_x: s.x == "f_Hz" }),
        }
    }
    let x_label = if s.x == "f_Hz" { "Frequency (Hz)" } else { "Time (s)" };
    write(file, &panels, x_label, &s.title)
}

/// `points` as a curve draws them: a series with values at few rows is sampled data (the
/// centroid, once a field, in 2 ms rows), so its samples are joined instead of left as
/// isolated points between NaN gaps; a series with values at most rows keeps its gaps.
fn joined_if_sampled(mut points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if points.iter().filter(|p| p.1.is_finite()).count() * 5 < points.len() {
        points.retain(|p| p.1.is_finite());
    }
    points
}

/// A panel over time of the curves `(label, style, column)` of `rows` (column 0 is time).
fn panel<R: AsRef<[f64]>>(y_label: &str, rows: &[R], curves: &[(&str, Style, usize)]) -> Panel {
    Panel {
        y_label: y_label.into(),
        curves: curves.iter().map(|&(l, st, k)| curve(l, st, rows, (0, k))).collect(),
        log_x: false,
    }
}

/// A fixation run's rows (time, target, camera, pixel error, axis demand, target-velocity
/// estimate) as the book's Figs. 7.5, 7.9 and 7.34 show them: target and camera angle over
/// the image-plane error, the velocities on top for the feed-forward controller.
pub fn fixation(file: &Path, rows: &[[f64; 6]], caption: &str) -> Result<(), Error> {
    let mut panels = Vec::new();
    if rows.iter().any(|r| r[4].is_finite()) {
        let v = [("axis demand", Style::Solid, 4), ("target velocity estimate", Style::Dotted, 5)];
        panels.push(panel("Velocity (rad/s)", rows, &v));
    }
    panels.push(panel(
        "Angle (rad)",
        rows,
        &[("camera", Style::Solid, 2), ("target", Style::Dotted, 1)],
    ));
    panels.push(panel("Error (pixel)", rows, &[("", Style::Solid, 3)]));
    write(file, &panels, "Time (s)", caption)
}

/// A two-axis run's rows (time, target pan and tilt, camera pan and tilt, x and y pixel
/// errors): pan, tilt and the errors (Figs. 7.35–7.39).
pub fn two_axis(file: &Path, rows: &[[f64; 7]], caption: &str) -> Result<(), Error> {
    let panels = [
        panel("Pan (rad)", rows, &[("camera", Style::Solid, 3), ("target", Style::Dotted, 1)]),
        panel("Tilt (rad)", rows, &[("camera", Style::Solid, 4), ("target", Style::Dotted, 2)]),
        panel("Error (pixel)", rows, &[("x (pan)", Style::Solid, 5), ("y (tilt)", Style::Grey, 6)]),
    ];
    write(file, &panels, "Time (s)", caption)
}

/// A histogram of `values` in bins of a quarter decade of their log10 (Fig. 2.32's spread
/// of the torque coefficients), titled `title`.
pub fn histogram(file: &Path, title: &str, values: &[f64]) -> Result<(), Error> {
    let logs: Vec<f64> = values.iter().map(|c| c.abs().log10()).filter(|v| v.is_finite()).collect();
    let lo = logs.iter().copied().fold(f64::INFINITY, f64::min).floor() as i32;
    let hi = logs.iter().copied().fold(f64::NEG_INFINITY, f64::max).ceil() as i32;
    let (lo, hi) = if lo < hi { (lo, hi) } else { (-1, 1) };
    let bins_per_decade = 4;
    let nbins = ((hi - lo) * bins_per_decade) as usize;
    let mut counts = vec![0u32; nbins.max(1)];
    for v in &logs {
        let b = (((v - lo as f64) * bins_per_decade as f64) as usize).min(counts.len() - 1);
        counts[b] += 1;
    }
    let ymax = counts.iter().copied().max().unwrap_or(1).max(1);
    let plot = || -> Result<(), Box<dyn std::error::Error>> {
        let root = SVGBackend::new(file, (800, 480)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(lo as f64..hi as f64, 0u32..ymax + ymax / 10 + 1)?;
        chart.configure_mesh().x_desc("log10 |coefficient|").y_desc("terms").draw()?;
        chart.draw_series(counts.iter().enumerate().map(|(b, &c)| {
            let x0 = lo as f64 + b as f64 / bins_per_decade as f64;
            let x1 = x0 + 1.0 / bins_per_decade as f64;
            Rectangle::new([(x0, 0), (x1, c)], BLUE.mix(0.6).filled())
        }))?;
        root.present()?;
        Ok(())
    };
    plot().map_err(|e| Error::Figure {
        file: file.to_path_buf(),
        what: "histogram",
        message: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn tick_labels_are_short_and_never_negative_zero() {
        use super::tick;
        assert_eq!(tick(-0.0001, 2.0), "0");
        assert_eq!(tick(0.45, 0.6), "0.45");
        assert_eq!(tick(10.0, 12.0), "10");
        assert_eq!(tick(-1.8, 2.0), "-1.8");
        assert_eq!(tick(2.5e-4, 1e-3), "0.00025");
        assert_eq!(tick(0.30000000000000004, 1.0), "0.3");
        assert_eq!(tick(2e8, 1e9), "2.00000e8");
    }

    #[test]
    fn sampled_series_are_joined_and_gaps_in_dense_ones_kept() {
        let sampled: Vec<(f64, f64)> =
            (0..100).map(|k| (k as f64, if k % 10 == 0 { 1.0 } else { f64::NAN })).collect();
        assert_eq!(super::joined_if_sampled(sampled).len(), 10);
        let dense: Vec<(f64, f64)> =
            (0..100).map(|k| (k as f64, if k == 50 { f64::NAN } else { 1.0 })).collect();
        assert_eq!(super::joined_if_sampled(dense).len(), 100);
    }

    #[test]
    fn captions_wrap_at_spaces() {
        let lines = super::wrap("aa bb cc dddddddd e", 5);
        assert_eq!(lines, ["aa bb", "cc", "dddddddd", "e"]);
        assert_eq!(super::wrap("", 5), [""]);
    }
}
