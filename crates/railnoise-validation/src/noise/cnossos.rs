//! Section 5.4: one axle against CNOSSOS-EU's transfer functions.

use anyhow::Result;

use super::*;
use crate::claim::{Claim, Criterion};
use crate::Section;

/// The CNOSSOS-EU transfer-function column of `text` per nominal band [dB].
fn cnossos_column(text: &str, column: &str) -> Result<Vec<(f64, f64)>> {
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().context("empty table")?.split(',').collect();
    let at = header
        .iter()
        .position(|h| *h == column)
        .with_context(|| format!("no column {column}"))?;
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            Ok((cells[0].parse()?, cells[at].parse()?))
        })
        .collect()
}

/// The bands of the CNOSSOS-EU comparison with their claims' ids (track, wheel).
const CNOSSOS_BANDS: [(f64, &str, &str); 14] = [
    (250.0, "5.4-track-250", "5.4-wheel-250"),
    (315.0, "5.4-track-315", "5.4-wheel-315"),
    (400.0, "5.4-track-400", "5.4-wheel-400"),
    (500.0, "5.4-track-500", "5.4-wheel-500"),
    (630.0, "5.4-track-630", "5.4-wheel-630"),
    (800.0, "5.4-track-800", "5.4-wheel-800"),
    (1000.0, "5.4-track-1000", "5.4-wheel-1000"),
    (1250.0, "5.4-track-1250", "5.4-wheel-1250"),
    (1600.0, "5.4-track-1600", "5.4-wheel-1600"),
    (2000.0, "5.4-track-2000", "5.4-wheel-2000"),
    (2500.0, "5.4-track-2500", "5.4-wheel-2500"),
    (3150.0, "5.4-track-3150", "5.4-wheel-3150"),
    (4000.0, "5.4-track-4000", "5.4-wheel-4000"),
    (5000.0, "5.4-track-5000", "5.4-wheel-5000"),
];

/// The bands where the track is known to be more than 5 dB below CNOSSOS's medium pad.
const TRACK_BELOW: [f64; 2] = [400.0, 500.0];
const TRACK_BELOW_WHY: &str =
    "the Table 1 track decays at 11–19 dB/m from 250 to 500 Hz (15.7 dB/m at 400 Hz, 1.7 dB/m \
     at 1 kHz): a stiff, well-damped support on which the rail radiates over a short length; \
     halving the pad stiffness lifts the track at 500 Hz by 5.5 dB, to within 1 dB of \
     CNOSSOS's generic medium pad (docs/noise.md)";
/// The bands where the wheel is known to be more than 5 dB below CNOSSOS's 920 mm wheel.
const WHEEL_BELOW: [f64; 5] = [315.0, 400.0, 500.0, 630.0, 800.0];
const WHEEL_BELOW_WHY: &str =
    "not explained yet: not the wheelset's rigid-body motion (with σ = 1 over the whole wheel \
     still 14–15 dB below at 500–630 Hz); part is the low contact force where the Table 1 \
     track's receptance peaks near 500 Hz, but a softer pad lifts the wheel by only 1.8–6 dB; \
     the rest is open (docs/noise.md)";

pub(super) fn cnossos_claims(s: &mut Section, runs: &Runs) -> Result<()> {
    s.push(
        "### 5.4 Plausibility against CNOSSOS-EU\n\nAn independent method, not an oracle: one \
         axle (two wheels and two rails: +3 dB on one wheel and its track) for 0 dB re 1 µm of \
         roughness in every band, 100 kN, against L_H,TR (monoblock sleepers, medium pad) and \
         L_H,VEH (920 mm wheel), dB re 1 pW; each band within ±5 dB, the spread between \
         generic transfer functions and one track and wheel.\n\n",
    );
    let bands = &runs.setup.bands;
    let responses = runs.setup.responses(100e3, &vec![1e-12; bands.len()])?;
    let track = cnossos_column(
        include_str!("../../../railnoise/data/cnossos_track_transfer_LH_TR.csv"),
        "LH_TR_monoblock_medium_pad_dB",
    )?;
    let vehicle = cnossos_column(
        include_str!("../../../railnoise/data/cnossos_vehicle_transfer_LH_VEH.csv"),
        "LH_VEH_wheel_D920mm_dB",
    )?;
    let axle_db = |w: f64| 10.0 * (2.0 * w / 1e-12).log10();
    let at = |table: &[(f64, f64)], f: f64| {
        table
            .iter()
            .find(|(b, _)| *b == f)
            .map_or(f64::NAN, |(_, v)| *v)
    };
    let mut claims = Vec::new();
    let mut ours = Vec::new();
    for (f, track_id, wheel_id) in CNOSSOS_BANDS {
        let p = bands
            .iter()
            .zip(&responses)
            .find(|(b, _)| b.nominal == f)
            .map(|(_, r)| r.power)
            .with_context(|| format!("no {f} Hz band"))?;
        let ours_track = axle_db(p.rail_vertical + p.rail_lateral + p.sleeper);
        let ours_wheel = axle_db(p.wheel);
        ours.push((f, ours_track, ours_wheel));
        let (dt, dw) = (ours_track - at(&track, f), ours_wheel - at(&vehicle, f));
        claims.push(within_5_db(
            track_id,
            "CNOSSOS-EU L_H,TR",
            format!("{f} Hz: track within 5 dB of CNOSSOS (monoblock, medium pad)"),
            (ours_track, dt),
            TRACK_BELOW.contains(&f).then_some(TRACK_BELOW_WHY),
        ));
        claims.push(within_5_db(
            wheel_id,
            "CNOSSOS-EU L_H,VEH",
            format!("{f} Hz: wheel within 5 dB of CNOSSOS (920 mm)"),
            (ours_wheel, dw),
            WHEEL_BELOW.contains(&f).then_some(WHEEL_BELOW_WHY),
        ));
    }
    let dominant = |low: f64, high: f64, track_louder: bool| -> (bool, String) {
        let cells: Vec<String> = ours
            .iter()
            .filter(|(f, _, _)| (low..=high).contains(f))
            .map(|(f, t, w)| format!("{f}: {:+.1}", t - w))
            .collect();
        let holds = ours
            .iter()
            .filter(|(f, _, _)| (low..=high).contains(f))
            .all(|(_, t, w)| (t > w) == track_louder);
        (holds, format!("track − wheel [dB] {}", cells.join(", ")))
    };
    let (rail_holds, rail_text) = dominant(400.0, 1600.0, true);
    let (wheel_holds, wheel_text) = dominant(2500.0, 5000.0, false);
    claims.push(
        Claim::new(
            "5.4-rail-dominates",
            "CNOSSOS-EU L_H,TR, L_H,VEH",
            "the track dominates from 400 to 1600 Hz",
        )
        .holds(rail_holds, rail_text, "in every band"),
    );
    claims.push(
        Claim::new(
            "5.4-wheel-dominates",
            "CNOSSOS-EU L_H,TR, L_H,VEH",
            "the wheel dominates above 2 kHz (2.5–5 kHz)",
        )
        .holds(wheel_holds, wheel_text, "in every band"),
    );
    s.claims(claims);
    s.push(
        "\nAbove 5 kHz the wheel falls far below CNOSSOS (its modal basis stops at 6 kHz, as \
         the paper's); those bands are not compared.\n",
    );
    Ok(())
}

/// A band's level [dB] and its difference from CNOSSOS-EU [dB], judged within ±5 dB, with the
/// reason it is known to fall outside where it does.
fn within_5_db(
    id: &'static str,
    source: &'static str,
    statement: String,
    (ours, difference): (f64, f64),
    known: Option<&'static str>,
) -> Claim {
    let claim = Claim::new(id, source, statement).judged(
        difference,
        format!("{ours:.1} dB, {difference:+.1} dB"),
        Criterion::Interval {
            low: -5.0,
            high: 5.0,
        },
        " dB",
        "CNOSSOS's transfer functions are generic: ±5 dB",
    );
    match known {
        Some(why) => claim.known_disagreement(why),
        None => claim,
    }
}
