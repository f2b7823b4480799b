//! Contact-point receptances of wheel models (Fig. 8): the curves and their plot.

use std::f64::consts::TAU;

use anyhow::Result;
use num_complex::Complex64;
use railnoise::spectrum::log_spaced;
use railnoise::wheel::LumpedWheel;
use railnoise::wheel::{ContactDirection, ModalWheel};

use crate::chart::{receptance_figure, Figure, ReceptanceCurve, Stroke};

/// One wheel receptance to tabulate and draw.
pub struct WheelCurve<'a> {
    /// Legend entry.
    pub label: String,
    /// Column prefix in the CSV, e.g. `two_mass`.
    pub key: String,
    /// The receptance [m/N] at angular frequency ω [rad/s].
    pub receptance: Box<dyn Fn(f64) -> Complex64 + 'a>,
    /// Line style.
    pub stroke: Stroke,
}

/// The lumped wheels of the paper: Fig. 7 and Fig. 15.
pub fn paper_wheels<'a>() -> Vec<WheelCurve<'a>> {
    let (two, three) = (LumpedWheel::two_mass(), LumpedWheel::three_mass());
    vec![
        WheelCurve {
            label: "two-mass wheel (Fig. 7)".into(),
            key: "two_mass".into(),
            receptance: Box::new(move |w| two.receptance(w)),
            stroke: Stroke::Dashed,
        },
        WheelCurve {
            label: "three-mass wheel (Fig. 15)".into(),
            key: "three_mass".into(),
            receptance: Box::new(move |w| three.receptance(w)),
            stroke: Stroke::Dashed,
        },
    ]
}

/// The modal wheel's radial and axial point receptances.
pub fn modal_wheel_curves(wheel: &ModalWheel) -> Vec<WheelCurve<'_>> {
    use ContactDirection::{Axial, Radial};
    vec![
        WheelCurve {
            label: "finite-element wheel, radial".into(),
            key: "finite_element_radial".into(),
            receptance: Box::new(move |w| wheel.receptance(w, Radial, Radial)),
            stroke: Stroke::Solid,
        },
        WheelCurve {
            label: "finite-element wheel, axial".into(),
            key: "finite_element_axial".into(),
            receptance: Box::new(move |w| wheel.receptance(w, Axial, Axial)),
            stroke: Stroke::Solid,
        },
    ]
}

/// Frequencies of the tables: 10 Hz to 10 kHz, 200 per decade (the lightly damped peaks of a
/// modal wheel are a few hertz wide).
pub fn frequencies() -> Vec<f64> {
    log_spaced(10.0, 10_000.0, 200)
}

/// Magnitude and phase against log frequency, like Fig. 8.
pub fn receptance_plot(curves: &[WheelCurve]) -> Result<Figure> {
    let f = frequencies();
    let drawn: Vec<ReceptanceCurve> = curves
        .iter()
        .map(|c| ReceptanceCurve {
            label: c.label.clone(),
            values: f.iter().map(|&v| (c.receptance)(TAU * v)).collect(),
            stroke: c.stroke,
        })
        .collect();
    receptance_figure(
        "Wheel receptance at the contact point (Fig. 8)",
        &f,
        &drawn,
        true,
    )
}
