//! Figures as inline SVG, for pages that must stay one self-contained file
//! (the vehicle report, [`crate::vehicle_report`]): a title, one or more
//! panels stacked on one figure, each with its axes (ticks, tick labels,
//! axis labels with units, grid), lines and markers, and a legend under the
//! panels.
//!
//! The SVG is a function of the data alone: no clock, no randomness, no
//! font read (text is left to the browser's sans-serif; its width is only
//! estimated for the legend's layout), no external asset, no script.
//! Coordinates are written to 0.1 px; a line's consecutive points that round
//! to the same pixel are written once. The axes' ranges enclose every finite
//! point of every series of the panel (with a small margin), so nothing is
//! clipped; the ticks are at multiples of 1, 2 or 5 × 10ⁿ.
//!
//! The structure is for tests as much as for readers: each panel is a
//! `<g class="panel">` whose `<rect class="plot-area">` is the area of the
//! axes' ranges, each series a `<g class="series" data-label="…">` of
//! `<polyline>`s or markers (`<circle>`, `<line>`), and the
//! figure's title is the SVG's `<title>`.

use std::fmt::Write as _;

use fmi_export::fmi2::model_description::escape;

/// A marker's shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Shape {
    /// A circle, 7 px across.
    Circle,
    /// A horizontal bar, 12 px long (the cap of a limit).
    Bar,
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Style {
    /// A line through the points in order.
    Line {
        /// Stroke colour (CSS).
        colour: &'static str,
        /// Stroke width \[px\].
        width: f64,
        /// Dash pattern (`stroke-dasharray`), none for a solid line.
        dash: Option<&'static str>,
    },
    /// A marker at each point.
    Markers {
        /// Colour (CSS).
        colour: &'static str,
        /// Shape.
        shape: Shape,
        /// Filled, or drawn as an outline on white.
        filled: bool,
    },
}

/// One series: points in data units, drawn in one style, named in the
/// legend.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Series {
    /// The legend's entry (series with the same label and style share one).
    pub(crate) label: String,
    /// How it is drawn.
    pub(crate) style: Style,
    /// (x, y) in the axes' units; non-finite points are left out (a line
    /// is broken there).
    pub(crate) points: Vec<(f64, f64)>,
}

/// One panel: a pair of axes and the series drawn on them.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Panel {
    /// The x axis's label, with its unit.
    pub(crate) x_label: String,
    /// The y axis's label, with its unit.
    pub(crate) y_label: String,
    /// The series, drawn in order (the first underneath).
    pub(crate) series: Vec<Series>,
}

/// A figure: a title over panels stacked vertically, one legend.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Figure {
    /// The title.
    pub(crate) title: String,
    /// The panels, top to bottom.
    pub(crate) panels: Vec<Panel>,
}

/// Width of a figure \[px\].
const WIDTH: f64 = 760.0;
/// Left margin: tick labels and the y label \[px\].
const LEFT: f64 = 84.0;
/// Right margin \[px\].
const RIGHT: f64 = 18.0;
/// Height of the title's band \[px\].
const TITLE_BAND: f64 = 34.0;
/// Height of a panel's plot area \[px\].
const PANEL_HEIGHT: f64 = 180.0;
/// Below each plot area: tick labels and the x label \[px\].
const BELOW_PANEL: f64 = 46.0;
/// Height of a legend row \[px\].
const LEGEND_ROW: f64 = 20.0;
/// Ticks aimed at per axis.
const TICKS: f64 = 7.0;
/// Font sizes \[px\].
const TITLE_FONT: f64 = 15.0;
const LABEL_FONT: f64 = 12.0;
const TICK_FONT: f64 = 11.0;
/// Estimated width of a character of the legend's text (sans-serif at
/// 12 px: about 0.55 em) \[px\].
const CHAR_WIDTH: f64 = 6.6;

/// An axis: its range and its ticks.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Axis {
    /// Lower end.
    pub(crate) lo: f64,
    /// Upper end.
    pub(crate) hi: f64,
    /// Tick spacing.
    pub(crate) step: f64,
}

impl Axis {
    /// The axis over `[min, max]` (both finite) widened by `margin` of its
    /// span on each side (an empty or one-point range is first widened
    /// around its value), with ticks at the multiples of the step of 1, 2
    /// or 5 × 10ⁿ that puts the number of ticks inside nearest to
    /// [`TICKS`] (the larger step on a tie).
    pub(crate) fn over(min: f64, max: f64, margin: f64) -> Axis {
        let (min, max) = if max - min > 1e-12 * max.abs().max(min.abs()) {
            (min, max)
        } else {
            let pad = if min == 0.0 { 1.0 } else { 0.1 * min.abs() };
            (min - pad, max + pad)
        };
        let (lo, hi) = (min - margin * (max - min), max + margin * (max - min));
        let decade = ((hi - lo) / TICKS).log10().floor() as i32;
        let mut best = (f64::INFINITY, 0.0);
        for e in decade - 1..=decade + 1 {
            for m in [1.0, 2.0, 5.0] {
                let step = m * 10f64.powi(e);
                let count = Axis { lo, hi, step }.ticks().len() as f64;
                let miss = (count - TICKS).abs();
                if miss < best.0 || (miss == best.0 && step > best.1) {
                    best = (miss, step);
                }
            }
        }
        Axis { lo, hi, step: best.1 }
    }

    /// The tick values, lowest first.
    pub(crate) fn ticks(&self) -> Vec<f64> {
        let first = (self.lo / self.step - 1e-9).ceil() as i64;
        let last = (self.hi / self.step + 1e-9).floor() as i64;
        (first..=last)
            .map(|k| if k == 0 { 0.0 } else { k as f64 * self.step })
            .collect()
    }

    /// A tick value as its label: as many decimals as the step needs, a
    /// minus sign for negatives.
    pub(crate) fn label(&self, x: f64) -> String {
        // 1e-9: log10 of a power of ten may come out an ulp low
        let decimals = (-(self.step.log10() + 1e-9).floor()).max(0.0) as usize;
        let s = format!("{:.*}", decimals, x.abs());
        if x < 0.0 && s.chars().any(|c| c.is_ascii_digit() && c != '0') {
            format!("\u{2212}{s}")
        } else {
            s
        }
    }

    /// `x` as a fraction of the range (0 at `lo`, 1 at `hi`).
    fn fraction(&self, x: f64) -> f64 {
        (x - self.lo) / (self.hi - self.lo)
    }
}

/// Margin of a y axis beyond the data, a fraction of their span: a line at
/// the data's extreme (a limit, a reference) is not hidden by the frame.
const Y_MARGIN: f64 = 0.04;
/// Margin of an x axis beyond the data of a panel with circles (a circle
/// at the first or last x is not cut by the frame); none for lines and
/// bars (a time axis spans the flight exactly, a limit's cap at its end
/// may reach past the frame).
const X_MARGIN_MARKERS: f64 = 0.03;

/// The axes of a panel: over every finite point of its series, with the
/// margins above (a panel without one gets the unit square).
fn axes_of(panel: &Panel) -> (Axis, Axis) {
    let circles = |s: &Series| {
        matches!(
            s.style,
            Style::Markers {
                shape: Shape::Circle,
                ..
            }
        )
    };
    let x_margin = if panel.series.iter().any(circles) {
        X_MARGIN_MARKERS
    } else {
        0.0
    };
    let mut x = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y = (f64::INFINITY, f64::NEG_INFINITY);
    for s in &panel.series {
        for &(px, py) in &s.points {
            if px.is_finite() && py.is_finite() {
                x = (x.0.min(px), x.1.max(px));
                y = (y.0.min(py), y.1.max(py));
            }
        }
    }
    if x.0 > x.1 {
        (Axis::over(0.0, 1.0, 0.0), Axis::over(0.0, 1.0, 0.0))
    } else {
        (Axis::over(x.0, x.1, x_margin), Axis::over(y.0, y.1, Y_MARGIN))
    }
}

/// A coordinate as written: 0.1 px.
fn px(v: f64) -> String {
    let s = format!("{v:.1}");
    if s == "-0.0" {
        "0.0".to_owned()
    } else {
        s
    }
}

/// The stroke attributes of a line style.
fn stroke(colour: &str, width: f64, dash: Option<&str>) -> String {
    let mut s = format!("fill=\"none\" stroke=\"{colour}\" stroke-width=\"{width}\"");
    if let Some(d) = dash {
        let _ = write!(s, " stroke-dasharray=\"{d}\"");
    }
    s
}

/// One marker centred at (cx, cy).
fn marker(out: &mut String, shape: Shape, colour: &str, filled: bool, cx: f64, cy: f64) {
    let fill = if filled { colour } else { "#fff" };
    match shape {
        Shape::Circle => {
            let _ = write!(
                out,
                "<circle cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"{fill}\" stroke=\"{colour}\" stroke-width=\"1.3\"/>",
                px(cx),
                px(cy)
            );
        }
        Shape::Bar => {
            let _ = write!(
                out,
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{colour}\" stroke-width=\"2.5\"/>",
                px(cx - 6.0),
                px(cy),
                px(cx + 6.0),
                px(cy)
            );
        }
    }
}

/// The legend's swatch of `style` at (x, y) (its left end, mid-height).
fn swatch(out: &mut String, style: &Style, x: f64, y: f64) {
    match *style {
        Style::Line { colour, width, dash } => {
            let _ = write!(
                out,
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {}/>",
                px(x),
                px(y),
                px(x + 24.0),
                px(y),
                stroke(colour, width, dash)
            );
        }
        Style::Markers { colour, shape, filled } => marker(out, shape, colour, filled, x + 12.0, y),
    }
}

impl Figure {
    /// The figure as an `<svg>` element (no XML declaration: for inline
    /// use in HTML; a well-formed XML document on its own).
    pub(crate) fn svg(&self) -> String {
        let legend = self.legend();
        let rows = legend_rows(&legend);
        let panels_height = self.panels.len() as f64 * (PANEL_HEIGHT + BELOW_PANEL);
        let height = TITLE_BAND + panels_height + rows.len() as f64 * LEGEND_ROW + 8.0;
        let title = escape(&self.title);
        let mut out = String::new();
        let _ = write!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"figure\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
             font-family=\"sans-serif\" role=\"img\"><title>{title}</title>\
             <rect width=\"{w}\" height=\"{h}\" fill=\"#fff\"/>\
             <text class=\"title\" x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"{TITLE_FONT}\" font-weight=\"bold\">{title}</text>",
            px(WIDTH / 2.0),
            w = px(WIDTH),
            h = px(height),
        );
        for (k, panel) in self.panels.iter().enumerate() {
            let top = TITLE_BAND + k as f64 * (PANEL_HEIGHT + BELOW_PANEL);
            draw_panel(&mut out, panel, top);
        }
        let mut y = TITLE_BAND + panels_height + LEGEND_ROW / 2.0;
        out.push_str("<g class=\"legend\">");
        for row in rows {
            for (x, (label, style)) in row {
                swatch(&mut out, style, x, y);
                let _ = write!(
                    out,
                    "<text x=\"{}\" y=\"{}\" font-size=\"{LABEL_FONT}\">{}</text>",
                    px(x + 30.0),
                    px(y + 4.0),
                    escape(label)
                );
            }
            y += LEGEND_ROW;
        }
        out.push_str("</g></svg>");
        out
    }

    /// The legend's entries: each (label, style) once, in order of
    /// appearance; series with an empty label are not listed.
    fn legend(&self) -> Vec<(&str, &Style)> {
        let mut entries: Vec<(&str, &Style)> = Vec::new();
        for s in self.panels.iter().flat_map(|p| &p.series) {
            if !s.label.is_empty() && !entries.iter().any(|(l, st)| *l == s.label && **st == s.style) {
                entries.push((&s.label, &s.style));
            }
        }
        entries
    }
}

/// The legend's entries placed in rows: (x of the swatch, entry).
fn legend_rows<'a>(entries: &[(&'a str, &'a Style)]) -> Vec<Vec<(f64, (&'a str, &'a Style))>> {
    let mut rows: Vec<Vec<(f64, (&str, &Style))>> = Vec::new();
    let mut x = LEFT;
    for &e in entries {
        let width = 30.0 + CHAR_WIDTH * e.0.chars().count() as f64 + 20.0;
        if rows.is_empty() || (x + width > WIDTH - RIGHT && x > LEFT) {
            rows.push(Vec::new());
            x = LEFT;
        }
        rows.last_mut().expect("a row").push((x, e));
        x += width;
    }
    rows
}

/// One panel whose plot area starts at `top`.
fn draw_panel(out: &mut String, panel: &Panel, top: f64) {
    let (ax, ay) = axes_of(panel);
    let (left, width, height) = (LEFT, WIDTH - LEFT - RIGHT, PANEL_HEIGHT);
    let to_x = |x: f64| left + ax.fraction(x) * width;
    let to_y = |y: f64| top + (1.0 - ay.fraction(y)) * height;
    let _ = write!(
        out,
        "<g class=\"panel\" data-x-range=\"{} {}\" data-y-range=\"{} {}\">\
         <rect class=\"plot-area\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\"/>",
        ax.lo,
        ax.hi,
        ay.lo,
        ay.hi,
        px(left),
        px(top),
        px(width),
        px(height)
    );
    // grid and tick labels
    out.push_str("<g class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"1\">");
    for t in ax.ticks() {
        let x = px(to_x(t));
        let _ = write!(
            out,
            "<line x1=\"{x}\" y1=\"{}\" x2=\"{x}\" y2=\"{}\"/>",
            px(top),
            px(top + height)
        );
    }
    for t in ay.ticks() {
        let y = px(to_y(t));
        let _ = write!(
            out,
            "<line x1=\"{}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\"/>",
            px(left),
            px(left + width)
        );
    }
    let _ = write!(out, "</g><g class=\"ticks\" font-size=\"{TICK_FONT}\" fill=\"#333\">");
    for t in ax.ticks() {
        let _ = write!(
            out,
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
            px(to_x(t)),
            px(top + height + 15.0),
            ax.label(t)
        );
    }
    for t in ay.ticks() {
        let _ = write!(
            out,
            "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>",
            px(left - 6.0),
            px(to_y(t) + 4.0),
            ay.label(t)
        );
    }
    out.push_str("</g>");
    // axis labels
    let _ = write!(
        out,
        "<text class=\"x-label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"{LABEL_FONT}\">{}</text>\
         <text class=\"y-label\" x=\"0\" y=\"0\" transform=\"translate({} {}) rotate(-90)\" text-anchor=\"middle\" font-size=\"{LABEL_FONT}\">{}</text>",
        px(left + width / 2.0),
        px(top + height + 33.0),
        escape(&panel.x_label),
        px(16.0),
        px(top + height / 2.0),
        escape(&panel.y_label)
    );
    // the series
    for s in &panel.series {
        let _ = write!(out, "<g class=\"series\" data-label=\"{}\">", escape(&s.label));
        match s.style {
            Style::Line { colour, width, dash } => {
                let attributes = stroke(colour, width, dash);
                for run in s
                    .points
                    .split(|(x, y)| !(x.is_finite() && y.is_finite()))
                    .filter(|r| !r.is_empty())
                {
                    let mut points = String::new();
                    let mut last = String::new();
                    for &(x, y) in run {
                        let p = format!("{},{}", px(to_x(x)), px(to_y(y)));
                        if p != last {
                            if !points.is_empty() {
                                points.push(' ');
                            }
                            points.push_str(&p);
                            last = p;
                        }
                    }
                    let _ = write!(out, "<polyline {attributes} points=\"{points}\"/>");
                }
            }
            Style::Markers { colour, shape, filled } => {
                for &(x, y) in s.points.iter().filter(|(x, y)| x.is_finite() && y.is_finite()) {
                    marker(out, shape, colour, filled, to_x(x), to_y(y));
                }
            }
        }
        out.push_str("</g>");
    }
    // the frame over the series
    let _ = write!(
        out,
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\" stroke-width=\"1\"/></g>",
        px(left),
        px(top),
        px(width),
        px(height)
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line() -> Style {
        Style::Line {
            colour: "#1f77b4",
            width: 1.5,
            dash: None,
        }
    }

    #[test]
    fn an_axis_encloses_its_range_with_ticks_on_steps_of_1_2_or_5() {
        for (min, max, margin) in [
            (0.0, 35.0, 0.0),
            (49.987, 50.011, Y_MARGIN),
            (-0.01, 0.01, Y_MARGIN),
            (0.0312, 0.1195, Y_MARGIN),
            (1200.0, 8400.0, X_MARGIN_MARKERS),
            (-1.3e-5, 7.7e-6, Y_MARGIN),
            (3.0, 3.0, Y_MARGIN),
            (0.0, 0.0, 0.0),
            (-250.0, -0.2, Y_MARGIN),
        ] {
            let a = Axis::over(min, max, margin);
            assert!(a.lo <= min && a.hi >= max, "{min} {max}: {a:?}");
            let m = a.step / 10f64.powf((a.step.log10() + 1e-9).floor());
            assert!([1.0, 2.0, 5.0].iter().any(|n| (m - n).abs() < 1e-9), "{a:?}");
            let ticks = a.ticks();
            // the nearest to seven of the steps: the steps 1-2-5 are at most
            // 2.5 apart, so at least 3 and at most 14 ticks lie inside
            assert!((3..=14).contains(&ticks.len()), "{a:?}: {ticks:?}");
            assert!(ticks[0] >= a.lo - 1e-9 * a.step && *ticks.last().unwrap() <= a.hi + 1e-9 * a.step);
        }
        // a time axis spans the flight exactly, a tick every 5 s
        let t = Axis::over(0.0, 35.0, 0.0);
        assert_eq!((t.lo, t.hi, t.step), (0.0, 35.0, 5.0));
    }

    #[test]
    fn tick_labels_carry_the_decimals_the_step_needs() {
        let a = Axis {
            lo: -0.0105,
            hi: 0.0105,
            step: 0.005,
        };
        let labels: Vec<String> = a.ticks().iter().map(|t| a.label(*t)).collect();
        assert_eq!(labels, ["\u{2212}0.010", "\u{2212}0.005", "0.000", "0.005", "0.010"]);
        let b = Axis::over(0.0, 35.0, 0.0);
        assert_eq!(
            b.ticks().iter().map(|t| b.label(*t)).collect::<Vec<_>>(),
            ["0", "5", "10", "15", "20", "25", "30", "35"]
        );
    }

    #[test]
    fn the_svg_is_the_same_for_the_same_data_and_escapes_its_text() {
        let f = Figure {
            title: "C_T <fitted> & \"predicted\"".into(),
            panels: vec![Panel {
                x_label: "J".into(),
                y_label: "C_T".into(),
                series: vec![
                    Series {
                        label: "model".into(),
                        style: line(),
                        points: vec![(0.0, 0.1), (0.5, f64::NAN), (0.6, 0.05), (0.7, 0.02)],
                    },
                    Series {
                        label: "measured".into(),
                        style: Style::Markers {
                            colour: "#d62728",
                            shape: Shape::Circle,
                            filled: false,
                        },
                        points: vec![(0.1, 0.09), (0.3, 0.07)],
                    },
                ],
            }],
        };
        let svg = f.svg();
        assert_eq!(svg, f.clone().svg());
        assert!(svg.contains("<title>C_T &lt;fitted&gt; &amp; &quot;predicted&quot;</title>"));
        // the NaN breaks the line in two; two markers
        assert_eq!(svg.matches("<polyline").count(), 2);
        // two markers and the legend's swatch
        assert_eq!(svg.matches("<circle").count(), 3);
        assert!(!svg.contains("NaN") && !svg.contains("inf"));
    }

    #[test]
    fn points_on_the_same_pixel_are_written_once() {
        let f = Figure {
            title: "t".into(),
            panels: vec![Panel {
                x_label: "x".into(),
                y_label: "y".into(),
                series: vec![Series {
                    label: "a".into(),
                    style: line(),
                    points: (0..=10_000).map(|k| (k as f64, 0.0)).collect(),
                }],
            }],
        };
        let svg = f.svg();
        let points = svg.split("points=\"").nth(1).unwrap().split('"').next().unwrap();
        // 658 px of plot width at 0.1 px: at most 6581 distinct positions
        let n = points.split(' ').count();
        assert!(n <= 6581 && n > 6000, "{n}");
    }

    #[test]
    fn the_legend_lists_each_entry_once_and_wraps() {
        let s = |label: &str| Series {
            label: label.into(),
            style: line(),
            points: vec![(0.0, 0.0), (1.0, 1.0)],
        };
        let panel = |labels: &[&str]| Panel {
            x_label: "x".into(),
            y_label: "y".into(),
            series: labels.iter().map(|l| s(l)).collect(),
        };
        let long = "a long legend entry that takes a good third of the width";
        let f = Figure {
            title: "t".into(),
            panels: vec![
                panel(&["flown", long, ""]),
                panel(&["flown", long, "another long legend entry, forcing a row"]),
            ],
        };
        let legend = f.legend();
        assert_eq!(legend.len(), 3);
        let rows = legend_rows(&legend);
        assert!(rows.len() >= 2, "{rows:?}");
        for row in &rows {
            let (x, e) = row.last().unwrap();
            assert!(row.len() == 1 || x + 30.0 + CHAR_WIDTH * e.0.chars().count() as f64 <= WIDTH - RIGHT);
        }
    }
}
