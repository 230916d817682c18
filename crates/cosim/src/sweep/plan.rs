//! Sweep files (TOML) and the variant of each run.
//!
//! ```toml
//! name = "monte_carlo_mass_gains"
//! description = "±10 % mass, ±20 % gains"
//! scenario = "../scenarios/evaluation.toml" # relative to this file
//! seed = 2026                               # Monte Carlo only
//! runs = 1000                               # Monte Carlo only
//! # duration = 5.0                          # [s], overrides the scenario's
//!
//! [[parameter]]
//! variable = "plant.mass"                   # instance.variable: any start value
//! uniform_relative = 0.10                   # base × U(0.9, 1.1)
//! ```
//!
//! Each `[[parameter]]` names a variable that the scenario may set in
//! initialization mode (causality parameter or input) and exactly one law:
//!
//! | key | values of the parameter |
//! |---|---|
//! | `values = [a, b, …]` | a grid axis: each value in turn |
//! | `uniform = [lo, hi]` | uniform on [lo, hi) |
//! | `uniform_relative = r` | uniform on [b(1 − r), b(1 + r)) |
//! | `normal = [mean, std]` | normal |
//! | `normal_relative = r` | normal, mean b, standard deviation \|b\|·r |
//! | `choice = [a, b, …]` | one of the values, each equally likely |
//!
//! b, the base value, is the scenario's start value of the variable, or
//! else the `start` of the FMU's modelDescription.xml. The continuous laws
//! need a Real variable; `values` and `choice` take any TOML value the
//! variable's type accepts (a wrong one fails that run, with its message).
//!
//! **Grid**: every parameter has `values`; the runs are the full factorial
//! product, in the order of nested loops over the parameters in file order
//! (the last varies fastest); `runs` and `seed` are not given. **Monte
//! Carlo**: every parameter has a distribution (`choice` included); `runs`
//! is the number of runs; run i draws its values from the generator of
//! (seed, i) ([`super::rng`]), the parameters in file order. Either way the
//! values of run i depend on i alone: any slice of runs gives the rows the
//! whole sweep has for them.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::rng::RunRng;
use crate::error::{Error, Result};
use crate::fmu_archive::{Causality, VarType};
use crate::metrics::FlightMetrics;
use crate::scenario::{fmu_file, LoadedFmus, Scenario};
use crate::system::Endpoint;

/// One `[[parameter]]` as written.
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ParameterEntry {
    /// `instance.variable`.
    pub variable: String,
    /// A grid axis.
    pub values: Option<Vec<toml::Value>>,
    /// [lo, hi].
    pub uniform: Option<[f64; 2]>,
    /// Half width relative to the base value.
    pub uniform_relative: Option<f64>,
    /// [mean, standard deviation].
    pub normal: Option<[f64; 2]>,
    /// Standard deviation relative to the base value.
    pub normal_relative: Option<f64>,
    /// Values to choose from.
    pub choice: Option<Vec<toml::Value>>,
}

/// A sweep file.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// Short name (file names of the results).
    pub name: String,
    /// What the sweep varies.
    #[serde(default)]
    pub description: String,
    /// The base scenario, relative to the sweep file unless absolute.
    pub scenario: PathBuf,
    /// Monte Carlo: the seed of every run's generator.
    pub seed: Option<u64>,
    /// Monte Carlo: the number of runs.
    pub runs: Option<u64>,
    /// Overrides the scenario's duration \[s\].
    pub duration: Option<f64>,
    /// The parameters.
    #[serde(rename = "parameter")]
    pub parameters: Vec<ParameterEntry>,
    /// Where it was read from (not in the file).
    #[serde(skip)]
    pub source: PathBuf,
}

impl SweepFile {
    /// Read a sweep file.
    pub fn load(path: impl AsRef<Path>) -> Result<SweepFile> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::sweep(path, format!("cannot read: {e}")))?;
        Self::parse(&text, path)
    }

    /// Parse sweep text; `origin` names it in messages and anchors the
    /// scenario's relative path.
    pub fn parse(text: &str, origin: &Path) -> Result<SweepFile> {
        let mut s: SweepFile = toml::from_str(text).map_err(|e| Error::sweep(origin, e.to_string()))?;
        s.source = origin.to_path_buf();
        Ok(s)
    }

    /// The base scenario's file.
    pub fn scenario_path(&self) -> PathBuf {
        if self.scenario.is_absolute() {
            self.scenario.clone()
        } else {
            self.source.parent().unwrap_or(Path::new("")).join(&self.scenario)
        }
    }
}

/// The law of one parameter (relative ones resolved on the base value).
#[derive(Debug, Clone, PartialEq)]
pub enum Law {
    /// A grid axis.
    Grid(Vec<toml::Value>),
    /// Uniform on [lo, hi).
    Uniform {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
    /// Normal.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation.
        std: f64,
    },
    /// One of the values.
    Choice(Vec<toml::Value>),
}

/// One varied start value.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Where it is set.
    pub at: Endpoint,
    /// Its law.
    pub law: Law,
}

/// Grid or Monte Carlo.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Design {
    /// The full factorial product of the parameters' `values`.
    Grid,
    /// Seeded random draws.
    MonteCarlo {
        /// The seed.
        seed: u64,
    },
}

/// A sweep made ready: the base scenario (its duration overridden, its
/// recording the metrics' columns), the parameters, the number of runs.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The sweep's name.
    pub name: String,
    /// The scenario every run starts from.
    pub base: Scenario,
    /// The varied start values.
    pub parameters: Vec<Parameter>,
    /// Grid or Monte Carlo.
    pub design: Design,
    /// The number of runs of the whole sweep.
    pub runs: u64,
}

fn as_f64(v: &toml::Value) -> Option<f64> {
    v.as_float().or_else(|| v.as_integer().map(|i| i as f64))
}

impl Sweep {
    /// Resolve `file` against its scenario and the scenario's FMUs
    /// (`fmus`, loaded from `fmu_dir` by [`crate::scenario::load_fmus`]):
    /// every parameter must name a settable variable, relative laws a Real
    /// one with a base value. `duration` (e.g. from the command line)
    /// overrides the file's and the scenario's.
    pub fn plan(
        file: &SweepFile,
        base: &Scenario,
        fmus: &LoadedFmus,
        fmu_dir: &Path,
        duration: Option<f64>,
    ) -> Result<Sweep> {
        let fault = |f: String| Error::sweep(&file.source, f);
        let mut base = base.clone();
        if let Some(d) = duration.or(file.duration) {
            base.duration = d;
            base.steps().map_err(|e| fault(format!("duration = {d}: {e}")))?;
        }
        // record what the metrics need, nothing else (every point is kept)
        let instances: Vec<&str> = base.fmus.iter().map(|f| f.instance.as_str()).collect();
        let mut columns = Vec::new();
        for c in FlightMetrics::COLUMNS {
            let at = Endpoint::parse(c).expect("a metric column is instance.variable");
            if !instances.contains(&at.instance.as_str()) {
                return Err(fault(format!(
                    "the scenario {} has no instance '{}': a sweep's metrics (cosim::FlightMetrics) read {c}",
                    base.source.display(),
                    at.instance
                )));
            }
            columns.push(c.to_string());
        }
        base.output.variables = columns;
        base.output.csv_interval = None;

        if file.parameters.is_empty() {
            return Err(fault("no [[parameter]]".into()));
        }
        let mut parameters = Vec::new();
        for p in &file.parameters {
            parameters.push(
                Self::parameter(p, &base, fmus, fmu_dir)
                    .map_err(|f| fault(format!("parameter {}: {f}", p.variable)))?,
            );
        }
        let grid = parameters.iter().filter(|p| matches!(p.law, Law::Grid(_))).count();
        let (design, runs) = if grid == parameters.len() {
            if file.runs.is_some() || file.seed.is_some() {
                return Err(fault("a grid (every parameter has `values`) takes neither `runs` nor `seed`: its runs are the product of the axes".into()));
            }
            let mut n: u64 = 1;
            for p in &parameters {
                if let Law::Grid(v) = &p.law {
                    n = n
                        .checked_mul(v.len() as u64)
                        .ok_or_else(|| fault("the grid has more than 2^64 runs".into()))?;
                }
            }
            (Design::Grid, n)
        } else if grid == 0 {
            let seed = file
                .seed
                .ok_or_else(|| fault("a Monte Carlo sweep needs `seed`".into()))?;
            let runs = file
                .runs
                .ok_or_else(|| fault("a Monte Carlo sweep needs `runs`".into()))?;
            (Design::MonteCarlo { seed }, runs)
        } else {
            return Err(fault(
                "a sweep is a grid (every parameter has `values`) or a Monte Carlo (every parameter has a distribution), not both".into(),
            ));
        };
        if runs == 0 {
            return Err(fault("no runs".into()));
        }
        Ok(Sweep {
            name: file.name.clone(),
            base,
            parameters,
            design,
            runs,
        })
    }

    fn parameter(
        p: &ParameterEntry,
        base: &Scenario,
        fmus: &LoadedFmus,
        fmu_dir: &Path,
    ) -> std::result::Result<Parameter, String> {
        let at = Endpoint::parse(&p.variable).ok_or("expected \"instance.variable\"")?;
        let entry = base
            .fmus
            .iter()
            .find(|f| f.instance == at.instance)
            .ok_or_else(|| format!("the scenario has no instance '{}'", at.instance))?;
        let fmu = fmus
            .get(&fmu_file(entry, fmu_dir))
            .ok_or_else(|| format!("{} is not loaded", entry.file.display()))?;
        let v = fmu
            .model()
            .variable(&at.variable)
            .ok_or_else(|| format!("{} has no variable '{}'", fmu.model().model_name, at.variable))?;
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            return Err(format!(
                "'{}' of {} is not a parameter or an input: no start value can be set",
                at.variable,
                fmu.model().model_name
            ));
        }
        let real = v.kind.access() == VarType::Real;
        let base_value = || -> std::result::Result<f64, String> {
            entry
                .start
                .get(&at.variable)
                .and_then(as_f64)
                .or_else(|| v.start.as_deref().and_then(|s| s.trim().parse().ok()))
                .ok_or_else(|| {
                    "a relative law needs a base value: neither the scenario nor the modelDescription gives a start"
                        .to_string()
                })
        };
        let mut laws = Vec::new();
        if let Some(values) = &p.values {
            laws.push(Law::Grid(values.clone()));
        }
        if let Some(values) = &p.choice {
            laws.push(Law::Choice(values.clone()));
        }
        if let Some([lo, hi]) = p.uniform {
            laws.push(Law::Uniform { lo, hi });
        }
        if let Some(r) = p.uniform_relative {
            let b = base_value()?;
            laws.push(Law::Uniform {
                lo: b * (1.0 - r),
                hi: b * (1.0 + r),
            });
        }
        if let Some([mean, std]) = p.normal {
            laws.push(Law::Normal { mean, std });
        }
        if let Some(r) = p.normal_relative {
            let b = base_value()?;
            laws.push(Law::Normal {
                mean: b,
                std: b.abs() * r,
            });
        }
        if laws.len() != 1 {
            return Err(format!(
                "{} laws given: exactly one of values, uniform, uniform_relative, normal, normal_relative, choice",
                laws.len()
            ));
        }
        let law = laws.pop().expect("one law");
        match &law {
            Law::Grid(v) | Law::Choice(v) if v.is_empty() => return Err("an empty list of values".into()),
            Law::Uniform { lo, hi } if !(lo.is_finite() && hi.is_finite() && lo <= hi) => {
                return Err(format!("uniform on [{lo}, {hi}]: needs finite lo ≤ hi"))
            }
            Law::Normal { mean, std } if !(mean.is_finite() && std.is_finite() && *std >= 0.0) => {
                return Err(format!("normal({mean}, {std}): needs a finite mean and std ≥ 0"))
            }
            Law::Uniform { .. } | Law::Normal { .. } if !real => {
                return Err(format!(
                    "a continuous law needs a Real variable; '{}' is {}",
                    at.variable,
                    v.kind.label()
                ))
            }
            _ => {}
        }
        Ok(Parameter { at, law })
    }

    /// The values of run `run` (< [`Sweep::runs`]), one per parameter.
    pub fn values(&self, run: u64) -> Vec<toml::Value> {
        assert!(run < self.runs, "run {run} of a sweep of {} runs", self.runs);
        match self.design {
            Design::Grid => {
                // mixed radix, the last parameter the least significant digit
                let mut rest = run;
                let mut out = vec![toml::Value::Boolean(false); self.parameters.len()];
                for (slot, p) in out.iter_mut().zip(&self.parameters).rev() {
                    let Law::Grid(v) = &p.law else {
                        unreachable!("a grid has grid laws only")
                    };
                    let n = v.len() as u64;
                    *slot = v[(rest % n) as usize].clone();
                    rest /= n;
                }
                out
            }
            Design::MonteCarlo { seed } => {
                let mut g = RunRng::new(seed, run);
                self.parameters
                    .iter()
                    .map(|p| match &p.law {
                        Law::Uniform { lo, hi } => toml::Value::Float(lo + (hi - lo) * g.uniform()),
                        Law::Normal { mean, std } => toml::Value::Float(mean + std * g.normal()),
                        Law::Choice(v) => v[g.index(v.len())].clone(),
                        Law::Grid(_) => unreachable!("a Monte Carlo sweep has no grid law"),
                    })
                    .collect()
            }
        }
    }

    /// The scenario of run `run`: the base with the run's start values.
    pub fn scenario(&self, run: u64) -> Result<Scenario> {
        let mut s = self.base.clone();
        for (p, v) in self.parameters.iter().zip(self.values(run)) {
            s.set_start(&p.at.instance, &p.at.variable, v)?;
        }
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sweep(design: Design, runs: u64, laws: Vec<Law>) -> Sweep {
        let base = Scenario::parse(
            "name = \"s\"\nduration = 1.0\nstep = 0.001\n[[fmu]]\ninstance = \"plant\"\nfile = \"Quadrotor.fmu\"\n",
            Path::new("s.toml"),
        )
        .unwrap();
        Sweep {
            name: "t".into(),
            base,
            parameters: laws
                .into_iter()
                .enumerate()
                .map(|(i, law)| Parameter {
                    at: Endpoint::parse(&format!("plant.p{i}")).unwrap(),
                    law,
                })
                .collect(),
            design,
            runs,
        }
    }

    fn ints(v: &[i64]) -> Vec<toml::Value> {
        v.iter().map(|&i| toml::Value::Integer(i)).collect()
    }

    #[test]
    fn a_grid_is_the_product_of_its_axes_in_nested_loop_order() {
        let s = sweep(
            Design::Grid,
            6,
            vec![Law::Grid(ints(&[1, 2])), Law::Grid(ints(&[10, 20, 30]))],
        );
        let all: Vec<Vec<toml::Value>> = (0..6).map(|i| s.values(i)).collect();
        let want: Vec<Vec<toml::Value>> = [[1, 10], [1, 20], [1, 30], [2, 10], [2, 20], [2, 30]]
            .iter()
            .map(|r| ints(r))
            .collect();
        assert_eq!(all, want);
        let sc = s.scenario(4).unwrap();
        assert_eq!(sc.fmus[0].start["p0"], toml::Value::Integer(2));
        assert_eq!(sc.fmus[0].start["p1"], toml::Value::Integer(20));
    }

    #[test]
    fn monte_carlo_values_depend_on_seed_and_run_alone() {
        let laws = vec![
            Law::Uniform { lo: 2.0, hi: 3.0 },
            Law::Normal { mean: 5.0, std: 0.5 },
            Law::Choice(ints(&[1, 2, 3])),
        ];
        let a = sweep(Design::MonteCarlo { seed: 7 }, 100, laws.clone());
        let b = sweep(Design::MonteCarlo { seed: 7 }, 100, laws.clone());
        // the same run in any order, any number of times, equal bit for bit
        let forward: Vec<_> = (0..100).map(|i| a.values(i)).collect();
        let backward: Vec<_> = (0..100).rev().map(|i| b.values(i)).rev().collect();
        assert_eq!(forward, backward);
        let other = sweep(Design::MonteCarlo { seed: 8 }, 100, laws);
        assert_ne!(forward[0], other.values(0), "another seed, other values");
        assert_ne!(forward[0], forward[1], "another run, other values");
        for v in &forward {
            let u = v[0].as_float().unwrap();
            assert!((2.0..3.0).contains(&u), "{u}");
            assert!(v[1].as_float().unwrap().is_finite());
            assert!((1..=3).contains(&v[2].as_integer().unwrap()));
        }
        // a uniform law on [0, 1) gives the first uniform of the generator
        // of (seed, run): the values are the documented function of the two
        let again = sweep(
            Design::MonteCarlo { seed: 7 },
            100,
            vec![Law::Uniform { lo: 0.0, hi: 1.0 }],
        );
        let mut g = RunRng::new(7, 3);
        assert_eq!(again.values(3)[0], toml::Value::Float(g.uniform()));
    }

    #[test]
    fn sweep_files_are_checked() {
        let f = SweepFile::parse(
            "name = \"x\"\nscenario = \"a.toml\"\nseed = 1\nruns = 3\n[[parameter]]\nvariable = \"plant.mass\"\nuniform_relative = 0.1\n",
            Path::new("dir/x.toml"),
        )
        .unwrap();
        assert_eq!(f.scenario_path(), Path::new("dir/a.toml"));
        assert_eq!(f.parameters[0].uniform_relative, Some(0.1));
        let e = SweepFile::parse(
            "name = \"x\"\nscenario = \"a\"\nrun = 3\nparameter = []\n",
            Path::new("x.toml"),
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("sweep x.toml") && e.to_string().contains("run"),
            "{e}"
        );
    }
}
