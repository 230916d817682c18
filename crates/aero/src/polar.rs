//! Airfoil polars: lift and drag coefficients against angle of attack and
//! Reynolds number, extended past stall to ±180° (docs/ARCHITECTURE.md §3).
//!
//! The measured-like data are XFOIL (xflr5 v6.61) tables at a list of
//! Reynolds numbers, each over the angles where XFOIL converged (about
//! −15°…+15°). Each table is extended over the whole circle:
//!
//! * from its last angle α_s (positive stall side) to 90°, and from its
//!   first angle α_n to −90°, by the **Viterna–Corrigan** method
//!   (C_D = B₁ sin²α + B₂ cos α, C_L = A₁ sin 2α + A₂ cos²α / sin α with
//!   B₁ = C_D,max, A₁ = B₁/2 and A₂, B₂ chosen so that both coefficients are
//!   continuous at the table's end);
//! * beyond ±90° (the flow meets the trailing edge first) by the usual
//!   reversed-airfoil mirror: C_L(α) = −0.7·C_L*(±180° − α) and
//!   C_D(α) = C_D*(±180° − α), where C_L*, C_D* is the Viterna branch and,
//!   within the stall angle of ±180°, a linear ramp to C_L = 0 and
//!   C_D = 2·C_D,min at ±180°.
//!
//! C_D,max = 1.3 (Viterna's 1.11 + 0.018·AR for a propeller blade of aspect
//! ratio ≈ 10). Every extended table is resampled on a uniform grid of
//! [`ALPHA_STEP`] over [−180°, 180°], so a lookup is one index computation;
//! between Reynolds numbers the coefficients are interpolated linearly in
//! ln Re and clamped outside the tabulated range.

use std::f64::consts::PI;

/// Resampling step of the extended tables \[rad\] (0.25°).
pub(crate) const ALPHA_STEP: f64 = PI / 720.0;
/// Number of samples over [−π, π].
const SAMPLES: usize = 1441;
/// Drag coefficient of the blade broadside to the flow (α = ±90°).
pub(crate) const CD_MAX: f64 = 1.3;
/// Lift reduction of the reversed airfoil (flow from the trailing edge).
const REVERSED_LIFT_FACTOR: f64 = 0.7;

/// One tabulated polar at one Reynolds number, as read from a file.
#[derive(Debug, Clone, PartialEq)]
pub struct PolarTable {
    /// Reynolds number.
    pub reynolds: f64,
    /// Angles of attack \[deg\], strictly increasing.
    pub alpha_deg: Vec<f64>,
    /// Lift coefficients.
    pub cl: Vec<f64>,
    /// Drag coefficients.
    pub cd: Vec<f64>,
}

impl PolarTable {
    /// Parse an xflr5/XFOIL polar file (header with `Re = x.xxx e 6`, then
    /// rows `alpha CL CD ...`). `name` is used in error messages.
    pub fn parse_xflr5(name: &str, text: &str) -> Result<PolarTable, String> {
        let mut reynolds = None;
        let mut rows: Vec<(f64, f64, f64)> = Vec::new();
        for (n, line) in text.lines().enumerate() {
            if let Some(pos) = line.find("Re =") {
                let rest: Vec<&str> = line[pos + 4..].split_whitespace().collect();
                // "0.100 e 6"
                if rest.len() >= 3 && rest[1] == "e" {
                    let mant: f64 = rest[0].parse().map_err(|_| format!("{name}: bad Reynolds number"))?;
                    let exp: i32 = rest[2].parse().map_err(|_| format!("{name}: bad Reynolds exponent"))?;
                    reynolds = Some(mant * 10f64.powi(exp));
                }
                continue;
            }
            let f: Vec<&str> = line.split_whitespace().collect();
            if f.len() < 3 {
                continue;
            }
            let parsed: Result<Vec<f64>, _> = f[..3].iter().map(|s| s.parse::<f64>()).collect();
            let Ok(v) = parsed else { continue };
            if v.iter().any(|x| !x.is_finite()) {
                return Err(format!("{name}, line {}: non-finite value", n + 1));
            }
            rows.push((v[0], v[1], v[2]));
        }
        let reynolds = reynolds.ok_or_else(|| format!("{name}: no 'Re =' line in the header"))?;
        PolarTable::new(name, reynolds, rows)
    }

    /// Parse a NeuralFoil-style table (`# ...` comments, rows `alpha CL CD
    /// ...`) at a given Reynolds number.
    pub(crate) fn parse_columns(name: &str, reynolds: f64, text: &str) -> Result<PolarTable, String> {
        let mut rows = Vec::new();
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let v: Result<Vec<f64>, _> = line.split_whitespace().take(3).map(str::parse::<f64>).collect();
            let v = v.map_err(|e| format!("{name}, line {}: {e}", n + 1))?;
            if v.len() < 3 {
                return Err(format!("{name}, line {}: expected alpha, CL, CD", n + 1));
            }
            rows.push((v[0], v[1], v[2]));
        }
        PolarTable::new(name, reynolds, rows)
    }

    fn new(name: &str, reynolds: f64, mut rows: Vec<(f64, f64, f64)>) -> Result<PolarTable, String> {
        if !(reynolds > 0.0 && reynolds.is_finite()) {
            return Err(format!("{name}: Reynolds number {reynolds} is not positive"));
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        rows.dedup_by(|a, b| a.0 == b.0);
        if rows.len() < 4 {
            return Err(format!("{name}: only {} polar points (need at least 4)", rows.len()));
        }
        if rows.iter().any(|r| r.2 <= 0.0) {
            return Err(format!("{name}: a drag coefficient is not positive"));
        }
        let (lo, hi) = (rows[0].0, rows[rows.len() - 1].0);
        if !(lo < 0.0 && hi > 0.0 && lo > -90.0 && hi < 90.0) {
            return Err(format!(
                "{name}: the polar must span α = 0 and stay within ±90° (it covers {lo}°…{hi}°)"
            ));
        }
        Ok(PolarTable {
            reynolds,
            alpha_deg: rows.iter().map(|r| r.0).collect(),
            cl: rows.iter().map(|r| r.1).collect(),
            cd: rows.iter().map(|r| r.2).collect(),
        })
    }

    /// Linear interpolation inside the tabulated range (α in degrees).
    fn interpolate(&self, a_deg: f64) -> (f64, f64) {
        let a = &self.alpha_deg;
        let i = match a.partition_point(|&x| x <= a_deg) {
            0 => 0,
            k if k >= a.len() => a.len() - 2,
            k => k - 1,
        };
        let t = (a_deg - a[i]) / (a[i + 1] - a[i]);
        (
            self.cl[i] + t * (self.cl[i + 1] - self.cl[i]),
            self.cd[i] + t * (self.cd[i + 1] - self.cd[i]),
        )
    }

    /// The coefficients over the whole circle (α in radians, any value in
    /// [−π, π]): the table inside its range, Viterna beyond, the mirror past
    /// ±90°.
    pub fn extended(&self, alpha: f64) -> (f64, f64) {
        self.extension().at(self, alpha)
    }

    /// What [`Self::extended`] needs of the table besides α (its end
    /// angles, C_D,min and the two Viterna fits), computed once: resampling
    /// a table then costs one evaluation per angle instead of two fits and
    /// a scan of the table (fmi2Instantiate rebuilds every airfoil, issue
    /// #13). The same operations on the same values: the same bits.
    fn extension(&self) -> Extension {
        let n = self.alpha_deg.len();
        let (a_hi, a_lo) = (self.alpha_deg[n - 1].to_radians(), self.alpha_deg[0].to_radians());
        Extension {
            a_hi,
            a_lo,
            cd_min: self.cd.iter().copied().fold(f64::INFINITY, f64::min),
            stall_hi: Viterna::fit(a_hi, self.cl[n - 1], self.cd[n - 1]),
            stall_lo: Viterna::fit(a_lo, self.cl[0], self.cd[0]),
        }
    }
}

/// The per-table constants of the extension over the circle.
#[derive(Debug, Clone, Copy)]
struct Extension {
    /// Table's last and first angle \[rad\].
    a_hi: f64,
    a_lo: f64,
    /// Smallest C_D of the table.
    cd_min: f64,
    /// Viterna fits at the last and the first angle.
    stall_hi: Viterna,
    stall_lo: Viterna,
}

impl Extension {
    /// The coefficients of table `t` (whose extension this is) at α \[rad\].
    fn at(&self, t: &PolarTable, alpha: f64) -> (f64, f64) {
        let n = t.alpha_deg.len();
        let Extension {
            a_hi,
            a_lo,
            cd_min,
            stall_hi,
            stall_lo,
        } = *self;
        // Forward flow branch, α in [−π/2, π/2].
        let forward = |a: f64| -> (f64, f64) {
            if a > a_hi {
                stall_hi.eval(a)
            } else if a < a_lo {
                stall_lo.eval(a)
            } else {
                t.interpolate(a.to_degrees())
            }
        };
        // Reversed-flow helper on the mirrored angle a' ∈ [0, π/2] (or
        // [−π/2, 0]): Viterna beyond the stall angle, a ramp inside it.
        let reversed = |ap: f64| -> (f64, f64) {
            let (cl, cd) = if ap >= a_hi || ap <= a_lo {
                forward(ap)
            } else if ap >= 0.0 {
                let s = ap / a_hi;
                (s * t.cl[n - 1], 2.0 * cd_min + s * (t.cd[n - 1] - 2.0 * cd_min))
            } else {
                let s = ap / a_lo;
                (s * t.cl[0], 2.0 * cd_min + s * (t.cd[0] - 2.0 * cd_min))
            };
            (-REVERSED_LIFT_FACTOR * cl, cd)
        };
        if alpha > PI / 2.0 {
            reversed(PI - alpha)
        } else if alpha < -PI / 2.0 {
            reversed(-PI - alpha)
        } else {
            forward(alpha)
        }
    }
}

/// The Viterna–Corrigan post-stall coefficients fitted at one stall point.
#[derive(Debug, Clone, Copy)]
struct Viterna {
    a1: f64,
    a2: f64,
    b1: f64,
    b2: f64,
}

impl Viterna {
    fn fit(alpha_s: f64, cl_s: f64, cd_s: f64) -> Viterna {
        let (s, c) = alpha_s.sin_cos();
        let b1 = CD_MAX;
        Viterna {
            a1: 0.5 * b1,
            a2: (cl_s - b1 * s * c) * s / (c * c),
            b1,
            b2: (cd_s - b1 * s * s) / c,
        }
    }

    fn eval(&self, alpha: f64) -> (f64, f64) {
        let (s, c) = alpha.sin_cos();
        let cl = if s.abs() < 1e-12 {
            0.0
        } else {
            self.a1 * (2.0 * alpha).sin() + self.a2 * c * c / s
        };
        (cl, self.b1 * s * s + self.b2 * c)
    }
}

/// One airfoil: its extended tables resampled on the uniform α grid, at the
/// Reynolds numbers of the source tables.
#[derive(Debug, Clone)]
pub struct Airfoil {
    /// Name, e.g. "Eppler E63".
    pub name: String,
    /// Where the tables come from.
    pub source: String,
    /// The source tables (kept for the load-map metadata).
    pub tables: Vec<PolarTable>,
    ln_re: Vec<f64>,
    /// Per Reynolds number: (C_L, C_D) at α = −π + k·ALPHA_STEP.
    samples: Vec<Vec<(f64, f64)>>,
}

/// Lift and drag coefficients and their slopes with α [1/rad].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    /// Lift coefficient.
    pub cl: f64,
    /// Drag coefficient.
    pub cd: f64,
    /// dC_L/dα [1/rad].
    pub dcl: f64,
    /// dC_D/dα [1/rad].
    pub dcd: f64,
}

impl Airfoil {
    /// Build from tables at several Reynolds numbers (any order; duplicates
    /// refused).
    pub fn new(name: &str, source: &str, mut tables: Vec<PolarTable>) -> Result<Airfoil, String> {
        if tables.is_empty() {
            return Err(format!("airfoil {name}: no polar tables"));
        }
        tables.sort_by(|a, b| a.reynolds.total_cmp(&b.reynolds));
        if tables.windows(2).any(|w| w[0].reynolds == w[1].reynolds) {
            return Err(format!("airfoil {name}: two tables at the same Reynolds number"));
        }
        let samples = tables
            .iter()
            .map(|t| {
                let ext = t.extension();
                (0..SAMPLES)
                    .map(|k| ext.at(t, -PI + k as f64 * ALPHA_STEP))
                    .collect::<Vec<_>>()
            })
            .collect();
        Ok(Airfoil {
            name: name.to_owned(),
            source: source.to_owned(),
            ln_re: tables.iter().map(|t| t.reynolds.ln()).collect(),
            tables,
            samples,
        })
    }

    /// How far the table's zero-lift angle lies above the attached-flow one
    /// \[deg\], averaged over the tables with Re in [`re_min`, `re_max`]: per
    /// table, the lift line fitted over α = 2°…6° (attached flow above the
    /// laminar-bubble region) extrapolated to C_L = 0, against the angle
    /// where the tabulated C_L itself crosses zero. At low Reynolds numbers
    /// XFOIL's laminar separation collapses the lift of thin cambered
    /// sections at small and negative α, so the table crosses zero later
    /// than the camber implies; a rotating blade in its own turbulent wake
    /// behaves closer to the attached-flow line. Computed from the polars
    /// alone (no propeller data). `None` if no table qualifies.
    pub fn zero_lift_shift_deg(&self, re_min: f64, re_max: f64) -> Option<f64> {
        let shifts: Vec<f64> = self
            .tables
            .iter()
            .filter(|t| (re_min..=re_max).contains(&t.reynolds))
            .filter_map(|t| {
                let pts: Vec<(f64, f64)> = t
                    .alpha_deg
                    .iter()
                    .zip(&t.cl)
                    .filter(|(a, _)| (2.0..=6.0).contains(*a))
                    .map(|(a, c)| (*a, *c))
                    .collect();
                if pts.len() < 3 {
                    return None;
                }
                let n = pts.len() as f64;
                let (sx, sy) = pts.iter().fold((0.0, 0.0), |(x, y), p| (x + p.0, y + p.1));
                let (mx, my) = (sx / n, sy / n);
                let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
                let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
                let slope = sxy / sxx;
                let a0_line = mx - my / slope;
                let k = t.cl.windows(2).position(|w| w[0] < 0.0 && w[1] >= 0.0)?;
                let (a, b) = (t.alpha_deg[k], t.alpha_deg[k + 1]);
                let a0_table = a - t.cl[k] * (b - a) / (t.cl[k + 1] - t.cl[k]);
                Some(a0_table - a0_line)
            })
            .collect();
        (!shifts.is_empty()).then(|| shifts.iter().sum::<f64>() / shifts.len() as f64)
    }

    /// Coefficients at angle of attack `alpha` [rad, any value: wrapped to
    /// (−π, π]] and Reynolds number `reynolds`.
    #[inline]
    pub fn coefficients(&self, alpha: f64, reynolds: f64) -> Coefficients {
        let a = wrap_pi(alpha);
        let x = (a + PI) / ALPHA_STEP;
        let k = (x.floor() as usize).min(SAMPLES - 2);
        let t = x - k as f64;
        let lookup = |s: &[(f64, f64)]| {
            let (l0, d0) = s[k];
            let (l1, d1) = s[k + 1];
            (
                l0 + t * (l1 - l0),
                d0 + t * (d1 - d0),
                (l1 - l0) / ALPHA_STEP,
                (d1 - d0) / ALPHA_STEP,
            )
        };
        let n = self.ln_re.len();
        let lr = if reynolds > 0.0 {
            reynolds.ln()
        } else {
            f64::NEG_INFINITY
        };
        let (cl, cd, dcl, dcd) = if n == 1 || lr <= self.ln_re[0] {
            lookup(&self.samples[0])
        } else if lr >= self.ln_re[n - 1] {
            lookup(&self.samples[n - 1])
        } else {
            let j = self.ln_re.partition_point(|&v| v <= lr) - 1;
            let w = (lr - self.ln_re[j]) / (self.ln_re[j + 1] - self.ln_re[j]);
            let a = lookup(&self.samples[j]);
            let b = lookup(&self.samples[j + 1]);
            (
                a.0 + w * (b.0 - a.0),
                a.1 + w * (b.1 - a.1),
                a.2 + w * (b.2 - a.2),
                a.3 + w * (b.3 - a.3),
            )
        };
        Coefficients { cl, cd, dcl, dcd }
    }
}

pub(crate) use conventions::wrap_angle as wrap_pi;

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> PolarTable {
        // A thin-airfoil-like table: C_L = 2π α + 0.4, C_D = 0.01 + 0.5 α².
        let rows = (-10..=12)
            .map(|d| {
                let a = (d as f64).to_radians();
                (d as f64, 2.0 * PI * a + 0.4, 0.01 + 0.5 * a * a)
            })
            .collect();
        PolarTable::new("test", 1e5, rows).unwrap()
    }

    #[test]
    fn inside_the_table_the_data_is_reproduced() {
        let t = table();
        let f = Airfoil::new("t", "test", vec![t.clone()]).unwrap();
        for (i, &a) in t.alpha_deg.iter().enumerate() {
            let c = f.coefficients(a.to_radians(), 1e5);
            // Resampling at 0.25° of a table at 1° steps reproduces the
            // nodes exactly up to rounding of the sample positions.
            assert!((c.cl - t.cl[i]).abs() < 1e-9, "{a}: {} vs {}", c.cl, t.cl[i]);
            assert!((c.cd - t.cd[i]).abs() < 1e-9);
        }
        let c = f.coefficients(0.0, 1e5);
        // Slope of C_L in the linear range is 2π per radian.
        assert!((c.dcl - 2.0 * PI).abs() < 1e-6, "{}", c.dcl);
    }

    #[test]
    fn the_extension_is_continuous_and_bounded_over_the_circle() {
        let t = table();
        let mut prev = t.extended(-PI);
        let n = 36_000;
        for k in 1..=n {
            let a = -PI + 2.0 * PI * k as f64 / n as f64;
            let c = t.extended(a);
            assert!(c.0.is_finite() && c.1.is_finite());
            assert!(c.1 > 0.0 && c.1 <= CD_MAX + 1e-9, "C_D {} at {a}", c.1);
            assert!(c.0.abs() < 2.0, "C_L {} at {a}", c.0);
            // 0.01° steps: no coefficient jumps by more than what a slope of
            // 2π per radian allows, i.e. no discontinuity anywhere.
            let step = 2.0 * PI / n as f64;
            assert!((c.0 - prev.0).abs() < 8.0 * step, "C_L jumps at {a}");
            assert!((c.1 - prev.1).abs() < 8.0 * step, "C_D jumps at {a}");
            prev = c;
        }
        // Broadside: drag is C_D,max and lift vanishes.
        let c = t.extended(PI / 2.0);
        assert!((c.1 - CD_MAX).abs() < 1e-12 && c.0.abs() < 1e-12);
        // Periodic: ±180° agree.
        let (a, b) = (t.extended(PI), t.extended(-PI));
        assert!((a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12);
    }

    #[test]
    fn reynolds_interpolation_is_linear_in_log_re_and_clamped() {
        let mut lo = table();
        let mut hi = table();
        lo.reynolds = 1e5;
        hi.reynolds = 4e5;
        hi.cl.iter_mut().for_each(|c| *c += 0.2);
        let f = Airfoil::new("t", "test", vec![hi, lo]).unwrap();
        let at = |re| f.coefficients(0.0, re).cl;
        assert!((at(2e5) - (0.4 + 0.1)).abs() < 1e-9, "geometric mean is half way");
        assert_eq!(at(1e3), at(1e5));
        assert_eq!(at(1e7), at(4e5));
    }

    #[test]
    fn parses_an_xflr5_file() {
        let text = "xflr5 v6.61\n Mach =   0.000     Re =     0.100 e 6     Ncrit =   7.000\n  alpha     CL        CD\n ------- -------- ---------\n -2.000  0.1  0.02 0 0\n 0.000 0.3 0.01 0 0\n 2.000 0.5 0.012 0 0\n 4.000 0.7 0.015 0 0\n";
        let t = PolarTable::parse_xflr5("f", text).unwrap();
        assert_eq!(t.reynolds, 1e5);
        assert_eq!(t.alpha_deg, vec![-2.0, 0.0, 2.0, 4.0]);
        let e = PolarTable::parse_xflr5("f.txt", "alpha CL CD\n0 0.3 0.01\n").unwrap_err();
        assert!(e.contains("f.txt") && e.contains("Re"), "{e}");
    }

    #[test]
    fn wrap_is_into_minus_pi_pi() {
        assert_eq!(wrap_pi(PI), PI);
        assert!((wrap_pi(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_pi(-3.5 * PI) - 0.5 * PI).abs() < 1e-12);
    }
}
