//! A small hand-written SVG plotter: axes (linear or log), grid, polylines, markers, legend.

use std::fmt::Write;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Style {
    /// Polyline with markers.
    LineMarkers,
    /// Markers only.
    Markers,
    /// Dashed polyline without markers (references, fits).
    Dashed,
}

/// One data series.
#[derive(Clone, Debug)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
}

impl Series {
    pub fn new(name: &str, points: Vec<(f64, f64)>, style: Style) -> Series {
        Series {
            name: name.to_string(),
            points,
            style,
        }
    }
}

/// A plot: title, axis labels and scales, series.
#[derive(Clone, Debug)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_log: bool,
    pub y_log: bool,
    pub series: Vec<Series>,
    /// Horizontal reference lines (value, label).
    pub h_lines: Vec<(f64, String)>,
    /// Vertical reference lines (value, label).
    pub v_lines: Vec<(f64, String)>,
}

const COLORS: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
];
const W: f64 = 720.0;
const H: f64 = 460.0;
const LEFT: f64 = 80.0;
const RIGHT: f64 = 200.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 60.0;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Tick values and labels for an axis over [lo, hi] (in data units).
fn ticks(lo: f64, hi: f64, log: bool) -> Vec<(f64, String)> {
    if log {
        let (a, b) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        let step = ((b - a) as f64 / 8.0).ceil().max(1.0) as i32;
        (a..=b)
            .filter(|e| (e - a) % step == 0)
            .map(|e| (10f64.powi(e), format!("1e{e}")))
            .filter(|(v, _)| *v >= lo * 0.999 && *v <= hi * 1.001)
            .collect()
    } else {
        let span = hi - lo;
        let raw = span / 6.0;
        let mag = 10f64.powf(raw.log10().floor());
        let step = [1.0, 2.0, 5.0, 10.0]
            .iter()
            .map(|m| m * mag)
            .find(|s| *s >= raw)
            .unwrap_or(10.0 * mag);
        let mut v = (lo / step).ceil() * step;
        let mut out = Vec::new();
        while v <= hi + 1e-9 * span {
            let label = if step >= 1.0 && v.abs() < 1e6 {
                format!("{v:.0}")
            } else if step >= 0.01 && v.abs() < 1e6 {
                format!("{v:.2}")
            } else {
                format!("{v:.1e}")
            };
            out.push((v, label));
            v += step;
        }
        out
    }
}

impl Plot {
    pub fn new(title: &str, x_label: &str, y_label: &str, x_log: bool, y_log: bool) -> Plot {
        Plot {
            title: title.to_string(),
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            x_log,
            y_log,
            series: Vec::new(),
            h_lines: Vec::new(),
            v_lines: Vec::new(),
        }
    }

    pub fn add(&mut self, s: Series) -> &mut Plot {
        self.series.push(s);
        self
    }

    fn usable(&self, (x, y): (f64, f64)) -> bool {
        x.is_finite() && y.is_finite() && (!self.x_log || x > 0.0) && (!self.y_log || y > 0.0)
    }

    fn range(&self, pick: impl Fn((f64, f64)) -> f64, log: bool, extra: &[f64]) -> (f64, f64) {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for s in &self.series {
            for &p in &s.points {
                if self.usable(p) {
                    lo = lo.min(pick(p));
                    hi = hi.max(pick(p));
                }
            }
        }
        for &v in extra {
            if v.is_finite() && (!log || v > 0.0) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        if !lo.is_finite() {
            return if log { (0.1, 10.0) } else { (0.0, 1.0) };
        }
        if log {
            let (a, b) = (lo.log10().floor(), hi.log10().ceil());
            let b = if b <= a { a + 1.0 } else { b };
            (10f64.powf(a), 10f64.powf(b))
        } else {
            let pad = if hi > lo { 0.05 * (hi - lo) } else { 0.5 };
            (lo - pad, hi + pad)
        }
    }

    /// The SVG document.
    pub fn render(&self) -> String {
        let hv: Vec<f64> = self.h_lines.iter().map(|h| h.0).collect();
        let vv: Vec<f64> = self.v_lines.iter().map(|v| v.0).collect();
        let (x0, x1) = self.range(|p| p.0, self.x_log, &vv);
        let (y0, y1) = self.range(|p| p.1, self.y_log, &hv);
        let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
        let fx = |x: f64| -> f64 {
            let t = if self.x_log {
                (x.log10() - x0.log10()) / (x1.log10() - x0.log10())
            } else {
                (x - x0) / (x1 - x0)
            };
            LEFT + t * pw
        };
        let fy = |y: f64| -> f64 {
            let t = if self.y_log {
                (y.log10() - y0.log10()) / (y1.log10() - y0.log10())
            } else {
                (y - y0) / (y1 - y0)
            };
            TOP + (1.0 - t) * ph
        };
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12">"#
        );
        let _ = writeln!(s, r#"<rect width="{W}" height="{H}" fill="white"/>"#);
        let _ = writeln!(
            s,
            r#"<text x="{}" y="22" text-anchor="middle" font-size="14" font-weight="bold">{}</text>"#,
            LEFT + pw / 2.0,
            escape(&self.title)
        );
        // Grid and ticks.
        for (v, label) in ticks(x0, x1, self.x_log) {
            let x = fx(v);
            let _ = writeln!(
                s,
                r##"<line x1="{x:.1}" y1="{TOP}" x2="{x:.1}" y2="{:.1}" stroke="#ddd"/><text x="{x:.1}" y="{:.1}" text-anchor="middle">{label}</text>"##,
                TOP + ph,
                TOP + ph + 16.0
            );
        }
        for (v, label) in ticks(y0, y1, self.y_log) {
            let y = fy(v);
            let _ = writeln!(
                s,
                r##"<line x1="{LEFT}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{:.1}" y="{:.1}" text-anchor="end">{label}</text>"##,
                LEFT + pw,
                LEFT - 6.0,
                y + 4.0
            );
        }
        let _ = writeln!(
            s,
            r#"<rect x="{LEFT}" y="{TOP}" width="{pw}" height="{ph}" fill="none" stroke="black"/>"#
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
            LEFT + pw / 2.0,
            H - 18.0,
            escape(&self.x_label)
        );
        let _ = writeln!(
            s,
            r#"<text x="18" y="{}" text-anchor="middle" transform="rotate(-90 18 {})">{}</text>"#,
            TOP + ph / 2.0,
            TOP + ph / 2.0,
            escape(&self.y_label)
        );
        for (v, label) in &self.h_lines {
            if self.y_log && *v <= 0.0 {
                continue;
            }
            let y = fy(*v);
            let _ = writeln!(
                s,
                r##"<line x1="{LEFT}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#555" stroke-dasharray="2,3"/><text x="{:.1}" y="{:.1}" fill="#555" text-anchor="end">{}</text>"##,
                LEFT + pw,
                LEFT + pw - 4.0,
                y - 4.0,
                escape(label)
            );
        }
        for (v, label) in &self.v_lines {
            if self.x_log && *v <= 0.0 {
                continue;
            }
            let x = fx(*v);
            let _ = writeln!(
                s,
                r##"<line x1="{x:.1}" y1="{TOP}" x2="{x:.1}" y2="{:.1}" stroke="#555" stroke-dasharray="2,3"/><text x="{:.1}" y="{:.1}" fill="#555">{}</text>"##,
                TOP + ph,
                x + 4.0,
                TOP + 14.0,
                escape(label)
            );
        }
        // Series.
        for (k, series) in self.series.iter().enumerate() {
            let color = COLORS[k % COLORS.len()];
            let pts: Vec<(f64, f64)> = series
                .points
                .iter()
                .copied()
                .filter(|&p| self.usable(p))
                .map(|(x, y)| (fx(x), fy(y)))
                .collect();
            if series.style != Style::Markers && pts.len() > 1 {
                let list: Vec<String> = pts.iter().map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
                let dash = if series.style == Style::Dashed {
                    r#" stroke-dasharray="6,4""#
                } else {
                    ""
                };
                let _ = writeln!(
                    s,
                    r#"<polyline points="{}" fill="none" stroke="{color}" stroke-width="1.5"{dash}/>"#,
                    list.join(" ")
                );
            }
            if series.style != Style::Dashed {
                for (x, y) in &pts {
                    let _ = writeln!(s, "{}", marker(k, *x, *y, color));
                }
            }
            // Legend entry.
            let ly = TOP + 10.0 + 20.0 * k as f64;
            let lx = LEFT + pw + 12.0;
            let dash = if series.style == Style::Dashed {
                r#" stroke-dasharray="6,4""#
            } else {
                ""
            };
            if series.style != Style::Markers {
                let _ = writeln!(
                    s,
                    r#"<line x1="{lx}" y1="{ly}" x2="{}" y2="{ly}" stroke="{color}" stroke-width="1.5"{dash}/>"#,
                    lx + 24.0
                );
            }
            if series.style != Style::Dashed {
                let _ = writeln!(s, "{}", marker(k, lx + 12.0, ly, color));
            }
            let _ = writeln!(
                s,
                r#"<text x="{}" y="{}">{}</text>"#,
                lx + 30.0,
                ly + 4.0,
                escape(&series.name)
            );
        }
        s.push_str("</svg>\n");
        s
    }
}

fn marker(k: usize, x: f64, y: f64, color: &str) -> String {
    match k % 4 {
        0 => format!(r#"<circle cx="{x:.1}" cy="{y:.1}" r="3.5" fill="{color}"/>"#),
        1 => format!(
            r#"<rect x="{:.1}" y="{:.1}" width="7" height="7" fill="{color}"/>"#,
            x - 3.5,
            y - 3.5
        ),
        2 => format!(
            r#"<polygon points="{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}" fill="{color}"/>"#,
            x,
            y - 4.5,
            x - 4.0,
            y + 3.5,
            x + 4.0,
            y + 3.5
        ),
        _ => format!(
            r#"<polygon points="{:.1},{:.1} {:.1},{:.1} {:.1},{:.1} {:.1},{:.1}" fill="none" stroke="{color}" stroke-width="1.5"/>"#,
            x,
            y - 4.5,
            x + 4.5,
            y,
            x,
            y + 4.5,
            x - 4.5,
            y
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_ticks_are_decades_inside_the_range() {
        let t = ticks(1e-3, 1e2, true);
        assert_eq!(t.first().unwrap().1, "1e-3");
        assert_eq!(t.last().unwrap().1, "1e2");
    }

    #[test]
    fn a_plot_skips_points_a_log_axis_cannot_show() {
        let mut p = Plot::new("t", "x", "y", true, true);
        p.add(Series::new(
            "a",
            vec![(1.0, 1.0), (0.0, 2.0), (10.0, f64::NAN), (100.0, 5.0)],
            Style::LineMarkers,
        ));
        let svg = p.render();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<circle").count(), 2 + 1); // two points and the legend
        assert!(!svg.contains("NaN"));
    }
}
