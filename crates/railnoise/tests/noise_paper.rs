//! Section 6.2 of the paper through the noise stage: the finite-element preset wheel on the
//! Table 1 track, the flats of Fig. 13 run in the time domain on the scenarios'
//! `wu-thompson-2002` track and their equivalent roughness (or x₀) into the noise model, and
//! the tread-braked roughness (CNOSSOS cast-iron tread + EN ISO 3095 rail).
//!
//! The paper computed the noise with TWINS, whose contact filter is the distributed-contact
//! theory (Remington 1987) falling as (ka)⁻³: the analytic filter [2J₁(ka)/ka]² is that kind
//! of filter and stands for the paper's model; the CNOSSOS-EU A3 filter (the scenarios'
//! default) is reported beside it. One sweep per input is shared by every test.

use std::sync::OnceLock;

use railnoise::contact::ContactFilter;
use railnoise::scenario::{DefectInput, Scenario, NOISE_FIG21_SCENARIO};
use railnoise::study::{
    lwa_slope, noise_sources, noise_sweep, speed_curve, NoiseOutcome, NoiseSetup, NoiseSource,
};

/// Fig. 21's speeds [km/h].
fn speeds() -> Vec<f64> {
    (3..=20).map(|i| 10.0 * f64::from(i)).collect()
}

const ROUNDED_2MM: &str = "rounded-flat 2 mm / 121 mm";
const NEW_2MM: &str = "new-flat 2 mm / 86 mm";

struct Study {
    setup: NoiseSetup,
    sources: Vec<NoiseSource>,
}

fn study() -> &'static Study {
    static STUDY: OnceLock<Study> = OnceLock::new();
    STUDY.get_or_init(|| {
        let scenario = Scenario::from_toml(NOISE_FIG21_SCENARIO).unwrap();
        let setup = NoiseSetup::of_scenario(&scenario, &|_| Err("no files".into())).unwrap();
        let sources = noise_sources(&scenario, &|_| Err("no files".into())).unwrap();
        Study { setup, sources }
    })
}

/// Every source of Fig. 21 at 100 and 50 kN, the flats by their equivalent roughness, the
/// roughness with the scenario's (CNOSSOS, load-scaled) filter.
fn fig21() -> &'static [NoiseOutcome] {
    static OUT: OnceLock<Vec<NoiseOutcome>> = OnceLock::new();
    OUT.get_or_init(|| {
        let s = study();
        noise_sweep(
            &s.setup,
            &s.sources,
            &speeds(),
            &[100.0, 50.0],
            DefectInput::EquivalentRoughness,
            &|| {},
        )
        .unwrap()
    })
}

/// The two 2 mm flats at 100 kN excited by their own x₀ (Fig. 22's thin lines).
fn x0() -> &'static [NoiseOutcome] {
    static OUT: OnceLock<Vec<NoiseOutcome>> = OnceLock::new();
    OUT.get_or_init(|| {
        let s = study();
        let flats: Vec<NoiseSource> = s
            .sources
            .iter()
            .filter(|src| [ROUNDED_2MM, NEW_2MM].contains(&src.label()))
            .cloned()
            .collect();
        assert_eq!(flats.len(), 2, "both 2 mm flats are in the scenario");
        noise_sweep(
            &s.setup,
            &flats,
            &speeds(),
            &[100.0],
            DefectInput::X0,
            &|| {},
        )
        .unwrap()
    })
}

/// The roughness alone at 100 and 50 kN with the filter `kind`, its patch sized for each load
/// (`fixed_kn` None) or for `fixed_kn`. No time-domain run: a fraction of a second.
fn roughness(kind: ContactFilter, fixed_kn: Option<f64>) -> Vec<NoiseOutcome> {
    let s = study();
    let mut setup = s.setup.clone();
    setup.filter.kind = Some(kind);
    setup.filter.load_kn = fixed_kn;
    let source: Vec<NoiseSource> = s
        .sources
        .iter()
        .filter(|src| matches!(src, NoiseSource::Roughness(_)))
        .cloned()
        .collect();
    noise_sweep(
        &setup,
        &source,
        &speeds(),
        &[100.0, 50.0],
        DefectInput::EquivalentRoughness,
        &|| {},
    )
    .unwrap()
}

/// Least-squares slope over speeds in [low, high] [dB per decade].
fn slope(curve: &[&NoiseOutcome], low: f64, high: f64) -> f64 {
    lwa_slope(curve, low, high).unwrap()
}

#[test]
fn roughness_noise_rises_steeper_than_the_papers_30_db_per_decade_with_the_analytic_filter() {
    let analytic = roughness(ContactFilter::Analytic, None);
    let analytic = speed_curve(&analytic, None, 100.0);
    let cnossos = speed_curve(fig21(), None, 100.0);
    let (sa, sc) = (slope(&analytic, 30.0, 120.0), slope(&cnossos, 30.0, 120.0));
    let (low, high) = (slope(&analytic, 30.0, 60.0), slope(&analytic, 60.0, 120.0));
    println!(
        "roughness, 100 kN, 30-120 km/h: analytic filter {sa:.1} dB/decade \
         (30-60: {low:.1}, 60-120: {high:.1}), CNOSSOS A3 filter {sc:.1} dB/decade"
    );
    for o in analytic
        .iter()
        .filter(|o| [30.0, 60.0, 120.0].contains(&o.speed_kmh))
    {
        println!("analytic filter, {} km/h: band, roughness [dB re 1 µm], filter [dB], wheel and track [dB re 1 pW]", o.speed_kmh);
        for b in &o.bands {
            let p = b.response.power;
            let db = |w: f64| 10.0 * (w / 1e-12).log10();
            println!(
                "  {:6} Hz {:6.1} {:6.1} {:6.1} {:6.1}",
                b.band.nominal,
                b.roughness_db(),
                b.contact_filter_db(),
                db(p.wheel),
                db(p.rail_vertical + p.rail_lateral + p.sleeper)
            );
        }
    }
    // The paper's "approximately 30 lg V", taken as 25-35, with the TWINS-type filter: not
    // reproduced. The paper's roughness is not tabulated. With the CNOSSOS cast-iron tread
    // roughness the slope steepens above 60 km/h: the rail's 800-2000 Hz bands, which carry
    // L_WA, then have wavelengths of 8-42 mm, where the roughness rises 12 dB from 6.3 to 50
    // mm and the filter leaves its main fall (1250 Hz band, 60 -> 120 km/h: roughness +2.3 ->
    // +8.4 dB, filter -15.3 -> -3.2 dB; 30 -> 60 km/h: -0.4 -> +2.3 and -23.9 -> -15.3).
    // This test fails once the slope is within the paper's range: then assert the range.
    assert!(
        !(25.0..=35.0).contains(&sa),
        "the analytic-filter slope {sa:.1} is now within the paper's 25-35 dB/decade"
    );
    // The explanation, in numbers: from 30 to 60 km/h the slope is the paper's 25-35; above
    // 60 km/h it steepens by more than 5 dB/decade.
    assert!((25.0..=35.0).contains(&low), "30-60 km/h: {low:.1}");
    assert!(high > low + 5.0, "60-120 km/h: {high:.1} against {low:.1}");
    // The CNOSSOS A3 filter saturates near -30 dB while the cast-iron roughness rises again
    // to +3.1 dB at <= 2 mm: at 30 km/h the 2-5 kHz bands keep much roughness, so the
    // low-speed level is higher and the slope lower than with a filter falling as (ka)^-3.
    assert!(sc < sa - 5.0, "CNOSSOS {sc:.1} against analytic {sa:.1}");
    assert!(
        cnossos[0].levels.total > analytic[0].levels.total,
        "at 30 km/h CNOSSOS keeps more short-wavelength roughness"
    );
}

#[test]
fn a_new_2_mm_flat_rises_about_20_db_per_decade_and_is_louder_than_roughness() {
    let out = fig21();
    let flat = speed_curve(out, Some(NEW_2MM), 100.0);
    let analytic = roughness(ContactFilter::Analytic, None);
    let analytic = speed_curve(&analytic, None, 100.0);
    let cnossos = speed_curve(out, None, 100.0);
    let s_flat = slope(&flat, 40.0, 200.0);
    let (sa, sc) = (slope(&analytic, 30.0, 120.0), slope(&cnossos, 30.0, 120.0));
    println!(
        "new 2 mm flat, 100 kN, 40-200 km/h: {s_flat:.1} dB/decade; roughness 30-120 km/h: \
         analytic {sa:.1}, CNOSSOS {sc:.1}"
    );
    // "An average of only around 20 lg V once loss of contact occurs": 40 km/h is the first
    // speed above the paper's 30 km/h of first loss; +-5 dB/decade as for the roughness.
    assert!((15.0..=25.0).contains(&s_flat), "{s_flat:.1}");
    // The paper's 30 against 20: at least half that difference, with either filter.
    assert!(s_flat <= sa - 5.0 && s_flat <= sc - 5.0);
    let mut quieter_with_cnossos = Vec::new();
    for (i, f) in flat.iter().enumerate() {
        for (r, twins_type) in [(analytic[i], true), (cnossos[i], false)] {
            assert_eq!(f.speed_kmh, r.speed_kmh);
            // "Exceeds ... at all speeds": any margin.
            assert!(
                f.levels.total > r.levels.total,
                "{} km/h: flat {:.1}, roughness {:.1}",
                f.speed_kmh,
                f.levels.total,
                r.levels.total
            );
            // "... and in all frequency bands" (Fig. 20, 30-120 km/h); the 50-100 Hz bands
            // hold little power of either source and are left out.
            if f.speed_kmh > 120.0 {
                continue;
            }
            for (fb, rb) in f.bands.iter().zip(&r.bands) {
                let (pf, pr) = (fb.response.power.total(), rb.response.power.total());
                if fb.band.nominal > 100.0 && pf <= pr {
                    println!(
                        "{} km/h, {} Hz: flat {pf:.2e} W <= roughness {pr:.2e} W \
                         (CNOSSOS filter {:.1} dB)",
                        f.speed_kmh,
                        fb.band.nominal,
                        rb.contact_filter_db()
                    );
                    assert!(!twins_type, "with the analytic filter, in every band");
                    quieter_with_cnossos.push(fb.band.nominal);
                }
            }
        }
    }
    // With the CNOSSOS filter the flat is quieter only in the 8 and 10 kHz bands at the
    // lowest speeds: wavelengths of 1-3 mm, where A3 levels off near -30 dB while the
    // cast-iron roughness stays at +3.1 dB, and above the 6 kHz modal basis of the wheel.
    assert!(
        quieter_with_cnossos.iter().all(|&f| f >= 8000.0),
        "{quieter_with_cnossos:?}"
    );
}

#[test]
fn halving_the_load_lowers_the_2_mm_rounded_flat_by_about_3_db() {
    let out = fig21();
    let (full, half) = (
        speed_curve(out, Some(ROUNDED_2MM), 100.0),
        speed_curve(out, Some(ROUNDED_2MM), 50.0),
    );
    let drops: Vec<f64> = full
        .iter()
        .zip(&half)
        .map(|(a, b)| a.levels.total - b.levels.total)
        .collect();
    for (o, d) in full.iter().zip(&drops) {
        println!(
            "{:5} km/h: 100 -> 50 kN lowers L_WA by {d:.2} dB",
            o.speed_kmh
        );
    }
    let mean = drops.iter().sum::<f64>() / drops.len() as f64;
    println!("mean over 30-200 km/h: {mean:.2} dB");
    // "For a halving of the wheel load ... reduced by about 3 dB", over Fig. 23's speeds: the
    // mean within +-1 dB, about the spread of the paper's curves read by eye.
    assert!((2.0..=4.0).contains(&mean), "{mean:.2}");
}

#[test]
fn roughness_noise_changes_by_under_a_decibel_when_the_load_halves_with_the_filter_fixed() {
    let change = |out: &[NoiseOutcome]| -> Vec<f64> {
        let (full, half) = (speed_curve(out, None, 100.0), speed_curve(out, None, 50.0));
        full.iter()
            .zip(&half)
            .map(|(a, b)| b.levels.total - a.levels.total)
            .collect()
    };
    let range = |c: &[f64]| {
        c.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
                (lo.min(x), hi.max(x))
            })
    };
    let fixed_analytic = change(&roughness(ContactFilter::Analytic, Some(100.0)));
    let fixed_cnossos = change(&roughness(ContactFilter::Cnossos, Some(100.0)));
    let scaled_analytic = change(&roughness(ContactFilter::Analytic, None));
    let scaled_cnossos = change(fig21());
    for (name, c) in [
        ("analytic, fixed at 100 kN", &fixed_analytic),
        ("CNOSSOS, fixed at 100 kN", &fixed_cnossos),
        ("analytic, load-scaled", &scaled_analytic),
        ("CNOSSOS, load-scaled", &scaled_cnossos),
    ] {
        let (lo, hi) = range(c);
        println!("L_WA(50 kN) - L_WA(100 kN), filter {name}: {lo:+.2} to {hi:+.2} dB");
    }
    // The paper's 0.7 dB is "due to a change in contact stiffness": the filter held, only the
    // stiffness changes. 0.2-1.2 dB is the paper's 0.7 +-0.5, its figure read by eye. The
    // load-scaled filter (smaller patch, less filtering) makes 50 kN louder instead: not the
    // paper's case, printed only.
    for c in [&fixed_analytic, &fixed_cnossos] {
        for (v, d) in speeds().iter().zip(c) {
            assert!((0.2..=1.2).contains(&d.abs()), "{v} km/h: {d:+.2} dB");
        }
    }
}

#[test]
fn the_x0_input_is_louder_than_the_equivalent_roughness_once_contact_is_lost() {
    let (er, x0) = (fig21(), x0());
    for flat in [ROUNDED_2MM, NEW_2MM] {
        let (a, b) = (
            speed_curve(er, Some(flat), 100.0),
            speed_curve(x0, Some(flat), 100.0),
        );
        let mut lost = 0;
        for (a, b) in a.iter().zip(&b) {
            assert_eq!(a.speed_kmh, b.speed_kmh);
            let run = b.defect.unwrap();
            assert_eq!(
                run.loss_of_contact_count,
                a.defect.unwrap().loss_of_contact_count
            );
            println!(
                "{flat}, {:5} km/h: x0 {:.1}, equivalent roughness {:.1} dB(A), {} losses",
                a.speed_kmh, b.levels.total, a.levels.total, run.loss_of_contact_count
            );
            // Fig. 22: "a higher noise level once loss of contact occurs"; any margin, since
            // the part of x0 during the loss excites nothing in the equivalent roughness.
            if run.loss_of_contact_count > 0 {
                lost += 1;
                assert!(
                    b.levels.total > a.levels.total,
                    "{flat}, {} km/h",
                    a.speed_kmh
                );
            }
        }
        assert!(lost > 0, "{flat}: contact is lost at some speed");
    }
}
