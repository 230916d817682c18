//! The seeded Gaussian white-noise generator (docs/ARCHITECTURE.md §14.5):
//! xoshiro256** (Blackman and Vigna 2018) seeded through splitmix64, and the
//! Box–Muller transform (Box and Muller 1958). Written here so that the same
//! seed gives the same sequence in every importer and on every platform the
//! FMU is built for: integer arithmetic and `ln`, `sqrt`, `sin_cos` only.
//!
//! The whole generator is plain data (four words and the spare normal), so
//! an FMU state saves and restores it exactly.

use serde::{Deserialize, Serialize};

/// splitmix64 (Steele, Lea and Flood 2014): one step, used only to expand a
/// seed into the xoshiro state (the seeding its authors recommend).
fn splitmix64(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A Gaussian white-noise source: xoshiro256** and Box–Muller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct Gaussian {
    /// The xoshiro256** state (never all zero).
    pub s: [u64; 4],
    /// The second normal of the last Box–Muller pair, not yet used.
    pub spare: Option<f64>,
}

impl Gaussian {
    /// The generator of `seed`: its state is four splitmix64 outputs.
    pub(crate) fn new(seed: u64) -> Self {
        let mut x = seed;
        let s = [
            splitmix64(&mut x),
            splitmix64(&mut x),
            splitmix64(&mut x),
            splitmix64(&mut x),
        ];
        // splitmix64 is a bijection of a counter: four zeros cannot follow
        debug_assert!(s != [0; 4]);
        Gaussian { s, spare: None }
    }

    /// Is this a usable state (xoshiro's all-zero state is a fixed point)?
    /// What a restored FMU state is checked for.
    pub(crate) fn check(&self) -> Result<(), String> {
        if self.s == [0; 4] {
            return Err("the noise generator's state is all zero (not a xoshiro256** state)".into());
        }
        if let Some(z) = self.spare {
            if !z.is_finite() {
                return Err(format!("the noise generator's spare normal {z} is not finite"));
            }
        }
        Ok(())
    }

    /// The next 64 random bits (xoshiro256**).
    pub(crate) fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// A uniform number in (0, 1]: the top 53 bits, plus one ulp so that
    /// the logarithm of Box–Muller never sees 0.
    fn uniform_open0(&mut self) -> f64 {
        ((self.next_u64() >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniform number in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A standard normal number (mean 0, variance 1): the two of a
    /// Box–Muller pair are returned in turn.
    pub(crate) fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let r = (-2.0 * self.uniform_open0().ln()).sqrt();
        let (s, c) = (std::f64::consts::TAU * self.uniform()).sin_cos();
        self.spare = Some(r * s);
        r * c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xoshiro_matches_the_reference_implementation() {
        // The reference C code (prng.di.unimi.it/xoshiro256starstar.c) with
        // s = {1, 2, 3, 4} gives these first outputs.
        let mut g = Gaussian {
            s: [1, 2, 3, 4],
            spare: None,
        };
        let first: Vec<u64> = (0..4).map(|_| g.next_u64()).collect();
        assert_eq!(first, [11520, 0, 1509978240, 1215971899390074240]);
    }

    #[test]
    fn splitmix64_matches_the_reference_implementation() {
        // Reference (prng.di.unimi.it/splitmix64.c), x = 0: the first output.
        let mut x = 0;
        assert_eq!(splitmix64(&mut x), 0xE220_A839_7B1D_CDAF);
    }

    #[test]
    fn the_normals_have_mean_zero_variance_one_and_gaussian_tails() {
        // n = 10^6: the sample mean's standard deviation is 1e-3 and the
        // sample variance's sqrt(2/n) = 1.4e-3; the bounds are 5 of them.
        let mut g = Gaussian::new(7);
        let n = 1_000_000;
        let (mut s1, mut s2, mut s4, mut beyond2) = (0.0, 0.0, 0.0, 0usize);
        for _ in 0..n {
            let z = g.normal();
            s1 += z;
            s2 += z * z;
            s4 += z * z * z * z;
            beyond2 += usize::from(z.abs() > 2.0);
        }
        let nf = n as f64;
        let mean = s1 / nf;
        let var = s2 / nf - mean * mean;
        assert!(mean.abs() < 5e-3, "mean {mean}");
        assert!((var - 1.0).abs() < 7e-3, "variance {var}");
        // kurtosis 3 (its estimate's sd is sqrt(96/n) ≈ 0.01)
        assert!((s4 / nf - 3.0).abs() < 0.05, "fourth moment {}", s4 / nf);
        // P(|z| > 2) = 0.0455 (binomial sd 2.1e-4)
        let p = beyond2 as f64 / nf;
        assert!((p - 0.0455).abs() < 1.1e-3, "P(|z|>2) = {p}");
    }

    #[test]
    fn the_same_seed_gives_the_same_sequence_and_another_seed_another() {
        let run = |seed| {
            let mut g = Gaussian::new(seed);
            (0..1000).map(|_| g.normal().to_bits()).collect::<Vec<_>>()
        };
        assert_eq!(run(42), run(42));
        assert_ne!(run(42), run(43));
        assert!(Gaussian::new(0).check().is_ok());
        assert!(Gaussian { s: [0; 4], spare: None }.check().is_err());
    }
}
