//! Wind shear with height (docs/ARCHITECTURE.md §14.2): the logarithmic
//! profile of MIL-F-8785C §3.7.3.3,
//!
//! ```text
//! U(h) = U_ref ln(h / z_0) / ln(h_ref / z_0)
//! ```
//!
//! with the speed U_ref at the reference height h_ref (the specification's
//! is W20 at 20 ft) and the surface roughness length z_0 (0.15 ft for its
//! Category C flight phases — terminal flight over a runway —, 2.0 ft
//! otherwise). The specification states it for 3 ft ≤ h ≤ 1000 ft (a
//! neutral surface layer); outside that the bound's speed holds (no
//! extrapolation: ln(h/z_0) changes sign at z_0).

/// Lowest height of the law \[m\]: 3 ft.
pub(crate) const H_MIN: f64 = 3.0 * crate::dryden::FT;
/// Highest height of the law \[m\]: 1000 ft.
pub(crate) const H_MAX: f64 = 1000.0 * crate::dryden::FT;

/// The mean wind speed at height `h` \[m\] for `u_ref` \[m/s\] at `h_ref`
/// \[m\] over roughness `z0` \[m\] (0 < z0 < H_MIN ≤ h_ref; the parameter
/// ranges ensure it). `h` is clamped to [[`H_MIN`], [`H_MAX`]].
pub(crate) fn log_law(u_ref: f64, h_ref: f64, z0: f64, h: f64) -> f64 {
    let h = h.clamp(H_MIN, H_MAX);
    u_ref * (h / z0).ln() / (h_ref / z0).ln()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dryden::FT;

    #[test]
    fn the_profile_is_the_log_law_within_its_range_and_held_outside() {
        let z0 = 0.15 * FT;
        let h_ref = 20.0 * FT;
        assert!((log_law(10.0, h_ref, z0, h_ref) - 10.0).abs() < 1e-14, "U_ref at h_ref");
        // at 200 ft: ln(200/0.15)/ln(20/0.15) = 7.1954/4.8929 = 1.4706
        let want = 10.0 * (200.0f64 / 0.15).ln() / (20.0f64 / 0.15).ln();
        assert!((log_law(10.0, h_ref, z0, 200.0 * FT) - want).abs() < 1e-12);
        assert!((want - 14.706).abs() < 1e-3);
        assert_eq!(log_law(10.0, h_ref, z0, 0.0), log_law(10.0, h_ref, z0, H_MIN));
        assert_eq!(log_law(10.0, h_ref, z0, -3.0), log_law(10.0, h_ref, z0, H_MIN));
        assert_eq!(log_law(10.0, h_ref, z0, 1e5), log_law(10.0, h_ref, z0, H_MAX));
        assert!(log_law(10.0, h_ref, z0, H_MIN) > 0.0);
    }
}
