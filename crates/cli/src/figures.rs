//! The figures: signals of recorded flights against time, as PNGs.
//!
//! Drawn by plotters' bitmap backend; text is rendered by ab_glyph from the
//! DejaVu Sans font compiled into the binary (the `dejavu` crate), so no
//! system font, fontconfig or freetype is needed.

use std::path::{Path, PathBuf};

use cosim::Recording;

/// Column of a recording, or an error naming it.
pub(crate) fn column(r: &Recording, name: &str) -> Result<Vec<f64>, String> {
    r.column(name)
        .ok_or_else(|| format!("the recording has no column {name}"))
}

/// One figure: a signal of every run against time.
pub(crate) struct Figure {
    /// File name.
    pub(crate) file: &'static str,
    /// Title (the paper's caption).
    pub(crate) title: &'static str,
    /// y-axis label.
    pub(crate) y_label: &'static str,
    /// The value plotted, from a recording.
    pub(crate) signal: fn(&Recording) -> Result<Vec<f64>, String>,
}

fn deg(r: &Recording, name: &str) -> Result<Vec<f64>, String> {
    Ok(column(r, name)?.into_iter().map(f64::to_degrees).collect())
}

/// The paper's Figs. 15–20.
pub(crate) const FIGURES: [Figure; 6] = [
    Figure {
        file: "fig15_roll.png",
        title: "Fig. 15 Roll angle for basic and enhanced autopilot",
        y_label: "roll φ [deg]",
        signal: |r| deg(r, "plant.phi"),
    },
    Figure {
        file: "fig16_pitch.png",
        title: "Fig. 16 Pitch angle for basic and enhanced autopilot",
        y_label: "pitch θ [deg]",
        signal: |r| deg(r, "plant.theta"),
    },
    Figure {
        file: "fig17_horizontal_speed.png",
        title: "Fig. 17 Horizontal speed for basic and enhanced autopilot",
        y_label: "horizontal speed [m/s]",
        signal: |r| {
            let (n, e) = (column(r, "plant.v_n")?, column(r, "plant.v_e")?);
            Ok(n.iter().zip(&e).map(|(a, b)| a.hypot(*b)).collect())
        },
    },
    Figure {
        file: "fig18_inclination.png",
        title: "Fig. 18 Inclination angle for basic and enhanced autopilot",
        y_label: "inclination γ [deg]",
        signal: |r| deg(r, "plant.inclination"),
    },
    Figure {
        file: "fig19_altitude.png",
        title: "Fig. 19 Altitude for basic and enhanced autopilot",
        y_label: "altitude h [m]",
        signal: |r| column(r, "plant.altitude"),
    },
    Figure {
        file: "fig20_azimuth.png",
        title: "Fig. 20 Azimuth angle for basic and enhanced autopilot",
        y_label: "azimuth ψ [deg]",
        signal: |r| deg(r, "plant.psi"),
    },
];

pub(crate) fn register_font() -> Result<(), String> {
    use plotters::style::{register_font, FontStyle};
    static ONCE: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    ONCE.get_or_init(|| {
        register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
            .map_err(|_| "the embedded DejaVu Sans font is not a valid TrueType font".to_string())
    })
    .clone()
}

/// Draw every figure of [`FIGURES`] for the labelled recordings into `dir`;
/// returns the files written.
pub(crate) fn draw_figures(dir: &Path, runs: &[(&str, &Recording)]) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut written = Vec::new();
    for f in &FIGURES {
        let path = dir.join(f.file);
        let series: Vec<(&str, &[f64], Vec<f64>)> = runs
            .iter()
            .map(|(label, r)| (f.signal)(r).map(|y| (*label, r.time.as_slice(), y)))
            .collect::<Result<_, _>>()?;
        draw(&path, f.title, f.y_label, &series).map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
    }
    Ok(written)
}

/// One PNG (1000 × 560) of `series` (label, t, y) against time.
pub(crate) fn draw(path: &Path, title: &str, y_label: &str, series: &[(&str, &[f64], Vec<f64>)]) -> Result<(), String> {
    use plotters::prelude::*;
    register_font()?;
    let err = |e: &dyn std::fmt::Display| e.to_string();
    let (mut t_max, mut y_min, mut y_max) = (0.0f64, f64::INFINITY, f64::NEG_INFINITY);
    for (_, t, y) in series {
        t_max = t_max.max(t.last().copied().unwrap_or(0.0));
        for v in y {
            y_min = y_min.min(*v);
            y_max = y_max.max(*v);
        }
    }
    if !(y_min.is_finite() && y_max.is_finite()) {
        return Err(format!("{title}: no finite values to plot"));
    }
    let pad = ((y_max - y_min) * 0.08).max(1e-6 * y_max.abs().max(1.0));
    let root = BitMapBackend::new(path, (1000, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(72)
        .build_cartesian_2d(0.0..t_max.max(1e-9), (y_min - pad)..(y_max + pad))
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc("time t [s]")
        .y_desc(y_label)
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(|e| err(&e))?;
    let colours = [
        RGBColor(200, 30, 30),
        RGBColor(20, 80, 200),
        RGBColor(20, 150, 60),
        RGBColor(120, 60, 160),
        RGBColor(230, 140, 20),
        RGBColor(20, 160, 170),
    ];
    for (i, (label, t, y)) in series.iter().enumerate() {
        let c = colours[i % colours.len()];
        // Each sample-to-sample segment is its own two-point path: plotters
        // 0.3 joins a 2-px polyline with miters, and at a sharp corner (a
        // step in the data, e.g. the take-off's altitude hold re-latching)
        // the miter spikes far outside the data, even below the axis
        // (plotters-rs/plotters#549). A lone segment has no join.
        let points: Vec<(f64, f64)> = t.iter().copied().zip(y.iter().copied()).collect();
        chart
            .draw_series(
                points
                    .windows(2)
                    .map(|w| PathElement::new(vec![w[0], w[1]], c.stroke_width(2))),
            )
            .map_err(|e| err(&e))?
            .label(*label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 16))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
