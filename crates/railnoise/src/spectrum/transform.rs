//! The first lines of the discrete Fourier transform of a period from its record: by the
//! real FFT of the whole period, or by the chirp-z transform of the record alone
//! ([`crate::spectrum::chirp`]), whichever costs less; with the plans and buffers each thread
//! keeps for them.

use std::cell::RefCell;
use std::sync::Arc;

use num_complex::Complex64;
use realfft::{RealFftPlanner, RealToComplex};

use crate::spectrum::chirp;

/// Forward plans a thread keeps: the points of a sweep on one thread run at a few speeds in
/// turn, each with its own record length, and re-planning costs as much as a transform.
const KEPT_PLANS: usize = 32;

thread_local! {
    /// This thread's most recently used forward plans, the newest last.
    static PLANS: RefCell<Vec<Arc<dyn RealToComplex<f64>>>> = const { RefCell::new(Vec::new()) };
}

/// The buffers of a transform, kept per thread: a revolution's record is some 10⁵ samples, and
/// fresh buffers of that size come from the system as untouched pages, whose first writes
/// cost more than the transform.
#[derive(Default)]
struct Scratch {
    input: Vec<f64>,
    output: Vec<Complex64>,
    work: Vec<Complex64>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// A forward real transform of length n, from this thread's kept plans if one fits.
fn plan(n: usize) -> Arc<dyn RealToComplex<f64>> {
    PLANS.with(|plans| {
        let mut plans = plans.borrow_mut();
        let plan = match plans.iter().position(|plan| plan.len() == n) {
            Some(i) => plans.remove(i),
            None => RealFftPlanner::<f64>::new().plan_fft_forward(n),
        };
        if plans.len() == KEPT_PLANS {
            plans.remove(0);
        }
        plans.push(Arc::clone(&plan));
        plan
    })
}

/// Whether the chirp transform of L points costs less than the real transform of the whole
/// period of N: three complex transforms of L points against a real one of N (about a complex
/// one of N/2), which also needs a plan of its own for each N, some N sines and cosines and
/// 16N bytes of fresh pages, while the chirp's lengths share one plan each. Weighed 1 : 1 for
/// that: against 2 : 1, the 80-point Fig. 13 sweep takes 2.0 % fewer instructions and 19 %
/// fewer page faults, the 240-point one (whose three loads share each N's plan) 0.4 % more
/// instructions and 14 % fewer page faults (callgrind and `perf stat`, one thread).
fn prefers_chirp(length: usize, n: usize) -> bool {
    let half = 0.5 * n as f64;
    transform_cost(length) < half * half.log2()
}

/// The cost of a complex transform of L points, L log₂ L.
fn transform_cost(length: usize) -> f64 {
    let l = length as f64;
    l * l.log2()
}

/// How each of a group of records of one period of N (their lengths) goes to `lines` lines:
/// `Some(L)` by the chirp transform of L points, `None` by the real transform of the period.
/// Records that go by the chirp share one length, and so the transform of its filter, where
/// the 2 transforms each and the one shared cost less than their 3 each at their own lengths
/// (the force and x₀ of a revolution at low speed, whose records are alike in length).
fn transform_lengths(records: &[usize], lines: usize, n: usize) -> Vec<Option<usize>> {
    let own: Vec<Option<usize>> = records
        .iter()
        .map(|&m| Some(chirp::length(m, lines, n)).filter(|&l| prefers_chirp(l, n)))
        .collect();
    // An empty record costs nothing, whatever its length.
    let chirped = |i: &usize| records[*i] > 0 && own[*i].is_some();
    let sharing: Vec<usize> = (0..records.len()).filter(chirped).collect();
    let Some(longest) = sharing.iter().map(|&i| records[i]).max() else {
        return own;
    };
    let shared = chirp::length(longest, lines, n);
    let apart: f64 = (sharing.iter())
        .filter_map(|&i| own[i])
        .map(|l| 3.0 * transform_cost(l))
        .sum();
    let together = (2 * sharing.len() + 1) as f64 * transform_cost(shared);
    if together >= apart {
        return own;
    }
    (0..records.len())
        .map(|i| if chirped(&i) { Some(shared) } else { own[i] })
        .collect()
}

/// The first `lines` lines of the real transform of a period of N whose first samples are
/// `recorded` and the rest zero.
fn whole_period_lines(recorded: &[f64], n: usize, lines: usize) -> Vec<Complex64> {
    SCRATCH.with(|scratch| {
        let Scratch {
            input,
            output,
            work,
        } = &mut *scratch.borrow_mut();
        input.clear();
        input.extend_from_slice(recorded);
        input.resize(n, 0.0);
        let transform = plan(n);
        output.resize(n / 2 + 1, Complex64::new(0.0, 0.0));
        work.resize(transform.get_scratch_len(), Complex64::new(0.0, 0.0));
        transform
            .process_with_scratch(input, output, work)
            .expect("buffers sized for the plan");
        output[..lines].to_vec()
    })
}

/// Lines 0 … `lines` − 1 of the N-point transforms Σ_k x_k e^{−2πimk/N} of periods of
/// `samples` = N whose first samples are the `records` and the rest zero, each by the cheaper
/// of the chirp and the whole period's real transform ([`transform_lengths`]).
pub(super) fn first_lines<const S: usize>(
    records: [&[f64]; S],
    samples: usize,
    lines: usize,
) -> [Vec<Complex64>; S] {
    // Trailing zeros (x₀ after the defect) need no transform.
    let trimmed = records.map(|record| {
        let end = record.iter().rposition(|&x| x != 0.0).map_or(0, |k| k + 1);
        &record[..end]
    });
    let lengths = transform_lengths(&trimmed.map(<[f64]>::len), lines, samples);
    std::array::from_fn(|i| match lengths[i] {
        Some(l) => chirp::first_lines(trimmed[i], samples, lines, l),
        None => whole_period_lines(trimmed[i], samples, lines),
    })
}

/// The forward discrete Fourier transform X_m = Σ x_k e^{−2πimk/N}, m = 0 … N/2, of `input`
/// (used as scratch).
pub(super) fn transform(input: &mut [f64]) -> Vec<Complex64> {
    let transform = plan(input.len());
    let mut output = transform.make_output_vec();
    transform
        .process(input, &mut output)
        .expect("buffers made by the plan have its lengths");
    output
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_chirp_of_the_decimated_record_has_the_lines_of_the_whole_period() {
        // An impact-like record: 3 000 samples of a load with a decaying oscillation, in a
        // period of 23 520 (zero after them), to lines below 0.049 cycles a sample, which the
        // chirp takes decimated by 4.
        let (n, lines) = (23_520, 1_152);
        let record: Vec<f64> = (0..3_000)
            .map(|k| 1e5 + 3e4 * (-(k as f64) / 400.0).exp() * (0.11 * k as f64).sin())
            .collect();
        assert_eq!(chirp::decimation(n, lines), 4);
        let l = chirp::length(record.len(), lines, n);
        assert!(prefers_chirp(l, n));
        let chirped = chirp::first_lines(&record, n, lines, l);
        let whole = whole_period_lines(&record, n, lines);
        // The filter's passband (within 3e-10 of 1 at these lines); its stopband (2e-10) times
        // the record's content at the 3 aliases, at most its total variation (the jumps from
        // and to zero included) over |2 sin(θ/2)| ≥ 2 sin(π (1/4 − 0.049)) = 1.18; rounding,
        // 1e-13 of Σ|x|.
        let variation: f64 = (record.windows(2).map(|w| (w[1] - w[0]).abs()).sum::<f64>())
            + record[0].abs()
            + record[record.len() - 1].abs();
        let aliases = 3.0 * 2e-10 * variation / 1.18;
        let rounding = 1e-13 * record.iter().map(|x| x.abs()).sum::<f64>();
        for (m, (c, w)) in chirped.iter().zip(&whole).enumerate() {
            let bound = 3e-10 * w.norm() + aliases + rounding;
            assert!((c - w).norm() < bound, "line {m}: {c} vs {w}");
        }
    }
}
