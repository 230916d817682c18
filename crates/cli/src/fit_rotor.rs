//! `quadrotor-fmu fit-autopilot-rotor`: the coefficients of the autopilot's
//! thrust model (VC-1 of `quadrotor_autopilot::ThrustModel`) fitted to the
//! default rotor's load map, the fit's error over the flight envelope, and
//! whether they equal the autopilot's defaults (docs/ARCHITECTURE.md §4.7).
//!
//! The autopilot never reads the plant's map (crate map, §7): the fit runs
//! here, and its result becomes the parameters' defaults
//! (`quadrotor_autopilot::AutopilotParams`), checked by the test below.
//!
//! **Samples.** The map's own nodes (no interpolation error) with
//! Ω ∈ [300, 1200] rad/s, V_ax ∈ [−4, 20] m/s (below −4 m/s of descent the
//! vortex-ring transition, which no low-order model follows), V_ip ≥ 0,
//! √(V_ax² + V_ip²) ≤ 25 m/s, and a thrust a flying vehicle uses: between ½
//! and 4 times the hover thrust T_H = T_map(Ω_H, 0, 0) (4 = 1/cos γ at the
//! floor of eq. 14). These are the **flight envelope**.
//!
//! **Fit.** T = k_T Ω² + β_ax ΩV_ax/R + (β_ax2 V_ax² + β_ip2 V_ip²)/R² +
//! β_axip2 V_ax V_ip²/(Ω R³) + β_ip4 V_ip⁴/(Ω² R⁴) is linear in (k_T, β…):
//! weighted linear least squares with weights 1/T_map
//! (the relative thrust error is minimised), then c = β/k_T. R is the map's
//! propeller radius. The model is even in V_ip, as the rotor's thrust is
//! (VC-1 in `quadrotor_autopilot::ThrustModel` says why no odd term).
//!
//! **Another rotor.** Generate its load map (docs/ARCHITECTURE.md §3.8), run
//! `quadrotor-fmu fit-autopilot-rotor --map FILE [--omega-hover W]`, and set
//! the printed `thrust_model_*` values as the autopilot's parameters.

use std::path::PathBuf;

use quadrotor_autopilot::{AutopilotParams, ThrustModel};
use rotor_aero::loadmap::{LoadMap, LoadMapFile};

/// Options of `quadrotor-fmu fit-autopilot-rotor`.
#[derive(clap::Args, Debug)]
pub struct FitArgs {
    /// A load map file (binary or JSON) [default: the one packaged in FMU_DIR/Quadrotor.fmu].
    #[arg(long)]
    pub(crate) map: Option<PathBuf>,
    /// Where Quadrotor.fmu is, when no --map is given.
    #[arg(long, default_value = crate::DEFAULT_FMU_DIR)]
    pub(crate) fmu_dir: PathBuf,
    /// Hover rotor speed of the vehicle [rad/s] (sets the thrust band; default: the autopilot's omega_hover).
    #[arg(long)]
    pub(crate) omega_hover: Option<f64>,
}

/// Decimals the coefficients are printed (and stored in params.rs) with.
pub(crate) const DECIMALS: usize = 5;

/// One sample of the map: (Ω, V_ax, V_ip, T).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sample {
    /// Ω [rad/s].
    pub(crate) omega: f64,
    /// V_ax [m/s].
    pub(crate) v_axial: f64,
    /// V_ip [m/s].
    pub(crate) v_inplane: f64,
    /// T_map \[N\].
    pub(crate) thrust: f64,
}

/// The fit's result.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Fit {
    /// k_T [N·s²/rad²].
    pub(crate) k_t: f64,
    /// R and the five coefficients.
    pub(crate) model: ThrustModel,
}

/// A region of the samples for the error table.
pub(crate) struct Region {
    /// Its name in the table.
    pub(crate) name: &'static str,
    /// Ω range [rad/s].
    pub(crate) omega: (f64, f64),
    /// V_ax range [m/s].
    pub(crate) v_axial: (f64, f64),
    /// V_ip range [m/s].
    pub(crate) v_inplane: (f64, f64),
}

/// The regions of the error table: the flight envelope and the rotor states
/// of the evaluation manoeuvre (docs/ARCHITECTURE.md §6: γ up to 60° at up
/// to 20 m/s, Ω_H√2 ≈ 850 rad/s up to the 1200 rad/s limit).
pub(crate) const REGIONS: &[Region] = &[
    Region {
        name: "flight envelope (fitted)",
        omega: (300.0, 1200.0),
        v_axial: (-4.0, 20.0),
        v_inplane: (0.0, 25.0),
    },
    Region {
        name: "evaluation manoeuvre",
        omega: (550.0, 1200.0),
        v_axial: (-3.0, 18.0),
        v_inplane: (0.0, 22.0),
    },
];

/// How another vehicle's envelope relates to the paper's: rotor speeds
/// scaled to its motor limit, inflow speeds to its tip speed there (as its
/// load map's default envelope is, docs/VEHICLE.md). The paper's vehicle is
/// [`Scale::PAPER`], ones exactly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Scale {
    /// Rotor-speed factor.
    pub(crate) omega: f64,
    /// Inflow-speed factor.
    pub(crate) speed: f64,
}

impl Scale {
    /// The paper's vehicle.
    pub(crate) const PAPER: Scale = Scale { omega: 1.0, speed: 1.0 };

    /// A vehicle with the motor limit `max_speed` [rad/s] and rotor radius
    /// `radius` \[m\].
    pub(crate) fn of(max_speed: f64, radius: f64) -> Scale {
        let (omega, speed) = vehicle::envelope_scale(max_speed, radius);
        Scale { omega, speed }
    }
}

impl Region {
    /// The region for a vehicle of scale `k`.
    pub(crate) fn scaled(&self, k: Scale) -> Region {
        let s = |(a, b): (f64, f64), f: f64| (a * f, b * f);
        Region {
            name: self.name,
            omega: s(self.omega, k.omega),
            v_axial: s(self.v_axial, k.speed),
            v_inplane: s(self.v_inplane, k.speed),
        }
    }
}

/// The samples of the flight envelope (module docs) of `map`, `radius` its
/// rotor radius, for a vehicle hovering at `omega_hover`, of scale `k`: the
/// paper's envelope scaled.
pub(crate) fn samples_scaled(
    map: &LoadMap,
    omega_hover: f64,
    axes: &rotor_aero::loadmap::Axes,
    k: Scale,
) -> Vec<Sample> {
    let rho = map.reference_density;
    let hover = map.lookup(omega_hover, 0.0, 0.0, rho).0.thrust;
    let region = REGIONS[0].scaled(k);
    let (o_lo, o_hi) = region.omega;
    let (a_lo, a_hi) = region.v_axial;
    let v_max = region.v_inplane.1;
    let mut out = Vec::new();
    for &omega in axes.omega.iter().filter(|&&o| (o_lo..=o_hi).contains(&o)) {
        for &v_inplane in &axes.v_inplane {
            for &v_axial in axes.v_axial.iter().filter(|&&v| (a_lo..=a_hi).contains(&v)) {
                if v_axial.hypot(v_inplane) > v_max {
                    continue;
                }
                let (loads, clamped) = map.lookup(omega, v_inplane, v_axial, rho);
                if clamped || !(0.5 * hover..=4.0 * hover).contains(&loads.thrust) {
                    continue;
                }
                out.push(Sample {
                    omega,
                    v_axial,
                    v_inplane,
                    thrust: loads.thrust,
                });
            }
        }
    }
    out
}

fn features(s: &Sample, r: f64) -> [f64; 6] {
    let (o, va, vp) = (s.omega, s.v_axial / r, s.v_inplane / r);
    let vp2 = vp * vp;
    [o * o, o * va, va * va, vp2, va * vp2 / o, vp2 * vp2 / (o * o)]
}

/// Weighted linear least squares (module docs) over `samples`.
pub(crate) fn fit(samples: &[Sample], radius: f64) -> Result<Fit, String> {
    const N: usize = 6;
    let mut a = [[0.0f64; N]; N];
    let mut b = [0.0f64; N];
    for s in samples {
        // rows divided by T_map: the residual is the relative error
        let f = features(s, radius).map(|x| x / s.thrust);
        for i in 0..N {
            b[i] += f[i];
            for j in 0..N {
                a[i][j] += f[i] * f[j];
            }
        }
    }
    // Gaussian elimination with partial pivoting on the normal equations
    for c in 0..N {
        let p = (c..N)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .expect("rows");
        a.swap(c, p);
        b.swap(c, p);
        if a[c][c].abs() < 1e-300 {
            return Err("the samples do not determine the coefficients (singular normal equations)".into());
        }
        for r in c + 1..N {
            let k = a[r][c] / a[c][c];
            let pivot_row = a[c];
            for (x, p) in a[r].iter_mut().zip(pivot_row).skip(c) {
                *x -= k * p;
            }
            b[r] -= k * b[c];
        }
    }
    let mut x = [0.0f64; N];
    for c in (0..N).rev() {
        x[c] = (b[c] - (c + 1..N).map(|j| a[c][j] * x[j]).sum::<f64>()) / a[c][c];
    }
    let k_t = x[0];
    Ok(Fit {
        k_t,
        model: ThrustModel {
            radius,
            c_ax: x[1] / k_t,
            c_ax2: x[2] / k_t,
            c_ip2: x[3] / k_t,
            c_axip2: x[4] / k_t,
            c_ip4: x[5] / k_t,
        },
    })
}

/// Round to the printed precision.
pub(crate) fn rounded(model: &ThrustModel) -> ThrustModel {
    let r = |x: f64| {
        let s = 10f64.powi(DECIMALS as i32);
        (x * s).round() / s
    };
    ThrustModel {
        radius: model.radius,
        c_ax: r(model.c_ax),
        c_ax2: r(model.c_ax2),
        c_ip2: r(model.c_ip2),
        c_axip2: r(model.c_axip2),
        c_ip4: r(model.c_ip4),
    }
}

/// (count, max, rms) of the relative thrust error of `fit` over the samples
/// inside `region`.
pub(crate) fn errors(fit: &Fit, samples: &[Sample], region: &Region) -> (usize, f64, f64) {
    let inside = |(lo, hi): (f64, f64), x: f64| lo <= x && x <= hi;
    let e: Vec<f64> = samples
        .iter()
        .filter(|s| {
            inside(region.omega, s.omega) && inside(region.v_axial, s.v_axial) && inside(region.v_inplane, s.v_inplane)
        })
        .map(|s| fit.model.thrust(fit.k_t, s.omega, s.v_axial, s.v_inplane) / s.thrust - 1.0)
        .collect();
    let max = e.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let rms = (e.iter().map(|x| x * x).sum::<f64>() / e.len().max(1) as f64).sqrt();
    (e.len(), max, rms)
}

/// Load the map, fit, and the text of the report.
pub(crate) fn run(args: &FitArgs) -> Result<(Fit, String), String> {
    let file = crate::loadmap::given_or_packaged(args.map.as_deref(), &args.fmu_dir)?;
    run_on(&file, args.omega_hover)
}

/// Fit the map `file`, and the text of the report; `omega_hover` sets the
/// thrust band (default: the autopilot's `omega_hover`).
pub(crate) fn run_on(file: &LoadMapFile, omega_hover: Option<f64>) -> Result<(Fit, String), String> {
    run_scaled(file, omega_hover, Scale::PAPER)
}

/// [`run_on`] for a vehicle of scale `k`.
pub(crate) fn run_scaled(file: &LoadMapFile, omega_hover: Option<f64>, k: Scale) -> Result<(Fit, String), String> {
    let map = LoadMap::from_file(file, "load map")?;
    let radius = 0.5 * file.propeller.diameter;
    let omega_hover = omega_hover.unwrap_or(AutopilotParams::default().omega_hover);
    let s = samples_scaled(&map, omega_hover, &file.axes, k);
    let fit = fit(&s, radius)?;
    let m = rounded(&fit.model);
    let mut out = String::new();
    out.push_str(&format!(
        "autopilot thrust model T = k_T W^2 (1 + c_ax l + c_ax2 l^2 + c_ip2 m^2 + c_axip2 l m^2 + c_ip4 m^4), l = V_ax/(W R), m = V_ip/(W R)\n\
         fitted to {} samples of the map ({}; W {}..{} rad/s, V_ax {}..{} m/s, |V| <= {} m/s, T within 0.5..4 x T(omega_hover = {omega_hover} rad/s))\n\n",
        s.len(),
        file.propeller.name,
        REGIONS[0].scaled(k).omega.0,
        REGIONS[0].scaled(k).omega.1,
        REGIONS[0].scaled(k).v_axial.0,
        REGIONS[0].scaled(k).v_axial.1,
        REGIONS[0].scaled(k).v_inplane.1,
    ));
    out.push_str(&format!(
        "  k_T (information; cancels from the law) = {:.6e} N s^2/rad^2\n",
        fit.k_t
    ));
    let d = DECIMALS;
    for (name, x) in [
        ("thrust_model_radius", m.radius),
        ("thrust_model_c_ax", m.c_ax),
        ("thrust_model_c_ax2", m.c_ax2),
        ("thrust_model_c_ip2", m.c_ip2),
        ("thrust_model_c_axip2", m.c_axip2),
        ("thrust_model_c_ip4", m.c_ip4),
    ] {
        out.push_str(&format!("  {name:<22} = {x:.d$}\n"));
    }
    out.push_str("\nrelative thrust error (T_model - T_map)/T_map:\n");
    out.push_str(&format!(
        "  {:<28} {:>7} {:>9} {:>9}\n",
        "region", "samples", "max", "rms"
    ));
    for r in REGIONS.iter().map(|r| r.scaled(k)) {
        let (n, max, rms) = errors(&fit, &s, &r);
        out.push_str(&format!(
            "  {:<28} {n:>7} {:>8.2}% {:>8.2}%   (W {:?}, V_ax {:?}, V_ip {:?})\n",
            r.name,
            100.0 * max,
            100.0 * rms,
            r.omega,
            r.v_axial,
            r.v_inplane
        ));
    }
    let defaults = AutopilotParams::default().thrust_model;
    let equal = rounded(&defaults) == m && defaults == m;
    out.push_str(&format!(
        "\nthe autopilot's defaults (crates/autopilot/src/params.rs) {}\n",
        if equal {
            "equal these values"
        } else {
            "DIFFER from these values: update params.rs (FIT_C_*) to refit the default rotor"
        }
    ));
    Ok((fit, out))
}

/// The command.
pub fn fit_autopilot_rotor(args: FitArgs) -> Result<(), String> {
    let (_, text) = run(&args)?;
    print!("{text}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The defaults in params.rs are the command's output for the default
    /// map, to the printed precision (DECIMALS decimals: rounding the fit
    /// gives the defaults exactly), so `quadrotor-fmu fit-autopilot-rotor`
    /// reproduces them.
    #[test]
    fn the_defaults_are_the_fit() {
        let (fit, text) = run_on(&default_map(), None).unwrap();
        println!("{text}");
        let defaults = AutopilotParams::default().thrust_model;
        assert_eq!(rounded(&fit.model), defaults, "{text}");
        // and the fit stays as good as documented (docs/ARCHITECTURE.md
        // §4.7: 1.84 % rms, 5.85 % max); bounds at about twice that, the
        // point being to catch a model or sampling change that breaks the
        // fit, not to restate the figures
        let (_, max, rms) = errors(&fit, &samples_default(), &REGIONS[1]);
        assert!(rms < 0.03 && max < 0.15, "evaluation region: max {max}, rms {rms}");
    }

    /// The default map, from the repository's cache (generated when stale).
    fn default_map() -> LoadMapFile {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/loadmap");
        rotor_aero::default_loadmap_cached(&dir).unwrap()
    }

    fn samples_default() -> Vec<Sample> {
        let file = default_map();
        let map = LoadMap::from_file(&file, "default").unwrap();
        samples_scaled(&map, AutopilotParams::default().omega_hover, &file.axes, Scale::PAPER)
    }
}
