//! A schedule: the points of each signal of [`SIGNALS`], read from a CSV
//! file (docs/ARCHITECTURE.md §13).
//!
//! The file has one point per line, in long form, so that each signal has
//! its own times:
//!
//! ```text
//! # the evaluation manoeuvre: phi_ref and theta_ref ramp to 45 deg
//! signal,time,value
//! mode,0,1
//! phi_ref,0,0
//! phi_ref,2,0
//! phi_ref,3,0.7853981633974483
//! ```
//!
//! * Blank lines and lines whose first character is `#` are skipped.
//! * The first other line is the header `signal,time,value`.
//! * `signal` is an output's name; `time` is in seconds, `value` in the
//!   output's unit (SI: rad, m/s, rad/s). Each signal's points are in the
//!   file's order, with times that never decrease; points of different
//!   signals may interleave.
//! * A Real signal is linear between its points; `mode` holds each point's
//!   value until the next, and must be a whole number in its range. Before a
//!   signal's first point its first value holds, after its last point its
//!   last value; two points at one time are a jump (`conventions::series`).
//! * A signal without points keeps its unscheduled value (the start value
//!   of the input it is named after).
//!
//! Every fault names the file, the line and what is wrong; nothing of a
//! faulty file is used.

use fmi_export::parameter_file::excerpt;
use serde::{Deserialize, Serialize};

use crate::signals::{index, Kind, SIGNALS};

/// The longest line of a schedule file \[bytes\]: far more than any
/// `signal,time,value` line needs.
pub(crate) const MAX_LINE_BYTES: usize = 1024;

/// The header line of a schedule file.
pub(crate) const HEADER: &str = "signal,time,value";

/// The points of every signal (index = position in [`SIGNALS`]); an empty
/// list for an unscheduled signal.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Schedule {
    /// `points[i]`: the `[t, value]` points of `SIGNALS[i]`.
    pub points: Vec<Vec<[f64; 2]>>,
}

impl Schedule {
    /// A schedule with no points: every signal unscheduled.
    pub fn empty() -> Schedule {
        Schedule {
            points: vec![Vec::new(); SIGNALS.len()],
        }
    }

    /// Parse the text of a schedule file; `origin` names it in messages.
    pub fn parse(text: &str, origin: &str) -> Result<Schedule, String> {
        Schedule::read(text.as_bytes(), origin, &|e| format!("{origin}: {e}"))
    }

    /// Parse a schedule as it is read, line by line, so that a file that is
    /// not a schedule is refused after its first line and no line longer
    /// than `MAX_LINE_BYTES` (1024) is held; `origin` names the source in
    /// messages, `io_fault` words a read error. Nothing of a line is quoted
    /// before the header matched (docs/ARCHITECTURE.md §5.6), and after it
    /// only short excerpts.
    pub fn read(
        mut source: impl std::io::BufRead,
        origin: &str,
        io_fault: &dyn Fn(&std::io::Error) -> String,
    ) -> Result<Schedule, String> {
        use std::io::BufRead;
        let mut s = Schedule::empty();
        let mut header_seen = false;
        let mut line_of: Vec<Vec<usize>> = vec![Vec::new(); SIGNALS.len()];
        let mut raw_bytes = Vec::new();
        let mut line_no = 0;
        let mut blank_lines = 0;
        loop {
            raw_bytes.clear();
            let n = std::io::Read::take(source.by_ref(), MAX_LINE_BYTES as u64 + 1)
                .read_until(b'\n', &mut raw_bytes)
                .map_err(|e| io_fault(&e))?;
            if n == 0 {
                break;
            }
            line_no += 1;
            let at = |why: String| format!("{origin} line {line_no}: {why}");
            if raw_bytes.len() > MAX_LINE_BYTES && raw_bytes.last() != Some(&b'\n') {
                return Err(at(format!(
                    "longer than the {MAX_LINE_BYTES} bytes a line of a schedule may have{}",
                    if header_seen { "" } else { ": not a schedule file" }
                )));
            }
            let Ok(raw) = std::str::from_utf8(&raw_bytes) else {
                return Err(at(format!(
                    "not UTF-8 text{}",
                    if header_seen { "" } else { ": not a schedule file" }
                )));
            };
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                blank_lines += 1;
                continue;
            }
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if !header_seen {
                if fields.join(",") != HEADER {
                    // nothing of the line is quoted: the file has not shown
                    // it is a schedule (docs/ARCHITECTURE.md §5.6)
                    return Err(at(format!(
                        "expected the header '{HEADER}' (its first line that is neither blank nor a comment, {} bytes long, is not): not a schedule file",
                        line.len()
                    )));
                }
                header_seen = true;
                continue;
            }
            let [name, t, v] = fields[..] else {
                return Err(at(format!(
                    "expected three fields 'signal,time,value', found {}",
                    fields.len()
                )));
            };
            let i = index(name).ok_or_else(|| {
                let names: Vec<&str> = SIGNALS.iter().map(|s| s.name).collect();
                at(format!(
                    "'{}' is not a signal of Manoeuvre.fmu (one of {})",
                    excerpt(name),
                    names.join(", ")
                ))
            })?;
            let number = |what: &str, x: &str| -> Result<f64, String> {
                match x.parse::<f64>() {
                    Ok(y) if y.is_finite() => Ok(y),
                    _ => Err(at(format!(
                        "{name}: the {what} '{}' is not a finite number",
                        excerpt(x)
                    ))),
                }
            };
            let (t, v) = (number("time", t)?, number("value", v)?);
            let sig = &SIGNALS[i];
            if v < sig.range.0 || v > sig.range.1 {
                return Err(at(format!(
                    "{name} = {v} is outside its range [{}, {}]",
                    sig.range.0, sig.range.1
                )));
            }
            if sig.kind == Kind::Integer && v.fract() != 0.0 {
                return Err(at(format!("{name} = {v} is not a whole number (an Integer signal)")));
            }
            if let Some(&[t_prev, _]) = s.points[i].last() {
                if t < t_prev {
                    return Err(at(format!(
                        "{name} at t = {t} s comes before its previous point at t = {t_prev} s (line {}): a signal's times must not decrease",
                        line_of[i].last().copied().unwrap_or(0)
                    )));
                }
            }
            s.points[i].push([t, v]);
            line_of[i].push(line_no);
        }
        if !header_seen {
            return Err(format!(
                "{origin}: no header '{HEADER}' ({}): not a schedule file",
                if line_no == 0 {
                    "the file is empty".to_owned()
                } else {
                    format!("{blank_lines} lines of blanks and comments only")
                }
            ));
        }
        Ok(s)
    }

    /// Check a schedule that came from outside the parser (a restored FMU
    /// state): one list per signal, each a valid series in range.
    pub fn check(&self) -> Result<(), String> {
        if self.points.len() != SIGNALS.len() {
            return Err(format!(
                "the schedule has {} signals, Manoeuvre.fmu has {}",
                self.points.len(),
                SIGNALS.len()
            ));
        }
        for (sig, p) in SIGNALS.iter().zip(&self.points) {
            if p.is_empty() {
                continue;
            }
            if let Some(why) = conventions::series::check(p) {
                return Err(format!("signal {}: {why}", sig.name));
            }
            if p.iter()
                .any(|&[_, v]| v < sig.range.0 || v > sig.range.1 || (sig.kind == Kind::Integer && v.fract() != 0.0))
            {
                return Err(format!(
                    "signal {}: a value is outside its range or not whole",
                    sig.name
                ));
            }
        }
        Ok(())
    }

    /// The value of signal `i` at `t` \[s\].
    pub fn value(&self, i: usize, t: f64) -> f64 {
        let p = &self.points[i];
        if p.is_empty() {
            SIGNALS[i].unscheduled
        } else {
            conventions::series::evaluate(p, t, SIGNALS[i].kind == Kind::Real)
        }
    }

    /// The schedule as a file [`Schedule::parse`] reads back to the same
    /// points (numbers written with Rust's shortest round-trip form), with
    /// `comment` lines first.
    pub fn to_csv(&self, comment: &str) -> String {
        let mut out = String::new();
        for line in comment.lines() {
            out.push_str("# ");
            out.push_str(line);
            out.push('\n');
        }
        out.push_str(HEADER);
        out.push('\n');
        for (sig, p) in SIGNALS.iter().zip(&self.points) {
            for [t, v] in p {
                match sig.kind {
                    Kind::Real => out.push_str(&format!("{},{t:?},{v:?}\n", sig.name)),
                    Kind::Integer => out.push_str(&format!("{},{t:?},{}\n", sig.name, *v as i64)),
                }
            }
        }
        out
    }

    /// The names of the scheduled signals.
    pub fn scheduled(&self) -> impl Iterator<Item = &'static str> + '_ {
        SIGNALS
            .iter()
            .zip(&self.points)
            .filter(|(_, p)| !p.is_empty())
            .map(|(s, _)| s.name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EVAL: &str = "# a comment\n\nsignal,time,value\nmode,0,1\nphi_ref,0,0\nphi_ref,2,0\ntheta_ref,2,0\nphi_ref,3,0.5\ntheta_ref , 3 , -0.5\n";

    #[test]
    fn parses_interleaved_signals_and_evaluates_as_the_master_does() {
        let s = Schedule::parse(EVAL, "s.csv").unwrap();
        let phi = index("phi_ref").unwrap();
        let theta = index("theta_ref").unwrap();
        assert_eq!(s.points[phi], vec![[0.0, 0.0], [2.0, 0.0], [3.0, 0.5]]);
        assert_eq!(s.points[theta], vec![[2.0, 0.0], [3.0, -0.5]]);
        assert_eq!(s.value(phi, 2.5), 0.25);
        assert_eq!(s.value(theta, 2.5), -0.25);
        assert_eq!(s.value(theta, 99.0), -0.5);
        assert_eq!(s.value(crate::signals::MODE, 0.0), 1.0);
        // unscheduled: the driven input's start value
        assert_eq!(s.value(index("omega_cmd_3").unwrap(), 1.0), 600.0);
        assert_eq!(s.value(index("u_ref").unwrap(), 1.0), 0.0);
        assert_eq!(s.scheduled().collect::<Vec<_>>(), ["phi_ref", "theta_ref", "mode"]);
    }

    #[test]
    fn round_trips_through_its_own_csv() {
        let mut s = Schedule::empty();
        s.points[index("wind_n").unwrap()] = vec![[0.0, 0.1], [0.5, 1.0 / 3.0], [0.5, -2.0]];
        s.points[crate::signals::MODE] = vec![[1.0, 1.0]];
        let text = s.to_csv("written by a test\nsecond line");
        assert!(text.starts_with("# written by a test\n# second line\nsignal,time,value\n"));
        assert_eq!(Schedule::parse(&text, "t").unwrap(), s);
    }

    #[test]
    fn every_fault_names_the_line_and_what_is_wrong() {
        let bad = |body: &str| Schedule::parse(&format!("signal,time,value\n{body}"), "f.csv").unwrap_err();
        let e = bad("phi_ref,1,0\nphi_ref,0.5,0");
        assert!(
            e.contains("f.csv line 3") && e.contains("must not decrease") && e.contains("(line 2)"),
            "{e}"
        );
        let e = bad("roll,0,0");
        assert!(
            e.contains("line 2") && e.contains("'roll' is not a signal") && e.contains("phi_ref"),
            "{e}"
        );
        let e = bad("phi_ref,0,NaN");
        assert!(e.contains("value 'NaN' is not a finite number"), "{e}");
        let e = bad("phi_ref,inf,0");
        assert!(e.contains("time 'inf'"), "{e}");
        let e = bad("mode,0,0.5");
        assert!(e.contains("not a whole number"), "{e}");
        let e = bad("mode,0,2");
        assert!(e.contains("outside its range [0, 1]"), "{e}");
        let e = bad("wind_n,0,300");
        assert!(e.contains("outside its range"), "{e}");
        let e = bad("phi_ref,0");
        assert!(e.contains("three fields"), "{e}");
        let e = Schedule::parse("time,phi_ref\n0,0\n", "g.csv").unwrap_err();
        assert!(e.contains("g.csv line 1") && e.contains("expected the header"), "{e}");
        let e = Schedule::parse("# only a comment\n", "h.csv").unwrap_err();
        assert!(e.contains("no header"), "{e}");
    }

    #[test]
    fn check_refuses_what_parse_would() {
        assert!(Schedule::empty().check().is_ok());
        let mut s = Schedule::empty();
        s.points[0] = vec![[1.0, 0.0], [0.0, 0.0]];
        assert!(s.check().unwrap_err().contains("u_ref"));
        let mut s = Schedule::empty();
        s.points[crate::signals::MODE] = vec![[0.0, 0.5]];
        assert!(s.check().is_err());
        assert!(Schedule { points: vec![] }.check().is_err());
    }
}
