//! PNG figures of a closed-loop run, after the paper's Figs. 7–10 (side and
//! top views of the trajectories with the obstacles' danger zones), 21–22
//! (thrusts and rudder angles), 23 (inter-vehicle distances), 24 (distance
//! to the nearest danger zone) and 25 (prediction window length).
//!
//! Drawn with `plotters`' bitmap backend; the text uses the DejaVu Sans font
//! embedded in the binary, so no system font is needed.

use auv_formation::geom::Sphere;
use auv_formation::sim::PeriodRecord;
use auv_formation::{Error, Result};
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

const FONT: &str = "sans-serif";
static FONT_INIT: Once = Once::new();

/// Registers the embedded DejaVu Sans as plotters' `sans-serif` (once per
/// process; every figure of the command uses it).
pub(crate) fn init_font() {
    FONT_INIT.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, bytes);
    });
}

fn err(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::io(
        path,
        std::io::Error::other(format!("cannot draw the figure: {e}")),
    )
}

const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

/// One curve.
struct Series {
    name: String,
    points: Vec<(f64, f64)>,
    dashed: bool,
}

fn bounds(series: &[Series], extra: &[(f64, f64)]) -> (f64, f64, f64, f64) {
    let mut b = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in series.iter().flat_map(|s| s.points.iter()).chain(extra) {
        if p.0.is_finite() && p.1.is_finite() {
            b.0 = b.0.min(p.0);
            b.1 = b.1.max(p.0);
            b.2 = b.2.min(p.1);
            b.3 = b.3.max(p.1);
        }
    }
    if !b.0.is_finite() {
        return (0.0, 1.0, 0.0, 1.0);
    }
    let px = ((b.1 - b.0) * 0.05).max(1e-3);
    let py = ((b.3 - b.2) * 0.05).max(1e-3);
    (b.0 - px, b.1 + px, b.2 - py, b.3 + py)
}

fn line_chart(
    path: &Path,
    title: &str,
    xlabel: &str,
    ylabel: &str,
    series: &[Series],
    circles: &[((f64, f64), f64, String)],
    equal_axes: bool,
) -> Result<()> {
    init_font();
    let root = BitMapBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    let mut extra = Vec::new();
    for ((x, y), r, _) in circles {
        extra.push((x - r, y - r));
        extra.push((x + r, y + r));
    }
    let (mut x0, mut x1, mut y0, mut y1) = bounds(series, &extra);
    if equal_axes {
        // keep the aspect ratio of the plotting area (≈ 900 × 600 px)
        let (w, h) = (x1 - x0, y1 - y0);
        let ratio = 1.5;
        if w / h > ratio {
            let c = 0.5 * (y0 + y1);
            y0 = c - 0.5 * w / ratio;
            y1 = c + 0.5 * w / ratio;
        } else {
            let c = 0.5 * (x0 + x1);
            x0 = c - 0.5 * h * ratio;
            x1 = c + 0.5 * h * ratio;
        }
    }
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FONT, 24))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(path, e))?;
    chart
        .configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .draw()
        .map_err(|e| err(path, e))?;
    for (k, ((x, y), r, name)) in circles.iter().enumerate() {
        let pts: Vec<(f64, f64)> = (0..=72)
            .map(|i| {
                let a = i as f64 / 72.0 * std::f64::consts::TAU;
                (x + r * a.cos(), y + r * a.sin())
            })
            .collect();
        let style = RGBColor(200, 60, 60).mix(0.5);
        chart
            .draw_series(std::iter::once(Polygon::new(
                pts.clone(),
                RGBColor(230, 120, 120).mix(0.15).filled(),
            )))
            .map_err(|e| err(path, e))?;
        let s = chart
            .draw_series(LineSeries::new(pts, style.stroke_width(1)))
            .map_err(|e| err(path, e))?;
        if k == 0 {
            s.label(name.clone()).legend(|(x, y)| {
                Rectangle::new(
                    [(x, y - 5), (x + 15, y + 5)],
                    RGBColor(230, 120, 120).filled(),
                )
            });
        }
    }
    for (k, s) in series.iter().enumerate() {
        let color = COLORS[k % COLORS.len()];
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        let drawn = if s.dashed {
            chart
                .draw_series(DashedLineSeries::new(pts, 6, 4, color.stroke_width(1)))
                .map_err(|e| err(path, e))?
        } else {
            chart
                .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                .map_err(|e| err(path, e))?
        };
        drawn.label(s.name.clone()).legend(move |(x, y)| {
            PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
        });
    }
    chart
        .configure_series_labels()
        .label_font((FONT, 14))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| err(path, e))?;
    root.present().map_err(|e| err(path, e))?;
    Ok(())
}

/// Write every figure of a run into `dir`: `trajectories_top.png`,
/// `trajectories_side.png`, `distances.png`, `danger_distance.png`,
/// `window.png`, `thrust.png`, `rudder.png`.
///
/// `names` are the vehicles' names; `danger` the obstacle danger distance
/// R_danger (added to each radius) and `vehicle_danger` the vehicles'.
///
/// # Errors
/// [`Error::Io`] when a file cannot be written or drawn.
pub fn write_figures(
    dir: &Path,
    records: &[PeriodRecord],
    names: &[String],
    danger: f64,
    vehicle_danger: f64,
) -> Result<()> {
    if records.is_empty() {
        return Ok(());
    }
    let n = records[0].vehicles.len();
    let name = |i: usize| names.get(i).cloned().unwrap_or_else(|| format!("V{i}"));
    let per_vehicle = |f: &dyn Fn(&PeriodRecord, usize) -> (f64, f64)| -> Vec<Series> {
        (0..n)
            .map(|i| Series {
                name: name(i),
                points: records.iter().map(|r| f(r, i)).collect(),
                dashed: false,
            })
            .collect()
    };
    // obstacles' danger zones at the start and at the end, and their paths
    let first = &records[0];
    let last = &records[records.len() - 1];
    let zones = |view: fn(&[f64; 3]) -> (f64, f64)| -> Vec<((f64, f64), f64, String)> {
        let mut v = Vec::new();
        for (c, r) in first.obstacles.iter().chain(&last.obstacles) {
            let zone = Sphere::new(*c, *r);
            v.push((
                view(c),
                zone.danger_radius(danger),
                "danger zones (start, end)".to_string(),
            ));
        }
        v
    };
    let obstacle_paths = |view: fn(&[f64; 3]) -> (f64, f64)| -> Vec<Series> {
        (0..first.obstacles.len())
            .map(|l| Series {
                name: format!("obstacle {} path", l + 1),
                points: records.iter().map(|r| view(&r.obstacles[l].0)).collect(),
                dashed: true,
            })
            .collect()
    };
    let top = |p: &[f64; 3]| (p[0], p[1]);
    let side = |p: &[f64; 3]| (p[0], p[2]);
    let mut s = per_vehicle(&|r, i| (r.vehicles[i].eta[0], r.vehicles[i].eta[1]));
    s.extend(obstacle_paths(top));
    line_chart(
        &dir.join("trajectories_top.png"),
        "Trajectories, top view",
        "x (m)",
        "y (m)",
        &s,
        &zones(top),
        true,
    )?;
    let mut s = per_vehicle(&|r, i| (r.vehicles[i].eta[0], r.vehicles[i].eta[2]));
    s.extend(obstacle_paths(side));
    line_chart(
        &dir.join("trajectories_side.png"),
        "Trajectories, side view",
        "x (m)",
        "z (m)",
        &s,
        &zones(side),
        true,
    )?;
    let mut s = per_vehicle(&|r, i| (r.t, r.vehicles[i].nearest_vehicle));
    s.push(Series {
        name: "danger distance".into(),
        points: vec![(first.t, vehicle_danger), (last.t, vehicle_danger)],
        dashed: true,
    });
    line_chart(
        &dir.join("distances.png"),
        "Distance to the nearest other vehicle",
        "t (s)",
        "distance (m)",
        &s,
        &[],
        false,
    )?;
    let mut s = per_vehicle(&|r, i| (r.t, r.vehicles[i].danger_margin));
    s.push(Series {
        name: "danger-zone boundary".into(),
        points: vec![(first.t, 0.0), (last.t, 0.0)],
        dashed: true,
    });
    line_chart(
        &dir.join("danger_distance.png"),
        "Distance to the nearest obstacle danger zone",
        "t (s)",
        "distance (m)",
        &s,
        &[],
        false,
    )?;
    line_chart(
        &dir.join("window.png"),
        "Prediction window length",
        "t (s)",
        "P",
        &per_vehicle(&|r, i| (r.t, r.vehicles[i].window as f64)),
        &[],
        false,
    )?;
    let mut s = Vec::new();
    for (k, axis) in ["surge", "sway", "heave"].iter().enumerate() {
        for i in 0..n {
            s.push(Series {
                name: format!("{} {axis}", name(i)),
                points: records
                    .iter()
                    .map(|r| (r.t, r.vehicles[i].thrust[k]))
                    .collect(),
                dashed: k > 0,
            });
        }
    }
    line_chart(
        &dir.join("thrust.png"),
        "Thrusts",
        "t (s)",
        "thrust (N)",
        &s,
        &[],
        false,
    )?;
    let mut s = Vec::new();
    for (k, axis) in ["horizontal", "vertical"].iter().enumerate() {
        for i in 0..n {
            s.push(Series {
                name: format!("{} {axis}", name(i)),
                points: records
                    .iter()
                    .map(|r| (r.t, r.vehicles[i].rudder[k].to_degrees()))
                    .collect(),
                dashed: k > 0,
            });
        }
    }
    line_chart(
        &dir.join("rudder.png"),
        "Rudder angles",
        "t (s)",
        "angle (°)",
        &s,
        &[],
        false,
    )?;
    Ok(())
}
