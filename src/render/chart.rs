//! Grouped bar charts (the accuracy benchmark's plot): plain SVG, deterministic bytes.

use std::fmt::Write;

/// One panel: a value per (group, series), `None` when not measured.
pub struct Panel<'a> {
    /// The panel's title.
    pub title: &'a str,
    /// Logarithmic value axis (values must be positive; zeros are drawn as empty).
    pub log: bool,
    /// `values[group][series]`.
    pub values: Vec<Vec<Option<f64>>>,
}

const COLORS: [&str; 6] = [
    "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
];

/// Panels stacked vertically, sharing the group labels (x axis) and the series legend.
///
/// ```
/// use penumbra::render::{bar_chart, Panel};
/// let p = Panel { title: "wrong", log: false, values: vec![vec![Some(2.0), Some(0.0)]] };
/// let svg = bar_chart(&["family"], &["f64", "exact"], &[p]);
/// assert!(svg.starts_with("<svg") && svg.contains("f64"));
/// ```
pub fn bar_chart(groups: &[&str], series: &[&str], panels: &[Panel]) -> String {
    let (w, ph, left, top, bottom) = (760.0, 220.0, 70.0, 40.0, 70.0);
    let height = top + panels.len() as f64 * (ph + 40.0) + bottom;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{height}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    for (k, name) in series.iter().enumerate() {
        let x = left + 130.0 * k as f64;
        let _ = writeln!(
            s,
            r#"<rect x="{x}" y="12" width="12" height="12" fill="{}"/><text x="{}" y="22">{name}</text>"#,
            COLORS[k % COLORS.len()],
            x + 16.0
        );
    }
    let gw = (w - left - 10.0) / groups.len().max(1) as f64;
    let bw = gw * 0.8 / series.len().max(1) as f64;
    for (pi, p) in panels.iter().enumerate() {
        let y0 = top + pi as f64 * (ph + 40.0) + 20.0;
        let vals: Vec<f64> = p.values.iter().flatten().flatten().copied().collect();
        let (lo, hi) = if p.log {
            let pos: Vec<f64> = vals.iter().copied().filter(|v| *v > 0.0).collect();
            let lo = pos.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = pos.iter().copied().fold(0.0, f64::max);
            if pos.is_empty() {
                (0.0, 1.0)
            } else {
                (
                    lo.log10().floor(),
                    hi.log10().ceil().max(lo.log10().floor() + 1.0),
                )
            }
        } else {
            // four gridlines at whole numbers
            let m = vals.iter().copied().fold(1.0, f64::max);
            (0.0, (m / 4.0).ceil() * 4.0)
        };
        let scale = |v: f64| {
            let t = if p.log {
                (v.log10() - lo) / (hi - lo)
            } else {
                v / hi
            };
            y0 + ph - ph * t.clamp(0.0, 1.0)
        };
        let _ = writeln!(
            s,
            r#"<text x="{left}" y="{}" font-weight="bold">{}</text>"#,
            y0 - 6.0,
            p.title
        );
        // axis ticks
        let ticks: Vec<f64> = if p.log {
            (lo as i32..=hi as i32).map(|e| 10f64.powi(e)).collect()
        } else {
            (0..=4).map(|i| hi * i as f64 / 4.0).collect()
        };
        for t in ticks {
            let y = scale(t);
            let _ = writeln!(
                s,
                r##"<line x1="{left}" x2="{}" y1="{y:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{}" y="{:.1}" text-anchor="end">{}</text>"##,
                w - 10.0,
                left - 4.0,
                y + 4.0,
                if p.log {
                    format!("{t:e}")
                } else {
                    format!("{t:.0}")
                }
            );
        }
        for (g, row) in p.values.iter().enumerate() {
            for (k, v) in row.iter().enumerate() {
                let Some(v) = *v else { continue };
                if p.log && v <= 0.0 {
                    continue;
                }
                let x = left + g as f64 * gw + gw * 0.1 + k as f64 * bw;
                let y = scale(v);
                let _ = writeln!(
                    s,
                    r#"<rect x="{x:.1}" y="{y:.1}" width="{:.1}" height="{:.1}" fill="{}"><title>{}: {v:.2}</title></rect>"#,
                    bw * 0.9,
                    (y0 + ph - y).max(0.0),
                    COLORS[k % COLORS.len()],
                    series[k]
                );
            }
        }
        let _ = writeln!(
            s,
            r#"<line x1="{left}" x2="{}" y1="{}" y2="{}" stroke="black"/>"#,
            w - 10.0,
            y0 + ph,
            y0 + ph
        );
    }
    let ylab = height - bottom + 16.0;
    for (g, name) in groups.iter().enumerate() {
        let x = left + g as f64 * gw + gw / 2.0;
        let _ = writeln!(
            s,
            r#"<text x="{x:.1}" y="{ylab}" text-anchor="end" transform="rotate(-30 {x:.1} {ylab})">{name}</text>"#
        );
    }
    s.push_str("</svg>\n");
    s
}
