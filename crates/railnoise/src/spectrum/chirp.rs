//! The first lines of a long period's discrete Fourier transform from a short record: the
//! chirp-z transform (Bluestein), of the record decimated.
//!
//! A sweep's point records its force up to where the settled tail takes over and x₀ up to the
//! end of the defect: at 10 km/h some 10⁴ samples of a period of N = 2.35·10⁵, of whose lines
//! only the K ≈ 1.2·10⁴ below the highest band are wanted. With mk = (m² + k² − (m − k)²)/2,
//!
//! X_m = Σ_{k<M} x_k W^{mk} = W^{m²/2} Σ_k (x_k W^{k²/2}) W^{−(m−k)²/2},  W = e^{−2πi/N},
//!
//! a convolution of the record, times the chirp W^{k²/2}, with the conjugate chirp: three
//! complex transforms of a length L ≥ M + K − 1 instead of a real one of N. L is taken from a
//! short ladder (2^a times 1, 5/4, 3/2 or 7/4), so that the plans of one thread serve every
//! speed of a sweep, where each N would need its own.
//!
//! **Decimation.** The wanted lines lie below ν = K/N cycles a sample: 0.05 at the band step
//! 0.05/f_u. So the record is first filtered by a symmetric low-pass FIR g of 2P + 1 taps and
//! only every D-th sample z_{jD} of the filtered record z = g ∗ x is transformed, with
//! W^D in place of W. The transform of z_{jD} is (1/D) Σ_{a<D} Z(θ + 2πa/D) with Z = G X:
//! line m is D times it, to the filter's passband at the line and to the aliases a ≠ 0,
//! which lie at 1/D − ν cycles a sample or more, in its stopband. The filter (Kaiser window,
//! P = 45) has its stopband below 2·10⁻¹⁰ from 0.0745 above its cutoff 1/2D and is flat to
//! 10⁻⁸ up to 0.0745 below it (to 3·10⁻¹⁰ up to 0.05 for D = 4); D is the largest with
//! ν ≤ 1/2D − 0.0745, 4 at the band step. A line is then exact to 10⁻⁸ of itself and 2·10⁻¹⁰
//! of the record's content at its aliases: over the 240 paper points the band levels moved
//! by 5·10⁻¹⁰ dB. L needs only M/D + 2P/D + K − 1 points: the transforms of a sweep's points
//! are half as long.

use std::cell::RefCell;
use std::f64::consts::PI;

use num_complex::Complex64;
use rustfft::FftPlanner;

/// Chirp values between two exact ones: the products in between round by some 1e-16 each.
const ANCHOR_EVERY: usize = 64;

/// Half the decimation filter's taps, P.
const HALF_TAPS: usize = 45;

/// Kaiser's β for the filter: 0.1102 (A − 8.7) for a stopband A = 200 dB. With P = 45 the
/// window's transition is 0.15 cycles a sample (Kaiser's estimate (A − 7.95)/(14.36 Δf) = 89
/// for 2P), and the stopband is below −197 dB (computed at 2·10⁴ frequencies).
const KAISER_BETA: f64 = 0.1102 * (200.0 - 8.7);

/// Half the filter's transition in cycles a sample: its stopband (below 2·10⁻¹⁰) begins this
/// far above the cutoff 1/2D, and its response is within 10⁻⁸ of 1 up to this far below it
/// (computed at 5·10⁴ frequencies: 0.0744–0.0745 above and 0.0738–0.0740 below, D = 2 … 6).
const HALF_TRANSITION: f64 = 0.0745;

thread_local! {
    /// This thread's planner (it keeps every plan it made), its last chirp and filter, and the
    /// transform's buffers.
    static CHIRP: RefCell<(FftPlanner<f64>, Buffers)> = RefCell::new((FftPlanner::new(), Buffers::default()));
}

/// Periods whose chirp, filter and line factors a thread keeps: a sweep's points at one speed
/// share the revolution's count of steps, or take one of two (the band step and the step of
/// firm contact, `study::band_step`), in any order.
const KEPT_PERIODS: usize = 2;

#[derive(Default)]
struct Buffers {
    signal: Vec<Complex64>,
    /// The values of the periods used last, the newest last ([`KEPT_PERIODS`] at most).
    periods: Vec<PeriodValues>,
    /// The record between zeros, and every D-th sample of it filtered.
    padded: Vec<f64>,
    decimated: Vec<f64>,
    /// The filter's taps for the decimation `taps_of` (0: none yet).
    taps: Vec<f64>,
    taps_of: usize,
    scratch: Vec<Complex64>,
}

/// What the transforms of one period's records share.
#[derive(Default)]
struct PeriodValues {
    /// W^{D j²/2} for the (period, decimation) of `chirp_key`, j = 0 … len − 1.
    chirp: Vec<Complex64>,
    chirp_key: (usize, usize),
    /// The transformed filter for (N, D, lines, L): the force and x₀ of one revolution share
    /// it.
    filter: Vec<Complex64>,
    filter_key: (usize, usize, usize, usize),
    /// Each line's factor after the transform for (N, D, lines): the chirp and the shift of
    /// the decimated record's first sample.
    lines: Vec<Complex64>,
    lines_key: (usize, usize, usize),
}

/// The kept values of the period of (N, D) `key`, made the newest; else the oldest values'
/// room (or new room), to be filled.
fn kept_period(periods: &mut Vec<PeriodValues>, key: (usize, usize)) -> &mut PeriodValues {
    let at = periods.iter().position(|p| p.chirp_key == key);
    let values = match at {
        Some(i) => periods.remove(i),
        None if periods.len() == KEPT_PERIODS => periods.remove(0),
        None => PeriodValues::default(),
    };
    periods.push(values);
    let newest = periods.len() - 1;
    &mut periods[newest]
}

/// The decimation D for `lines` lines of a period of `samples`: the largest whose aliases of
/// the lines, at 1/D − ν cycles a sample and above (ν = lines/samples), lie in the filter's
/// stopband. The transition allows D ≤ 6.
pub(crate) fn decimation(samples: usize, lines: usize) -> usize {
    let highest = lines as f64 / samples as f64;
    let most = 1.0 / (2.0 * (highest + HALF_TRANSITION));
    (most.floor() as usize).max(1)
}

/// The taps g_p, p = −P … P, of the low-pass filter for decimation D (the single tap 1 for
/// D = 1): the Kaiser-windowed ideal filter of cutoff 1/2D, summing to 1.
///
/// The window's I₀ is its power series; only the stopband depends on how exact it is, and
/// that is checked in the tests.
fn taps(decimation: usize) -> Vec<f64> {
    if decimation == 1 {
        return vec![1.0];
    }
    let cutoff = 0.5 / decimation as f64;
    let half = HALF_TAPS as f64;
    let raw: Vec<f64> = (0..=2 * HALF_TAPS)
        .map(|i| {
            let p = i as f64 - half;
            let ideal = if p == 0.0 {
                2.0 * cutoff
            } else {
                (2.0 * PI * cutoff * p).sin() / (PI * p)
            };
            let window = bessel_i0(KAISER_BETA * (1.0 - (p / half).powi(2)).sqrt());
            ideal * window
        })
        .collect();
    let sum: f64 = raw.iter().sum();
    raw.into_iter().map(|g| g / sum).collect()
}

/// I₀(x) by its power series Σ ((x/2)^k / k!)², to the last bit for the window's x ≤ 21.
fn bessel_i0(x: f64) -> f64 {
    let (mut sum, mut term, mut k) = (1.0, 1.0, 1.0);
    while term > 1e-17 * sum {
        term *= (0.5 * x / k).powi(2);
        sum += term;
        k += 1.0;
    }
    sum
}

/// The filter's half width P and ⌊P/D⌋, minus the index j₀ of the first decimated sample.
fn reach(decimation: usize) -> (usize, usize) {
    let half = if decimation == 1 { 0 } else { HALF_TAPS };
    (half, half / decimation)
}

/// The number of samples the chirp transform takes from `recorded` samples at decimation D:
/// z_{jD} for jD from −P to M − 1 + P.
fn decimated_len(recorded: usize, decimation: usize) -> usize {
    let (half, first) = reach(decimation);
    if recorded == 0 {
        return 0;
    }
    (recorded - 1 + half) / decimation + first + 1
}

/// The length L of the chirp transform of `recorded` samples of a period of `samples` to
/// `lines` lines.
pub(crate) fn length(recorded: usize, lines: usize, samples: usize) -> usize {
    let decimated = decimated_len(recorded, decimation(samples, lines));
    let least = (decimated + lines).saturating_sub(1).max(1);
    let power = least.next_power_of_two();
    [
        power / 2 + power / 8,
        power / 2 + power / 4,
        power / 2 + 3 * power / 8,
        power,
    ]
    .into_iter()
    .find(|&l| l >= least)
    .unwrap_or(power)
}

/// Lines 0 … `lines` − 1 of the N-point transform Σ_k x_k e^{−2πimk/N} of a period of
/// `samples` = N whose first samples are `recorded` and the rest zero, by transforms of
/// `length` points (at least [`length`] of the record and lines).
///
/// The filter's transform depends on N, D, the lines and L alone (it holds the conjugate
/// chirp for every record L can take), so that records transformed alike share it, and the
/// result is the same to the bit whether it was kept from the call before or not.
pub(crate) fn first_lines(
    recorded: &[f64],
    samples: usize,
    lines: usize,
    length: usize,
) -> Vec<Complex64> {
    let (k, l) = (lines, length);
    if recorded.is_empty() || k == 0 {
        return vec![Complex64::new(0.0, 0.0); k];
    }
    let d = decimation(samples, k);
    CHIRP.with(|cell| {
        let (planner, buffers) = &mut *cell.borrow_mut();
        let Buffers {
            signal,
            periods,
            padded,
            decimated,
            taps: low_pass,
            taps_of,
            scratch,
        } = buffers;
        let PeriodValues {
            chirp,
            chirp_key,
            filter,
            filter_key,
            lines: factors,
            lines_key,
        } = kept_period(periods, (samples, d));
        if *taps_of != d {
            *low_pass = taps(d);
            *taps_of = d;
        }
        decimate(recorded, low_pass, d, padded, decimated);
        let m = decimated.len();
        debug_assert!(l >= m + k - 1, "{l} points for {m} samples and {k} lines");
        // The inverse transform is the forward one of the conjugate, conjugated: one plan per
        // length, whose twiddles (16 bytes a point) are fresh pages the first time.
        let forward = planner.plan_fft_forward(l);
        scratch.resize(forward.get_inplace_scratch_len(), Complex64::new(0.0, 0.0));
        // Records of up to L − K + 1 samples fit; the filter covers them all.
        let longest = l + 1 - k;
        extend_chirp(chirp, chirp_key, k.max(longest), (samples, d));
        if *filter_key != (samples, d, k, l) {
            // W^{−D j²/2} for j = −(L − K) … K − 1, placed circularly.
            filter.clear();
            filter.extend(chirp[..k].iter().map(|c| c.conj()));
            filter.resize(l, Complex64::new(0.0, 0.0));
            for j in 1..longest {
                filter[l - j] = chirp[j].conj();
            }
            forward.process_with_scratch(filter, scratch);
            *filter_key = (samples, d, k, l);
        }
        if *lines_key != (samples, d, k) {
            line_factors(factors, samples, d, k);
            *lines_key = (samples, d, k);
        }
        signal.clear();
        signal.extend(decimated.iter().zip(chirp.iter()).map(|(x, c)| x * c));
        signal.resize(l, Complex64::new(0.0, 0.0));
        forward.process_with_scratch(signal, scratch);
        for (s, f) in signal.iter_mut().zip(filter.iter()) {
            *s = (*s * f).conj();
        }
        forward.process_with_scratch(signal, scratch);
        let scale = d as f64 / l as f64;
        (factors.iter().zip(signal.iter()))
            .map(|(factor, s)| factor * s.conj() * scale)
            .collect()
    })
}

/// Every D-th sample z_{jD}, jD = −P … M − 1 + P, of the record filtered by the taps `g`
/// ([`taps`]): the record itself for D = 1.
fn decimate(
    recorded: &[f64],
    g: &[f64],
    decimation: usize,
    padded: &mut Vec<f64>,
    out: &mut Vec<f64>,
) {
    out.clear();
    if decimation == 1 {
        out.extend_from_slice(recorded);
        return;
    }
    let (half, first) = reach(decimation);
    // padded[t] = x_{t − 2P}: every z_n = Σ_i g_i x_{n − P + i} (g is symmetric) a full dot
    // product, z_n = Σ_i g_i padded[n + P + i], from n = −P on.
    padded.clear();
    padded.resize(2 * half, 0.0);
    padded.extend_from_slice(recorded);
    padded.resize(recorded.len() + 4 * half, 0.0);
    let count = decimated_len(recorded.len(), decimation);
    out.resize(count, 0.0);
    let start = half - first * decimation;
    pulp::Arch::new().dispatch(Filtered {
        padded,
        taps: g,
        out,
        start,
        stride: decimation,
    });
}

/// The decimation's dot products, compiled for the instruction set dispatched to.
struct Filtered<'a> {
    padded: &'a [f64],
    taps: &'a [f64],
    out: &'a mut [f64],
    /// The first output's first sample in `padded`.
    start: usize,
    stride: usize,
}

impl pulp::WithSimd for Filtered<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) {
        const WIDE: usize = 8;
        let taps = self.taps;
        let (whole, rest) = taps.as_chunks::<WIDE>();
        for (j, z) in self.out.iter_mut().enumerate() {
            let window = &self.padded[self.start + j * self.stride..][..taps.len()];
            let (window_whole, window_rest) = window.as_chunks::<WIDE>();
            // Eight sums side by side, added in a fixed order: the same bits whatever the
            // instruction set.
            let mut sums = [0.0; WIDE];
            for (g, x) in whole.iter().zip(window_whole) {
                for i in 0..WIDE {
                    sums[i] += g[i] * x[i];
                }
            }
            let mut rest_sum = 0.0;
            for (g, x) in rest.iter().zip(window_rest) {
                rest_sum += g * x;
            }
            *z = ((sums[0] + sums[1]) + (sums[2] + sums[3]))
                + ((sums[4] + sums[5]) + (sums[6] + sums[7]))
                + rest_sum;
        }
    }
}

/// Each line's factor after the transform: W^{D m²/2} (the chirp) times e^{2πi m j₀' D/N} for
/// the decimated record's first sample at −j₀' D, j₀' = ⌊P/D⌋.
fn line_factors(out: &mut Vec<Complex64>, samples: usize, decimation: usize, lines: usize) {
    let (_, first) = reach(decimation);
    let n = samples as u64;
    let shift = 2 * (first * decimation) as u64 % (2 * n);
    // e^{−iπ(D m² − 2 j₀' D m)/N}, reduced exactly.
    out.clear();
    fill_phasors(
        out,
        0,
        lines,
        n,
        decimation as u64,
        (2 * n - shift) % (2 * n),
    );
}

/// Makes `chirp` hold W^{D j²/2} = e^{−iπ D j²/N} for j = 0 … count − 1 at least, for
/// (N, D) = `key`: kept values are kept (they are the same whatever the count), new ones
/// follow from the last exact anchor ([`fill_phasors`]).
fn extend_chirp(
    chirp: &mut Vec<Complex64>,
    of: &mut (usize, usize),
    count: usize,
    key: (usize, usize),
) {
    if *of != key {
        chirp.clear();
        *of = key;
    }
    if chirp.len() < count {
        let from = chirp.len() / ANCHOR_EVERY * ANCHOR_EVERY;
        chirp.truncate(from);
        fill_phasors(chirp, from, count, key.0 as u64, key.1 as u64, 0);
    }
}

/// Appends e^{−iπ q_j/N}, q_j = a j² + b j, for j = `from` … count − 1 (`from` a multiple of
/// [`ANCHOR_EVERY`]): q_j reduced exactly (modulo 2N in integers) every [`ANCHOR_EVERY`]
/// values, products of the step e^{−iπ(q_{j+1} − q_j)/N} in between.
fn fill_phasors(out: &mut Vec<Complex64>, from: usize, count: usize, n: u64, a: u64, b: u64) {
    let period = 2 * n as u128;
    let reduced = |q: u128| (q % period) as f64;
    // e^{−iπ q/N} for an integer q ≥ 0, reduced modulo 2N before it becomes an angle.
    let exact = |q: u128| Complex64::from_polar(1.0, -PI * reduced(q) / n as f64);
    let (a, b) = (a as u128, b as u128);
    let turn = exact(2 * a);
    let (mut value, mut step) = (Complex64::new(1.0, 0.0), exact(a + b));
    for j in from..count {
        if j.is_multiple_of(ANCHOR_EVERY) {
            let j = j as u128;
            value = exact(a * j * j + b * j);
            step = exact(a * (2 * j + 1) + b);
        }
        out.push(value);
        value *= step;
        step *= turn;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// Σ_k x_k e^{−2πifk} at f cycles a sample, summed directly.
    fn direct_at(recorded: &[f64], f: f64) -> Complex64 {
        (recorded.iter().enumerate())
            .map(|(k, x)| x * Complex64::from_polar(1.0, -TAU * (f * k as f64).fract()))
            .sum()
    }

    /// The filter's response G(f) at f cycles a sample.
    fn response(g: &[f64], f: f64) -> f64 {
        let half = (g.len() / 2) as f64;
        (g.iter().enumerate())
            .map(|(i, tap)| tap * (TAU * f * (i as f64 - half)).cos())
            .sum()
    }

    #[test]
    fn the_lengths_are_on_the_ladder_and_long_enough() {
        let n = 235_200;
        for (m, k) in [(1, 1), (10_000, 11_700), (5_000, 585), (7, 3), (1 << 14, 1)] {
            let l = length(m, k, n);
            let decimated = decimated_len(m, decimation(n, k));
            let odd = l >> l.trailing_zeros();
            assert!(
                l >= decimated + k - 1 && [1, 3, 5, 7].contains(&odd),
                "{m}, {k}: {l}"
            );
            assert!(l < 2 * (decimated + k), "{m}, {k}: {l}");
        }
    }

    #[test]
    fn the_band_step_decimates_by_four_and_a_coarse_one_not_at_all() {
        // The band step 0.05/f_u puts the highest line at 0.05 cycles a sample.
        assert_eq!(decimation(235_200, 11_760), 4);
        assert_eq!(decimation(2_000, 600), 1);
        assert_eq!(decimation(1_000_000, 10), 6);
    }

    #[test]
    fn the_filter_passes_the_lines_and_stops_their_aliases() {
        for d in 2..=6 {
            let g = taps(d);
            let cutoff = 0.5 / d as f64;
            // 2·10⁴ frequencies over each band: the design's stopband is −197.6 dB.
            let grid =
                |from: f64, to: f64| (0..=20_000).map(move |i| from + (to - from) * i as f64 / 2e4);
            let stop = grid(cutoff + HALF_TRANSITION, 0.5)
                .map(|f| response(&g, f).abs())
                .fold(0.0, f64::max);
            let pass = grid(0.0, cutoff - HALF_TRANSITION)
                .map(|f| (response(&g, f) - 1.0).abs())
                .fold(0.0, f64::max);
            assert!(stop < 2e-10, "D = {d}: stopband {stop:e}");
            assert!(pass < 1e-8, "D = {d}: passband {pass:e}");
        }
    }

    #[test]
    fn a_shared_filter_gives_the_lines_of_a_fresh_one_to_the_bit() {
        let (n, k) = (23_520, 900);
        let record = |len: usize, f: f64| -> Vec<f64> {
            (0..len).map(|j| (f * j as f64).sin() + 0.1).collect()
        };
        let (long, short) = (record(1_300, 0.013), record(700, 0.021));
        let l = length(1_300, k, n);
        // The short record after the long one (the filter kept), and after a call with other
        // lines (the filter made anew), and the chirp values extended in between.
        first_lines(&long, n, k, l);
        let kept = first_lines(&short, n, k, l);
        first_lines(&short, n, 10, length(700, 10, n));
        let fresh = first_lines(&short, n, k, l);
        assert_eq!(kept, fresh);
        // At its own, shorter length the record has the same lines to rounding.
        let own = first_lines(&short, n, k, length(700, k, n));
        for (a, b) in own.iter().zip(&kept) {
            assert!((a - b).norm() < 1e-11, "{a} vs {b}");
        }
    }

    /// Two periods in turn, as a speed's points at the band step and the step of firm contact
    /// come: each keeps its values, and its lines are those of a thread that saw it alone.
    #[test]
    fn two_periods_in_turn_give_the_lines_of_each_alone() {
        let record: Vec<f64> = (0..1_300).map(|j| (0.013 * j as f64).sin() + 0.1).collect();
        let (band, firm, third) = (23_520, 9_720, 4_000);
        let lines = |n: usize| first_lines(&record, n, 900, length(1_300, 900, n));
        let alone = |n: usize| std::thread::scope(|s| s.spawn(|| lines(n)).join().unwrap());
        let (band_alone, firm_alone) = (alone(band), alone(firm));
        for _ in 0..2 {
            assert_eq!(lines(band), band_alone);
            assert_eq!(lines(firm), firm_alone);
        }
        // A third period takes the room of the oldest, and the newest is still kept.
        lines(third);
        assert_eq!(lines(firm), firm_alone);
        CHIRP.with(|cell| {
            let kept: Vec<usize> = cell
                .borrow()
                .1
                .periods
                .iter()
                .map(|p| p.chirp_key.0)
                .collect();
            assert_eq!(kept, [third, firm]);
        });
    }

    #[test]
    fn the_lines_are_those_of_the_zero_padded_period_to_their_aliases() {
        // Decimated by 4 (900 lines of 23 520), and not at all (600 of 2 000).
        for (n, lines, len) in [(23_520, 900, 1_300), (2_000, 600, 1_300)] {
            let recorded: Vec<f64> = (0..len)
                .map(|k| (0.013 * k as f64).sin() * (-1e-3 * k as f64).exp() + 0.3)
                .collect();
            let found = first_lines(&recorded, n, lines, length(len, lines, n));
            let d = decimation(n, lines);
            let g = taps(d);
            for m in [0, 1, 17, 450, lines - 1] {
                let f = m as f64 / n as f64;
                // The line as the filter's passband leaves it, G(f) X(f) (within 3e-10 of X
                // here) ...
                let line = direct_at(&recorded, f) * response(&g, f);
                // ... to what the filter lets through of the aliases at f + a/D (the record's
                // jumps to and from 0.3 at its ends put some 0.3 there), and to rounding: the
                // chirp values err by up to 64 products' worth (1.4e-14) between anchors, so
                // 1e-13 of the largest a line can be, Σ|x|.
                let aliases: f64 = (1..d)
                    .map(|a| 2e-10 * direct_at(&recorded, f + a as f64 / d as f64).norm())
                    .sum();
                let rounding = 1e-13 * recorded.iter().map(|x| x.abs()).sum::<f64>();
                let error = (found[m] - line).norm();
                assert!(
                    error < aliases + rounding,
                    "{n}, line {m}: {} vs {line}, {error:e} against {aliases:e}",
                    found[m]
                );
            }
        }
    }
}
