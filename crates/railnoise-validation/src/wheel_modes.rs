//! `docs/wheel-modes.md`: the finite-element wheel, the modes of the UIC 920 mm preset and
//! their convergence, computed afresh.

use std::fmt::Write;

use anyhow::Result;
use railnoise::wheel::fe::{
    mesh, modal_analysis, HubBoundary, Material, ModalOptions, WheelSection,
};
use railnoise::wheel::{ModalWheel, ModeFamily};

use crate::markdown::Table;
use crate::report::REGENERATE;

/// Element size of the tables [m], the default of `railnoise wheel-modes`.
const ELEMENT_SIZE: f64 = 0.01;

/// The paper's unsprung mass per wheel, M_w of Fig. 7 [kg].
const UNSPRUNG_MASS: f64 = 600.0;

/// Element sizes of the convergence table [m]: steps of √2 from 20 mm to 3.5 mm (about 10 s
/// for the six meshes, n = 0 … 2).
const SIZES: [f64; 6] = [
    0.02,
    0.02 / std::f64::consts::SQRT_2,
    0.01,
    0.01 / std::f64::consts::SQRT_2,
    0.005,
    0.005 / std::f64::consts::SQRT_2,
];

fn family(f: ModeFamily) -> &'static str {
    match f {
        ModeFamily::Axial => "axial",
        ModeFamily::Radial => "radial",
        ModeFamily::Circumferential => "circumferential",
    }
}

fn analyse(h: f64, options: &ModalOptions) -> Result<ModalWheel> {
    let section = WheelSection::uic_920_freight().outline()?;
    Ok(modal_analysis(
        &mesh(&section, h)?,
        &Material::steel(),
        options,
    )?)
}

/// Frequencies of one order and family, with nodal circles if asked, or "–".
fn frequency_list(wheel: &ModalWheel, n: u32, fam: ModeFamily, circles: bool) -> String {
    let items: Vec<String> = wheel
        .modes
        .iter()
        .filter(|m| m.order == n && m.family == fam)
        .map(|m| {
            if circles {
                format!("{:.0} ({})", m.natural_frequency, m.nodal_circles)
            } else {
                format!("{:.0}", m.natural_frequency)
            }
        })
        .collect();
    if items.is_empty() {
        "–".to_string()
    } else {
        items.join(", ")
    }
}

fn highest_order(wheel: &ModalWheel) -> u32 {
    wheel.modes.iter().map(|m| m.order).max().unwrap_or(0)
}

fn overview(wheel: &ModalWheel) -> String {
    let mut table = Table::new(&[
        "n",
        "axial [Hz] (nodal circles)",
        "radial [Hz]",
        "circumferential [Hz]",
    ]);
    for n in 0..=highest_order(wheel) {
        table.row(vec![
            n.to_string(),
            frequency_list(wheel, n, ModeFamily::Axial, true),
            frequency_list(wheel, n, ModeFamily::Radial, false),
            frequency_list(wheel, n, ModeFamily::Circumferential, false),
        ]);
    }
    table.render()
}

fn detail(wheel: &ModalWheel) -> String {
    let mut table = Table::new(&[
        "n",
        "family",
        "nodal circles",
        "f [Hz]",
        "U (radial)",
        "W (axial)",
        "V (circumferential)",
    ]);
    for m in &wheel.modes {
        let s = m.contact_shape;
        table.row(vec![
            m.order.to_string(),
            family(m.family).to_string(),
            m.nodal_circles.to_string(),
            format!("{:.1}", m.natural_frequency),
            format!("{:+.4}", s.radial),
            format!("{:+.4}", s.axial),
            format!("{:+.4}", s.circumferential),
        ]);
    }
    table.render()
}

/// The convergence study: the frequency table, the table of observed rates and the largest
/// relative differences of the 10 mm and 20 mm meshes from the finest.
struct Convergence {
    frequencies: String,
    rates: String,
    error_10mm: f64,
    error_20mm: f64,
}

/// The frequencies of the n = 0 … 2 modes below 3.5 kHz on each mesh of [`SIZES`].
fn convergence() -> Result<Convergence> {
    let options = ModalOptions {
        max_order: 2,
        frequency_limit: 3500.0,
        ..ModalOptions::default()
    };
    let runs: Vec<ModalWheel> = SIZES
        .iter()
        .map(|&h| analyse(h, &options))
        .collect::<Result<_>>()?;
    let mut header = vec!["mode (n, family, circles)".to_string()];
    header.extend(SIZES.iter().map(|h| format!("h = {:.1} mm", h * 1e3)));
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut table = Table::new(&header);
    let count = runs.iter().map(|r| r.modes.len()).min().unwrap_or(0);
    // Rates from halvings of the element size (every other mesh): steps of √2 are too small
    // against the scatter of non-nested meshes.
    let mut rates = vec![Vec::new(); SIZES.len() - 4];
    let (mut error_10mm, mut error_20mm) = (0.0f64, 0.0f64);
    for i in 0..count {
        let m = &runs[0].modes[i];
        let f: Vec<f64> = runs.iter().map(|r| r.modes[i].natural_frequency).collect();
        let mut row = vec![format!(
            "{} {} {}",
            m.order,
            family(m.family),
            m.nodal_circles
        )];
        row.extend(f.iter().map(|v| format!("{v:.2}")));
        table.row(row);
        for (k, rate) in rates.iter_mut().enumerate() {
            rate.push(((f[k] - f[k + 2]) / (f[k + 2] - f[k + 4])).log2());
        }
        let finest = f[f.len() - 1];
        error_10mm = error_10mm.max((f[2] / finest - 1.0).abs());
        error_20mm = error_20mm.max((f[0] / finest - 1.0).abs());
    }
    let mut rate_table = Table::new(&[
        "meshes [mm]",
        "median observed rate p (|Δf| ∝ h^p)",
        "range",
    ]);
    for (k, r) in rates.iter_mut().enumerate() {
        r.sort_by(f64::total_cmp);
        rate_table.row(vec![
            format!(
                "{:.1}, {:.1}, {:.1}",
                SIZES[k] * 1e3,
                SIZES[k + 2] * 1e3,
                SIZES[k + 4] * 1e3
            ),
            format!("{:.2}", r[r.len() / 2]),
            format!("{:.2} … {:.2}", r[0], r[r.len() - 1]),
        ]);
    }
    Ok(Convergence {
        frequencies: table.render(),
        rates: rate_table.render(),
        error_10mm,
        error_20mm,
    })
}

fn checks(convergence: &Convergence) -> String {
    format!(
        "## Checks\n\n\
         In `crates/railnoise/tests/`: `wheel_fe_element.rs` (patch test, rigid-body modes, axle \
         mass), `wheel_fe_preset.rs` (the preset's mass and modes, JSON round trip, bad input) and \
         `wheel_fe_references.rs` (mesh convergence, Bessel functions, annular plate, thin \
         ring).\n\n{PATCH_TEST}\
         **Rigid-body modes of a free wheel** (preset, 20 mm elements): n = 0 and n = 1 each have \
         two modes at 0 Hz (to round-off) before the first elastic one. Their mass normalisation \
         checks exactly: Σ W² at the contact point over the n = 0 pair is 1/m, and Σ U² over the \
         n = 1 pair is 1/(m − (tᵀMρ)²/ρᵀMρ) — the wheel pushed at the contact point, off its \
         axial centre of mass, responds like a slightly lighter body. With the hub on an axle \
         share of mass M, the single zero mode of n = 0 and of n = 1 carries 1/(m + M) and the \
         receptance at 1 Hz is the mass line −1/((m + M)ω²).\n\n\
         **Thin annular plate**, clamped at r = 0.1 m, free at 0.5 m, 10 mm thick, 5 mm elements, \
         against Kirchhoff theory for n = 0, 1 and 2 (Bessel-function frequency equation solved \
         in the test; Bessel functions from their integral representations, checked against \
         tabulated values), and a **thin ring**, square 10 mm section at R = 0.5 m, free, 2.5 mm \
         elements, in-plane flexural modes n = 2, 3 and 4 against \
         f_n = (1/2π) √(EI/(ρAR⁴)) · n(n²−1)/√(n²+1). The FE results lie slightly below the thin \
         theories, increasingly with n, as shear deformation and rotary inertia (absent from \
         Kirchhoff and thin-ring theory) require.\n\n\
         **Mesh convergence** (preset, fixed bore, n = 0 … 2 below 3.5 kHz). The frequencies \
         decrease monotonically under refinement (displacement elements converge from \
         above):\n\n{}\nObserved rates from halvings of the element size:\n\n{}\n{CORNERS}\
         In absolute terms the 10 mm mesh is within {:.2} % of the {:.1} mm one for every mode, \
         the 20 mm mesh within {:.2} %. The test asserts monotone decrease and a change ratio above \
         2 per halving (rate > 1) for 20 → 10 → 5 mm.\n\n\
         **Timing**: `cargo bench -p railnoise --bench wheel_fe` (divan) times the mesh and \
         every mode below 6 kHz for n = 0 … 10 of the preset with 10 mm and 20 mm elements, and \
         meshing alone. About half of the time is assembly, half factorisations (one for the \
         shift, one for the inertia count per order) and Lanczos.\n\n{ROUND_TRIP}",
        convergence.frequencies,
        convergence.rates,
        100.0 * convergence.error_10mm,
        SIZES[SIZES.len() - 1] * 1e3,
        100.0 * convergence.error_20mm,
    )
}

fn modal_data(wheel: &ModalWheel) -> String {
    let sample = wheel.modes.iter().find(|m| m.order == 2);
    let (f, u, w, v) = sample.map_or((f64::NAN, f64::NAN, f64::NAN, f64::NAN), |m| {
        let s = m.contact_shape;
        (m.natural_frequency, s.radial, s.axial, s.circumferential)
    });
    MODAL_DATA_TEMPLATE
        .replace("{mass}", &format!("{:.2}", wheel.wheel_mass))
        .replace("{f}", &format!("{f:.2}"))
        .replace("{u}", &format!("{u:.4}"))
        .replace("{w}", &format!("{w:.4}"))
        .replace("{v}", &format!("{v:.4}"))
}

/// The range of |U| at the contact point over the n ≥ 2 radial modes [kg^-1/2].
fn radial_shape_range(wheel: &ModalWheel) -> (f64, f64) {
    wheel
        .modes
        .iter()
        .filter(|m| m.order >= 2 && m.family == ModeFamily::Radial)
        .map(|m| m.contact_shape.radial.abs())
        .fold((f64::INFINITY, 0.0), |(lo, hi), u| (lo.min(u), hi.max(u)))
}

/// The lowest mode whose largest contact-point component is radial.
fn first_radial(wheel: &ModalWheel) -> Option<(u32, f64)> {
    wheel
        .modes
        .iter()
        .filter(|m| m.family == ModeFamily::Radial && m.order >= 1)
        .map(|m| (m.order, m.natural_frequency))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// The whole page.
pub fn document() -> Result<String> {
    let preset = WheelSection::uic_920_freight().outline()?;
    let fine = mesh(&preset, ELEMENT_SIZE)?;
    let fixed = analyse(ELEMENT_SIZE, &ModalOptions::default())?;
    let axle = UNSPRUNG_MASS - fixed.wheel_mass;
    let on_axle = analyse(
        ELEMENT_SIZE,
        &ModalOptions {
            hub: HubBoundary::Mass { mass: axle },
            max_order: 1,
            ..ModalOptions::default()
        },
    )?;
    let convergence = convergence()?;
    let mut text = String::new();
    text.push_str(&intro());
    text.push_str(&method());
    text.push_str(&preset_text(fixed.wheel_mass));
    let limit_order = ModalOptions::default().max_order;
    let highest = highest_order(&fixed);
    let (u_low, u_high) = radial_shape_range(&fixed);
    let _ = write!(
        text,
        "## Modes below 6 kHz\n\n\
         Fixed bore, steel (E = 210 GPa, ν = 0.3, ρ = 7850 kg/m³), {:.0} mm elements ({} elements, \
         {} nodes, {} DOFs per order), orders n = 0 … {limit_order} (no mode below 6 kHz above \
         n = {highest}, so the basis is complete in n). {} modes (each n ≥ 1 entry is a pair).\n\n{}\n\
         Contact-point shapes (mass-normalised, kg^-1/2; radial = vertical at the contact point). \
         The radial column is what vertical roughness excites; from about {:.1} kHz the n ≥ 2 \
         radial modes (|U| ≈ {u_low:.2}–{u_high:.2} kg^-1/2) dominate it, as section 5.1 says.\n\n{}\n",
        ELEMENT_SIZE * 1e3,
        fine.elements.len(),
        fine.nodes.len(),
        3 * fine.nodes.len(),
        fixed.modes.len(),
        overview(&fixed),
        first_radial(&fixed).map_or(f64::NAN, |m| m.1 / 1e3),
        detail(&fixed),
    );
    let _ = write!(
        text,
        "With the hub on an axle share of {UNSPRUNG_MASS:.0} − {:.0} = {axle:.0} kg \
         (`HubBoundary::Mass`; the paper's M_w = {UNSPRUNG_MASS:.0} kg per wheel), orders n = 0 and 1 \
         change; n ≥ 2 do not (the bore is held for them):\n\n{}\n",
        fixed.wheel_mass,
        detail(&on_axle),
    );
    text.push_str(&paper_comparison(&fixed));
    text.push_str(&checks(&convergence));
    text.push_str(&modal_data(&fixed));
    text.push_str(NOT_DONE);
    Ok(text)
}

fn paper_comparison(wheel: &ModalWheel) -> String {
    let (order, f) = first_radial(wheel).unwrap_or((0, f64::NAN));
    format!(
        "Compared with the paper: the paper's FE wheel (Fig. 8) has its \"first main, lightly \
         damped, resonance\" in the radial receptance at 1688 Hz (section 5.3). Here the first \
         mode with a large radial component at the contact point is the n = {order} radial mode at \
         {f:.0} Hz, {:+.0} %; the idealised section (straight web, rectangular rim without \
         chamfers or tread cone) is stiffer in-plane than a real curved-web wheel, and the paper \
         does not give its wheel's dimensions. No test compares these two numbers.\n\n",
        100.0 * (f / 1688.0 - 1.0)
    )
}

fn intro() -> String {
    format!(
        "# Wheel modes from the axisymmetric finite-element model\n\n\
         Generated by `{REGENERATE}`; do not edit by hand. Section 6.2 of Wu & Thompson (2002) \
         computes the noise with the wheel \"represented by its full modal basis in the frequency \
         range up to 6 kHz, determined from a finite element model\". This page documents how \
         `railnoise::wheel::fe` computes that basis, the modes of the UIC 920 mm freight-wheel \
         preset, and the checks behind them. Conventions (directions, the two orientations of \
         each n ≥ 1 mode, mass normalisation, the receptance and its damping) are stated once in \
         the doc comment of `railnoise::wheel::modal`.\n\n\
         ```rust\n\
         use railnoise::wheel::fe::{{mesh, modal_analysis, Material, ModalOptions, WheelSection}};\n\
         use railnoise::wheel::ContactDirection;\n\n\
         let section = WheelSection::uic_920_freight().outline()?;      // or any SectionPolygon\n\
         let wheel = modal_analysis(&mesh(&section, 0.01)?, &Material::steel(), &ModalOptions::default())?;\n\
         let alpha = wheel.receptance(omega, ContactDirection::Radial, ContactDirection::Radial);\n\
         let json = wheel.to_json()?;                                    // ModalWheel::from_json reads it back\n\
         ```\n\n\
         From the command line, `railnoise wheel-modes [SCENARIO.toml]` solves the model of a \
         scenario's `[modal_wheel]` table (or the preset) and writes the modes (`modes.csv`, \
         `modes.json`), the mesh, the frequencies by order and the contact-point receptances.\n\n\
         The receptance of a wheel solved with its bore held adds the wheelset's rigid-body \
         motion, −1/(m ω²) in the radial and axial directions with m the unsprung mass per wheel \
         ({UNSPRUNG_MASS:.0} kg by default, the paper's M_w of Fig. 7; `axle_mass_kg`): without it a \
         held bore makes the wheel look infinitely heavy below its first mode, where the lumped \
         wheels of Figs. 7 and 15 are mass-like.\n\n"
    )
}

/// Text of the method (element, mesh, eigenproblem, hub, labels, damping).
const METHOD: &str = r#"## Method

- **Element.** Nine-node Lagrange quadrilaterals in the (r, z) cross-section with three
  displacement components (U radial, W axial, V circumferential) of circumferential Fourier
  order n: u_r = U cos nθ, u_z = W cos nθ, u_θ = V sin nθ. Full 3 × 3 Gauss integration,
  consistent mass, isotropic linear elasticity. Orders decouple exactly, so each n is its own
  eigenproblem K φ = ω² M φ; the sine and cosine orientations of an n ≥ 1 mode have the same
  matrices and are solved once (for n = 0, V is torsion and decouples from U, W).
- **Mesh.** The outline polygon is divided into segments of at most twice the target element
  size, the inside filled with a triangular lattice of that spacing, and the points joined by
  a constrained Delaunay triangulation (ear clipping + Lawson flips: the triangulation never
  leaves the polygon). Each triangle is split into three quadrilaterals through its centroid,
  which are then given mid-side and centre nodes. Any simple polygon gets an all-quadrilateral
  mesh this way; mid-side nodes on the outline lie on its straight edges, so the mesh volume
  equals the polygon's (checked to 1e-12).
- **Eigenproblem.** Sparse shift-invert Lanczos in the M inner product with full
  reorthogonalisation, the shift at σ = −ω²_limit/2 (positive definite even for a free wheel).
  The number of modes below the limit is taken from the inertia of K − ω²_limit M (negative
  pivots of a sparse LDLᵀ, faer's simplicial factorisation: Sylvester's law, the Sturm
  check of FE codes); Lanczos restarts, deflated against the converged vectors, until that
  count is reached, which also finds both copies of repeated eigenvalues (a free wheel's n = 1
  translation and tilt are both at 0 Hz).
- **Hub.** `HubBoundary::Fixed` (default): bore nodes held (rigid, immovable axle).
  `Free`: nothing held. `Mass { mass }`: the bore moves rigidly with an axle share of mass
  `mass` along the axle (n = 0) and across it (n = 1); the axle's rotations are held (its
  rotational inertia with the other wheel 1.5 m away is large) and so is the bore for n ≥ 2.
  The "bore" is the set of outline nodes at the smallest radius.
- **Labels.** Family = the component with most kinetic energy (axial when W carries at least
  half); nodal circles = sign changes of the dominant component along the radius after
  averaging it (mass-weighted) over the section at each radius, ignoring radii below 10 % of
  its peak. They are labels only: strongly coupled modes (for example the two n = 2 modes near
  1.9 and 2.1 kHz, or the n = 0 modes when the hub moves) can be named differently from the
  TWINS convention.
- **Damping.** Loss factor 1e-4 for n ≥ 2 (section 5.1, "loss factors around 1e-4"); n = 0 and
  n = 1 modes move the hub and are damped by the axle: η = 2e-3 and 2e-2 (damping ratios 1e-3
  and 1e-2, the values used with TWINS for these orders according to Thompson, *Railway Noise
  and Vibration*, 2009, ch. 5; not yet checked against the book's text). `DampingRule` sets them; every `WheelMode::loss_factor` can also be
  edited.

"#;

/// The preset's dimensions and their sources, before the computed mass.
const PRESET_BEFORE_MASS: &str = r#"## The UIC 920 mm freight-wheel preset

`WheelSection::uic_920_freight()` is an idealised section: hub and rim rectangles, a straight
web, a trapezoidal flange, 25 mm fillets where the web meets hub and rim. Axial positions z
are from the taping line (where the contact point is), positive towards the field side.

| dimension | value | source |
|---|---|---|
| tread (rolling) radius | 460 mm | the paper's r = 0.46 m (section 4.3); nominal Ø920 mm |
| rim width | 135 mm | standard UIC rim width (EN 13715 / UIC 510-2) |
| taping line from the back of the rim | 70 mm | standard (EN 13715, profile S1002) |
| flange height | 28 mm | nominal S1002 flange height |
| flange width, root / tip | 45 / 15 mm | trapezoid 32.5 mm wide 10 mm above the tread (nominal S1002 flange thickness) |
| rim depth below the tread | 65 mm | 40 mm radial wear (Ø920 → Ø840 mm) plus a 25 mm residual rim |
| bore radius | 100 mm | Ø200 mm wheel seat, typical of 22.5 t freight axles |
| hub outer radius, hub width | 145 mm, 175 mm | engineering estimate |
| web thickness | 28 mm | engineering estimate |
| web mid-plane, hub mid-width (z) | −15 mm, −5 mm | engineering estimate (towards the flange) |
| fillet radius | 25 mm | engineering estimate |

None of the estimates is taken from a drawing of a particular wheel; the preset is meant to
have the mass and the modal pattern of a Ø920 mm freight wheel, not to reproduce one.

"#;

/// The reference range of the preset's mass, after the computed mass.
const PRESET_AFTER_MASS: &str = r#" (polygon volume × 7850 kg/m³; the mesh gives the same to 1e-12).
Reference range: a railway wheel separated from its axle weighs 800–900 lb, 362–408 kg
(train-wheels.com, "train wheel weight"); published figures for Indian Railways wheels run
from 326 kg (LHB coach wheel) to 384–394 kg (broad-gauge wagon wheels) (News18 Lokmat,
"how much does a train wheel weigh"). Ø920 mm monobloc freight wheels therefore lie between
about 330 and 410 kg; an idealised straight-web section without the reinforced hub boss of a
forged wheel sits at the light end. Independently, the paper's unsprung mass of 600 kg per
wheel (Fig. 7: the wheel plus half the axle and bearings, a freight axle weighing roughly
400–500 kg) bounds the wheel well below 600 kg. The acceptance test checks 330–410 kg.

"#;

fn method() -> String {
    METHOD.to_string()
}

fn preset_text(mass: f64) -> String {
    format!("{PRESET_BEFORE_MASS}**Mass: {mass:.1} kg**{PRESET_AFTER_MASS}")
}

/// The patch test, as `patch_test_reproduces_uniform_strain_exactly` asserts it.
const PATCH_TEST: &str = r#"**Patch test.** A 2 × 2 patch of distorted straight-sided elements with the boundary held at a
field of uniform Cartesian strain (n = 0: radial and axial stretch plus rigid rotation; n = 1:
the shear u_x = cz, u_z = cx plus a translation; n = 2: the stretch u_x = εx): the interior
nodes reproduce the field to round-off (assertion 1e-10 of the field's size).

"#;

/// Why the observed rates fall below the elements' order.
const CORNERS: &str = r#"Between 20 and 5 mm the rate is about 3 (quadratic elements reach 4 on smooth solutions);
it then falls towards the asymptotic rate set by the corners of the section, 2λ with λ the
Williams singularity exponent: λ = 0.71 where the clamped bore meets the free hub faces
(rate 1.42), λ = 0.68 at the re-entrant flange root (223°, rate 1.37), λ = 0.80 at the
vertices of the polygonal fillets (202.5°, rate 1.6). The n = 0 modes from 10 to 2.5 mm
(`--example wheel_modes -- corners`) converge at rates 1.2–1.45 with or without the flange,
and 0.5–1.0 with sharp (unfilleted) web corners (λ = 0.54 for 270°, rate 1.09), so the bore
corners are what limits the preset. "#;

/// The JSON round trip and the bad-input checks.
const ROUND_TRIP: &str = r#"**JSON round trip.** Modes written with `to_json` and read with `from_json` are identical
(serde_json's `float_roundtrip` parsing), and so are their receptances, bit for bit.

**Bad input.** Self-intersecting or degenerate outlines, a folded element (non-positive
Jacobian at an integration point), a non-physical material (ν outside (−1, 0.5), E or ρ ≤ 0)
and a frequency limit below the first mode (the error names the first mode's frequency) are
reported with the offending values.

"#;

/// The modal data format; `{mass}`, `{f}`, `{u}`, `{w}`, `{v}` are filled from the preset.
const MODAL_DATA_TEMPLATE: &str = r#"## Modal data files

`ModalWheel::to_json` / `from_json` (the library does no file I/O). Keys carrying a unit say
so; shapes are mass-normalised [kg^-1/2]; `surface_shape` (U, W, V at `surface_nodes_m`, the
outline nodes in order from the contact point) is for the radiation model and may be left out
by users who bring modes from another FE package.

```json
{
  "contact_point_m": [0.46, 0.0],
  "frequency_limit_hz": 6000.0,
  "wheel_mass_kg": {mass},
  "surface_nodes_m": [[0.46, 0.0], ...],
  "modes": [
    {
      "order": 2,
      "natural_frequency_hz": {f},
      "loss_factor": 0.0001,
      "family": "axial",
      "nodal_circles": 0,
      "contact_shape": { "radial": {u}, "axial": {w}, "circumferential": {v} },
      "surface_shape": [[{u}, {w}, {v}], ...]
    }
  ]
}
```

"#;

/// What the model leaves out.
const NOT_DONE: &str = r#"## Not done here

- The wheel's rotation (gyroscopic splitting of the n ≥ 1 pairs) and the coupling of the
  wheel with the axle's own flexibility.
- A residual (static) correction for modes above the limit: the modal sum is truncated at the
  limit, as in section 6.2 (the modes up to 6 kHz); near 6 kHz the truncated modes' stiffness-like contribution is
  missing. (A point force on a 3D solid has no finite static compliance, so such a correction
  needs the contact patch size.)
- Curved element edges: polygonal outlines only (fillets are 4-segment polygons).
"#;
