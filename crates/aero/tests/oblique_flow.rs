//! The blade-element model in oblique flow against Gill & D'Andrea's
//! wind-tunnel fits (docs/ARCHITECTURE.md §3.9), and the load map's shape
//! at small advance ratio against the model it tabulates.
//!
//! What calibrates and what validates: the model's lift and drag factors
//! are fitted to the UIUC static data of the APC 11×4.7SF only; Gill's
//! oblique-flow coefficients (APC 10×4.7SF and 8×3.5SF) are never used to
//! fit or choose anything. The tolerances are the constants of
//! `rotor_aero::oblique` ([`RATIO_MARGIN`], [`C_FT0_TOLERANCE`]), whose
//! reasons are stated there and were fixed before the comparison was run.

use std::sync::OnceLock;

use rotor_aero::loadmap::LoadMap;
use rotor_aero::{
    compare_apc_11x4_7sf, paper_15x4, ratio_band, ObliqueComparison, RotorCondition, C_FT0_TOLERANCE, RATIO_MARGIN,
    RATIO_NAMES, REFERENCE_DENSITY,
};

fn comparison() -> &'static ObliqueComparison {
    static C: OnceLock<ObliqueComparison> = OnceLock::new();
    C.get_or_init(|| compare_apc_11x4_7sf().expect("the oblique-flow grid solves"))
}

/// The model's ratio `i` of [`RATIO_NAMES`] and the band of the two APC
/// Slow Flyers.
fn ratio(i: usize) -> (f64, (f64, f64)) {
    let c = comparison();
    let (a, b) = (c.apcsf_10x4_7.thrust_ratios()[i], c.apcsf_8x3_5.thrust_ratios()[i]);
    (c.fit.thrust_ratios()[i], ratio_band(a, b))
}

#[test]
fn signs_follow_the_advancing_blade() {
    let c = comparison();
    // Edgewise flow speeds the advancing blade more than it slows the
    // retreating one (lift ∝ U_T²): more thrust (k2 > 0), a drag along the
    // relative wind (k4 > 0), and a roll towards the retreating side (k9 > 0,
    // our roll_moment > 0 for the clockwise reference rotor). Climb unloads
    // the blades (k1 < 0). The same signs in both measured Slow Flyers.
    for m in [&c.fit, &c.apcsf_10x4_7, &c.apcsf_8x3_5] {
        let [_, k1, k2, k3] = m.thrust;
        assert!(k1 < 0.0 && k2 > 0.0 && k3 < 0.0, "{}: {:?}", m.propeller, m.thrust);
        assert!(m.h_force[0] > 0.0 && m.roll[0] > 0.0, "{}", m.propeller);
    }
    // point by point, not only in the fit
    for p in c.points.iter().filter(|p| p.mu > 0.0) {
        assert!(p.c_fh > 0.0 && p.c_mr > 0.0, "{p:?}");
    }
    let edgewise: Vec<_> = c.points.iter().filter(|p| p.disk_angle_deg == 90.0).collect();
    assert!(edgewise.len() > 10);
    assert!(
        edgewise.windows(2).all(|w| w[1].c_ft > w[0].c_ft),
        "edgewise thrust rises with μ"
    );
}

#[test]
fn the_multinomial_represents_the_model() {
    // The coefficients are compared at ±20 % (RATIO_MARGIN); a least-squares
    // fit whose residual were a sizeable part of that would make them
    // meaningless. Required: rms residual ≤ 5 % of C_FT0 (C_MQ0 for torque),
    // a quarter of the margin.
    let c = comparison();
    for (name, r) in ["C_FT", "C_FH", "C_MQ", "C_MR"].iter().zip(c.fit_rms) {
        assert!(r <= 0.05, "{name}: rms residual {r:.4}");
    }
}

#[test]
fn static_thrust_coefficient_against_the_wind_tunnel() {
    let c = comparison();
    for g in [&c.apcsf_10x4_7, &c.apcsf_8x3_5] {
        let e = c.fit.thrust[0] / g.thrust[0] - 1.0;
        assert!(e.abs() <= C_FT0_TOLERANCE, "{}: C_FT0 {:+.1} %", g.propeller, 100.0 * e);
    }
}

fn assert_in_band(i: usize) {
    let (r, (lo, hi)) = ratio(i);
    assert!(
        (lo..=hi).contains(&r),
        "{}: model {r:.4}, band {lo:.4} .. {hi:.4} (two APC SF ± {} %)",
        RATIO_NAMES[i],
        100.0 * RATIO_MARGIN
    );
}

/// A strict expected failure: the ratio is outside its band (on the side
/// `above`); it fails, and must be revisited, the day the model enters it.
fn assert_outside_band(i: usize, above: bool) {
    let (r, (lo, hi)) = ratio(i);
    let outside = if above { r > hi } else { r < lo };
    assert!(
        outside,
        "{} now in or across its band: model {r:.4}, band {lo:.4} .. {hi:.4}: update the expected failure",
        RATIO_NAMES[i]
    );
}

#[test]
fn edgewise_thrust_gain_k2_within_the_family_band() {
    assert_in_band(1);
}

/// Expected failure: the model's climb slope k1/C_FT0 = −3.12 lies just
/// beyond the band −3.12 … −1.51 (the two Slow Flyers −2.03, −2.60): the
/// model loses thrust with climb faster than the data, as it does against
/// the UIUC J-sweeps of its own propeller (RESULTS §3; Gill's fit of those
/// sweeps gives −2.07). In a quadratic fit k1 and k3 trade off (see k3).
#[test]
fn climb_slope_k1_outside_the_family_band_expected_failure() {
    assert_outside_band(0, false);
}

/// Expected failure: k3/C_FT0 = −15.8 beyond −15.4 … −8.4 (the Slow
/// Flyers −12.8, −11.0); Gill's fit of the UIUC sweeps of our own 11×4.7SF
/// gives −16.2, so this part is the propeller (11″, P/D 0.43), not the
/// oblique flow.
#[test]
fn climb_curvature_k3_outside_the_family_band_expected_failure() {
    assert_outside_band(2, false);
}

/// Expected failure: the model's in-plane force k4/C_FT0 = 0.32 is 32-41 %
/// of the data's 0.78 (10×4.7) and 1.00 (8×3.5), below the band 0.58 …
/// 1.20. The model's H is the tangential blade forces' in-plane component
/// only: no radial-flow drag (neglected, §3.2), no blade flapping (a rigid
/// blade: the flexible blades' disk tilts back, adding T·a₁), no hub or
/// motor drag (the rig's is in the data unless tared, which the source
/// does not say). Gill's own rigid blade-element fit needs C_d0 = 0.055,
/// C_dα = 3.9 to reproduce it, several times an airfoil's.
#[test]
fn in_plane_force_k4_below_the_family_band_expected_failure() {
    assert_outside_band(3, false);
}

/// Expected failure: the model's rolling moment k9/C_FT0 = 1.36 is 1.5 to
/// 1.7 times the data's 0.81 and 0.90, above the band 0.63 … 1.08.
/// Rigid-blade theory with uniform inflow gives the model's figure
/// (ideal twist: k9/C_FT0 = (θ_t − λ/2)/(θ_t − λ) ≈ 1.4 at this loading);
/// the measured moment is smaller, through what the model leaves out: the
/// flexible blades' flapping, which turns part of the moment into a disk
/// tilt, and a lateral inflow gradient (more induced velocity on the more
/// loaded advancing side; the model's inflow varies only fore and aft).
#[test]
fn rolling_moment_k9_above_the_family_band_expected_failure() {
    assert_outside_band(5, true);
}

#[test]
fn the_report_has_the_oblique_flow_section() {
    let r = comparison().report();
    for s in ["Oblique flow", "k2/C_FT0", "k9/C_FT0", "C_MR model", "Gill 8x3.5SF"] {
        assert!(r.contains(s), "{s} missing from\n{r}");
    }
    println!("{r}");
}

/// The default map (the cache `cargo xtask package` keeps; generated here
/// when it is stale) and its blade-element model.
fn default_map() -> LoadMap {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/loadmap");
    let file = rotor_aero::default_loadmap_cached(&dir).expect("the default map reads or generates");
    LoadMap::from_file(&file, "default map").expect("the default map is valid")
}

/// The first V_ip cell [0, V₁] of the default map (V₁ = 1.5 m/s, μ₁ =
/// 0.013 at hover's Ω = 600 rad/s, V_ax = 0: nodes of both other axes, so
/// the lookup is the 1-D cubic Hermite along V_ip of docs/ARCHITECTURE.md
/// §3.7) and the blade-element model it tabulates, at t = V/V₁.
struct FirstCell {
    t: Vec<f64>,
    /// map, model: (T − T₀)/V², H/V, M_r/V at each t
    map: Vec<[f64; 3]>,
    model: Vec<[f64; 3]>,
    /// the map's ratios at the nodes V₁ and 2V₁
    nodes: [[f64; 3]; 2],
    /// the map's ratios at t = 0.001 (the model's are noise there: T − T₀
    /// is 5·10⁻⁹ T₀, its solution converges to about 10⁻⁹)
    map_tiny: [f64; 3],
    /// the model's ratios over [0, 2V₁] (the t's, V₁, 2V₁): min, max
    spread: [(f64, f64); 3],
}

const V1: f64 = 1.5;

fn first_cell() -> &'static FirstCell {
    static C: OnceLock<FirstCell> = OnceLock::new();
    C.get_or_init(|| {
        let map = default_map();
        let rotor = paper_15x4();
        let omega = 600.0;
        let model = |v: f64| {
            rotor
                .solve(&RotorCondition {
                    omega,
                    v_inplane: v,
                    v_axial: 0.0,
                    rho: REFERENCE_DENSITY,
                })
                .expect("model solution")
                .loads
        };
        let looked_up = |v: f64| {
            let (l, clamped) = map.lookup(omega, v, 0.0, REFERENCE_DENSITY);
            assert!(!clamped);
            l
        };
        // the map's node holds the model's hover thrust to the solver's
        // tolerance (10⁻⁹ in v; the map's nodes start from their
        // neighbours'): each side's ratios are taken from its own T₀
        let (t0, t0_map) = (model(0.0).thrust, looked_up(0.0).thrust);
        assert!((t0_map / t0 - 1.0).abs() < 1e-9, "map {t0_map}, model {t0}");
        let ratios = |l: rotor_aero::RotorLoads, t0: f64, v: f64| {
            [(l.thrust - t0) / (v * v), l.h_force / v, l.roll_moment / v]
        };
        // from t = 0.02 (V = 0.03 m/s, T − T₀ = 1.5·10⁻⁶ T₀: the model's
        // ratio good to 0.1 %)
        let t = vec![0.02, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9];
        let map_tiny = ratios(looked_up(0.001 * V1), t0_map, 0.001 * V1);
        let map_at: Vec<_> = t.iter().map(|t| ratios(looked_up(t * V1), t0_map, t * V1)).collect();
        let model_at: Vec<_> = t.iter().map(|t| ratios(model(t * V1), t0, t * V1)).collect();
        let nodes = [V1, 2.0 * V1].map(|v| ratios(looked_up(v), t0_map, v));
        let ends = [V1, 2.0 * V1].map(|v| ratios(model(v), t0, v));
        let spread = [0, 1, 2].map(|k| {
            let all = model_at.iter().chain(&ends).map(|r| r[k]);
            (all.clone().fold(f64::INFINITY, f64::min), all.fold(f64::NEG_INFINITY, f64::max))
        });
        // Gill's normalisation, for the record (docs/RESULTS.md §3)
        let (r, tip) = (rotor.geometry.radius, omega * rotor.geometry.radius);
        let force = 0.5 * REFERENCE_DENSITY * std::f64::consts::PI * r * r * tip * tip;
        let scale = [tip * tip / force, tip / force, tip / (force * r)];
        for (k, name) in ["(C_FT-C_FT0)/mu^2", "C_FH/mu", "C_MR/mu"].iter().enumerate() {
            println!(
                "15x4, 600 rad/s, {name}: model {:.4e} .. {:.4e} over 0..{} m/s; map at mu -> 0 {:.4e}, at t = 0.5 {:.4e} (model {:.4e})",
                scale[k] * spread[k].0,
                scale[k] * spread[k].1,
                2.0 * V1,
                scale[k] * map_tiny[k],
                scale[k] * map_at[4][k],
                scale[k] * model_at[4][k]
            );
        }
        for (i, t) in t.iter().enumerate() {
            let f = |r: &[f64; 3]| format!("{:.4e} {:.4e} {:.4e}", scale[0] * r[0], scale[1] * r[1], scale[2] * r[2]);
            println!("  t = {t:.2}: map {}   model {}", f(&map_at[i]), f(&model_at[i]));
        }
        FirstCell {
            t,
            map: map_at,
            model: model_at,
            nodes,
            map_tiny,
            spread,
        }
    })
}

/// The lookup's small-μ shape is the documented one, checked from its
/// nodes alone (independent of its code): with the mirrored Bessel slopes
/// (0 for thrust, H₁/V₁ for the in-plane loads at node 0; the parabola
/// through 0, V₁, 2V₁ at node 1), a load whose ratios at the nodes are
/// r₁ = c + dV₁² and r₂ = c + 4dV₁² is, in the cell,
///
/// ```text
/// (T − T₀)/V² = c + d V₁² (6t − 5)           (thrust: T₀ + cV² + dV⁴ reproduced, zero slope at μ = 0)
/// H/V         = a + b V₁² (3t² − 3t + 1)     (in-plane: aV + bV³; H ∝ μ at μ → 0)
/// ```
///
/// Tolerance 10⁻⁷ relative: rounding of the differences T − T₀ (≥ 10⁻⁹ T₀
/// at the smallest t).
#[test]
fn the_map_s_small_mu_shape_is_its_documented_hermite_form() {
    let c = first_cell();
    let all = c.t.iter().zip(&c.map).map(|(t, r)| (*t, *r));
    for (t, map) in std::iter::once((0.001, c.map_tiny)).chain(all) {
        for (k, got) in map.into_iter().enumerate() {
            let (r1, r2) = (c.nodes[0][k], c.nodes[1][k]);
            let dv = (r2 - r1) / 3.0;
            let expected = if k == 0 {
                r1 - dv + dv * (6.0 * t - 5.0)
            } else {
                r1 - dv + dv * (3.0 * t * t - 3.0 * t + 1.0)
            };
            assert!(
                (got - expected).abs() <= 1e-7 * expected.abs(),
                "load {k} at t = {t}: map {got:e}, expected {expected:e}"
            );
        }
    }
}

/// The map's C_FH/μ and C_MR/μ at small μ against the model's. The lookup
/// sees the model only at the nodes 0, V₁, 2V₁, so the map is expected
/// within the model's own spread of the ratio over [0, 2V₁] (what no
/// interpolant on these nodes can resolve), at every t.
#[test]
fn the_map_s_in_plane_loads_follow_the_model_at_small_mu() {
    let c = first_cell();
    for k in [1, 2] {
        let (lo, hi) = c.spread[k];
        let w = hi - lo;
        for (i, &t) in c.t.iter().enumerate() {
            let e = c.map[i][k] - c.model[i][k];
            assert!(
                e.abs() <= w,
                "load {k} at t = {t}: map − model {e:e}, model's spread {w:e}"
            );
        }
    }
}

/// Thrust has zero slope at μ = 0 in the map: (T − T₀)/V² stays finite as
/// V → 0 (within a factor 2 of its value at V₁ down to V₁/1000), where a
/// cone T₀ + k|V| would grow as 1/V (×1000).
#[test]
fn the_map_s_thrust_has_zero_slope_at_zero_mu() {
    let c = first_cell();
    let at_node = c.nodes[0][0];
    let all = c.t.iter().zip(&c.map).map(|(t, r)| (*t, r[0]));
    for (t, r) in std::iter::once((0.001, c.map_tiny[0])).chain(all) {
        assert!(
            r > 0.5 * at_node && r < 2.0 * at_node,
            "t = {t}: {r:e} against {at_node:e} at V₁"
        );
    }
}

/// Expected failure: the same target as for the in-plane loads (the map
/// within the model's own spread over [0, 2V₁]) is missed by the thrust's
/// curvature near μ = 0: the map's (C_FT − C_FT0)/μ² tends to 0.41, the
/// model's is 0.54 below 0.15 m/s, and the model's spread over 0 … 3 m/s is
/// 0.44 … 0.54. The model's curvature is not constant within the first cell
/// (0.54 below 0.15 m/s, 0.44 at 0.3-0.75 m/s, 0.46 at V₁, 0.49 at 2V₁): an
/// effect of its tabulated polars, linear between 0.25° nodes, seen through
/// 20 radial elements (with 80 elements the curvature changes, with 144
/// azimuth stations instead of 36 it does not), which nodes 1.5 m/s apart
/// cannot resolve. In load terms the map and the model part by at most
/// 2·10⁻⁴ N in the cell, 10⁻⁵ of the hover thrust (T − T₀ is 0.075 N at V₁).
#[test]
fn the_map_s_thrust_curvature_at_zero_mu_below_the_model_s_expected_failure() {
    let c = first_cell();
    let (lo, hi) = c.spread[0];
    let w = hi - lo;
    let e = c.map[0][0] - c.model[0][0];
    assert!(
        e < -w,
        "the map's thrust curvature at μ → 0 now within the model's spread: map − model {e:e}, spread {w:e}: update the expected failure"
    );
}
