//! The rows of a sweep as CSV, and their summary statistics.
//!
//! One header line, then one line per run in index order:
//! `run`, one column per parameter (`instance.variable`, the value set),
//! `status` (`ok` or `failed`), the metrics of [`FlightMetrics`] (empty for
//! a failed run) and `error` (the failure's text, quoted; empty when ok).
//! Floats are written by Rust's `{:?}` (the shortest text that reads back
//! to the same f64), so the file is a function of the values alone. The
//! lines of a slice of runs are the lines of the whole sweep for those runs:
//! the slices' data lines, concatenated in run order under one header, are
//! the whole file.

use super::plan::Sweep;
use super::runner::RunRow;
use crate::metrics::FlightMetrics;

/// A metric column: (CSV name, unit, its value in a run's figures).
pub(super) type Metric = (&'static str, &'static str, fn(&FlightMetrics) -> f64);

/// The metric columns.
pub const METRICS: [Metric; 7] = [
    ("ise_h", "m^2 s", |m| m.ise_altitude),
    ("ise_psi", "rad^2 s", |m| m.ise_azimuth),
    ("ise_v", "m^2/s", |m| m.ise_climb_rate.unwrap_or(f64::NAN)),
    ("max_altitude_error", "m", |m| m.max_altitude_error),
    ("altitude_loss", "m", |m| m.altitude_loss),
    ("peak_speed", "m/s", |m| m.peak_speed),
    ("peak_inclination", "rad", |m| m.peak_inclination),
];

fn float(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        // NaN and ±inf as Python's float() and pandas read them
        match x {
            x if x.is_nan() => "nan".into(),
            x if x > 0.0 => "inf".into(),
            _ => "-inf".into(),
        }
    }
}

fn quoted(text: &str) -> String {
    let one_line: String = text
        .chars()
        .map(|c| if c == '\n' || c == '\r' { ' ' } else { c })
        .collect();
    format!("\"{}\"", one_line.replace('"', "\"\""))
}

/// A parameter value as a CSV field.
pub(super) fn field(v: &toml::Value) -> String {
    match v {
        toml::Value::Float(x) => float(*x),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Boolean(b) => b.to_string(),
        toml::Value::String(s) => quoted(s),
        other => quoted(&format!("{other:?}")),
    }
}

impl Sweep {
    /// The CSV header line (no newline).
    pub fn csv_header(&self) -> String {
        let mut h = vec!["run".to_string()];
        h.extend(self.parameters.iter().map(|p| p.at.to_string()));
        h.push("status".into());
        h.extend(METRICS.iter().map(|(n, _, _)| n.to_string()));
        h.push("error".into());
        h.join(",")
    }
}

impl RunRow {
    /// The CSV line of the run (no newline).
    pub fn csv_line(&self) -> String {
        let mut f = vec![self.run.to_string()];
        f.extend(self.values.iter().map(field));
        match &self.outcome {
            Ok(m) => {
                f.push("ok".into());
                f.extend(METRICS.iter().map(|(_, _, get)| float(get(m))));
                f.push(String::new());
            }
            Err(e) => {
                f.push("failed".into());
                f.extend(METRICS.iter().map(|_| String::new()));
                f.push(quoted(e));
            }
        }
        f.join(",")
    }
}

/// The CSV text of `rows` under the header of `sweep`.
pub fn csv(sweep: &Sweep, rows: &[RunRow]) -> String {
    let mut s = sweep.csv_header();
    s.push('\n');
    for r in rows {
        s.push_str(&r.csv_line());
        s.push('\n');
    }
    s
}

/// The statistics of one metric over the runs that flew.
#[derive(Debug, Clone, PartialEq)]
pub struct Stats {
    /// The metric's CSV name.
    pub metric: &'static str,
    /// Its unit.
    pub unit: &'static str,
    /// The number of runs with a finite value.
    pub count: usize,
    /// Arithmetic mean (summed in run order).
    pub mean: f64,
    /// Sample standard deviation (n − 1; NaN for fewer than 2 values).
    pub std: f64,
    /// Smallest value.
    pub min: f64,
    /// Percentiles 5, 25, 50, 75, 95: linear interpolation between the
    /// order statistics at (n − 1)·p (Hyndman & Fan type 7, NumPy's and
    /// pandas' default).
    pub percentiles: [(u8, f64); 5],
    /// Largest value.
    pub max: f64,
}

/// The summary of a sweep's rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Rows summarised.
    pub runs: usize,
    /// Rows with status ok.
    pub ok: usize,
    /// Rows that failed.
    pub failed: usize,
    /// One entry per metric of [`METRICS`].
    pub metrics: Vec<Stats>,
}

/// The p-quantile (0 ≤ p ≤ 1) of sorted values by linear interpolation
/// (type 7); NaN for no values.
pub(super) fn quantile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let h = (sorted.len() - 1) as f64 * p;
    let (lo, frac) = (h.floor() as usize, h - h.floor());
    match sorted.get(lo + 1) {
        Some(next) if frac > 0.0 => sorted[lo] + frac * (next - sorted[lo]),
        _ => sorted[lo],
    }
}

/// Summarise `rows`: count, mean, std, min, percentiles and max of each
/// metric over the ok rows (non-finite values left out of the count).
pub fn summarize(rows: &[RunRow]) -> Summary {
    let ok: Vec<&FlightMetrics> = rows.iter().filter_map(|r| r.outcome.as_ref().ok()).collect();
    let metrics = METRICS
        .iter()
        .map(|&(metric, unit, get)| {
            let x: Vec<f64> = ok.iter().map(|m| get(m)).filter(|x| x.is_finite()).collect();
            let n = x.len();
            let mean = if n == 0 {
                f64::NAN
            } else {
                x.iter().sum::<f64>() / n as f64
            };
            let std = if n < 2 {
                f64::NAN
            } else {
                (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
            };
            let mut sorted = x.clone();
            sorted.sort_by(f64::total_cmp);
            let percentiles = [5u8, 25, 50, 75, 95].map(|p| (p, quantile(&sorted, p as f64 / 100.0)));
            Stats {
                metric,
                unit,
                count: n,
                mean,
                std,
                min: sorted.first().copied().unwrap_or(f64::NAN),
                percentiles,
                max: sorted.last().copied().unwrap_or(f64::NAN),
            }
        })
        .collect();
    Summary {
        runs: rows.len(),
        ok: ok.len(),
        failed: rows.len() - ok.len(),
        metrics,
    }
}

impl Summary {
    /// As a text table.
    pub fn table(&self) -> String {
        let mut s = format!("{} runs: {} ok, {} failed\n", self.runs, self.ok, self.failed);
        s.push_str(&format!(
            "{:<26} {:>5} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}\n",
            "metric", "n", "mean", "std", "min", "p5", "p50", "p95", "max"
        ));
        for m in &self.metrics {
            let p = |q: u8| {
                m.percentiles
                    .iter()
                    .find(|(k, _)| *k == q)
                    .map_or(f64::NAN, |(_, v)| *v)
            };
            s.push_str(&format!(
                "{:<26} {:>5} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e}\n",
                format!("{} [{}]", m.metric, m.unit),
                m.count,
                m.mean,
                m.std,
                m.min,
                p(5),
                p(50),
                p(95),
                m.max
            ));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_interpolate_between_order_statistics() {
        // NumPy: np.percentile([1, 2, 3, 4], [0, 25, 50, 95, 100]) =
        // [1, 1.75, 2.5, 3.85, 4] (type 7: h = 3p)
        let x = [1.0, 2.0, 3.0, 4.0];
        let q: Vec<f64> = [0.0, 0.25, 0.5, 0.95, 1.0].iter().map(|&p| quantile(&x, p)).collect();
        let want = [1.0, 1.75, 2.5, 3.85, 4.0];
        for (a, b) in q.iter().zip(want) {
            // 3.85 = 3 + 0.85·1 carries one rounding of 0.95·3
            assert!((a - b).abs() < 1e-12, "{q:?}");
        }
        assert!(quantile(&[], 0.5).is_nan());
        assert_eq!(quantile(&[7.0], 0.95), 7.0);
    }

    #[test]
    fn fields_read_back_and_quote() {
        assert_eq!(field(&toml::Value::Float(0.1)), "0.1");
        assert_eq!(field(&toml::Value::Float(1.0)), "1.0");
        assert_eq!(field(&toml::Value::Float(1e-20)), "1e-20");
        assert_eq!(field(&toml::Value::Integer(2)), "2");
        assert_eq!(field(&toml::Value::Boolean(true)), "true");
        assert_eq!(quoted("a \"b\"\nc"), "\"a \"\"b\"\" c\"");
        let x = 0.1 + 0.2;
        assert_eq!(float(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
    }
}
