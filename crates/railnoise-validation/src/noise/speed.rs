//! Section 5.1: the noise against speed (Figs. 20, 21).

use anyhow::Result;
use railnoise::contact::ContactFilter;
use railnoise::study::{speed_curve as curve, NoiseOutcome};
use railnoise_plot::{noise_sweep_plot, SpeedCurve};

use super::*;
use crate::claim::{Claim, Criterion};
use crate::Section;

pub(super) fn speed_claims(s: &mut Section, runs: &Runs) -> Result<()> {
    s.push("### 5.1 Speed (Figs. 20, 21)\n\n");
    let analytic_out = runs.roughness(ContactFilter::Analytic, None)?;
    let analytic = curve(&analytic_out, None, 100.0);
    let cnossos = curve(&runs.fig21, None, 100.0);
    let flat = curve(&runs.fig21, Some(NEW_2MM), 100.0);
    let (sa, sc) = (slope(&analytic, 30.0, 120.0), slope(&cnossos, 30.0, 120.0));
    let sc_full = slope(&cnossos, 30.0, 200.0);
    let (sa_low, sa_high) = (slope(&analytic, 30.0, 60.0), slope(&analytic, 60.0, 120.0));
    let s_flat = slope(&flat, 40.0, 200.0);
    let margin = |r: &[&NoiseOutcome]| {
        flat.iter()
            .zip(r)
            .map(|(f, r)| f.levels.total - r.levels.total)
            .fold(f64::INFINITY, f64::min)
    };
    // Bands above 100 Hz, 30–120 km/h, where the flat is not louder than the roughness.
    let quieter = |r: &[&NoiseOutcome]| -> Vec<(f64, f64)> {
        flat.iter()
            .zip(r)
            .filter(|(f, _)| f.speed_kmh <= 120.0)
            .flat_map(|(f, r)| {
                f.bands
                    .iter()
                    .zip(&r.bands)
                    .filter(|(fb, rb)| {
                        fb.band.nominal > 100.0
                            && fb.response.power.total() <= rb.response.power.total()
                    })
                    .map(|(fb, _)| (f.speed_kmh, fb.band.nominal))
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    let (q_analytic, q_cnossos) = (quieter(&analytic), quieter(&cnossos));
    let listed = |q: &[(f64, f64)]| {
        if q.is_empty() {
            "in every band".to_string()
        } else {
            let cells: Vec<String> = q.iter().map(|(v, f)| format!("{v} km/h {f} Hz")).collect();
            format!("not louder at {}", cells.join(", "))
        }
    };
    // The flat louder than the roughness in every band above 100 Hz, with one filter or the
    // other.
    let louder_in_bands = |id: &'static str, filter: &str, quieter: &[(f64, f64)]| {
        Claim::new(
            id,
            "section 6.2, Fig. 20",
            format!(
                "the new 2 mm flat is louder than the roughness in all frequency bands (above 100 \
                 Hz, 30–120 km/h, {filter} filter)"
            ),
        )
        .holds(
            quieter.is_empty(),
            listed(quieter),
            "\"exceeds\": any margin, band total power",
        )
    };
    let range_why = "the paper's \"approximately\" taken as ±5 dB/decade";
    // The flat's slope against the roughness's, with one filter or the other.
    let less_steep = |id: &'static str, filter: &str, difference: f64| {
        Claim::new(
            id,
            "section 6.2, Fig. 21",
            format!("the noise of the flat rises less steeply than that of roughness ({filter})"),
        )
        .judged(
            difference,
            format!("{difference:.1} dB/decade less steep"),
            Criterion::AtLeast(5.0),
            " dB/decade",
            "half the paper's 30 − 20",
        )
    };
    s.claims(vec![
        Claim::new(
            "5.1-roughness-slope",
            "section 6.2, Fig. 21",
            "rolling noise rises approximately as 30 lg V (30–120 km/h, analytic filter)",
        )
        .judged(
            sa,
            format!("{sa:.1} dB/decade (30–60 km/h {sa_low:.1}, 60–120 km/h {sa_high:.1})"),
            Criterion::Interval {
                low: 25.0,
                high: 35.0,
            },
            " dB/decade",
            range_why,
        )
        .known_disagreement(
            "the paper's roughness is not tabulated; with the CNOSSOS cast-iron tread the slope \
             steepens above 60 km/h (30–60 km/h within the range): the rail's 800–2000 Hz \
             bands, which carry L_WA, then have wavelengths of 8–42 mm, where the roughness \
             rises 12 dB from 6.3 to 50 mm and the filter leaves its main fall (1250 Hz band, \
             60 → 120 km/h: roughness +2.3 → +8.4 dB, filter −15.3 → −3.2 dB)",
        ),
        Claim::new(
            "5.1-roughness-slope-30-60",
            "section 6.2, Fig. 21",
            "rolling noise rises approximately as 30 lg V, 30–60 km/h (analytic filter)",
        )
        .judged(
            sa_low,
            format!("{sa_low:.1} dB/decade"),
            Criterion::Interval {
                low: 25.0,
                high: 35.0,
            },
            " dB/decade",
            range_why,
        ),
        Claim::new(
            "5.1-roughness-slope-cnossos",
            "section 6.2, Fig. 21",
            "rolling noise rises approximately as 30 lg V (30–120 km/h, CNOSSOS A3 filter)",
        )
        .judged(
            sc,
            format!("{sc:.1} dB/decade"),
            Criterion::Interval {
                low: 25.0,
                high: 35.0,
            },
            " dB/decade",
            range_why,
        )
        .known_disagreement(
            "A3 levels off near −30 dB while the cast-iron roughness rises from −1.2 dB at 6.3 \
             mm to +3.1 dB at ≤ 2 mm: at 30 km/h the 2–5 kHz bands (1.7–4 mm) keep much \
             roughness and the wheel dominates there, raising the low-speed level; a filter \
             falling as (ka)⁻³ (the distributed-contact theory TWINS builds on) does not",
        ),
        Claim::new(
            "5.1-roughness-slope-cnossos-30-200",
            "section 6.2, Fig. 21",
            "rolling noise rises approximately as 30 lg V over Fig. 21's speeds, 30–200 km/h \
             (CNOSSOS A3 filter)",
        )
        .judged(
            sc_full,
            format!("{sc_full:.1} dB/decade"),
            Criterion::Interval {
                low: 25.0,
                high: 35.0,
            },
            " dB/decade",
            range_why,
        ),
        Claim::new(
            "5.1-new-flat-slope",
            "section 6.2, Fig. 21",
            "the noise of flats rises at an average of only around 20 lg V (new 2 mm flat, \
             40–200 km/h, beyond the first loss of contact)",
        )
        .judged(
            s_flat,
            format!("{s_flat:.1} dB/decade"),
            Criterion::Interval {
                low: 15.0,
                high: 25.0,
            },
            " dB/decade",
            range_why,
        ),
        less_steep("5.1-flat-less-steep", "analytic filter", sa - s_flat),
        less_steep("5.1-flat-less-steep-cnossos", "CNOSSOS filter", sc - s_flat),
        Claim::new(
            "5.1-flat-louder-speeds",
            "section 6.2, Figs. 20, 21",
            "the new 2 mm flat is louder than the roughness at every speed 30–200 km/h (both \
             filters)",
        )
        .judged(
            margin(&analytic).min(margin(&cnossos)),
            format!(
                "louder by at least {:.1} dB (analytic), {:.1} dB (CNOSSOS)",
                margin(&analytic),
                margin(&cnossos)
            ),
            Criterion::Above(0.0),
            " dB",
            "\"exceeds\": any margin",
        ),
        louder_in_bands("5.1-flat-louder-bands", "analytic", &q_analytic),
        louder_in_bands("5.1-flat-louder-bands-cnossos", "CNOSSOS", &q_cnossos).known_disagreement(
            "only in the 8 and 10 kHz bands at the lowest speeds: wavelengths of 1–3 mm, where \
             A3 levels off near −30 dB while the cast-iron roughness stays at +3.1 dB, above \
             the wheel's 6 kHz modal basis; with the analytic filter the flat is louder in every \
             band",
        ),
    ]);
    let fig21: Vec<SpeedCurve> = [
        (ROUNDED_1MM, "1 mm rounded flat"),
        (ROUNDED_2MM, "2 mm rounded flat"),
        (NEW_1MM, "1 mm new flat"),
        (NEW_2MM, "2 mm new flat"),
    ]
    .iter()
    .map(|(source, label)| speed_curve(label, &curve(&runs.fig21, Some(source), 100.0), false))
    .chain([
        speed_curve("roughness, analytic filter", &analytic, true),
        speed_curve("roughness, CNOSSOS A3 filter", &cnossos, true),
    ])
    .collect();
    s.push("\n![Fig. 21](validation/noise_fig21.svg)\n\n");
    s.figure(
        "noise_fig21.svg",
        noise_sweep_plot(
            "Flats and roughness, one wheel and its track (Fig. 21), W = 100 kN",
            &fig21,
        )?
        .svg,
    );
    Ok(())
}
