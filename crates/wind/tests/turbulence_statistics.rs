//! The turbulence generator against the Dryden forms (docs/ARCHITECTURE.md
//! §14.4, the targets): over a long seeded run, the variance of
//! each component within 5 % of σ², and its Welch spectrum within 10 % of
//! Φ over a decade of frequency around the filter's corner.
//!
//! The run: h = 30 m (98.4 ft), W20 = 15.43 m/s (moderate), V = 50 m/s,
//! internal step 0.05 s, 4·10^6 steps (200 000 s). Then L_u = 152 m
//! (τ_u = L_u/V = 3.05 s) and L_w = 30 m (τ_w = 0.6 s). The variance
//! estimate of an exponentially correlated process over a record T has
//! relative standard deviation √(2τ/T) (√(5τ/4T) for the v, w form):
//! 0.55 % for u, 0.44 % for v, 0.19 % for w — the 5 % bound is nine
//! standard deviations for u and more for the others; for 5 % at three
//! standard deviations a record of 7200 τ_u = 6 h suffices. The spectral
//! bounds hold over the decades [0.2, 2]·f_c, f_c = V/(2π L): Welch with a
//! Hann window, segments of 2^12 samples (df = 4.9 mHz), 50 % overlap
//! (1952 segments); the decade is split into five bands of equal log width
//! and each band's mean estimate is compared with the band's mean of Φ. A
//! band of b bins averages about 1952 b periodograms: relative standard
//! deviation ≈ 1/√(0.95 · 1952 b) ≤ 2.3 % (the lowest u, v band holds one
//! bin), so 10 % is four of them; the Hann window's bias (a smooth
//! spectrum, its curvature scale several times the resolution) is below 1 %
//! and the aliasing of the sampled process below 1e-3 (Nyquist 10 Hz, the
//! highest band 0.53 Hz). The run is seeded: the figures are those of seed
//! 12 exactly, printed with --nocapture.

use wind::{spectrum_u, spectrum_v, Scales, Turbulence};

const DT: f64 = 0.05;
const N_STEPS: usize = 4_000_000;
const V: f64 = 50.0;
const H: f64 = 30.0;
const W20: f64 = 30.0 * 1852.0 / 3600.0;
const SEGMENT: usize = 1 << 12;
const BANDS: usize = 5;

/// In-place radix-2 FFT (length a power of two).
fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -std::f64::consts::TAU / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (s, c) = (ang * k as f64).sin_cos();
                let (a, b) = (start + k, start + k + len / 2);
                let (xr, xi) = (re[b] * c - im[b] * s, re[b] * s + im[b] * c);
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
        }
        len <<= 1;
    }
}

/// Welch's one-sided PSD estimate [(m/s)²/Hz] at f_k = k/(N dt), k < N/2:
/// Hann window, 50 % overlap, mean removed per segment.
fn welch(x: &[f64], dt: f64) -> Vec<f64> {
    let n = SEGMENT;
    let w: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / n as f64).cos())
        .collect();
    let u: f64 = w.iter().map(|w| w * w).sum();
    let mut psd = vec![0.0; n / 2];
    let mut count = 0;
    let mut start = 0;
    while start + n <= x.len() {
        let seg = &x[start..start + n];
        let mean = seg.iter().sum::<f64>() / n as f64;
        let mut re: Vec<f64> = seg.iter().zip(&w).map(|(x, w)| (x - mean) * w).collect();
        let mut im = vec![0.0; n];
        fft(&mut re, &mut im);
        for k in 1..n / 2 {
            psd[k] += 2.0 * (re[k] * re[k] + im[k] * im[k]) * dt / u;
        }
        count += 1;
        start += n / 2;
    }
    psd.iter().map(|p| p / count as f64).collect()
}

fn run(seed: u64) -> [Vec<f64>; 3] {
    let s = Scales::at(H, W20);
    let mut t = Turbulence::new(seed);
    let mut out = [
        Vec::with_capacity(N_STEPS),
        Vec::with_capacity(N_STEPS),
        Vec::with_capacity(N_STEPS),
    ];
    for _ in 0..N_STEPS {
        t.step(DT, V, &s);
        let [u, v, w] = t.velocity(&s);
        out[0].push(u);
        out[1].push(v);
        out[2].push(w);
    }
    out
}

#[test]
fn variance_and_spectra_match_the_dryden_forms() {
    let s = Scales::at(H, W20);
    let series = run(12);
    let components = [
        ("u", s.sigma_u, s.l_u, spectrum_u as fn(f64, f64, f64, f64) -> f64),
        ("v", s.sigma_u, s.l_u, spectrum_v),
        ("w", s.sigma_w, s.l_w, spectrum_v),
    ];
    let mut failures = Vec::new();
    for ((name, sigma, l, phi), x) in components.iter().zip(&series) {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
        let var_err = var / (sigma * sigma) - 1.0;
        println!(
            "{name}: sigma {sigma:.4} m/s, L {l:.2} m, variance {var:.5} vs {:.5}: {:+.2} %",
            sigma * sigma,
            100.0 * var_err
        );
        if var_err.abs() > 0.05 {
            failures.push(format!("{name}: variance off by {:+.2} %", 100.0 * var_err));
        }
        let psd = welch(x, DT);
        let df = 1.0 / (SEGMENT as f64 * DT);
        let fc = V / (std::f64::consts::TAU * l);
        let (f_lo, f_hi) = (0.2 * fc, 2.0 * fc);
        let mut worst: f64 = 0.0;
        for b in 0..BANDS {
            let a = f_lo * 10f64.powf(b as f64 / BANDS as f64);
            let z = f_lo * 10f64.powf((b + 1) as f64 / BANDS as f64);
            let bins: Vec<usize> = (1..SEGMENT / 2)
                .filter(|&k| (a..z).contains(&(k as f64 * df)))
                .collect();
            assert!(!bins.is_empty(), "{name}: band {a}..{z} Hz holds no bin");
            // one-sided in f: S(f) = 2π Φ(2π f)
            let est = bins.iter().map(|&k| psd[k]).sum::<f64>() / bins.len() as f64;
            let want = bins
                .iter()
                .map(|&k| std::f64::consts::TAU * phi(std::f64::consts::TAU * k as f64 * df, *sigma, *l, V))
                .sum::<f64>()
                / bins.len() as f64;
            let err = est / want - 1.0;
            worst = if err.abs() > worst.abs() { err } else { worst };
            println!(
                "  band {a:.4}-{z:.4} Hz ({} bins): Welch {est:.5e}, Dryden {want:.5e}: {:+.2} %",
                bins.len(),
                100.0 * err
            );
        }
        println!(
            "{name}: worst band {:+.2} % over {f_lo:.4}-{f_hi:.4} Hz (corner {fc:.4} Hz)",
            100.0 * worst
        );
        if worst.abs() > 0.10 {
            failures.push(format!("{name}: spectrum off by {:+.2} %", 100.0 * worst));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn the_fft_is_a_dft() {
    // against the direct sum on a small random-ish signal
    let n = 64;
    let x: Vec<f64> = (0..n).map(|i| ((i * 37 % 11) as f64 - 5.0) * 0.1).collect();
    let mut re = x.clone();
    let mut im = vec![0.0; n];
    fft(&mut re, &mut im);
    for k in 0..n {
        let (mut a, mut b) = (0.0, 0.0);
        for (i, xi) in x.iter().enumerate() {
            let ang = -std::f64::consts::TAU * (k * i) as f64 / n as f64;
            a += xi * ang.cos();
            b += xi * ang.sin();
        }
        assert!((re[k] - a).abs() < 1e-12 && (im[k] - b).abs() < 1e-12, "bin {k}");
    }
}
