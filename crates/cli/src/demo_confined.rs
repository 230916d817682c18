//! `quadrotor-fmu demo --confined` (and `cargo xtask demo --confined`): the
//! flights near the ground, under a ceiling, over a table edge and in
//! turbulence ([`crate::confined`], the same list the tests fly), through
//! the packaged FMUs. Writes to its output directory
//! (`target/demo/confined/` by default):
//! * `<key>.csv`, one row per 10 ms of each flight;
//! * `hover_altitude_error.png`: the altitude error of the five hovers
//!   (0.5 m; 0.2, 0.5 and 1 D above the ground; 0.5 D below a ceiling);
//! * `takeoff.png`: altitude and the altitude loop's hold, from rest on the gear;
//! * `table_edge.png`: the altitude error over the table edge, and the front
//!   rotor's thrust gain over the rear one (the partial ground effect);
//! * `turbulence.png`: the altitude error and the vertical wind in turbulence;
//! * `table.md`: the altitude error of each flight (printed at the end).

use std::path::{Path, PathBuf};
use std::time::Instant;

use cosim::{Recording, Simulation};

use crate::confined::{self, altitude_error, AltitudeError, Flight};
use crate::figures::draw;

/// The design target of a flight, as the table states it
/// (docs/ARCHITECTURE.md §2.6–2.7).
fn target(key: &str) -> &'static str {
    match key {
        "hover_0_5m" => "steady < 10 mm",
        "turbulence" => "no envelope error",
        "takeoff" => "lifts off, hovers",
        _ => "—",
    }
}

/// The table of the flights (Markdown), errors in mm.
pub(crate) fn table(runs: &[(Flight, AltitudeError)]) -> String {
    let mut s = String::from(
        "| flight | target | max over the flight | steady (from) | last 2 s | steady rms |\n\
         |---|---|---:|---:|---:|---:|\n",
    );
    for (f, e) in runs {
        s += &format!(
            "| {} | {} | {:.1} mm | {:.2} mm ({} s) | {:.2} mm | {:.2} mm |\n",
            f.title,
            target(f.key),
            e.max * 1e3,
            e.steady * 1e3,
            f.steady_from,
            e.end * 1e3,
            e.steady_rms * 1e3
        );
    }
    s += "\nAltitude error = plant.altitude − autopilot.altitude_hold. Every flight ended without an error \
          (an envelope error of the plant would have stopped it).\n";
    s
}

fn column(f: &Flight, r: &Recording, name: &str) -> Result<Vec<f64>, String> {
    r.column(name)
        .ok_or_else(|| format!("{}: the recording has no column {name}", f.key))
}

fn mm(x: Vec<f64>) -> Vec<f64> {
    x.into_iter().map(|v| v * 1e3).collect()
}

/// `quadrotor-fmu demo --confined`: fly the confined flights through the
/// FMUs in `fmu_dir`, write CSVs, figures and the table into `out`.
pub fn run(fmu_dir: &Path, out: &Path) -> Result<(), String> {
    let fmu_dir = crate::fmu_dir_with(fmu_dir, &["Quadrotor", "Autopilot", "Wind"])?;
    crate::create_dir(out)?;
    let started = Instant::now();
    let flights = confined::flights(None)?;
    let steps: Vec<u64> = flights
        .iter()
        .map(|f| f.scenario.steps())
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let bar = indicatif::ProgressBar::new(steps.iter().sum());
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg:<14} [{bar:40}] {percent:>3}% {elapsed_precise}")
            .map_err(|e| e.to_string())?
            .progress_chars("=> "),
    );
    let mut runs = Vec::new();
    let mut offset = 0;
    for (f, n) in flights.into_iter().zip(steps) {
        bar.set_message(f.key);
        let sim = Simulation::new(&f.scenario, &fmu_dir).map_err(|e| format!("{}: {e}", f.key))?;
        let rec = sim
            .run(|k, _| {
                if k % 500 == 0 {
                    bar.set_position(offset + k)
                }
            })
            .map_err(|e| format!("{}: {e}", f.key))?;
        offset += n;
        rec.write_csv(&out.join(format!("{}.csv", f.key)), Simulation::csv_every(&f.scenario))
            .map_err(|e| e.to_string())?;
        let e = AltitudeError::of(&f, &rec).map_err(|e| e.to_string())?;
        runs.push((f, rec, e));
    }
    bar.finish_and_clear();
    let figures = figures(out, &runs)?;
    let rows: Vec<(Flight, AltitudeError)> = runs.iter().map(|(f, _, e)| (f.clone(), *e)).collect();
    let table = table(&rows);
    std::fs::write(out.join("table.md"), &table).map_err(|e| e.to_string())?;
    println!("{table}");
    println!(
        "wrote {} CSVs, {} figures and table.md to {} in {:.1} s",
        runs.len(),
        figures.len(),
        out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The four figures; returns the files written.
fn figures(out: &Path, runs: &[(Flight, Recording, AltitudeError)]) -> Result<Vec<PathBuf>, String> {
    let find = |key: &str| {
        runs.iter()
            .find(|(f, ..)| f.key == key)
            .ok_or_else(|| format!("the set has no flight {key}"))
    };
    let error_mm = |key: &str| -> Result<(&str, &[f64], Vec<f64>), String> {
        let (f, r, _) = find(key)?;
        Ok((
            f.title,
            r.time.as_slice(),
            mm(altitude_error(f, r).map_err(|e| e.to_string())?),
        ))
    };
    let mut written = Vec::new();
    let mut figure = |file: &str, title: &str, y: &str, series: &[(&str, &[f64], Vec<f64>)]| {
        let path = out.join(file);
        draw(&path, title, y, series).map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
        Ok::<(), String>(())
    };
    let hovers = ["hover_0_5m", "hover_0_2d", "hover_0_5d", "hover_1d", "ceiling_0_5d"]
        .iter()
        .map(|k| error_mm(k))
        .collect::<Result<Vec<_>, _>>()?;
    figure(
        "hover_altitude_error.png",
        "Hover near the ground and below a ceiling (multirotor ground effect)",
        "altitude − altitude_hold [mm]",
        &hovers,
    )?;
    let (f, r, _) = find("takeoff")?;
    figure(
        "takeoff.png",
        "Take-off from rest on the landing gear to a 1 m hover",
        "altitude [m]",
        &[
            ("altitude", r.time.as_slice(), column(f, r, "plant.altitude")?),
            (
                "altitude_hold (autopilot)",
                r.time.as_slice(),
                column(f, r, "autopilot.altitude_hold")?,
            ),
        ],
    )?;
    let (f, r, _) = find("table_edge")?;
    let (t1, t2) = (column(f, r, "plant.thrust_1")?, column(f, r, "plant.thrust_2")?);
    let gain_mn: Vec<f64> = t1.iter().zip(&t2).map(|(a, b)| (a - b) * 1e3).collect();
    figure(
        "table_edge.png",
        "1 m/s pass over the edge of a 0.5 m table at 1 m (edge at x = 6 m)",
        "[mm], [mN]",
        &[
            (
                "altitude − altitude_hold [mm]",
                r.time.as_slice(),
                mm(altitude_error(f, r).map_err(|e| e.to_string())?),
            ),
            ("front − rear rotor thrust [mN]", r.time.as_slice(), gain_mn),
        ],
    )?;
    let (f, r, _) = find("turbulence")?;
    figure(
        "turbulence.png",
        "Hover at 50 m in a 7 m/s wind with moderate turbulence (Wind.fmu, seed 12)",
        "[m], [m/s]",
        &[
            (
                "altitude − altitude_hold [m]",
                r.time.as_slice(),
                altitude_error(f, r).map_err(|e| e.to_string())?,
            ),
            ("wind_d (down) [m/s]", r.time.as_slice(), column(f, r, "wind.wind_d")?),
        ],
    )?;
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_has_a_row_per_flight_in_millimetres() {
        let flights = confined::flights(None).unwrap();
        let e = AltitudeError {
            max: 0.052,
            steady: 0.00024,
            end: 0.0001,
            steady_rms: 0.0002,
        };
        let rows: Vec<_> = flights.into_iter().map(|f| (f, e)).collect();
        let t = table(&rows);
        assert_eq!(t.lines().filter(|l| l.starts_with("| hover")).count(), 6, "{t}");
        assert!(
            t.contains(
                "| hover 0.5 m above the ground | steady < 10 mm | 52.0 mm | 0.24 mm (10 s) | 0.10 mm | 0.20 mm |"
            ),
            "{t}"
        );
    }
}
