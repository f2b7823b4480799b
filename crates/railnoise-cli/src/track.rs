//! `railnoise track`: the track's exact receptance, its rational fit and decay rates (Fig. 6).

use std::f64::consts::TAU;
use std::path::Path;

use anyhow::Result;
use railnoise::scenario::{PreparedTrack, TrackModelName, TrackSpec};
use railnoise::track::{mismatch, FitBand, RationalReceptance, TrackParameters};
use railnoise::track::{track_decay_rate, wave_decay_rate};
use serde_json::{json, Value};

use crate::load::{located, parse_scenario, ScenarioText};
use crate::output::Outputs;
use railnoise_plot::chart::{receptance_figure, Figure, ReceptanceCurve, Stroke};

/// Frequencies of the outputs: 10 Hz to 10 kHz, 100 per decade.
fn frequencies() -> Vec<f64> {
    (0..=300)
        .map(|i| 10.0 * 10f64.powf(i as f64 / 100.0))
        .collect()
}

/// The track of a scenario and what its "exact" receptance is: the physical track's own, or,
/// for the paper's coefficients, the Table 1 track they were fitted to (Fig. 6).
struct TrackCase {
    source: String,
    model: PreparedTrack,
    exact: Option<TrackParameters>,
    fit_label: &'static str,
    criterion: Value,
}

fn track_case(scenario: Option<&ScenarioText>) -> Result<TrackCase> {
    let (source, spec) = match scenario {
        Some(input) => {
            let (source, scenario) = parse_scenario(input)?;
            let track = located(&source, scenario.track())?.clone();
            (source, track)
        }
        None => ("Table 1 track".to_string(), TrackSpec::table_1()),
    };
    let model = located(&source, spec.track_model())?;
    let criterion = serde_json::to_value(spec.fit_criterion())?;
    let (exact, fit_label) = match spec.model() {
        TrackModelName::WuThompson2002 => (
            Some(TrackParameters::table_1()),
            "eq. (7), Fig. 6 coefficients",
        ),
        TrackModelName::Rational => (None, "eq. (7), given coefficients"),
        TrackModelName::Table1 | TrackModelName::Continuous => {
            (model.physical.clone(), "eq. (7), fitted")
        }
    };
    Ok(TrackCase {
        source,
        model,
        exact,
        fit_label,
        criterion,
    })
}

/// Runs the command and writes its outputs to `out`.
pub fn track(scenario: Option<&Path>, out: &Path) -> Result<()> {
    let input = ScenarioText::read_optional(scenario)?;
    let case = track_case(input.as_ref())?;
    outputs(&case, true)?.write_and_report(out, [report(&case)])
}

/// The files of `railnoise track` for a scenario (the Table 1 track for `None`):
/// `track_receptance.csv`, `track_fit.json`, and with `figures` the plot.
///
/// # Errors
/// A scenario without a usable `[track]`.
pub fn track_outputs(scenario: Option<&ScenarioText>, figures: bool) -> Result<Outputs> {
    outputs(&track_case(scenario)?, figures)
}

fn outputs(case: &TrackCase, figures: bool) -> Result<Outputs> {
    let mut outputs = Outputs::new(figures);
    outputs.add("track_receptance.csv", receptance_csv(case)?);
    outputs.add(
        "track_fit.json",
        serde_json::to_string_pretty(&fit_json(case))? + "\n",
    );
    outputs.add_figure_with("track_receptance", || receptance_plot(case))?;
    Ok(outputs)
}

fn receptance_csv(case: &TrackCase) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record([
        "frequency_hz",
        "exact_abs_m_per_n",
        "exact_phase_deg",
        "fit_abs_m_per_n",
        "fit_phase_deg",
        "decay_rate_db_per_m",
        "wave_decay_rate_db_per_m",
    ])?;
    let blank = || String::new();
    for f in frequencies() {
        let fit = case.model.receptance.receptance(TAU * f);
        let (exact_abs, exact_phase, decay, wave) = match &case.exact {
            Some(track) => {
                let exact = track.point_receptance(f);
                (
                    exact.norm().to_string(),
                    exact.arg().to_degrees().to_string(),
                    track_decay_rate(track, f).to_string(),
                    wave_decay_rate(track, f).to_string(),
                )
            }
            None => (blank(), blank(), blank(), blank()),
        };
        writer.write_record([
            f.to_string(),
            exact_abs,
            exact_phase,
            fit.norm().to_string(),
            fit.arg().to_degrees().to_string(),
            decay,
            wave,
        ])?;
    }
    Ok(writer.into_inner()?)
}

/// Errors of eq. (7) against the exact receptance over a band [Hz], 400 log-spaced frequencies:
/// (max dB, rms dB, max °).
fn errors(
    rational: &RationalReceptance,
    exact: &TrackParameters,
    band: [f64; 2],
) -> (f64, f64, f64) {
    let frequencies = FitBand {
        low_hz: band[0],
        high_hz: band[1],
        points: 400,
    }
    .frequencies();
    let m = mismatch(
        &frequencies,
        |f| rational.receptance(TAU * f),
        |f| exact.point_receptance(f),
    );
    (m.max_error_db, m.rms_error_db, m.max_phase_error_deg)
}

fn fit_json(case: &TrackCase) -> Value {
    let r = &case.model.receptance;
    let band = case.model.fit_band_hz.unwrap_or([50.0, 5000.0]);
    let poles = r.poles().unwrap_or_default();
    let error = case.exact.as_ref().map(|exact| {
        let (max_db, rms_db, max_deg) = errors(r, exact, band);
        json!({ "band_hz": band, "max_error_db": max_db, "rms_error_db": rms_db, "max_phase_error_deg": max_deg })
    });
    json!({
        "source": case.source,
        "model": case.fit_label,
        "order": r.order(),
        "numerator_si": r.numerator,
        "denominator_si": r.denominator,
        "static_receptance_m_per_n": r.static_receptance(),
        "poles": poles.iter().map(|p| json!({
            "re_rad_per_s": p.re,
            "im_rad_per_s": p.im,
            "frequency_hz": p.norm() / TAU,
            "damping_ratio": -p.re / p.norm(),
        })).collect::<Vec<_>>(),
        "fit": case.model.fit.as_ref().map(|f| json!({
            "criterion": case.criterion,
            "max_error_db": f.report.max_error_db,
            "rms_error_db": f.report.rms_error_db,
            "max_phase_error_deg": f.report.max_phase_error_deg,
            "worst_frequency_hz": f.report.worst_frequency_hz,
        })),
        "against_exact": error,
    })
}

fn report(case: &TrackCase) -> String {
    let r = &case.model.receptance;
    let mut text = format!(
        "{} ({}), order {}\n",
        case.source,
        case.fit_label,
        r.order()
    );
    for (i, b) in r.numerator.iter().enumerate() {
        text.push_str(&format!("  b{} = {b:.6e}\n", i + 1));
    }
    for (i, a) in r.denominator.iter().enumerate() {
        text.push_str(&format!("  a{} = {a:.6e}\n", i + 1));
    }
    if let Some(exact) = &case.exact {
        let band = case.model.fit_band_hz.unwrap_or([50.0, 5000.0]);
        let (max_db, rms_db, max_deg) = errors(r, exact, band);
        text.push_str(&format!(
            "  against the exact receptance over {}–{} Hz: {max_db:.2} dB max, {rms_db:.2} dB rms, {max_deg:.1}° max",
            band[0], band[1]
        ));
    }
    text
}

fn receptance_plot(case: &TrackCase) -> Result<Figure> {
    let f = frequencies();
    let mut curves = vec![ReceptanceCurve {
        label: case.fit_label.to_string(),
        values: f
            .iter()
            .map(|&v| case.model.receptance.receptance(TAU * v))
            .collect(),
        stroke: Stroke::Dashed,
    }];
    if let Some(track) = &case.exact {
        curves.insert(
            0,
            ReceptanceCurve {
                label: "continuously supported track (exact)".to_string(),
                values: f.iter().map(|&v| track.point_receptance(v)).collect(),
                stroke: Stroke::Solid,
            },
        );
    }
    receptance_figure("Track point receptance (Fig. 6)", &f, &curves, true)
}
