//! Section 5 of the report: the noise of flats and of roughness (paper section 6.2, Figs.
//! 20–23), and one axle against CNOSSOS-EU (`docs/noise.md`).
//!
//! The computations are those of `crates/railnoise/tests/noise_paper.rs` and
//! `crates/railnoise/tests/noise.rs`: the Fig. 21 scenario, the preset finite-element wheel
//! with its shipped radiation table, the Table 1 track, the flats run in the time domain.
//! The paper computed the noise with TWINS, whose contact filter follows the
//! distributed-contact theory (Remington 1987) and falls as (ka)⁻³: the analytic filter
//! [2J₁(ka)/ka]² stands for it; the CNOSSOS-EU A3 filter (the scenarios' default) is reported
//! beside it.

use anyhow::{Context, Result};
use railnoise::contact::ContactFilter;
use railnoise::scenario::{DefectInput, Scenario, NOISE_FIG21_SCENARIO};
use railnoise::study::{
    lwa_slope, noise_sources, noise_sweep, NoiseOutcome, NoiseSetup, NoiseSource,
};
use railnoise_plot::SpeedCurve;

use crate::markdown::Table;
use crate::Section;

mod cnossos;
mod load;
mod speed;

use cnossos::cnossos_claims;
use load::{load_claims, x0_claims};
use speed::speed_claims;

const ROUNDED_1MM: &str = "rounded-flat 1 mm / 85.8 mm";
const ROUNDED_2MM: &str = "rounded-flat 2 mm / 121 mm";
const NEW_1MM: &str = "new-flat 1 mm / 60.7 mm";
const NEW_2MM: &str = "new-flat 2 mm / 86 mm";

/// The command that prints the same numbers.
const COMMAND: &str = "cargo test --release -p railnoise --test noise_paper -- --nocapture";

/// Fig. 21's speeds [km/h].
fn speeds() -> Vec<f64> {
    (3..=20).map(|i| 10.0 * f64::from(i)).collect()
}

/// The scenario's noise setup and sources, and every sweep the section reads.
struct Runs {
    setup: NoiseSetup,
    /// Every source at 100 kN, the flats by their equivalent roughness, the roughness with
    /// the scenario's CNOSSOS filter sized for the load.
    fig21: Vec<NoiseOutcome>,
    /// The 2 mm rounded flat at 50 and 25 kN.
    rounded_light: Vec<NoiseOutcome>,
    /// The two 2 mm flats at 100 kN excited by x₀.
    x0: Vec<NoiseOutcome>,
}

fn runs() -> Result<Runs> {
    let read = |_: &str| Err("no files".to_string());
    let scenario = Scenario::from_toml(NOISE_FIG21_SCENARIO)?;
    let setup = NoiseSetup::of_scenario(&scenario, &read)?;
    let sources = noise_sources(&scenario, &read)?;
    let only = |labels: &[&str]| -> Vec<NoiseSource> {
        sources
            .iter()
            .filter(|s| labels.contains(&s.label()))
            .cloned()
            .collect()
    };
    let er = DefectInput::EquivalentRoughness;
    let fig21 = noise_sweep(&setup, &sources, &speeds(), &[100.0], er, &|| {})?;
    let rounded_light = noise_sweep(
        &setup,
        &only(&[ROUNDED_2MM]),
        &speeds(),
        &[50.0, 25.0],
        er,
        &|| {},
    )?;
    let x0 = noise_sweep(
        &setup,
        &only(&[ROUNDED_2MM, NEW_2MM]),
        &speeds(),
        &[100.0],
        DefectInput::X0,
        &|| {},
    )?;
    Ok(Runs {
        setup,
        fig21,
        rounded_light,
        x0,
    })
}

impl Runs {
    /// The roughness at 100 and 50 kN with the filter `kind` sized for each load (`fixed_kn`
    /// None) or for `fixed_kn`: no time-domain run.
    fn roughness(&self, kind: ContactFilter, fixed_kn: Option<f64>) -> Result<Vec<NoiseOutcome>> {
        let mut setup = self.setup.clone();
        setup.filter.kind = Some(kind);
        setup.filter.load_kn = fixed_kn;
        let scenario = Scenario::from_toml(NOISE_FIG21_SCENARIO)?;
        let source = NoiseSource::Roughness(
            scenario
                .roughness
                .sources(&|_| Err("no files".to_string()))?
                .remove(0),
        );
        Ok(noise_sweep(
            &setup,
            &[source],
            &speeds(),
            &[100.0, 50.0],
            DefectInput::EquivalentRoughness,
            &|| {},
        )?)
    }
}

/// Least-squares slope over speeds in [low, high] [dB per decade].
fn slope(curve: &[&NoiseOutcome], low: f64, high: f64) -> f64 {
    lwa_slope(curve, low, high).unwrap_or(f64::NAN)
}

/// The levels of a curve, for a figure.
fn speed_curve(label: &str, curve: &[&NoiseOutcome], dashed: bool) -> SpeedCurve {
    SpeedCurve {
        label: label.to_string(),
        speeds_kmh: curve.iter().map(|o| o.speed_kmh).collect(),
        lwa_db: curve.iter().map(|o| o.levels.total).collect(),
        dashed,
        colour: None,
    }
}

/// L(b) − L(a) per speed [dB].
fn differences(a: &[&NoiseOutcome], b: &[&NoiseOutcome]) -> Vec<f64> {
    a.iter()
        .zip(b)
        .map(|(a, b)| b.levels.total - a.levels.total)
        .collect()
}

fn range(values: &[f64]) -> (f64, f64) {
    values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        })
}

/// Section 5: the noise of flats and roughness, and the CNOSSOS-EU plausibility check.
pub fn section() -> Result<Section> {
    let mut s = Section::new("## 5. Noise (section 6.2)");
    s.push(&format!(
        "One wheel and its track, A-weighted sound power L_WA [dB(A) re 1 pW]: the Fig. 21 \
         scenario (`scenarios/noise-fig21.toml`), the preset finite-element wheel with its \
         shipped radiation table, the Table 1 track, contact 10 mm off the crown; the flats \
         run in the time domain on the scenarios' `wu-thompson-2002` track and excite the \
         noise model by their equivalent roughness (eq. 10). The roughness is the CNOSSOS-EU \
         cast-iron tread on EN ISO 3095 rail (the paper's \"typical tread-braked\" roughness \
         is not tabulated). The paper used TWINS, whose contact filter falls as (ka)⁻³ like \
         the distributed-contact theory: the analytic filter [2J₁(ka)/ka]² stands for the \
         paper's model, the CNOSSOS A3 filter is reported beside it. `{COMMAND}` prints the \
         same numbers; `docs/noise.md` explains them.\n\n"
    ));
    let runs = runs()?;
    speed_claims(&mut s, &runs)?;
    load_claims(&mut s, &runs)?;
    x0_claims(&mut s, &runs)?;
    cnossos_claims(&mut s, &runs)?;
    Ok(s)
}
