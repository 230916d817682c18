//! Propeller blade geometry: chord and blade-angle stations, the hub
//! cut-out, the blade count, and the four span-wise airfoil sections of the
//! paper (section 2).
//!
//! Stations are given as r/R, c/R and the local blade angle β \[deg\]
//! measured from the plane of rotation (UIUC convention). Between stations
//! chord and β are interpolated linearly; the blade starts at the first
//! station (the hub cut-out) and ends at r/R = 1.

/// Station columns read from a file: r/R, c/R, β \[deg\].
pub(crate) type StationTables = (Vec<f64>, Vec<f64>, Vec<f64>);

/// One span-wise section with a constant airfoil.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// Inner edge r/R.
    pub r_start: f64,
    /// Outer edge r/R.
    pub r_end: f64,
    /// Index into the propeller model's airfoil list.
    pub airfoil: usize,
}

/// A propeller's blade geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct PropellerGeometry {
    /// Name, e.g. "APC 11x3.8SF".
    pub name: String,
    /// Where the geometry comes from (measurement or derivation).
    pub source: String,
    /// Tip radius R \[m\].
    pub radius: f64,
    /// Number of blades.
    pub blades: u32,
    /// Stations r/R, strictly increasing, the first is the hub cut-out, the
    /// last is 1.
    pub r: Vec<f64>,
    /// Chord c/R at the stations.
    pub chord: Vec<f64>,
    /// Blade angle β \[deg\] at the stations.
    pub beta_deg: Vec<f64>,
    /// The span-wise airfoil sections, contiguous from the hub to the tip.
    pub sections: Vec<Section>,
}

impl PropellerGeometry {
    /// Parse a UIUC geometry file (header line, then rows `r/R c/R beta`).
    pub(crate) fn parse_uiuc(name: &str, text: &str) -> Result<StationTables, String> {
        let (mut r, mut c, mut b) = (Vec::new(), Vec::new(), Vec::new());
        for (n, line) in text.lines().enumerate() {
            let f: Vec<&str> = line.split_whitespace().collect();
            if f.len() < 3 {
                continue;
            }
            let v: Result<Vec<f64>, _> = f[..3].iter().map(|s| s.parse::<f64>()).collect();
            match v {
                Ok(v) => {
                    r.push(v[0]);
                    c.push(v[1]);
                    b.push(v[2]);
                }
                Err(_) if n == 0 => continue, // header
                Err(e) => return Err(format!("{name}, line {}: {e}", n + 1)),
            }
        }
        Ok((r, c, b))
    }

    /// Check the geometry; the message names the propeller and the fault.
    pub fn validate(&self) -> Result<(), String> {
        let n = &self.name;
        if !(self.radius > 0.0 && self.radius.is_finite()) {
            return Err(format!("propeller {n}: radius {} m is not positive", self.radius));
        }
        if self.blades == 0 {
            return Err(format!("propeller {n}: no blades"));
        }
        let k = self.r.len();
        if k < 2 || self.chord.len() != k || self.beta_deg.len() != k {
            return Err(format!("propeller {n}: station tables have different or too few rows"));
        }
        if self.r.windows(2).any(|w| w[1] <= w[0] || w[1].is_nan()) {
            return Err(format!("propeller {n}: stations r/R are not strictly increasing"));
        }
        if !(self.r[0] > 0.0 && (self.r[k - 1] - 1.0).abs() < 1e-12) {
            return Err(format!(
                "propeller {n}: stations must run from the hub cut-out to r/R = 1"
            ));
        }
        if self.chord.iter().any(|c| !(*c > 0.0 && c.is_finite())) || self.beta_deg.iter().any(|b| !b.is_finite()) {
            return Err(format!(
                "propeller {n}: a chord is not positive or a blade angle is not finite"
            ));
        }
        if self.sections.is_empty() {
            return Err(format!("propeller {n}: no airfoil sections"));
        }
        let mut edge = self.r[0];
        for (i, s) in self.sections.iter().enumerate() {
            if (s.r_start - edge).abs() > 1e-12 || s.r_end <= s.r_start || s.r_end.is_nan() {
                return Err(format!(
                    "propeller {n}: section {} ({}–{}) does not continue the previous one at r/R = {edge}",
                    i + 1,
                    s.r_start,
                    s.r_end
                ));
            }
            edge = s.r_end;
        }
        if (edge - 1.0).abs() > 1e-12 {
            return Err(format!(
                "propeller {n}: the sections end at r/R = {edge}, not at the tip"
            ));
        }
        Ok(())
    }

    /// Chord c/R and blade angle β \[rad\] at r/R (linear between stations).
    pub fn chord_and_beta(&self, r: f64) -> (f64, f64) {
        let i = match self.r.partition_point(|&x| x <= r) {
            0 => 0,
            k if k >= self.r.len() => self.r.len() - 2,
            k => k - 1,
        };
        let t = ((r - self.r[i]) / (self.r[i + 1] - self.r[i])).clamp(0.0, 1.0);
        let c = self.chord[i] + t * (self.chord[i + 1] - self.chord[i]);
        let b = self.beta_deg[i] + t * (self.beta_deg[i + 1] - self.beta_deg[i]);
        (c, b.to_radians())
    }

    /// Index of the section that holds r/R.
    pub fn section_at(&self, r: f64) -> usize {
        self.sections
            .iter()
            .position(|s| r < s.r_end)
            .unwrap_or(self.sections.len() - 1)
    }

    /// Geometric pitch at r/R \[m\]: 2π r tan β.
    pub fn pitch_at(&self, r: f64) -> f64 {
        let (_, b) = self.chord_and_beta(r);
        2.0 * std::f64::consts::PI * r * self.radius * b.tan()
    }

    /// Disk area πR² \[m²\].
    pub fn disk_area(&self) -> f64 {
        std::f64::consts::PI * self.radius * self.radius
    }

    /// Blade solidity σ = B ∫c dr / (πR²) (thrust-weighted solidity would
    /// weight by r²; this is the plain geometric one).
    pub fn solidity(&self) -> f64 {
        let mut area = 0.0;
        for w in 0..self.r.len() - 1 {
            area += 0.5 * (self.chord[w] + self.chord[w + 1]) * (self.r[w + 1] - self.r[w]);
        }
        self.blades as f64 * area / std::f64::consts::PI
    }

    /// The geometry scaled to another diameter and nominal pitch: c/R is
    /// kept at every station and the blade angles are rescaled so that the
    /// local pitch keeps its distribution, tan β' = tan β · (P'/D')/(P/D).
    /// This is how the paper's 15×4″ is derived from the measured APC
    /// 11×3.8SF (see the crate's `propellers` module).
    pub fn rescaled(&self, name: &str, source: &str, diameter: f64, pitch_ratio_factor: f64) -> PropellerGeometry {
        PropellerGeometry {
            name: name.to_owned(),
            source: source.to_owned(),
            radius: 0.5 * diameter,
            beta_deg: self
                .beta_deg
                .iter()
                .map(|b| (b.to_radians().tan() * pitch_ratio_factor).atan().to_degrees())
                .collect(),
            ..self.clone()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn geom() -> PropellerGeometry {
        PropellerGeometry {
            name: "t".into(),
            source: "test".into(),
            radius: 0.2,
            blades: 2,
            r: vec![0.2, 0.6, 1.0],
            chord: vec![0.1, 0.2, 0.1],
            beta_deg: vec![30.0, 15.0, 10.0],
            sections: vec![
                Section {
                    r_start: 0.2,
                    r_end: 0.6,
                    airfoil: 0,
                },
                Section {
                    r_start: 0.6,
                    r_end: 1.0,
                    airfoil: 1,
                },
            ],
        }
    }

    #[test]
    fn interpolation_and_sections() {
        let g = geom();
        g.validate().unwrap();
        let (c, b) = g.chord_and_beta(0.4);
        assert!((c - 0.15).abs() < 1e-15 && (b - 22.5f64.to_radians()).abs() < 1e-15);
        assert_eq!(g.section_at(0.3), 0);
        assert_eq!(g.section_at(0.6), 1);
        assert_eq!(g.section_at(1.0), 1);
    }

    #[test]
    fn rescaling_keeps_the_pitch_distribution() {
        let g = geom();
        let s = g.rescaled("s", "test", 0.6, 0.5);
        for r in [0.2, 0.6, 1.0] {
            // Local pitch per diameter scales by the factor exactly at the
            // stations (between them β, not tan β, is interpolated).
            let ratio = (s.pitch_at(r) / 0.6) / (g.pitch_at(r) / 0.4);
            assert!((ratio - 0.5).abs() < 1e-12, "{ratio}");
        }
        assert_eq!(s.chord, g.chord);
    }

    #[test]
    fn a_broken_geometry_is_refused_with_its_name() {
        let mut g = geom();
        g.sections[1].r_start = 0.7;
        assert!(g.validate().unwrap_err().contains("section 2"));
        let mut g = geom();
        g.r[1] = 0.1;
        assert!(g.validate().unwrap_err().contains("increasing"));
    }
}
