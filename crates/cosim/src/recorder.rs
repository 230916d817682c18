//! Recording of chosen variables at every communication point, and CSV.
//!
//! The CSV has a header `time,<instance>.<variable>,…` and one row per
//! recorded point; numbers are written in Rust's shortest round-trip form,
//! so a reader gets back the exact f64 the FMU returned (the cross-importer
//! comparison at 1e-9 depends on it).

use std::io::Write;
use std::path::Path;

use super::error::{Error, Result};
use super::fmu_archive::VarType;
use super::system::{Endpoint, System};

/// Reads the recorded columns from a system.
#[derive(Debug, Clone)]
pub struct Recorder {
    names: Vec<String>,
    // (slave, vrs of its Real columns, their column positions)
    reals: Vec<(usize, Vec<u32>, Vec<usize>)>,
    // (slave, vr, kind, column) of the Integer/Boolean columns
    others: Vec<(usize, u32, VarType, usize)>,
    scratch: Vec<f64>,
    recording: Recording,
}

/// What a run recorded.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    /// Column names `instance.variable`.
    pub names: Vec<String>,
    /// Communication points \[s\].
    pub time: Vec<f64>,
    /// The rows one after another, one value per name in each (Integers and
    /// Booleans as f64): one allocation that grows, not one per point
    /// ([`Recording::row`], [`Recording::rows`]).
    values: Vec<f64>,
}

impl Recorder {
    /// A recorder of `columns` (`instance.variable`) in `system`.
    pub fn new(system: &System, columns: &[Endpoint]) -> Result<Recorder> {
        let mut per_slave: Vec<(Vec<u32>, Vec<usize>)> = vec![(Vec::new(), Vec::new()); system.slaves().len()];
        let mut others = Vec::new();
        for (col, at) in columns.iter().enumerate() {
            let s = system.slave_index(&at.instance)?;
            let v = system.slaves()[s].variable(&at.variable)?;
            match v.kind.access() {
                VarType::Real => {
                    per_slave[s].0.push(v.vr);
                    per_slave[s].1.push(col);
                }
                VarType::String => return Err(Error::variable(at.to_string(), "a String cannot be recorded")),
                kind => others.push((s, v.vr, kind, col)),
            }
        }
        let names: Vec<String> = columns.iter().map(|c| c.to_string()).collect();
        Ok(Recorder {
            reals: per_slave
                .into_iter()
                .enumerate()
                .filter(|(_, (vrs, _))| !vrs.is_empty())
                .map(|(s, (vrs, cols))| (s, vrs, cols))
                .collect(),
            others,
            scratch: Vec::new(),
            recording: Recording {
                names: names.clone(),
                ..Default::default()
            },
            names,
        })
    }

    /// Record the current values at the system's current time.
    pub fn sample(&mut self, system: &System) -> Result<()> {
        let values = &mut self.recording.values;
        let start = values.len();
        values.resize(start + self.names.len(), 0.0);
        let result = Self::fill(
            &self.reals,
            &self.others,
            &mut self.scratch,
            system,
            &mut values[start..],
        );
        if result.is_err() {
            // a failed sample leaves no partial row
            values.truncate(start);
            return result;
        }
        self.recording.time.push(system.time());
        Ok(())
    }

    /// The current values of every column into `row`.
    fn fill(
        reals: &[(usize, Vec<u32>, Vec<usize>)],
        others: &[(usize, u32, VarType, usize)],
        scratch: &mut Vec<f64>,
        system: &System,
        row: &mut [f64],
    ) -> Result<()> {
        for (s, vrs, cols) in reals {
            scratch.resize(vrs.len(), 0.0);
            system.slaves()[*s].get_reals(vrs, scratch)?;
            for (&c, &x) in cols.iter().zip(scratch.iter()) {
                row[c] = x;
            }
        }
        for &(s, vr, kind, col) in others {
            row[col] = if kind == VarType::Boolean {
                let mut b = [false];
                system.slaves()[s].get_booleans(&[vr], &mut b)?;
                b[0] as u8 as f64
            } else {
                let mut i = [0];
                system.slaves()[s].get_integers(&[vr], &mut i)?;
                i[0] as f64
            };
        }
        Ok(())
    }

    /// The recording so far.
    pub fn recording(&self) -> &Recording {
        &self.recording
    }

    /// The recording, ending the recorder.
    pub fn finish(self) -> Recording {
        self.recording
    }
}

impl Recording {
    /// A recording of `rows` (one per point of `time`, one value per name
    /// in each).
    ///
    /// # Panics
    /// If the rows and the points, or a row and the names, differ in
    /// number: a programming error.
    pub fn from_rows(names: Vec<String>, time: Vec<f64>, rows: Vec<Vec<f64>>) -> Recording {
        assert_eq!(time.len(), rows.len(), "one row per point");
        assert!(
            rows.iter().all(|r| r.len() == names.len()),
            "one value per name in each row"
        );
        Recording {
            names,
            time,
            values: rows.concat(),
        }
    }

    /// The values of point `k` (one per name).
    pub fn row(&self, k: usize) -> &[f64] {
        let n = self.names.len();
        &self.values[k * n..(k + 1) * n]
    }

    /// The rows in time order.
    pub fn rows(&self) -> impl ExactSizeIterator<Item = &[f64]> + '_ {
        let n = self.names.len();
        // with no column there are no values: one empty row per point
        (0..self.time.len()).map(move |k| &self.values[k * n..(k + 1) * n])
    }

    /// The samples of column `name` (`instance.variable`).
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = self.names.iter().position(|n| n == name)?;
        Some(self.rows().map(|r| r[j]).collect())
    }

    /// Write every `every`-th row (the first and the last always) as CSV.
    pub fn write_csv(&self, path: &Path, every: usize) -> Result<()> {
        let fault = |e: std::io::Error| Error::Output {
            path: path.to_path_buf(),
            fault: e.to_string(),
        };
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(fault)?;
        }
        let file = std::fs::File::create(path).map_err(fault)?;
        let mut w = std::io::BufWriter::new(file);
        write!(w, "time").map_err(fault)?;
        for n in &self.names {
            write!(w, ",{n}").map_err(fault)?;
        }
        writeln!(w).map_err(fault)?;
        let every = every.max(1);
        let last = self.time.len().saturating_sub(1);
        for (k, (t, row)) in self.time.iter().zip(self.rows()).enumerate() {
            if k % every != 0 && k != last {
                continue;
            }
            write!(w, "{t}").map_err(fault)?;
            for x in row {
                write!(w, ",{x}").map_err(fault)?;
            }
            writeln!(w).map_err(fault)?;
        }
        w.flush().map_err(fault)
    }

    /// Read a CSV written by [`Recording::write_csv`].
    pub fn read_csv(path: &Path) -> Result<Recording> {
        let fault = |f: String| Error::Output {
            path: path.to_path_buf(),
            fault: f,
        };
        let text = std::fs::read_to_string(path).map_err(|e| fault(e.to_string()))?;
        let mut lines = text.lines();
        let header = lines.next().ok_or_else(|| fault("empty file".into()))?;
        let mut names: Vec<String> = header.split(',').map(str::to_string).collect();
        if names.first().map(String::as_str) != Some("time") {
            return Err(fault("the first column is not `time`".into()));
        }
        names.remove(0);
        let mut rec = Recording {
            names,
            ..Default::default()
        };
        for (i, line) in lines.enumerate() {
            let values: std::result::Result<Vec<f64>, _> = line.split(',').map(str::parse::<f64>).collect();
            let mut values = values.map_err(|e| fault(format!("line {}: {e}", i + 2)))?;
            if values.len() != rec.names.len() + 1 {
                return Err(fault(format!(
                    "line {}: {} values for {} columns",
                    i + 2,
                    values.len(),
                    rec.names.len() + 1
                )));
            }
            rec.time.push(values.remove(0));
            rec.values.extend_from_slice(&values);
        }
        Ok(rec)
    }
}
