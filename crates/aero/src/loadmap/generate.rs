//! Generating a map: the blade-element model solved at every node of the
//! axes, on all cores, deterministically (docs/ARCHITECTURE.md §3.8).

use super::{
    validate_axes, AirfoilRecord, Axes, CalibrationRecord, LoadArrays, LoadMapFile, PolarRecord, PropellerRecord,
    SectionRecord, FORMAT, FORMAT_VERSION, LAYOUT,
};
use crate::bem::{BladeElementRotor, RotorCondition};

fn record_rotor(rotor: &BladeElementRotor) -> (PropellerRecord, Vec<AirfoilRecord>, CalibrationRecord) {
    let g = &rotor.geometry;
    let propeller = PropellerRecord {
        name: g.name.clone(),
        source: g.source.clone(),
        diameter: 2.0 * g.radius,
        blades: g.blades,
        r_over_radius: g.r.clone(),
        chord_over_radius: g.chord.clone(),
        beta_deg: g.beta_deg.clone(),
        sections: g
            .sections
            .iter()
            .map(|s| SectionRecord {
                r_start: s.r_start,
                r_end: s.r_end,
                airfoil: s.airfoil,
            })
            .collect(),
    };
    let airfoils = rotor
        .airfoils
        .iter()
        .map(|a| AirfoilRecord {
            name: a.name.clone(),
            source: a.source.clone(),
            polars: a
                .tables
                .iter()
                .map(|t| PolarRecord {
                    reynolds: t.reynolds,
                    alpha_deg: t.alpha_deg.clone(),
                    cl: t.cl.clone(),
                    cd: t.cd.clone(),
                })
                .collect(),
        })
        .collect();
    let c = &rotor.calibration;
    let calibration = CalibrationRecord {
        lift_scale: c.lift_scale.clone(),
        drag_scale: c.drag_scale.clone(),
        alpha_shift_deg: c.alpha_shift_deg.clone(),
        fitted_to: c.fitted_to.clone(),
    };
    (propeller, airfoils, calibration)
}

/// Generate a map: solve the blade-element model at every node, on all
/// available cores. Rows of constant Ω are independent tasks written to
/// their place, so the result does not depend on the number of threads;
/// within a row each node's search starts from its neighbour's solution
/// (about half the iterations of a cold start).
/// `progress(done, total)` is called after each row.
pub fn generate(
    rotor: &BladeElementRotor,
    axes: &Axes,
    reference_density: f64,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<LoadMapFile, String> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    generate_with_threads(rotor, axes, reference_density, threads, progress)
}

/// [`generate`] on `threads` worker threads (at least one; no more than
/// there are rows of constant Ω). The result is the same, bit for bit, for
/// every thread count: each row is computed by one thread, in a fixed
/// order, from a start that depends only on the row.
pub fn generate_with_threads(
    rotor: &BladeElementRotor,
    axes: &Axes,
    reference_density: f64,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<LoadMapFile, String> {
    validate_axes(axes)?;
    let rows = axes.omega.len();
    let per_row = axes.v_inplane.len() * axes.v_axial.len();
    let mut out = vec![[0.0f64; 6]; axes.len()];
    let next = std::sync::atomic::AtomicUsize::new(0);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let threads = threads.clamp(1, rows);
    let mut first_error: Option<String> = None;
    std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::channel::<(usize, Result<Vec<[f64; 6]>, String>)>();
        for _ in 0..threads {
            let tx = tx.clone();
            let next = &next;
            scope.spawn(move || loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if i >= rows {
                    break;
                }
                let mut row = Vec::with_capacity(per_row);
                let mut result = Ok(());
                // Warm start along each line of constant V_ip from the
                // previous node; each line starts from the previous line's
                // first node. The order is fixed, so the result is too.
                let mut line_start: Vec<f64> = Vec::new();
                'row: for &v_ip in &axes.v_inplane {
                    let mut guess = line_start.clone();
                    for (k, &v_ax) in axes.v_axial.iter().enumerate() {
                        let c = RotorCondition {
                            omega: axes.omega[i],
                            v_inplane: v_ip,
                            v_axial: v_ax,
                            rho: reference_density,
                        };
                        let solved = rotor.solve_from(&c, &mut guess);
                        if k == 0 {
                            line_start = guess.clone();
                        }
                        match solved {
                            Ok(s) => {
                                let l = s.loads;
                                row.push([
                                    l.thrust,
                                    l.h_force,
                                    l.side_force,
                                    l.torque,
                                    l.roll_moment,
                                    l.pitch_moment,
                                ]);
                            }
                            Err(e) => {
                                result = Err(e);
                                break 'row;
                            }
                        }
                    }
                }
                if tx.send((i, result.map(|_| row))).is_err() {
                    break;
                }
            });
        }
        drop(tx);
        for (i, row) in rx {
            match row {
                Ok(row) => out[i * per_row..(i + 1) * per_row].copy_from_slice(&row),
                Err(e) => {
                    first_error.get_or_insert(e);
                }
            }
            let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(d, rows);
        }
    });
    if let Some(e) = first_error {
        return Err(format!("load-map generation failed: {e}"));
    }
    let (propeller, airfoils, calibration) = record_rotor(rotor);
    let col = |k: usize| out.iter().map(|v| v[k]).collect::<Vec<f64>>();
    Ok(LoadMapFile {
        format: FORMAT.to_owned(),
        format_version: FORMAT_VERSION,
        generator: format!("quadrotor-fmu {} (aero::loadmap::generate)", env!("CARGO_PKG_VERSION")),
        propeller,
        airfoils,
        calibration,
        radial_stations: rotor.discretization.radial,
        azimuth_stations: rotor.discretization.azimuth,
        reference_density,
        axes: axes.clone(),
        layout: LAYOUT.to_owned(),
        loads: LoadArrays {
            thrust: col(0),
            h_force: col(1),
            side_force: col(2),
            torque: col(3),
            roll_moment: col(4),
            pitch_moment: col(5),
        },
    })
}
